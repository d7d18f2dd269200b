// DFG 2D channel with the cylinder (Schäfer & Turek 1996): cell and node counts, nodes of the
// cylinder on the exact circle, the discrete area equal to its closed form and within 1e-8 of the
// exact channel-minus-disk area for quad9 at level 1, face sets covering the boundary with
// outward normals, and the quality the layout is designed for (small cells at the cylinder,
// bounded aspect ratios, smooth size transitions).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "GeneratorChecks.hpp"
#include "core/mesh/generators/Shapes.hpp"

namespace fsci::core {
namespace {

using Vec2 = Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;
// Schäfer & Turek (1996), benchmark 2D-1/2D-2 geometry.
constexpr double kL = 2.2, kH = 0.41, kCx = 0.2, kCy = 0.2, kR = 0.05;

// Level-0 layout (DfgChannel.cpp): 10 cells per quarter of the cylinder, 6 radial, square of
// half-width 0.1 (cell size h = 0.02): 5 cells upstream, 5 below, 6 above (0.11 / 0.02 = 5.5,
// rounded up), round(1.9 ln 5 / (0.02 * 4)) = 38 downstream:
// 240 (O-grid) + 5 * 21 + 10 * 11 + 38 * 21 = 1253 cells.
constexpr int kLevel0Cells = 1253;
constexpr int kLevel0CylinderFaces = 40;

struct DfgCase {
  CellType type;
  int level;
};

class DfgChannel : public ::testing::TestWithParam<DfgCase> {};

TEST_P(DfgChannel, CountsCircleAreaAndFaceSets) {
  const auto [type, level] = GetParam();
  DfgChannelParams p;
  p.type = type;
  p.level = level;
  const Mesh mesh = make_dfg_channel(p);
  ASSERT_EQ(mesh.dim, 2);
  ASSERT_EQ(mesh.blocks.size(), 1u);
  EXPECT_EQ(mesh.blocks[0].name, "fluid");
  EXPECT_EQ(mesh.blocks[0].type, type);
  EXPECT_TRUE(find_inverted_cells(mesh).empty());

  const int f = 1 << level;
  const int quads = kLevel0Cells * f * f;
  EXPECT_EQ(mesh.num_cells(), (is_simplex(type) ? 2 : 1) * quads);
  const CellBlock boundary = extract_boundary(mesh);
  // Quadrilateral skeleton of an annulus (Euler characteristic 0): V - E + C = 0 and
  // 4 C = 2 E - E_boundary, so V = C + E_b / 2, E = 2 C + E_b / 2.
  const long Eb = boundary.num_cells(), V = quads + Eb / 2, E = 2L * quads + Eb / 2;
  long nodes = V;
  if (cell_order(type) == 2) nodes = V + E + (type == CellType::quad8 ? 0 : quads);
  EXPECT_EQ(mesh.num_nodes(), nodes);

  const CellBlock* cyl = mesh.find_face_set("cylinder");
  ASSERT_NE(cyl, nullptr);
  const int ncyl = kLevel0CylinderFaces * f;
  EXPECT_EQ(cyl->num_cells(), ncyl);
  for (int node : mesh.face_set_nodes("cylinder"))
    EXPECT_NEAR(std::hypot(mesh.node(node)[0] - kCx, mesh.node(node)[1] - kCy), kR, 1e-15);

  // Straight sides are exact; the disk lost by the cylinder's edges is pi r^2 minus one arc
  // segment deficit (chord or parabola) per cylinder face.
  const double exact = kL * kH - kPi * kR * kR;
  const double discrete =
      exact + ncyl * testing::arc_segment_deficit(kR, 2 * kPi / ncyl, cell_order(type));
  EXPECT_NEAR(mesh_volume(mesh), discrete, 1e-13 * exact);
  if (cell_order(type) == 2 && level >= 1) {
    EXPECT_NEAR(mesh_volume(mesh), exact, 1e-8 * exact);  // the brief's accuracy target
  }

  testing::expect_sets_cover_boundary<2>(mesh, {"inflow", "outflow", "walls", "cylinder"});
  struct Side {
    const char* name;
    std::function<bool(const Vec2&, const Vec2&)> ok;  // position and normal at face centre
  };
  const Side sides[] = {
      {"inflow",
       [](const Vec2& x, const Vec2& n) {
         return std::abs(x[0]) < 1e-14 && (n - Vec2(-1, 0)).norm() < 1e-14;
       }},
      {"outflow",
       [](const Vec2& x, const Vec2& n) {
         return std::abs(x[0] - kL) < 1e-14 && (n - Vec2(1, 0)).norm() < 1e-14;
       }},
      {"walls",
       [](const Vec2& x, const Vec2& n) {
         return (std::abs(x[1]) < 1e-14 && (n - Vec2(0, -1)).norm() < 1e-14) ||
                (std::abs(x[1] - kH) < 1e-14 && (n - Vec2(0, 1)).norm() < 1e-14);
       }},
      // Out of the fluid = into the cylinder. At the centre of an edge (chord or parabola
      // through nodes spaced evenly in angle) the normal is exactly radial, by symmetry.
      {"cylinder",
       [](const Vec2& x, const Vec2& n) {
         const Vec2 in = Vec2(kCx, kCy) - x;
         return n.dot(in) > (1 - 1e-12) * in.norm();
       }},
  };
  for (const Side& s : sides) {
    const CellBlock* fs = mesh.find_face_set(s.name);
    ASSERT_NE(fs, nullptr) << s.name;
    EXPECT_EQ(testing::count_faces_failing<2>(mesh, *fs, s.ok), 0) << s.name;
    testing::expect_normals_leave_parent<2>(mesh, *fs);
  }
  // Boundary lengths: 2 walls of 2.2, inflow and outflow of 0.41.
  EXPECT_NEAR(testing::face_set_measure<2>(mesh, *mesh.find_face_set("walls")), 2 * kL, 1e-12);
  EXPECT_NEAR(testing::face_set_measure<2>(mesh, *mesh.find_face_set("inflow")), kH, 1e-13);
  EXPECT_NEAR(testing::face_set_measure<2>(mesh, *mesh.find_face_set("outflow")), kH, 1e-13);
}

INSTANTIATE_TEST_SUITE_P(TypesAndLevels, DfgChannel,
                         ::testing::Values(DfgCase{CellType::quad4, 0}, DfgCase{CellType::quad8, 0},
                                           DfgCase{CellType::quad9, 0}, DfgCase{CellType::quad9, 1},
                                           DfgCase{CellType::quad9, 2}, DfgCase{CellType::tri3, 0},
                                           DfgCase{CellType::tri6, 1}),
                         [](const auto& info) {
                           return std::string(cell_name(info.param.type)) + "_level" +
                                  std::to_string(info.param.level);
                         });

// Quality of the quadrilateral layout, measured on the corner nodes (design in DfgChannel.cpp):
//  - cells at the cylinder are small: the first layer is thinner than the tangential size
//    2 pi r / 40 = 0.0079 (level 0) at the middle of each O-grid side (0.57 of it) and at most
//    1.3 times it on the O-grid diagonals (1.05; the ring is 1.83 times wider there);
//  - aspect ratio (longest / shortest edge) below 5.5: the worst cells are the last downstream
//    ones of the top row, 5 h long and 0.11 / 6 = 0.92 h high (5.46);
//  - smooth sizes: neighbouring cells differ in area by less than a factor 1.7. The largest
//    jump is from the ring's last layer (0.67 h thick, tangential size ~0.9 h) to the h x h
//    patches around the square (1.6); inside the ring radial growth 3^(1/5) = 1.25 per layer
//    times tangential growth ~1.2 stays below that.
TEST(DfgChannelQuality, SmallCellsAtCylinderModerateAspectSmoothSizes) {
  for (int level : {0, 1}) {
    DfgChannelParams p;
    p.type = CellType::quad4;
    p.level = level;
    const Mesh mesh = make_dfg_channel(p);
    const CellBlock& b = mesh.blocks[0];
    auto pt = [&](int n) { return Vec2(mesh.node(n)[0], mesh.node(n)[1]); };
    std::vector<double> area(b.num_cells());
    double max_aspect = 0;
    std::map<std::pair<int, int>, std::vector<int>> edge_cells;
    for (int c = 0; c < b.num_cells(); ++c) {
      auto v = b.cell(c);
      double lo = 1e300, hi = 0, a = 0;
      for (int i = 0; i < 4; ++i) {
        const Vec2 p0 = pt(v[i]), p1 = pt(v[(i + 1) % 4]);
        lo = std::min(lo, (p1 - p0).norm());
        hi = std::max(hi, (p1 - p0).norm());
        a += 0.5 * (p0[0] * p1[1] - p1[0] * p0[1]);
        edge_cells[{std::min(v[i], v[(i + 1) % 4]), std::max(v[i], v[(i + 1) % 4])}].push_back(c);
      }
      area[c] = a;
      max_aspect = std::max(max_aspect, hi / lo);
    }
    double max_jump = 1;
    for (const auto& [edge, cells] : edge_cells)
      if (cells.size() == 2)
        max_jump = std::max(
            max_jump, std::max(area[cells[0]] / area[cells[1]], area[cells[1]] / area[cells[0]]));
    EXPECT_LT(max_aspect, 5.5) << "level " << level;
    EXPECT_LT(max_jump, 1.7) << "level " << level;

    // First cell layer on the cylinder; the tangential size halves with each level.
    const double tangential = 2 * kPi * kR / (kLevel0CylinderFaces << level);
    const CellBlock& cyl = *mesh.find_face_set("cylinder");
    std::set<int> on_circle;
    for (int n : mesh.face_set_nodes("cylinder")) on_circle.insert(n);
    double min_radial = 1e300, max_radial = 0;
    for (int f = 0; f < cyl.num_cells(); ++f) {
      auto v = b.cell(cyl.parent_cell[f]);
      for (int i = 0; i < 4; ++i) {
        const int a = v[i], c = v[(i + 1) % 4];
        if (on_circle.count(a) == on_circle.count(c)) continue;  // not a radial edge
        min_radial = std::min(min_radial, (pt(a) - pt(c)).norm());
        max_radial = std::max(max_radial, (pt(a) - pt(c)).norm());
      }
    }
    EXPECT_LT(min_radial, 0.7 * tangential) << "level " << level;
    EXPECT_LT(max_radial, 1.3 * tangential) << "level " << level;
  }
}

// Explicit cell counts: cells_per_quarter = 20 and radial_cells = 12 are level 1 exactly;
// coarser meshes scale every Cartesian count with q / 10 (rounded); radial_grading and
// outflow_coarsening set the ratio of the last to the first cell of the O-grid's radial lines
// and of the downstream column.
TEST(DfgChannelCounts, ExplicitCountsMatchLevelsAndScale) {
  DfgChannelParams l1;
  l1.level = 1;
  l1.type = CellType::quad9;
  DfgChannelParams e = l1;
  e.level = 0;
  e.cells_per_quarter = 20;
  e.radial_cells = 12;
  const Mesh a = make_dfg_channel(l1), b = make_dfg_channel(e);
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  ASSERT_EQ(a.num_cells(), b.num_cells());
  double dmax = 0;
  for (int n = 0; n < a.num_nodes(); ++n)
    dmax = std::max(dmax, std::hypot(a.node(n)[0] - b.node(n)[0], a.node(n)[1] - b.node(n)[1]));
  EXPECT_EQ(dmax, 0.0);

  // q = 6, mr = 4, downstream coarsening 20: O-grid 4 * 6 * 4 = 96 cells; Cartesian counts
  // scaled by 0.6 from level 0 (5 upstream, 5 below, 6 above -> 3, 3, 4) and the downstream
  // count round(1.9 ln 20 / (0.02 * 19)) = 15 -> 9:
  // 96 + 3 * (3 + 6 + 4) + 6 * (3 + 4) + 9 * (3 + 6 + 4) = 294 cells.
  DfgChannelParams c;
  c.type = CellType::quad9;
  c.cells_per_quarter = 6;
  c.radial_cells = 4;
  c.outflow_coarsening = 20;
  const Mesh m = make_dfg_channel(c);
  EXPECT_EQ(m.num_cells(), 294);
  EXPECT_TRUE(find_inverted_cells(m).empty());
  EXPECT_EQ(m.find_face_set("cylinder")->num_cells(), 24);
  for (int node : m.face_set_nodes("cylinder"))
    EXPECT_NEAR(std::hypot(m.node(node)[0] - kCx, m.node(node)[1] - kCy), kR, 1e-15);
  const double exact = kL * kH - kPi * kR * kR;
  EXPECT_NEAR(mesh_volume(m), exact + 24 * testing::arc_segment_deficit(kR, 2 * kPi / 24, 2),
              1e-13 * exact);
  testing::expect_sets_cover_boundary<2>(m, {"inflow", "outflow", "walls", "cylinder"});
}

TEST(DfgChannelCounts, GradingAndCoarseningRatios) {
  DfgChannelParams p;
  p.type = CellType::quad4;
  p.cells_per_quarter = 8;
  p.radial_cells = 5;
  p.radial_grading = 4.0;
  p.outflow_coarsening = 12.0;
  const Mesh m = make_dfg_channel(p);
  // Radial line through (cx + r, cy) (the O-grid's symmetry line, y = cy): nodes at x > cx.
  std::vector<double> xr, xd;
  for (int n = 0; n < m.num_nodes(); ++n) {
    const double x = m.node(n)[0], y = m.node(n)[1];
    if (std::abs(y - kCy) > 1e-12) continue;
    if (x > kCx && x < kCx + 2 * kR + 1e-12) xr.push_back(x);
    if (x >= kCx + 2 * kR - 1e-12) xd.push_back(x);
  }
  std::sort(xr.begin(), xr.end());
  std::sort(xd.begin(), xd.end());
  ASSERT_EQ(xr.size(), 6u);  // 5 radial cells
  EXPECT_NEAR((xr[5] - xr[4]) / (xr[1] - xr[0]), 4.0, 1e-9);
  ASSERT_GE(xd.size(), 3u);
  const size_t k = xd.size() - 1;
  EXPECT_NEAR((xd[k] - xd[k - 1]) / (xd[1] - xd[0]), 12.0, 1e-9);
  EXPECT_NEAR(xd[k], kL, 1e-12);
}

TEST(DfgChannelInput, RejectsBadParameters) {
  DfgChannelParams p;
  p.cylinder_center = {0.03, 0.2};
  EXPECT_THROW(make_dfg_channel(p), std::invalid_argument);
  p = {};
  p.type = CellType::tet4;
  EXPECT_THROW(make_dfg_channel(p), std::invalid_argument);
  p = {};
  p.level = -1;
  EXPECT_THROW(make_dfg_channel(p), std::invalid_argument);
  p = {};
  p.cells_per_quarter = -2;
  EXPECT_THROW(make_dfg_channel(p), std::invalid_argument);
  p = {};
  p.radial_grading = 0;
  EXPECT_THROW(make_dfg_channel(p), std::invalid_argument);
  p = {};
  p.outflow_coarsening = 0.5;
  EXPECT_THROW(make_dfg_channel(p), std::invalid_argument);
}

}  // namespace
}  // namespace fsci::core
