// DFG benchmark 2D-1 (configs/dfg-2d-1.yaml) on the finer meshes, Taylor-Hood Q2/Q1 (label
// `long`: level 2 has 175k DOFs). Reference values as in test_dfg.cpp (John & Matthies 2001):
//   c_D = 5.57953523384, c_L = 0.010618948146, dp = 0.11752016697.
// Level 2 checks that the convergence continues below level 1 (c_D 4.5e-6, c_L 1.2e-4,
// dp 8.4e-4 there); measured at level 2 (182,312 DOFs): c_D 3.7e-7, c_L 7.7e-6, dp 2.1e-4.
// Level 1 with quadrature degree 7 instead of 5 checks that the quadrature does not limit the
// accuracy (the integrands are not polynomials on the curved cells): c_D changes by 2.4e-9.
#include <gtest/gtest.h>

#include <cstdio>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid {
namespace {

constexpr double kCd = 5.57953523384, kCl = 0.010618948146, kDp = 0.11752016697;

struct DfgResult {
  double cd, cl, dp;
};

DfgResult run(const std::vector<std::string>& overrides) {
  FluidField f(test::parse_scene("configs/dfg-2d-1.yaml", overrides));
  auto rep = test::solve_once(f);
  EXPECT_TRUE(rep.converged) << rep.failure;
  std::map<std::string, double> row;
  f.monitor(row);
  DfgResult r{row["c_d"], row["c_l"], row["p_front"] - row["p_back"]};
  std::printf(
      "DFG 2D-1 (%d DOFs, %d Newton): c_d %.10f (rel err %.2e)  c_l %.8f (rel err %.2e)  "
      "dp %.8f (rel err %.2e)\n",
      f.num_dofs(), rep.iterations, r.cd, std::abs(r.cd - kCd) / kCd, r.cl,
      std::abs(r.cl - kCl) / kCl, r.dp, std::abs(r.dp - kDp) / kDp);
  return r;
}

TEST(Dfg2d1Long, TaylorHoodLevel2) {
  const DfgResult r = run({"fields.fluid.mesh.level=2"});
  EXPECT_LT(std::abs(r.cd - kCd) / kCd, 1e-6);
  EXPECT_LT(std::abs(r.cl - kCl) / kCl, 5e-5);
  EXPECT_LT(std::abs(r.dp - kDp) / kDp, 5e-4);
}

TEST(Dfg2d1Long, QuadratureDoesNotLimitLevel1) {
  const DfgResult a = run({"fields.fluid.mesh.level=1"});
  const DfgResult b =
      run({"fields.fluid.mesh.level=1", "fields.fluid.element.quadrature_degree=7"});
  EXPECT_LT(std::abs(a.cd - b.cd) / kCd, 1e-7);
  EXPECT_LT(std::abs(a.cl - b.cl) / kCl, 1e-5);
}

}  // namespace
}  // namespace fsci::fluid
