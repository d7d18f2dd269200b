// DFG benchmark 2D-1 (configs/dfg-2d-1.yaml): steady flow around a cylinder at Re = 20 on the
// built-in body-fitted dfg-channel mesh (quad9, mid-edge nodes on the circle), Taylor-Hood
// Q2/Q1, forces from consistent reaction forces.
// Reference (Schäfer & Turek 1996 setup; high-accuracy values of John & Matthies 2001 as used
// by DuMux test/freeflow/navierstokes/unstructured and FEATool ex_navierstokes3.m):
//   c_D = 5.57953523384, c_L = 0.010618948146, dp = p(0.15,0.2) - p(0.25,0.2) = 0.11752016697.
// The issue asks for c_D within 1% and c_L within 5%; the finer mesh is held to far more.
#include <gtest/gtest.h>

#include <cstdio>
#include <tuple>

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

// The coarse curved meshes of bench/bench_fluid_dfg.cpp (cells_per_quarter x radial_cells,
// downstream coarsening 20) that reach the speed targets, c_D within 1e-3 and 1e-4.
// Measured (Newton converged): 6 x 4 (2,861 DOFs) 5.05e-4, 8 x 4 (4,533 DOFs) 3.61e-5.
TEST(Dfg2d1, CoarseCurvedMeshesReachBenchmarkTargets) {
  const std::string coarse = "fields.fluid.mesh.outflow_coarsening=20";
  auto mesh = [&](int q, int mr) {
    return std::vector<std::string>{"fields.fluid.mesh.level=0",
                                    "fields.fluid.mesh.cells_per_quarter=" + std::to_string(q),
                                    "fields.fluid.mesh.radial_cells=" + std::to_string(mr), coarse};
  };
  for (auto [q, mr, bound] : {std::tuple{6, 4, 1e-3}, std::tuple{8, 4, 1e-4}}) {
    FluidField f(test::parse_scene("configs/dfg-2d-1.yaml", mesh(q, mr)));
    auto rep = test::solve_once(f);
    ASSERT_TRUE(rep.converged) << rep.failure;
    std::map<std::string, double> row;
    f.monitor(row);
    const double err = std::abs(row["c_d"] - kCd) / kCd;
    std::printf("DFG 2D-1 %d x %d (%d DOFs, %d Newton): c_d %.8f (rel err %.2e)\n", q, mr,
                f.num_dofs(), rep.iterations, row["c_d"], err);
    EXPECT_LT(err, bound);
  }
}

TEST(Dfg2d1, StabilizedQ2Q2Level0) {
  const DfgResult a = run(0, "fields.fluid.element.technology=stabilized");
  EXPECT_LT(std::abs(a.cd - kCd) / kCd, 1e-2);
  EXPECT_LT(std::abs(a.cl - kCl) / kCl, 5e-2);
}

}  // namespace
}  // namespace fsci::fluid
