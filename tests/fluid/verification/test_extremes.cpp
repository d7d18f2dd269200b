// The fluid at the extremes (issue 12). The Reynolds number: pressure-driven Poiseuille flow in
// [0, 2] x [0, 1] with the largest speed U = 1 and viscosity 1/Re, Re = 1e-3 ... 1e3, is an
// exact Navier-Stokes solution that Q2 velocities represent exactly (u = 4 U y (1 - y), v = 0,
// p = G (2 - x) with G = 8 mu U; the convective term vanishes), so the stationary Newton must
// reach it to round-off at every Re, with Taylor-Hood and with the stabilized equal-order
// element, in a few iterations.
#include <gtest/gtest.h>

#include <cstdio>

#include "GhiaCavity.hpp"
#include "Poiseuille.hpp"
#include "TaylorGreen.hpp"

namespace fsci::fluid {
namespace {

using namespace extremes;

TEST(FluidExtremes, PoiseuilleIsExactFromRe1em3ToRe1e3) {
  for (const std::string tech : {"taylor-hood", "stabilized"})
    for (double re : {1e-3, 1e-1, 1e1, 1e3}) {
      const Result r = poiseuille_solve(re, tech);
      std::printf("%s Re = %g: converged %d in %d iterations, |u - u_ex| %.2e, |p - p_ex| %.2e\n",
                  tech.c_str(), re, r.converged, r.iterations, r.u_error, r.p_error);
      ASSERT_TRUE(r.converged) << tech << " Re = " << re;
      EXPECT_LE(r.iterations, 4) << tech << " Re = " << re;
      EXPECT_LT(r.u_error, 1e-9) << tech << " Re = " << re;
      EXPECT_LT(r.p_error, 1e-9) << tech << " Re = " << re;
    }
}

// The decaying Taylor-Green vortex (TaylorGreen.hpp), Q2/Q1 16 x 16, with dt from 1e-6 to 1e-1
// of its decay time tau = 1 / (2 nu) = 50, BDF2 and Crank-Nicolson. At dt = 1e-6 tau the step
// changes u by 2e-6 of itself and the time derivative divides by dt: the decay over steps 2-3
// must still be the physical one (measured within 1 %), the error the spatial one (6e-5). At
// dt = 1e-1 tau, 10 steps to t = tau: measured |u - u_ex| / |u_ex| 4.1e-4 (BDF2), 4.4e-4 (CN),
// the decay within 2e-5. Newton: at most 3 iterations per step.
TEST(FluidExtremes, TaylorGreenFromDt1em6To1em1OfTheDecayTime) {
  using namespace extremes;
  for (const std::string scheme : {"{scheme: bdf2}", "{scheme: theta, theta: 0.5}"}) {
    const TaylorGreenResult tiny = taylor_green(1e-6, 3, scheme, 16);
    const TaylorGreenResult large = taylor_green(1e-1, 10, scheme, 16);
    for (const auto* r : {&tiny, &large})
      std::printf("%s dt/tau %g: t = %g, %d iterations, |u - u_ex| %.3e, p %.3e, decay %.2e\n",
                  scheme.c_str(), r == &tiny ? 1e-6 : 1e-1, r->t, r->iterations, r->u_error,
                  r->p_error, r->decay_error);
    ASSERT_TRUE(tiny.converged) << tiny.failure;
    ASSERT_TRUE(large.converged) << large.failure;
    EXPECT_LE(tiny.iterations, 3 * 3);
    EXPECT_LE(large.iterations, 3 * 10);
    EXPECT_LT(tiny.u_error, 2e-4);
    EXPECT_LT(std::abs(tiny.decay_error), 0.05);
    EXPECT_LT(large.u_error, 1e-3);
    EXPECT_LT(std::abs(large.decay_error), 1e-3);
    EXPECT_LT(large.p_error, 1e-2);
    // BDF2's pressure is the spatial one at every dt; Crank-Nicolson's carries the initial
    // pressure's mismatch undamped when dt is tiny (p_n+1 = 2 p_n+1/2 - p_n), so only bounded.
    EXPECT_LT(tiny.p_error, scheme == "{scheme: bdf2}" ? 1e-2 : 1e-1);
  }
}

// The lid-driven cavity at Re = 1000 (GhiaCavity.hpp), Q2/Q1 32 x 32. From the Stokes solution
// Newton does not converge (|r| grows to 3e4 in 15 iterations) and the failure says what to do;
// with that remedy, a continuation in the lid speed over 2 steps (Re = 500, 1000), it converges
// in 12 iterations to within 1.7e-2 of Ghia's centreline values (measured 1.64e-2). On 64 x 64
// cells (extremes_long.cpp) the deviation is 1.85e-2 and the solution differs from 32 x 32 by
// 5.0e-3 at most: the mesh sequence converges, to values about 2e-2 from Ghia's five-decimal
// table at its worst point (their 129 x 129 second-order grid is coarse at Re = 1000; which of
// the two carries that difference is not settled here).
TEST(FluidExtremes, CavityAtRe1000NeedsAContinuationAndSaysSo) {
  using namespace extremes;
  const CavityResult direct = cavity_re1000(32, 1);
  std::printf("Re = 1000 at once: %s\n", direct.failure.c_str());
  ASSERT_FALSE(direct.converged);
  EXPECT_NE(direct.failure.find("no convergence"), std::string::npos) << direct.failure;
  EXPECT_NE(direct.failure.find("Re = U L / nu = 1e+03"), std::string::npos) << direct.failure;
  EXPECT_NE(direct.failure.find("continue in the driving data"), std::string::npos)
      << direct.failure;
  const CavityResult ramped = cavity_re1000(32, 2);
  std::printf("Re = 500, 1000: %d iterations, max |u - u_Ghia| = %.3e\n", ramped.iterations,
              ramped.max_deviation);
  ASSERT_TRUE(ramped.converged) << ramped.failure;
  EXPECT_LE(ramped.iterations, 14);
  EXPECT_LT(ramped.max_deviation, 2e-2);
}

}  // namespace
}  // namespace fsci::fluid
