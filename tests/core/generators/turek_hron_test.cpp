// Turek-Hron FSI geometry (Turek & Hron 2006): cell counts, no inverted cells, face sets that
// cover the boundary with outward normals, nodes on the exact circle, the areas of the fluid
// and of the flag against their closed forms, and the flag's surface nodes identical in the
// fluid and the structure mesh (matching interfaces) at every level.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "GeneratorChecks.hpp"
#include "core/mesh/generators/TurekHron.hpp"

namespace fsci::core {
namespace {

// Turek & Hron (2006): channel 2.5 x 0.41, cylinder at (0.2, 0.2) of radius 0.05, flag of
// thickness 0.02 centred on y = 0.2 with its tip at x = 0.6.
constexpr double kL = 2.5, kH = 0.41, kCx = 0.2, kCy = 0.2, kR = 0.05, kA = 0.01, kTip = 0.6;

// Area of the flag outside the circle: int over |y - 0.2| < 0.01 of (0.6 - x_root(y)).
double flag_area() {
  const double circle_part = kA * std::sqrt(kR * kR - kA * kA) + kR * kR * std::asin(kA / kR);
  return 2 * kA * (kTip - kCx) - circle_part;
}

// Level 0 (TurekHron.cpp): ring 3 * 8 * 4 + 2 * 4 * 4 = 128, upstream 4 * (4 + 8 + 4) = 64,
// square column 8 * (4 + 4) = 64, flag column 12 * 16 = 192, wake 31 * 18 = 558.
constexpr int kLevel0Cells = 1006;
constexpr int kLevel0FlagCells = 32;

std::vector<std::array<double, 2>> sorted_nodes(const Mesh& m, const std::string& set) {
  std::vector<std::array<double, 2>> p;
  for (int n : m.face_set_nodes(set)) p.push_back({m.node(n)[0], m.node(n)[1]});
  std::sort(p.begin(), p.end());
  return p;
}

class TurekHron : public ::testing::TestWithParam<std::pair<CellType, int>> {};

TEST_P(TurekHron, ChannelAndFlag) {
  const auto [type, level] = GetParam();
  TurekHronParams p;
  p.type = type;
  p.level = level;
  const Mesh fluid = make_turek_hron_channel(p);
  const Mesh flag = make_turek_hron_flag(p);
  const int f = 1 << level;
  EXPECT_EQ(fluid.num_cells(), kLevel0Cells * f * f);
  EXPECT_EQ(flag.num_cells(), kLevel0FlagCells * f * f);
  EXPECT_TRUE(find_inverted_cells(fluid).empty());
  EXPECT_TRUE(find_inverted_cells(flag).empty());

  testing::expect_sets_cover_boundary<2>(fluid, {"inflow", "outflow", "walls", "cylinder", "flag"});
  testing::expect_sets_cover_boundary<2>(flag, {"root", "wet"});
  for (const char* s : {"inflow", "outflow", "walls", "cylinder", "flag", "obstacle"})
    testing::expect_normals_leave_parent<2>(fluid, *fluid.find_face_set(s));
  for (const char* s : {"root", "wet", "tip"})
    testing::expect_normals_leave_parent<2>(flag, *flag.find_face_set(s));
  EXPECT_EQ(
      fluid.find_face_set("obstacle")->num_cells(),
      fluid.find_face_set("cylinder")->num_cells() + fluid.find_face_set("flag")->num_cells());

  // Nodes of the circle on the circle, in both meshes.
  for (const auto& [m, s] : {std::pair{&fluid, "cylinder"}, std::pair{&flag, "root"}})
    for (int n : m->face_set_nodes(s))
      EXPECT_NEAR(std::hypot(m->node(n)[0] - kCx, m->node(n)[1] - kCy), kR, 1e-14) << s;

  // The interface: the same nodes on both sides.
  const auto a = sorted_nodes(fluid, "flag"), b = sorted_nodes(flag, "wet");
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k][0], b[k][0], 1e-14);
    EXPECT_NEAR(a[k][1], b[k][1], 1e-14);
  }
  EXPECT_EQ(static_cast<int>(a.size()), (cell_order(type) * (16 + 16 + 2) * f) + 1);

  // Areas: the discrete boundary replaces the circle's arcs by chords (quad4) or parabolas
  // through three points of the arc (quad9), which lie inside the circle: both domains (outside
  // the circle) gain those segments. The ring's faces are uniform in angle: 3 quarters of 8 f
  // faces and 2 x 4 f faces between the flag's corner (theta_f) and 45 degrees.
  const int order = cell_order(type);
  const double theta_f = std::asin(kA / kR), pi = std::numbers::pi;
  const double ring =
      3 * 8 * f * testing::arc_segment_deficit(kR, pi / 2 / (8 * f), order) +
      2 * 4 * f * testing::arc_segment_deficit(kR, (pi / 4 - theta_f) / (4 * f), order);
  const double exact_fluid = kL * kH - pi * kR * kR - flag_area();
  EXPECT_NEAR(mesh_volume(fluid), exact_fluid + ring, 1e-12) << "ring deficit " << ring;
  // The flag's root arc: 2 f faces uniform in angle.
  const double root = 2 * f * testing::arc_segment_deficit(kR, 2 * theta_f / (2 * f), order);
  EXPECT_NEAR(mesh_volume(flag), flag_area() + root, 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Levels, TurekHron,
                         ::testing::Values(std::pair{CellType::quad9, 0},
                                           std::pair{CellType::quad9, 1},
                                           std::pair{CellType::quad4, 0}));

}  // namespace
}  // namespace fsci::core
