#pragma once
// Pressure-driven Poiseuille flow at a given Reynolds number (issue 12's extremes), shared by
// test_extremes.cpp and the extremes table (tests/app/extremes_long.cpp).
#include <cstdio>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid::extremes {

// G = 8 mu U / H^2 is the pressure gradient of u = 4 U y (1 - y); the inflow traction is
// p(0) = 2 G (do-nothing outflow at x = 2, p = 0 there).
inline std::string poiseuille(double re, const std::string& tech) {
  const double mu = 1.0 / re, G = 8 * mu;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "  mesh: {generator: rectangle, upper: [2, 1], cells: [4, 3], element: quad9}\n"
                "  viscosity: %.17g\n"
                "  element: {technology: %s}\n"
                "  nonlinear: {stokes_initial_guess: true}\n"
                "  dirichlet:\n"
                "    - {boundary: ymin, velocity: [0, 0]}\n"
                "    - {boundary: ymax, velocity: [0, 0]}\n"
                "  traction:\n"
                "    - {boundary: xmin, value: [%.17g, 0]}\n",
                mu, tech.c_str(), 2 * G);
  return buf;
}

struct Result {
  bool converged;
  int iterations;
  double u_error, p_error;  // max nodal errors, relative to U = 1 and p(0) = 2 G
};

inline Result poiseuille_solve(double re, const std::string& tech) {
  FluidField f(test::parse(poiseuille(re, tech), 2));
  const auto rep = test::solve_once(f);
  Result r{rep.converged, rep.iterations, 0, 0};
  if (!rep.converged) return r;
  const auto u = f.nodal_velocity();
  const auto p = f.nodal_pressure();
  const double G = 8.0 / re;
  for (int n = 0; n < f.mesh().num_nodes(); ++n) {
    const double* X = f.mesh().node(n);
    r.u_error =
        std::max({r.u_error, std::abs(u[2 * n] - 4 * X[1] * (1 - X[1])), std::abs(u[2 * n + 1])});
    r.p_error = std::max(r.p_error, std::abs(p[n] - G * (2 - X[0])) / (2 * G));
  }
  return r;
}

}  // namespace fsci::fluid::extremes
