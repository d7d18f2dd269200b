// The fluid at the extremes of the Reynolds number (issue 12): pressure-driven Poiseuille flow in
// [0, 2] x [0, 1] with the largest speed U = 1 and viscosity 1/Re, Re = 1e-3 ... 1e3, is an
// exact Navier-Stokes solution that Q2 velocities represent exactly (u = 4 U y (1 - y), v = 0,
// p = G (2 - x) with G = 8 mu U; the convective term vanishes), so the stationary Newton must
// reach it to round-off at every Re, with Taylor-Hood and with the stabilized equal-order
// element, in a few iterations.
#include <gtest/gtest.h>

#include <cstdio>

#include "Poiseuille.hpp"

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

}  // namespace
}  // namespace fsci::fluid
