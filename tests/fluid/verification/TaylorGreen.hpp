#pragma once
// The decaying Taylor-Green vortex (issue 12's time-step extremes), shared by test_extremes.cpp
// and the extremes table (tests/app/extremes_long.cpp): on [0, pi]^2 with rho = 1,
//   u = (-cos x sin y, sin x cos y) F(t),  p = -(cos 2x + cos 2y) F(t)^2 / 4,  F = exp(-2 nu t),
// an exact Navier-Stokes solution (Taylor & Green 1937) whose only time scale is the decay time
// tau = 1 / (2 nu); the exact velocity is the Dirichlet data on the whole boundary and the
// initial state. Q2/Q1 on cells x cells; `steps` steps of dt = fraction * tau from t = 0.
#include <cmath>
#include <string>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid::extremes {

inline constexpr double kTgNu = 0.01, kTgTau = 1 / (2 * kTgNu);

struct TaylorGreenResult {
  bool converged = false;
  int iterations = 0;  // Newton iterations, summed over the steps
  double t = 0;        // the end time
  double u_error = 0;  // relative L2 velocity error at t: |u - u_ex| / |u_ex|
  // The decay's relative error after the first step (which projects the interpolated initial
  // velocity onto the discretely divergence-free fields, a jump of the spatial error's size
  // at any dt): (|u(t)| / |u(t1)| - 1) / (F(t) / F(t1) - 1) - 1; needs steps >= 2.
  double decay_error = 0;
  double p_error = 0;  // L2 pressure error (mean removed) relative to |p_ex|
  std::string failure;
};

inline TaylorGreenResult taylor_green(double fraction, int steps, const std::string& scheme,
                                      int cells = 8) {
  const std::string F = "exp(-2*0.01*t)";
  const std::string u = "\"-cos(x)*sin(y)*" + F + "\"", v = "\"sin(x)*cos(y)*" + F + "\"";
  std::string s =
      "  mesh: {generator: rectangle, upper: [3.141592653589793, 3.141592653589793],\n"
      "         cells: [" +
      std::to_string(cells) + ", " + std::to_string(cells) +
      "], element: quad9}\n"
      "  viscosity: 0.01\n"
      "  element: {technology: taylor-hood}\n"
      "  time_integration: " +
      scheme +
      "\n"
      "  initial: {velocity: [\"-cos(x)*sin(y)\", \"sin(x)*cos(y)\"],\n"
      "            pressure: \"-(cos(2*x) + cos(2*y))/4\"}\n"
      "  pressure_fix: {position: [0, 0], value: 0}\n"
      "  dirichlet:\n";
  for (const char* b : {"xmin", "xmax", "ymin", "ymax"})
    s += std::string("    - {boundary: ") + b + ", velocity: [" + u + ", " + v + "]}\n";
  FluidField f(test::parse(s, 2));
  TaylorGreenResult r;
  const auto zero = [](const double*, double, double* w) { w[0] = w[1] = w[2] = w[3] = 0; };
  const auto zero_p = [](const double*, double) { return 0.0; };
  double norm1 = 0;
  const double dt = fraction * kTgTau;
  core::InterfaceData in, out;
  for (int n = 1; n <= steps; ++n) {
    f.prepare_step(n * dt, dt);
    const auto rep = f.solve_step(in, out);
    r.iterations += rep.iterations;
    if (!rep.converged) {
      r.failure = rep.failure;
      return r;
    }
    f.commit_step();
    if (n == 1) norm1 = test::errors<2>(f, zero, zero, zero_p, dt).u_l2;
  }
  r.converged = true;
  r.t = steps * dt;
  auto Ft = [](double t) { return std::exp(-2 * kTgNu * t); };
  const auto e = test::errors<2>(
      f,
      [&](const double* x, double t, double* w) {
        w[0] = -std::cos(x[0]) * std::sin(x[1]) * Ft(t);
        w[1] = std::sin(x[0]) * std::cos(x[1]) * Ft(t);
      },
      [&](const double* x, double t, double* g) {
        g[0] = std::sin(x[0]) * std::sin(x[1]) * Ft(t);
        g[1] = -std::cos(x[0]) * std::cos(x[1]) * Ft(t);
        g[2] = std::cos(x[0]) * std::cos(x[1]) * Ft(t);
        g[3] = -std::sin(x[0]) * std::sin(x[1]) * Ft(t);
      },
      [&](const double* x, double t) {
        return -(std::cos(2 * x[0]) + std::cos(2 * x[1])) * Ft(t) * Ft(t) / 4;
      },
      r.t);
  // |u_ex|_L2 = F pi / sqrt(2); |p_ex|_L2 (zero mean) = F^2 pi / (2 sqrt(2)).
  r.u_error = e.u_l2 / (Ft(r.t) * M_PI / std::sqrt(2.0));
  const double norm = test::errors<2>(f, zero, zero, zero_p, r.t).u_l2;
  r.decay_error = (norm / norm1 - 1) / (Ft(r.t) / Ft(dt) - 1) - 1;
  r.p_error = e.p_l2 / (Ft(r.t) * Ft(r.t) * M_PI / (2 * std::sqrt(2.0)));
  return r;
}

}  // namespace fsci::fluid::extremes
