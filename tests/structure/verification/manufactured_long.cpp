// Long verification runs (label `long`): the manufactured Neo-Hooke solution on the remaining
// element types and finer meshes, and Cook's membrane on the finest meshes of the reference
// table (deal.II code gallery, Pelteret & McBride 2016, doi:10.5281/zenodo.1228964:
// Q1 64: 14.72, Q2 32: 14.74, Q2 64: 14.74 mm).
#include <gtest/gtest.h>

#include "CooksRun.hpp"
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

TEST(ManufacturedNeoHookeLong, Tri3) {
  expect_rates(CellType::tri3, {8, 16, 32, 64});
}
TEST(ManufacturedNeoHookeLong, Tri6) {
  expect_rates(CellType::tri6, {4, 8, 16, 32});
}
TEST(ManufacturedNeoHookeLong, Quad8) {
  expect_rates(CellType::quad8, {4, 8, 16, 32});
}
TEST(ManufacturedNeoHookeLong, Quad9Fine) {
  expect_rates(CellType::quad9, {16, 32, 64});
}
TEST(ManufacturedNeoHookeLong, Tet4) {
  expect_rates(CellType::tet4, {4, 8, 12});
}
TEST(ManufacturedNeoHookeLong, Tet10) {
  expect_rates(CellType::tet10, {2, 4, 6});
}
TEST(ManufacturedNeoHookeLong, Hex20) {
  expect_rates(CellType::hex20, {2, 4, 6});
}
TEST(ManufacturedNeoHookeLong, Hex8Fine) {
  expect_rates(CellType::hex8, {8, 12, 16});
}
TEST(ManufacturedNeoHookeLong, Hex27Fine) {
  expect_rates(CellType::hex27, {4, 6, 8});
}

TEST(CooksMembraneLong, FinestMeshes) {
  struct Case {
    int n;
    const char* element;
    double ref;
  };
  for (const Case& c :
       {Case{64, "quad4", 14.72}, Case{32, "quad9", 14.74}, Case{64, "quad9", 14.74}}) {
    const auto r = test::run_cooks(c.n, c.element);
    const double uy = r.row.at("uy_tip");
    std::printf("cooks %s N=%d: u_y = %.5f mm (gallery %.2f)\n", c.element, c.n, uy, c.ref);
    EXPECT_NEAR(uy, c.ref, 5e-3 + 1e-3);
    EXPECT_LT(std::abs(uy - 14.74) / 14.74, 0.01);
  }
}

}  // namespace
}  // namespace fsci::structure
