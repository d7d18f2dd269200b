// A body moving through the fixed mesh: a circle (radius 0.15, 48 segments) translating at
// U = (1, 0) through fluid at rest in a closed channel (no-slip walls, traction-free outlet),
// 12 BDF2 steps of dt = 0.02 (the body crosses 3.8 cells). Every step re-cuts the mesh, changes
// the DOF set and gives the nodes that turn from fictitious to fluid history values
// (HistoryTransfer). Asserted per step for both methods: Newton converges; the fluid volume is
// the channel minus the polygon (it moves rigidly) to 1e-12; the mass balance int div u_h =
// int_G (u_h - U).n^f to round-off; the speed at the fluid's nodes stays below 1.5 U; the drag
// opposes the motion after the impulsive start (the second step, the first BDF2 one after a
// backward-Euler start, has drag +0.55 (multiplier) / +0.11 (Nitsche) against -5.1 / -6.1 at
// step 1); from step 5 on the drag changes by < 10 % per step (a third of a cell). And the DOF
// set changes: nodes ahead of the body leave the fluid, nodes behind it join.
// Measured: max speed in the fluid 1.08 U (multiplier), 1.06 U (Nitsche); drag at steps 3-12
// multiplier -0.72, -0.74, -0.69, -0.64, -0.63, -0.62, -0.60, -0.60, -0.60, -0.59 (at most 7 %
// per step), Nitsche -0.72, -0.77, -0.72, -0.70, ... -0.66 (at most 6 %). Before the multiplier
// had the continuity equation's interface term (fluid/xfem/StressMultiplier.hpp) its drag
// oscillated with the cut position, period one cell, by up to 60 % per step (-0.78, -1.11,
// -0.77, -0.61, -0.98, -0.66, ...). Not verified here: the accuracy of the drag itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "XfemTestUtil.hpp"

namespace fsci::fluid::xfem {
namespace {

void moving(const std::string& method) {
  std::string s =
      "  mesh: {generator: rectangle, upper: [2, 1], cells: [32, 16], element: quad4}\n";
  s += "  viscosity: 0.01\n";
  s += "  time_integration: {scheme: bdf2}\n";
  s += "  dirichlet:\n    - {boundary: xmin, velocity: [0, 0]}\n";
  s += "    - {boundary: ymin, velocity: [0, 0]}\n    - {boundary: ymax, velocity: [0, 0]}\n";
  s += "  embedded:\n    method: " + method + "\n    bodies:\n";
  s += "      - {name: b, shape: circle, center: [0.5, 0.5], radius: 0.15, segments: 48, "
       "velocity: [1, 0], force: {}}\n";
  XfemFluidField f(test::parse(s, 2));
  const double polygon = 0.5 * 48 * 0.15 * 0.15 * std::sin(2 * M_PI / 48);
  const double dt = 0.02;
  std::vector<char> first;
  double prev_drag = 0;
  for (int n = 0; n < f.mesh().num_nodes(); ++n) first.push_back(f.node_active(n));
  for (int k = 1; k <= 12; ++k) {
    auto rep = test::solve_once(f, k * dt, dt);
    ASSERT_TRUE(rep.converged) << method << " step " << k << ": " << rep.failure;
    std::map<std::string, double> row;
    f.monitor(row);
    EXPECT_NEAR(row["fluid_volume"], 2.0 - polygon, 1e-12) << k;
    // Mass balance: int div u_h = int_G (u_h - U).n^f to round-off (both methods).
    const double U[3] = {1, 0, 0};
    EXPECT_NEAR(row["mass_defect"], test::interface_slip_flux(f, U), 1e-13) << k;
    // Speed at the nodes in the fluid (outside the body's current circle; the fictitious
    // nodes of cut cells hold extension values, not the flow).
    double umax = 0;
    const auto u = f.nodal_velocity();
    const double cx = 0.5 + k * dt;
    for (int n = 0; n < f.mesh().num_nodes(); ++n) {
      const double* x = f.mesh().node(n);
      if (!f.node_active(n) || std::hypot(x[0] - cx, x[1] - 0.5) < 0.15) continue;
      umax = std::max(umax, std::hypot(u[2 * n], u[2 * n + 1]));
    }
    EXPECT_LT(umax, 1.5) << k;
    if (k >= 3) {
      EXPECT_LT(row["drag"], 0.0) << k;
    }
    // After the start-up (steps 1-4) the drag varies smoothly as the body crosses the cells:
    // < 10 % from one step (a third of a cell) to the next.
    if (k >= 5) {
      EXPECT_LT(std::abs(row["drag"] - prev_drag), 0.1 * std::abs(row["drag"])) << k;
    }
    prev_drag = row["drag"];
    std::printf("%s step %d: drag %.4f lift %.2e, max |u| %.3f, %d Newton, %g active nodes\n",
                method.c_str(), k, row["drag"], row["lift"], umax, rep.iterations,
                row["active_nodes"]);
  }
  int joined = 0, left = 0;
  for (int n = 0; n < f.mesh().num_nodes(); ++n) {
    joined += !first[n] && f.node_active(n);
    left += first[n] && !f.node_active(n);
  }
  EXPECT_GT(joined, 3);
  EXPECT_GT(left, 3);
}

TEST(XfemMovingBody, TranslatingCircleStressMultiplier) {
  moving("lagrange-multiplier");
}
TEST(XfemMovingBody, TranslatingCircleNitsche) {
  moving("nitsche");
}

}  // namespace
}  // namespace fsci::fluid::xfem
