// DFG benchmark 2D-1 with the cylinder embedded in a Cartesian mesh (configs/dfg-2d-1-xfem.yaml):
// steady flow at Re = 20, Q1/Q1 stabilized on a graded background grid, the no-slip condition
// on the embedded circle by the paper's stress-based Lagrange multiplier (and by Nitsche), forces
// from the interface traction. Reference (Schäfer & Turek 1996 setup; high-accuracy values of
// John & Matthies 2001, also used by DuMux and FEATool):
//   c_D = 5.57953523384, c_L = 0.010618948146, Delta p = p(0.15, 0.2) - p(0.25, 0.2) =
//   0.11752016697.
// The issue asks for c_D within 1 % and c_L within 10 %. Measured on the scene's mesh (30,129
// DOFs): multiplier c_D 5.59041 (+1.9e-3), c_L 0.010531 (-0.8 %), Delta p 0.116845 (-5.7e-3),
// 5 Newton iterations; Nitsche c_D 5.59126 (+2.1e-3), c_L 0.010956 (+3.2 %), Delta p 0.117283
// (-2.0e-3). The lift's convergence over a mesh sequence: tests/fluid/xfem/xfem_dfg_long.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "XfemTestUtil.hpp"

namespace fsci::fluid::xfem {
namespace {

constexpr double kCd = 5.57953523384, kCl = 0.010618948146, kDp = 0.11752016697;

std::map<std::string, double> solve(const std::string& method, int max_iterations) {
  XfemFluidField f(
      test::parse_scene("configs/dfg-2d-1-xfem.yaml", {"fields.fluid.embedded.method=" + method}));
  auto rep = test::solve_once(f);
  EXPECT_TRUE(rep.converged) << rep.failure;
  EXPECT_LE(rep.iterations, max_iterations);
  std::map<std::string, double> row;
  f.monitor(row);
  const double dp = row["p_front"] - row["p_back"];
  std::printf(
      "XFEM DFG 2D-1 %s (%d DOFs, %d Newton): c_d %.6f (%.2e) c_l %.6f (%.2e) dp %.6f "
      "(%.2e)\n",
      method.c_str(), f.dofs().num_dofs(), rep.iterations, row["c_d"], row["c_d"] / kCd - 1,
      row["c_l"], row["c_l"] / kCl - 1, dp, dp / kDp - 1);
  // The fluid volume is the channel minus the 512-gon, exactly.
  const double polygon = 0.5 * 512 * 0.05 * 0.05 * std::sin(2 * M_PI / 512);
  EXPECT_NEAR(row["fluid_volume"], 2.2 * 0.41 - polygon, 1e-12);
  // Mass balance: int div u_h over the fluid equals the flux of (u_h - g).n through the
  // cylinder (the continuity equation's interface term, both methods) to round-off; the flux
  // itself (measured 2.2e-6 multiplier, 4.8e-6 Nitsche) is bounded by 1e-3 of the inflow 0.082.
  const double g[3] = {0, 0, 0};
  EXPECT_NEAR(row["mass_defect"], test::interface_slip_flux(f, g), 1e-13);
  EXPECT_LT(std::abs(row["mass_defect"]), 1e-3 * 0.082);
  EXPECT_LT(std::abs(row["c_d"] - kCd) / kCd, 1e-2);
  EXPECT_LT(std::abs(dp - kDp) / kDp, 1e-2);
  return row;
}

TEST(XfemDfg2d1, StressMultiplierDragAndLiftOnTheSceneMesh) {
  const auto row = solve("lagrange-multiplier", 7);
  EXPECT_LT(std::abs(row.at("c_l") - kCl) / kCl, 0.1);
}

TEST(XfemDfg2d1, NitscheDragAndLiftOnTheSceneMesh) {
  const auto row = solve("nitsche", 8);
  EXPECT_LT(std::abs(row.at("c_l") - kCl) / kCl, 0.1);
}

}  // namespace
}  // namespace fsci::fluid::xfem
