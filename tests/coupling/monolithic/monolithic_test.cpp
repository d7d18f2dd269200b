// The monolithic coupling (coupling/monolithic/Monolithic.hpp) on the shipped scenes: Turek-Hron
// FSI1 within 2 % of Turek & Hron (2006) and at the partitioned (Dirichlet-Neumann + IQN-ILS)
// state within the coupling tolerance, the coupled Newton converging quadratically (with shape
// derivatives; without them: monolithic_long.cpp); on the added-mass scene at density ratio 1,
// where the plain partitioned iteration diverges, it converges in a few Newton iterations per
// step to the partitioned state.
#include <gtest/gtest.h>

#include <cmath>

#include "support/SceneRun.hpp"

using fsci::test::first_step_residuals;
using fsci::test::last;
using fsci::test::run_scene;
using fsci::test::SceneRun;

namespace {

// Turek & Hron (2006), FSI1, finest level (their table; tip displacement in m, forces in N/m).
constexpr double kUxA = 0.0227e-3, kUyA = 0.8209e-3, kDrag = 14.295, kLift = 0.7638;

}  // namespace

TEST(Monolithic, TurekHronFsi1QuadraticAndAtThePartitionedState) {
  const SceneRun mono =
      run_scene("turek-hron-fsi1.yaml", "monolithic_fsi1", "--set coupling.algorithm=monolithic");
  ASSERT_EQ(mono.exit_code, 0) << mono.err;
  const SceneRun dn = run_scene("turek-hron-fsi1.yaml", "monolithic_fsi1_dn",
                                "--set coupling.acceleration=iqn-ils");
  ASSERT_EQ(dn.exit_code, 0) << dn.err;
  const double ux = last(mono.monitor, "ux_A"), uy = last(mono.monitor, "uy_A");
  const double drag = last(mono.monitor, "drag"), lift = last(mono.monitor, "lift");
  EXPECT_NEAR(ux, kUxA, 0.02 * kUxA);
  EXPECT_NEAR(uy, kUyA, 0.02 * kUyA);
  EXPECT_NEAR(drag, kDrag, 0.02 * kDrag);
  EXPECT_NEAR(lift, kLift, 0.02 * kLift);
  // The partitioned run stops at a relative interface residual of 1e-6.
  EXPECT_NEAR(uy, last(dn.monitor, "uy_A"), 1e-5 * kUyA);
  EXPECT_NEAR(ux, last(dn.monitor, "ux_A"), 1e-4 * kUxA);
  EXPECT_NEAR(drag, last(dn.monitor, "drag"), 1e-5 * kDrag);
  EXPECT_NEAR(lift, last(dn.monitor, "lift"), 1e-4 * kLift);
  // Quadratic: once the residual is below 1e-2 each iteration squares it (up to a constant).
  const auto r = first_step_residuals(mono.residuals);
  ASSERT_GE(r.size(), 3u);
  int squared = 0;
  for (size_t k = 1; k < r.size(); ++k)
    if (r[k - 1] < 1e-2 && r[k - 1] > 1e-12) {
      EXPECT_LT(r[k], 10 * r[k - 1] * r[k - 1]) << "iteration " << k;
      ++squared;
    }
  EXPECT_GE(squared, 1);
  EXPECT_LE(last(mono.monitor, "coupling_iterations"), 8);
}

TEST(Monolithic, AddedMassLightWall) {
  const std::string common = "--steps 3 --set fields.structure.bodies[0].material.density=1 ";
  const SceneRun mono = run_scene("added-mass.yaml", "monolithic_added_mass",
                                  common + "--set coupling.algorithm=monolithic");
  ASSERT_EQ(mono.exit_code, 0) << mono.err;
  const SceneRun dn = run_scene("added-mass.yaml", "monolithic_added_mass_dn",
                                common + "--set coupling.acceleration=iqn-ils");
  ASSERT_EQ(dn.exit_code, 0) << dn.err;
  for (double it : mono.monitor.values("coupling_iterations")) EXPECT_LE(it, 5);
  const double u = last(mono.monitor, "uy_mid");
  EXPECT_NE(u, 0.0);
  EXPECT_NEAR(u, last(dn.monitor, "uy_mid"), 1e-4 * std::abs(u));
  EXPECT_NEAR(last(mono.monitor, "p_mid"), last(dn.monitor, "p_mid"),
              1e-4 * std::abs(last(dn.monitor, "p_mid")));
}

// The block-preconditioned GMRES (coupling.monolithic.linear_solver, core/la/BlockKrylovSolver)
// gives the direct solve's answer on the added-mass scene at density ratio 1 (the strongly
// coupled case): the same Newton iterations per step and the same state to well below the
// Newton tolerance, with Gauss-Seidel over the blocks needing fewer GMRES iterations than
// Jacobi (measured: 21-23 against 34-39 per step of 2 Newton iterations).
TEST(Monolithic, BlockGmresGivesTheDirectSolution) {
  const std::string common =
      "--steps 3 --set fields.structure.bodies[0].material.density=1 "
      "--set coupling.algorithm=monolithic --set coupling.monolithic.linear_solver=";
  const SceneRun direct =
      run_scene("added-mass.yaml", "monolithic_block_direct", common + "direct");
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  const SceneRun gs =
      run_scene("added-mass.yaml", "monolithic_block_gs", common + "block-gauss-seidel");
  ASSERT_EQ(gs.exit_code, 0) << gs.err;
  const SceneRun jac =
      run_scene("added-mass.yaml", "monolithic_block_jacobi", common + "block-jacobi");
  ASSERT_EQ(jac.exit_code, 0) << jac.err;
  const auto& t = direct.monitor;
  ASSERT_EQ(t.rows.size(), 3u);
  for (const SceneRun* o : {&gs, &jac}) {
    ASSERT_EQ(o->monitor.rows.size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
      const auto& a = t.rows[k];
      const auto& b = o->monitor.rows[k];
      EXPECT_EQ(b[o->monitor.column("coupling_iterations")], a[t.column("coupling_iterations")]);
      for (const char* q : {"uy_mid", "p_mid"}) {
        const double ref = a[t.column(q)];
        EXPECT_NEAR(b[o->monitor.column(q)], ref, 1e-9 * std::abs(ref)) << q << ", step " << k + 1;
      }
    }
  }
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(t.rows[k][t.column("linear_iterations")], 0);
    const double it_gs = gs.monitor.rows[k][gs.monitor.column("linear_iterations")];
    const double it_jac = jac.monitor.rows[k][jac.monitor.column("linear_iterations")];
    EXPECT_GE(it_gs, 2);   // at least one per Newton iteration
    EXPECT_LE(it_gs, 30);  // measured 21-23
    EXPECT_LT(it_gs, it_jac);
    EXPECT_LE(it_jac, 50);  // measured 34-39
  }
}
