// PointLocator: finds points in curved quadratic cells (where the chords of the corner nodes would
// miss them), inverts the isoparametric map to round-off, rejects points outside, and interpolates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/fem/ShapeFunctions.hpp"
#include "core/mesh/PointLocator.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {
namespace {

Mesh annulus(CellType t, int nr, int nt) {
  StructuredParams p;
  p.type = t;
  p.n = {nr, nt, 1};
  return make_structured_2d(p, [](double u, double v) {
    const double r = 1 + u, th = 2 * std::numbers::pi * v;
    return std::array<double, 2>{r * std::cos(th), r * std::sin(th)};
  });
}

std::array<double, 3> map_point(const Mesh& m, const PointLocation& loc) {
  const CellBlock& b = m.blocks[loc.block];
  double N[27];
  shape_values(b.type, loc.xi.data(), N);
  std::array<double, 3> x{0, 0, 0};
  for (int a = 0; a < b.nodes_per_cell(); ++a)
    for (int i = 0; i < 3; ++i) x[i] += N[a] * m.node(b.cell(loc.cell)[a])[i];
  return x;
}

TEST(PointLocator, CurvedQuad9Cells) {
  const int nt = 8;
  const Mesh m = annulus(CellType::quad9, 2, nt);
  const PointLocator loc(m);
  // Mid-angle of a cell, just inside the outer circle: inside the curved quad9 but outside the
  // chord between its corners (the chord is at radius 2 cos(pi/8) = 1.85).
  const double th = 2 * std::numbers::pi * 2.5 / nt, r = 1.99;
  const std::array<double, 3> x{r * std::cos(th), r * std::sin(th), 0};
  const auto found = loc.locate(x);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->cell, 2 * 2 + 1);  // cells are u-fastest: (i=1, j=2)
  const auto y = map_point(m, *found);
  EXPECT_NEAR(y[0], x[0], 1e-13);
  EXPECT_NEAR(y[1], x[1], 1e-13);
  EXPECT_LE(std::abs(found->xi[0]), 1.0);
  EXPECT_LE(std::abs(found->xi[1]), 1.0);
  // With straight quad4 cells the same point lies outside the mesh.
  const Mesh m4 = annulus(CellType::quad4, 2, nt);
  EXPECT_FALSE(PointLocator(m4).locate(x).has_value());
  // The hole and the far field are outside.
  EXPECT_FALSE(loc.locate({0.5, 0.1, 0}).has_value());
  EXPECT_FALSE(loc.locate({2.5, 0.0, 0}).has_value());
}

TEST(PointLocator, InterpolatesNodalFields) {
  for (CellType t : {CellType::quad9, CellType::quad8, CellType::tri6, CellType::quad4}) {
    const Mesh m = annulus(t, 3, 12);
    const PointLocator loc(m);
    // The nodal coordinates interpolate to the point itself (isoparametric), and a field in the
    // element's space is reproduced.
    std::vector<double> field(2 * m.num_nodes());
    for (int n = 0; n < m.num_nodes(); ++n) field[2 * n] = m.node(n)[0], field[2 * n + 1] = 3.0;
    // Radii inside the chords of the straight (quad4) cells too: 2 cos(pi/12) = 1.93.
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> ur(1.05, 1.9), ut(0, 2 * std::numbers::pi);
    for (int k = 0; k < 50; ++k) {
      const double r = ur(gen), th = ut(gen);
      const std::array<double, 3> x{r * std::cos(th), r * std::sin(th), 0};
      const auto v = loc.evaluate_at(x, field, 2);
      ASSERT_TRUE(v.has_value()) << cell_name(t) << " r=" << r << " th=" << th;
      EXPECT_NEAR((*v)[0], x[0], 1e-12);
      EXPECT_NEAR((*v)[1], 3.0, 1e-13);
    }
  }
}

TEST(PointLocator, NodesAndFacesAreFound) {
  const Mesh m = make_box({0, 0, 0}, {1, 1, 1}, {3, 3, 3}, CellType::tet10);
  const PointLocator loc(m);
  for (int n = 0; n < m.num_nodes(); n += 7) {
    const std::array<double, 3> x{m.node(n)[0], m.node(n)[1], m.node(n)[2]};
    const auto f = loc.locate(x);
    ASSERT_TRUE(f.has_value()) << "node " << n;
    const auto y = map_point(m, *f);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i], x[i], 1e-14);
  }
  EXPECT_FALSE(loc.locate({1.01, 0.5, 0.5}).has_value());
}

TEST(PointLocator, DistortedHex27) {
  StructuredParams p;
  p.type = CellType::hex27;
  p.n = {3, 3, 3};
  const Mesh m = make_structured_3d(p, [](double u, double v, double w) {
    return std::array<double, 3>{u + 0.1 * std::sin(std::numbers::pi * v) * w, v + 0.05 * u * u,
                                 w + 0.1 * std::sin(std::numbers::pi * u)};
  });
  const PointLocator loc(m);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> uni(0.02, 0.98);
  for (int k = 0; k < 40; ++k) {
    const double u = uni(gen), v = uni(gen), w = uni(gen);
    const std::array<double, 3> x{u + 0.1 * std::sin(std::numbers::pi * v) * w, v + 0.05 * u * u,
                                  w + 0.1 * std::sin(std::numbers::pi * u)};
    const auto f = loc.locate(x);
    ASSERT_TRUE(f.has_value());
    const auto y = map_point(m, *f);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i], x[i], 1e-13);
  }
}

}  // namespace
}  // namespace fsci::core
