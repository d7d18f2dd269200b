// Temporal convergence on an unsteady manufactured solution whose spatial part lies in the
// discrete spaces (quadratic velocity, linear pressure), so the error at the final time is
// purely the time-integration error:
//   u = g(t) (x^2, -2xy),  p = g(t) (x + y),  g(t) = 1 + sin(2t),  on [0,1]^2,  rho = 1,
//   nu = 0.1,  body force f = u_t + (u.grad)u + grad p - nu lap u, computed by hand:
//   f_x = g' x^2 + 2 g^2 x^3 + g - 2 nu g,   f_y = -2 g' x y + 2 g^2 x^2 y + g.
// Expected orders: one-step-theta theta = 1: 1; theta = 0.5: 2; BDF2: 2 (both started with one
// backward Euler step, which keeps the global order 2). Measured between dt = T/160 and T/320
// (BDF2 approaches 2 from below: 1.83 between T/40 and T/80, 1.96 between T/160 and T/320).
#include <gtest/gtest.h>

#include <cstdio>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid {
namespace {

constexpr double kNu = 0.1, kT = 1.0;

double g(double t) {
  return 1 + std::sin(2 * t);
}
void u_ex(const double* x, double t, double* u) {
  u[0] = g(t) * x[0] * x[0];
  u[1] = -2 * g(t) * x[0] * x[1];
}
void gu_ex(const double* x, double t, double* gr) {
  gr[0] = 2 * g(t) * x[0];
  gr[1] = 0;
  gr[2] = -2 * g(t) * x[1];
  gr[3] = -2 * g(t) * x[0];
}
double p_ex(const double* x, double t) {
  return g(t) * (x[0] + x[1]);
}

std::string config(const std::string& tech, const std::string& scheme) {
  const std::string G = "(1 + sin(2*t))", Gp = "(2*cos(2*t))";
  const std::string u = "\"" + G + "*x*x\"", v = "\"-2*" + G + "*x*y\"";
  std::string s =
      "  mesh: {generator: rectangle, cells: [2, 2], element: quad9}\n"
      "  viscosity: 0.1\n"
      "  element: {technology: " +
      tech +
      "}\n"
      "  stabilization: {include_dt: false}\n"
      "  time_integration: " +
      scheme +
      "\n"
      "  initial: {velocity: [\"x*x\", \"-2*x*y\"], pressure: \"x + y\"}\n"
      "  pressure_fix: {position: [0, 0], value: 0}\n"
      "  body_force: [\"" +
      Gp + "*x*x + 2*" + G + "^2*x^3 + " + G + " - 2*0.1*" + G + "\", \"-2*" + Gp + "*x*y + 2*" +
      G + "^2*x*x*y + " + G +
      "\"]\n"
      "  dirichlet:\n";
  for (const char* b : {"xmin", "xmax", "ymin", "ymax"})
    s += std::string("    - {boundary: ") + b + ", velocity: [" + u + ", " + v + "]}\n";
  return s;
}

test::Errors run(const std::string& tech, const std::string& scheme, int steps) {
  FluidField f(test::parse(config(tech, scheme), 2));
  const double dt = kT / steps;
  core::InterfaceData in, out;
  for (int n = 1; n <= steps; ++n) {
    f.prepare_step(n * dt, dt);
    auto rep = f.solve_step(in, out);
    EXPECT_TRUE(rep.converged) << rep.failure;
    if (!rep.converged) return {1e9, 1e9, 1e9};
    f.commit_step();
  }
  return test::errors<2>(f, u_ex, gu_ex, p_ex, kT);
}

void study(const std::string& tech, const std::string& scheme, double order) {
  std::vector<test::Errors> e;
  for (int steps : {20, 40, 80, 160, 320}) {
    e.push_back(run(tech, scheme, steps));
    std::printf("%s %s steps %d: |u|L2 %.3e |p|L2 %.3e\n", tech.c_str(), scheme.c_str(), steps,
                e.back().u_l2, e.back().p_l2);
  }
  const double ru = test::rate(e[3].u_l2, e[4].u_l2), rp = test::rate(e[3].p_l2, e[4].p_l2);
  std::printf("  rates (dt T/160 -> T/320): u %.2f  p %.2f\n", ru, rp);
  EXPECT_NEAR(ru, order, 0.15);
  EXPECT_GT(rp, order - 0.15);
}

TEST(TimeRates, BackwardEulerFirstOrder) {
  study("taylor-hood", "{scheme: theta, theta: 1.0}", 1.0);
}
TEST(TimeRates, CrankNicolsonSecondOrder) {
  study("taylor-hood", "{scheme: theta, theta: 0.5}", 2.0);
}
TEST(TimeRates, Bdf2SecondOrder) {
  study("taylor-hood", "{scheme: bdf2}", 2.0);
}
TEST(TimeRates, CrankNicolsonStabilizedSecondOrder) {
  study("stabilized", "{scheme: theta, theta: 0.5}", 2.0);
}
TEST(TimeRates, Bdf2StabilizedSecondOrder) {
  study("stabilized", "{scheme: bdf2}", 2.0);
}

}  // namespace
}  // namespace fsci::fluid
