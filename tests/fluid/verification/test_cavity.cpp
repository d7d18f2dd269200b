// Lid-driven cavity at Re = 100 (configs/cavity-re100.yaml) against the centreline velocities
// of Ghia, Ghia & Shin 1982 (J. Comput. Phys. 48, 387-411, tables I and II, Re = 100 column).
// Their data are given to 5 decimals on a 129 x 129 grid, so agreement better than ~1e-3 is
// not meaningful; the bound asserted is the maximum deviation over all 34 tabulated points.
#include <gtest/gtest.h>

#include <cstdio>

#include "../FluidTestUtil.hpp"
#include "core/mesh/PointLocator.hpp"

namespace fsci::fluid {
namespace {

// Ghia et al. 1982, Re = 100: u(0.5, y) and v(x, 0.5).
const double kGhiaY[] = {1.0000, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000,
                         0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547, 0.0000};
const double kGhiaU[] = {1.00000,  0.84123,  0.78871,  0.73722,  0.68717,  0.23151,
                         0.00332,  -0.13641, -0.20581, -0.21090, -0.15662, -0.10150,
                         -0.06434, -0.04775, -0.04192, -0.03717, 0.00000};
const double kGhiaX[] = {1.0000, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063, 0.8594, 0.8047, 0.5000,
                         0.2344, 0.2266, 0.1563, 0.0938, 0.0781, 0.0703, 0.0625, 0.0000};
const double kGhiaV[] = {0.00000,  -0.05906, -0.07391, -0.08864, -0.10313, -0.16914,
                         -0.22445, -0.24533, 0.05454,  0.17527,  0.17507,  0.16077,
                         0.12317,  0.10890,  0.10091,  0.09233,  0.00000};

double max_deviation(const FluidField& f) {
  core::PointLocator loc(f.mesh(), 1e-8);
  const auto u = f.nodal_velocity();
  double dev = 0;
  for (int k = 0; k < 17; ++k) {
    auto a = loc.evaluate_at({0.5, kGhiaY[k], 0}, u, 2);
    auto b = loc.evaluate_at({kGhiaX[k], 0.5, 0}, u, 2);
    EXPECT_TRUE(a && b);
    if (!a || !b) return 1e9;
    // The lid value itself (y = 1) is a Dirichlet value; the corners of the lid are walls.
    const double du = std::abs((*a)[0] - kGhiaU[k]), dv = std::abs((*b)[1] - kGhiaV[k]);
    std::printf("  y %.4f: u %+.5f (Ghia %+.5f, %.1e)   x %.4f: v %+.5f (Ghia %+.5f, %.1e)\n",
                kGhiaY[k], (*a)[0], kGhiaU[k], du, kGhiaX[k], (*b)[1], kGhiaV[k], dv);
    dev = std::max({dev, du, dv});
  }
  return dev;
}

// Two different discretizations (Q2/Q1 on 32 x 32 cells, stabilized Q1/Q1 on 64 x 64) agree
// with each other far better than with Ghia's table: the remaining deviation, largest near
// (0.86, 0.5) in v, is that of the 129 x 129 second-order reference itself. Measured: max
// deviation 9.3e-3 (Q2/Q1) and 9.1e-3 (Q1/Q1), mutual difference below 1e-3.
TEST(Cavity, MatchesGhiaCenterlines) {
  FluidField th(test::parse_scene("configs/cavity-re100.yaml"));
  auto rep = test::solve_once(th);
  ASSERT_TRUE(rep.converged) << rep.failure;
  EXPECT_LE(rep.iterations, 6);
  const double dev_th = max_deviation(th);
  std::printf("cavity Q2/Q1 32x32: max |u - u_Ghia| = %.2e (%d Newton)\n", dev_th, rep.iterations);
  EXPECT_LT(dev_th, 1.2e-2);

  FluidField st(
      test::parse_scene("configs/cavity-re100.yaml",
                        {"fields.fluid.mesh.element=quad4", "fields.fluid.mesh.cells=[64, 64]",
                         "fields.fluid.element.technology=stabilized"}));
  rep = test::solve_once(st);
  ASSERT_TRUE(rep.converged) << rep.failure;
  const double dev_st = max_deviation(st);
  std::printf("cavity Q1/Q1 stabilized 64x64: max |u - u_Ghia| = %.2e (%d Newton)\n", dev_st,
              rep.iterations);
  EXPECT_LT(dev_st, 1.2e-2);

  core::PointLocator loc(th.mesh(), 1e-8), los(st.mesh(), 1e-8);
  const auto ut = th.nodal_velocity(), us = st.nodal_velocity();
  double mutual = 0;
  for (int k = 0; k < 17; ++k)
    for (const std::array<double, 3> x :
         {std::array<double, 3>{0.5, kGhiaY[k], 0}, std::array<double, 3>{kGhiaX[k], 0.5, 0}}) {
      auto a = loc.evaluate_at(x, ut, 2);
      auto b = los.evaluate_at(x, us, 2);
      ASSERT_TRUE(a && b);
      mutual = std::max({mutual, std::abs((*a)[0] - (*b)[0]), std::abs((*a)[1] - (*b)[1])});
    }
  std::printf("cavity: max |Q2/Q1 - Q1/Q1| on the centrelines = %.2e\n", mutual);
  EXPECT_LT(mutual, 1e-3);
}

// Mesh convergence of the Q2/Q1 solution used above: 32 x 32 against 64 x 64 cells on the
// Ghia centrelines. The two differ by far less than either differs from Ghia's table, so the
// ~9e-3 deviation asserted above is the reference's, not the mesh's.
TEST(Cavity, TaylorHoodMeshConverged) {
  FluidField coarse(test::parse_scene("configs/cavity-re100.yaml"));
  FluidField fine(
      test::parse_scene("configs/cavity-re100.yaml", {"fields.fluid.mesh.cells=[64, 64]"}));
  for (FluidField* f : {&coarse, &fine}) {
    auto rep = test::solve_once(*f);
    ASSERT_TRUE(rep.converged) << rep.failure;
  }
  const double dev_fine = max_deviation(fine);
  std::printf("cavity Q2/Q1 64x64: max |u - u_Ghia| = %.2e\n", dev_fine);
  EXPECT_LT(dev_fine, 1.2e-2);
  core::PointLocator lc(coarse.mesh(), 1e-8), lf(fine.mesh(), 1e-8);
  const auto uc = coarse.nodal_velocity(), uf = fine.nodal_velocity();
  double diff = 0;
  for (int k = 0; k < 17; ++k)
    for (const std::array<double, 3> x :
         {std::array<double, 3>{0.5, kGhiaY[k], 0}, std::array<double, 3>{kGhiaX[k], 0.5, 0}}) {
      auto a = lc.evaluate_at(x, uc, 2);
      auto b = lf.evaluate_at(x, uf, 2);
      ASSERT_TRUE(a && b);
      diff = std::max({diff, std::abs((*a)[0] - (*b)[0]), std::abs((*a)[1] - (*b)[1])});
    }
  std::printf("cavity: max |Q2/Q1 32x32 - 64x64| on the centrelines = %.2e\n", diff);
  EXPECT_LT(diff, 1e-3);
}

}  // namespace
}  // namespace fsci::fluid
