// Cook's membrane generator: exact area, node counts, face sets on the four sides with outward
// normals, the evaluation point (48, 52) as a node.
#include <gtest/gtest.h>

#include <cmath>

#include "GeneratorChecks.hpp"
#include "core/mesh/generators/Shapes.hpp"

namespace fsci::core {
namespace {

using Vec2 = Eigen::Vector2d;

struct CookCase {
  CellType type;
  int n;
};

class CooksMembrane : public ::testing::TestWithParam<CookCase> {};

int expected_nodes(CellType t, int n) {
  switch (t) {
    case CellType::quad4:
    case CellType::tri3:
      return (n + 1) * (n + 1);
    case CellType::quad8:
      return (2 * n + 1) * (2 * n + 1) - n * n;  // no cell centres
    default:
      return (2 * n + 1) * (2 * n + 1);  // quad9, tri6
  }
}

TEST_P(CooksMembrane, GeometryTopologyAndFaceSets) {
  const auto [type, n] = GetParam();
  const Mesh mesh = make_cooks_membrane(n, type);
  ASSERT_EQ(mesh.dim, 2);
  ASSERT_EQ(mesh.blocks.size(), 1u);
  EXPECT_EQ(mesh.blocks[0].name, "membrane");
  EXPECT_EQ(mesh.blocks[0].type, type);
  EXPECT_EQ(mesh.num_cells(), is_simplex(type) ? 2 * n * n : n * n);
  EXPECT_EQ(mesh.num_nodes(), expected_nodes(type, n));
  EXPECT_TRUE(find_inverted_cells(mesh).empty());

  // Trapezoid with parallel sides 44 (x = 0) and 16 (x = 48), 48 apart: (44 + 16) * 48 / 2.
  // All cell edges are straight, so every cell type reproduces it to round-off.
  EXPECT_NEAR(mesh_volume(mesh), 1440.0, 1e-12 * 1440.0);

  using testing::count_faces_failing;
  for (const char* name : {"left", "right", "bottom", "top"}) {
    const CellBlock* f = mesh.find_face_set(name);
    ASSERT_NE(f, nullptr) << name;
    EXPECT_EQ(f->num_cells(), n) << name;
    testing::expect_normals_leave_parent<2>(mesh, *f);
  }
  testing::expect_sets_cover_boundary<2>(mesh, {"left", "right", "bottom", "top"});

  // Side lines and outward unit normals.
  const double lb = std::hypot(48.0, 44.0), lt = std::hypot(48.0, 16.0);
  struct Side {
    const char* name;
    Vec2 normal;
    double length;
    std::function<double(double, double)> line;  // zero on the side
  };
  const Side sides[] = {
      {"left", Vec2(-1, 0), 44.0, [](double x, double) { return x; }},
      {"right", Vec2(1, 0), 16.0, [](double x, double) { return x - 48.0; }},
      {"bottom", Vec2(44, -48) / lb, lb, [](double x, double y) { return y - 44.0 / 48.0 * x; }},
      {"top", Vec2(-16, 48) / lt, lt, [](double x, double y) { return y - 44.0 - x / 3.0; }},
  };
  for (const Side& s : sides) {
    const CellBlock& f = *mesh.find_face_set(s.name);
    for (int node : mesh.face_set_nodes(s.name))
      EXPECT_NEAR(s.line(mesh.node(node)[0], mesh.node(node)[1]), 0.0, 1e-12) << s.name;
    EXPECT_EQ((count_faces_failing<2>(
                  mesh, f,
                  [&](const Vec2&, const Vec2& nrm) { return (nrm - s.normal).norm() < 1e-12; })),
              0)
        << s.name;
    EXPECT_NEAR(testing::face_set_measure<2>(mesh, f), s.length, 1e-12 * s.length) << s.name;
  }

  // The evaluation point (48, 52) is a node of the right side for even n.
  if (n % 2 == 0) {
    int hits = 0;
    for (int node : mesh.face_set_nodes("right"))
      if (std::hypot(mesh.node(node)[0] - 48.0, mesh.node(node)[1] - 52.0) < 1e-12) ++hits;
    EXPECT_EQ(hits, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllTypes, CooksMembrane,
    ::testing::Values(CookCase{CellType::quad4, 4}, CookCase{CellType::quad4, 5},
                      CookCase{CellType::quad8, 4}, CookCase{CellType::quad9, 8},
                      CookCase{CellType::quad9, 3}, CookCase{CellType::tri3, 6},
                      CookCase{CellType::tri6, 4}),
    [](const auto& info) {
      return std::string(cell_name(info.param.type)) + "_n" + std::to_string(info.param.n);
    });

TEST(CooksMembraneInput, RejectsBadArguments) {
  EXPECT_THROW(make_cooks_membrane(0, CellType::quad4), std::invalid_argument);
  EXPECT_THROW(make_cooks_membrane(4, CellType::hex8), std::invalid_argument);
}

}  // namespace
}  // namespace fsci::core
