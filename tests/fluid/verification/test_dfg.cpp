// DFG benchmark 2D-1 (configs/dfg-2d-1.yaml): steady flow around a cylinder at Re = 20 on the
// built-in body-fitted dfg-channel mesh (quad9, mid-edge nodes on the circle), Taylor-Hood
// Q2/Q1, forces from consistent reaction forces.
// Reference (Schäfer & Turek 1996 setup; high-accuracy values of John & Matthies 2001 as used
// by DuMux test/freeflow/navierstokes/unstructured and FEATool ex_navierstokes3.m):
//   c_D = 5.57953523384, c_L = 0.010618948146, dp = p(0.15,0.2) - p(0.25,0.2) = 0.11752016697.
// The issue asks for c_D within 1% and c_L within 5%; the finer mesh is held to far more.
#include <gtest/gtest.h>

#include <cstdio>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid {
namespace {

constexpr double kCd = 5.57953523384, kCl = 0.010618948146, kDp = 0.11752016697;

struct DfgResult {
  double cd, cl, dp;
  int dofs, iterations;
};

DfgResult run(int level, const std::string& extra = "") {
  std::vector<std::string> ov = {"fields.fluid.mesh.level=" + std::to_string(level)};
  if (!extra.empty()) ov.push_back(extra);
  FluidField f(test::parse_scene("configs/dfg-2d-1.yaml", ov));
  auto rep = test::solve_once(f);
  EXPECT_TRUE(rep.converged) << rep.failure;
  std::map<std::string, double> row;
  f.monitor(row);
  DfgResult r{row["c_d"], row["c_l"], row["p_front"] - row["p_back"], f.num_dofs(), rep.iterations};
  std::printf(
      "DFG 2D-1 level %d (%d DOFs, %d Newton): c_d %.8f (rel err %.2e)  c_l %.6f "
      "(rel err %.2e)  dp %.6f (rel err %.2e)\n",
      level, r.dofs, r.iterations, r.cd, std::abs(r.cd - kCd) / kCd, r.cl,
      std::abs(r.cl - kCl) / kCl, r.dp, std::abs(r.dp - kDp) / kDp);
  return r;
}

TEST(Dfg2d1, TaylorHoodLevel0And1) {
  const DfgResult a = run(0);
  EXPECT_LT(std::abs(a.cd - kCd) / kCd, 1e-2);
  EXPECT_LT(std::abs(a.cl - kCl) / kCl, 5e-2);
  const DfgResult b = run(1);
  EXPECT_LT(std::abs(b.cd - kCd) / kCd, 1e-4);
  EXPECT_LT(std::abs(b.cl - kCl) / kCl, 1e-2);
  EXPECT_LT(std::abs(b.dp - kDp) / kDp, 1e-3);
  EXPECT_LE(b.iterations, 6);
}

TEST(Dfg2d1, DISABLED_Level2) {
  run(2);
  run(1, "fields.fluid.element.quadrature_degree=7");
}

TEST(Dfg2d1, StabilizedQ2Q2Level0) {
  const DfgResult a = run(0, "fields.fluid.element.technology=stabilized");
  EXPECT_LT(std::abs(a.cd - kCd) / kCd, 1e-2);
  EXPECT_LT(std::abs(a.cl - kCl) / kCl, 5e-2);
}

}  // namespace
}  // namespace fsci::fluid
