// Cook's membrane (compressible Neo-Hooke, plane strain, 10 load steps): the tip vertical
// displacement u_y(48, 52) from configs/cooks-membrane.yaml against the reference series.
//
// Reference (deal.II code gallery, "Quasi-Static Finite-Strain Compressible Elasticity",
// J-P. V. Pelteret & A. McBride 2016, doi:10.5281/zenodo.1228964, README table since 2021),
// u_y in mm per elements per edge:
//   Q1: 2: 8.638, 4: 12.07, 8: 13.86, 16: 14.49, 32: 14.67, 64: 14.72
//   Q2: 2: 14.30, 4: 14.65, 8: 14.71, 16: 14.73, 32: 14.74, 64: 14.74
// converged 14.74 mm (Abaqus CPE4H on 36864 cells: 14.7273 mm, solids4foam benchmarks).
// The gallery's values are rounded to the printed digits; we require agreement within that
// rounding plus 1e-3 mm, and at the finest mesh of the test within 1% of the converged value.
#include <gtest/gtest.h>

#include <cmath>

#include "CooksRun.hpp"

namespace fsci::structure {
namespace {

struct Ref {
  int n;
  double uy;
  double half_unit;  // half a unit in the last printed digit
};

void check_series(const std::string& element, const std::vector<Ref>& refs) {
  double last = 0;
  for (const Ref& r : refs) {
    const auto res = test::run_cooks(r.n, element);
    ASSERT_EQ(res.newton.size(), 10u);
    const double uy = res.row.at("uy_tip");
    std::printf("cooks %s N=%d: u_y = %.5f mm (gallery %.4g), Newton iterations:", element.c_str(),
                r.n, uy, r.uy);
    for (const auto& nr : res.newton) std::printf(" %d", nr.iterations);
    std::printf("\n");
    EXPECT_NEAR(uy, r.uy, r.half_unit + 1e-3) << element << " N=" << r.n;
    EXPECT_GT(uy, last) << "converges from below";
    last = uy;
    // The reaction at the clamped edge balances the applied 1 N.
    EXPECT_NEAR(res.row.at("reaction_y"), -1.0, 1e-8);
    int its = 0;
    for (const auto& nr : res.newton) {
      EXPECT_LE(nr.iterations, 5);
      its += nr.iterations;
    }
    // One symbolic analysis for the whole run (the pattern never changes), one numeric
    // factorization per Newton iteration.
    EXPECT_EQ(res.symbolic, 1);
    EXPECT_EQ(res.numeric, its);
  }
  EXPECT_LT(std::abs(last - 14.74) / 14.74, 0.01) << "finest mesh within 1% of 14.74 mm";
}

TEST(CooksMembrane, Q1MatchesGallerySeries) {
  check_series(
      "quad4",
      {{2, 8.638, 5e-4}, {4, 12.07, 5e-3}, {8, 13.86, 5e-3}, {16, 14.49, 5e-3}, {32, 14.67, 5e-3}});
}

TEST(CooksMembrane, Q2MatchesGallerySeries) {
  check_series("quad9", {{2, 14.30, 5e-3}, {4, 14.65, 5e-3}, {8, 14.71, 5e-3}, {16, 14.73, 5e-3}});
}

// Newton on the full load in one step (large deformation: u_y ~ 15 mm on a 16 mm edge):
// quadratic convergence: the observed order log(r_k+1/r_k)/log(r_k/r_k-1) above 1.8.
TEST(CooksMembrane, NewtonConvergesQuadratically) {
  const auto res = test::run_cooks(8, "quad9", 1,
                                   {"solver.structure.newton.residual_tolerance=1e-13",
                                    "solver.structure.newton.relative_tolerance=1e-16"});
  ASSERT_EQ(res.newton.size(), 1u);
  const auto& r = res.newton[0].residual_norms;
  std::printf("Newton residual norms (one load step):");
  for (double x : r) std::printf(" %.3e", x);
  std::printf("\n");
  ASSERT_GE(r.size(), 5u);
  // The asymptotic triple: the last three norms above the round-off floor (~1e-13 here).
  int k = static_cast<int>(r.size()) - 1;
  while (k >= 2 && r[k] < 1e-12) --k;
  ASSERT_GE(k, 2);
  const double order = std::log(r[k] / r[k - 1]) / std::log(r[k - 1] / r[k - 2]);
  EXPECT_GT(order, 1.8) << "observed order " << order;
  // Each step in the asymptotic range squares the relative residual (up to a constant).
  EXPECT_LT(r[k] / r[0], 1e3 * std::pow(r[k - 1] / r[0], 2.0));
}

}  // namespace
}  // namespace fsci::structure
