// Nonlinear manufactured solution (Neo-Hooke, ~30% strain, ManufacturedSolution.hpp): optimal
// rates on the finest pair of meshes, L2 p+1 and H1 p, for p = 1 and p = 2 in 2D and 3D
// (tolerance 0.15). Triangles, tetrahedra and finer meshes: manufactured_long.cpp.
#include <gtest/gtest.h>

#include "ManufacturedSolution.hpp"

namespace fsci::structure {
namespace {

using core::CellType;

void expect_rates(CellType t, const std::vector<int>& ns) {
  const int p = core::cell_order(t);
  const auto [l2, h1] = test::convergence_rates(t, ns);
  EXPECT_NEAR(l2, p + 1.0, 0.15) << core::cell_name(t) << " L2 rate";
  EXPECT_NEAR(h1, p, 0.15) << core::cell_name(t) << " H1 rate";
}

TEST(ManufacturedNeoHooke, Quad4) {
  expect_rates(CellType::quad4, {8, 16, 32});
}
TEST(ManufacturedNeoHooke, Quad9) {
  expect_rates(CellType::quad9, {4, 8, 16});
}
TEST(ManufacturedNeoHooke, Hex8) {
  expect_rates(CellType::hex8, {4, 8, 12});
}
TEST(ManufacturedNeoHooke, Hex27) {
  expect_rates(CellType::hex27, {2, 4, 6});
}

}  // namespace
}  // namespace fsci::structure
