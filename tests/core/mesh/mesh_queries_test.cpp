// extract_boundary, find_inverted_cells, mesh_volume and the cell lengths (smallest length,
// largest aspect ratio) on generated meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/mesh/CellLength.hpp"
#include "core/mesh/Mesh.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {
namespace {

TEST(MeshQueries, BoundaryCarriesParentsAndNoInteriorFaces) {
  const Mesh m = make_box({0, 0, 0}, {1, 1, 1}, {3, 3, 3}, CellType::tet10);
  const CellBlock b = extract_boundary(m, "skin");
  EXPECT_EQ(b.name, "skin");
  EXPECT_EQ(b.type, CellType::tri6);
  ASSERT_TRUE(b.has_parents());
  EXPECT_EQ(b.num_cells(), 6 * 2 * 9);
  // Every boundary node lies on the surface of the cube.
  for (int n : b.connectivity) {
    const double* x = m.node(n);
    bool on = false;
    for (int i = 0; i < 3; ++i) on = on || x[i] == 0.0 || x[i] == 1.0;
    EXPECT_TRUE(on);
  }
}

TEST(MeshQueries, VolumeOfCurvedQuadraticCells) {
  // Quarter annulus: hex27 with the exact circle at the nodes; volume error O(h^4).
  auto map = [](double u, double v, double w) {
    const double r = 1 + u, th = 0.5 * std::numbers::pi * v;
    return std::array<double, 3>{r * std::cos(th), r * std::sin(th), 2 * w};
  };
  const double exact = 0.25 * std::numbers::pi * 3 * 2;
  double e[2];
  for (int l = 0; l < 2; ++l) {
    StructuredParams p;
    p.type = CellType::hex27;
    p.n = {1, 2 << l, 1};
    e[l] = std::abs(mesh_volume(make_structured_3d(p, map)) - exact);
  }
  EXPECT_GT(std::log2(e[0] / e[1]), 3.7);
  EXPECT_LT(e[1], 1e-3);
}

TEST(MeshQueries, InvertedCellIsReported) {
  for (CellType t : {CellType::quad4, CellType::tri6, CellType::hex8, CellType::tet4,
                     CellType::hex27, CellType::quad9}) {
    Mesh m = cell_dim(t) == 2 ? make_rectangle(0, 0, 1, 1, 3, 3, t)
                              : make_box({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, t);
    ASSERT_TRUE(find_inverted_cells(m).empty());
    CellBlock& b = m.blocks[0];
    const int c = 2, npc = b.nodes_per_cell();
    // Swapping two vertices turns the cell inside out (quad/hex: two adjacent corners make a
    // bow-tie, simplices: the orientation flips).
    std::swap(b.connectivity[c * npc + 0], b.connectivity[c * npc + 1]);
    const auto bad = find_inverted_cells(m);
    ASSERT_EQ(bad.size(), 1u) << cell_name(t);
    EXPECT_EQ(bad[0].block, 0);
    EXPECT_EQ(bad[0].cell, c);
    EXPECT_LT(bad[0].min_detJ, 0.0);
  }
}

TEST(MeshQueries, MaxReportLimitsTheList) {
  Mesh m = make_rectangle(0, 0, 1, 1, 4, 4, CellType::quad4);
  for (double& x : m.coords) x = -x;  // a point reflection keeps orientation in 2D...
  EXPECT_TRUE(find_inverted_cells(m).empty());
  for (int n = 0; n < m.num_nodes(); ++n) m.node(n)[0] *= -1;  // ...a mirror does not
  EXPECT_EQ(find_inverted_cells(m, 5).size(), 5u);
  EXPECT_EQ(find_inverted_cells(m, 0).size(), 16u);  // 0 = report all
  EXPECT_NEAR(mesh_volume(m), -1.0, 1e-14);          // signed volume
}

TEST(MeshQueries, SlightlyCurvedButValidCellPasses) {
  // A quad9 whose mid-edge node is pushed out keeps det J > 0; pushed far past the opposite
  // side, the Jacobian changes sign inside the cell and the cell is reported.
  Mesh m = make_rectangle(0, 0, 1, 1, 1, 1, CellType::quad9);
  const int mid = m.blocks[0].cell(0)[4];  // bottom mid-edge node (0.5, 0)
  m.node(mid)[1] = -0.2;
  EXPECT_TRUE(find_inverted_cells(m).empty());
  m.node(mid)[1] = 0.9;
  EXPECT_EQ(find_inverted_cells(m).size(), 1u);
}

// Longest over shortest edge: squares and cubes 1; 20 x 1 cut into 8 x 40 cells (2.5 x 0.025)
// 100, in quad4 and quad9 (the vertices count) and in 3D; a triangle of a square's half: sqrt 2.
TEST(MeshQueries, LargestCellAspectRatio) {
  EXPECT_NEAR(largest_cell_aspect_ratio(make_rectangle(0, 0, 1, 1, 4, 4, CellType::quad4)), 1.0,
              1e-12);
  EXPECT_NEAR(largest_cell_aspect_ratio(make_rectangle(0, 0, 20, 1, 8, 40, CellType::quad4)), 100.0,
              1e-9);
  EXPECT_NEAR(largest_cell_aspect_ratio(make_rectangle(0, 0, 20, 1, 8, 40, CellType::quad9)), 100.0,
              1e-9);
  EXPECT_NEAR(largest_cell_aspect_ratio(make_box({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, CellType::hex8)),
              1.0, 1e-12);
  EXPECT_NEAR(
      largest_cell_aspect_ratio(make_box({0, 0, 0}, {20, 1, 1}, {8, 40, 1}, CellType::hex27)),
      100.0, 1e-9);
  EXPECT_NEAR(largest_cell_aspect_ratio(make_rectangle(0, 0, 1, 1, 1, 1, CellType::tri3)),
              std::sqrt(2.0), 1e-12);
  EXPECT_EQ(largest_cell_aspect_ratio(Mesh{}), 0.0);
}

}  // namespace
}  // namespace fsci::core
