#pragma once
// The translating-cylinder comparison of tests/fluid/xfem/xfem_translating_test.cpp and
// xfem_translating_long.cpp: a cylinder (diameter 1, a 96-gon) moving at U = 1 along the
// centre line of a channel [0, L] x [0, 4] of fluid at rest (no-slip walls and end x = L, free
// end x = 0), BDF2 from rest, against the same cylinder held fixed at the moving one's final
// position in the cylinder's frame: uniform flow -U entering at x = L, walls sliding at -U,
// stationary. The two problems are Galilean transforms of each other (the free end's traction
// condition is invariant), so once the moving cylinder's flow has settled its drag is the fixed
// one's. Both runs cut the same mesh at the same final position; what differs is the moving run's
// history: re-cut every step, nodes joining and leaving the fluid (history values by
// extension), the time derivative of a moving domain.
#include <cstdio>
#include <string>

#include "XfemTestUtil.hpp"

namespace fsci::fluid::xfem::test {

struct TranslatingSetup {
  std::string method;
  double h = 1.0 / 6;  // cell size (square cells)
  double L = 12;       // channel length (height 4)
  double x0 = 5;       // start of the moving cylinder's centre
  double T = 2;        // travel time (= distance)
  double nu = 1;       // Re = U D / nu
};

struct TranslatingResult {
  double drag_fixed = 0, drag_moving = 0;
  double drag_moving_prev = 0;  // two steps (one cell of travel) before the end
  int joined = 0, left = 0;     // nodes that joined / left the fluid during the travel
  int max_newton = 0;
};

inline std::string translating_scene(const TranslatingSetup& s, bool moving) {
  const double xc = moving ? s.x0 : s.x0 + s.T;
  const std::string wall = moving ? "0" : "-1";
  char b[1024];
  std::snprintf(b, sizeof b,
                "  mesh: {generator: rectangle, upper: [%.17g, 4], cells: [%ld, %ld], element: "
                "quad4}\n"
                "  viscosity: %.17g\n"
                "  time_integration: {scheme: %s}\n"
                "  dirichlet:\n"
                "    - {boundary: xmax, velocity: [%s, 0]}\n"
                "    - {boundary: ymin, velocity: [%s, 0]}\n"
                "    - {boundary: ymax, velocity: [%s, 0]}\n"
                "  embedded:\n"
                "    method: %s\n"
                "    bodies:\n"
                "      - {name: c, shape: circle, center: [%.17g, 2], radius: 0.5, segments: 96, "
                "velocity: [%s, 0], force: {}}\n",
                s.L, std::lround(s.L / s.h), std::lround(4 / s.h), s.nu,
                moving ? "bdf2" : "stationary", wall.c_str(), wall.c_str(), wall.c_str(),
                s.method.c_str(), xc, moving ? "1" : "0");
  return b;
}

inline TranslatingResult translating_cylinder(const TranslatingSetup& s) {
  TranslatingResult res;
  std::map<std::string, double> row;
  {
    XfemFluidField fixed(parse(translating_scene(s, false), 2));
    const auto rep = solve_once(fixed);
    EXPECT_TRUE(rep.converged) << rep.failure;
    fixed.monitor(row);
    res.drag_fixed = row["drag"];
  }
  XfemFluidField f(parse(translating_scene(s, true), 2));
  std::vector<char> was(f.mesh().num_nodes());
  for (int n = 0; n < f.mesh().num_nodes(); ++n) was[n] = f.node_active(n);
  const double dt = s.h / 2;  // half a cell per step
  const int steps = static_cast<int>(std::lround(s.T / dt));
  for (int k = 1; k <= steps; ++k) {
    const auto rep = solve_once(f, k * dt, dt);
    EXPECT_TRUE(rep.converged) << s.method << " step " << k << ": " << rep.failure;
    if (!rep.converged) return res;
    res.max_newton = std::max(res.max_newton, rep.iterations);
    for (int n = 0; n < f.mesh().num_nodes(); ++n) {
      const bool now = f.node_active(n);
      res.joined += !was[n] && now;
      res.left += was[n] && !now;
      was[n] = now;
    }
    f.monitor(row);
    if (k == steps - 2) res.drag_moving_prev = row["drag"];
    res.drag_moving = row["drag"];
  }
  std::printf(
      "translating cylinder %s Re %g h %.4g: fixed drag %.6f, moving %.6f (%+.2e), one "
      "cell earlier %.6f; %d nodes joined, %d left, <= %d Newton\n",
      s.method.c_str(), 1 / s.nu, s.h, res.drag_fixed, res.drag_moving,
      res.drag_moving / res.drag_fixed - 1, res.drag_moving_prev, res.joined, res.left,
      res.max_newton);
  return res;
}

}  // namespace fsci::fluid::xfem::test
