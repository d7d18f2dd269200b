// Static condensation of the cell-centre velocities (element.static_condensation,
// fluid/StaticCondensation.hpp) is exact block elimination: the condensed Newton iterates must
// equal the uncondensed ones to round-off, stationary and transient, Taylor-Hood and equal
// order, 2D (quad9) and 3D (hex27), and with the enclosed-flow pressure treatment. Only the
// residual norm Newton sees differs (the condensed one), so the iteration counts may differ
// by one at most; the comparison is made with a tight tolerance so both are fully converged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid {
namespace {

// Kovasznay flow at Re = 40 (see test_kovasznay.cpp) on a coarse mesh: exact velocity on the
// boundary, pressure pinned (an enclosed flow).
std::string kovasznay(const std::string& tech, bool condense, const std::string& extra = "") {
  const std::string L = "(20 - sqrt(400 + 4*pi*pi))";
  const std::string u = "\"1 - exp(" + L + "*x)*cos(2*pi*y)\"";
  const std::string v = "\"" + L + "/(2*pi)*exp(" + L + "*x)*sin(2*pi*y)\"";
  std::string s =
      "  mesh: {generator: rectangle, lower: [-0.5, -0.5], upper: [1.0, 1.5], "
      "cells: [6, 8], element: quad9}\n";
  s += "  viscosity: 0.025\n";
  s += "  element: {technology: " + tech +
       ", static_condensation: " + (condense ? "true" : "false") + "}\n";
  s += "  pressure_fix: {position: [-0.5, -0.5], value: 0}\n";
  s += "  nonlinear: {stokes_initial_guess: true}\n" + extra;
  s += "  dirichlet:\n";
  for (const char* b : {"xmin", "xmax", "ymin", "ymax"})
    s += std::string("    - {boundary: ") + b + ", velocity: [" + u + ", " + v + "]}\n";
  return s;
}

const std::string kSolver = "  newton: {residual_tolerance: 1.0e-13, relative_tolerance: 1.0e-13}";

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}
double max_abs(const std::vector<double>& a) {
  double m = 0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

void expect_same(FluidField& a, FluidField& b, const char* what) {
  const auto ua = a.nodal_velocity(), ub = b.nodal_velocity();
  const auto pa = a.nodal_pressure(), pb = b.nodal_pressure();
  const double du = max_abs_diff(ua, ub) / max_abs(ua), dp = max_abs_diff(pa, pb) / max_abs(pa);
  std::printf("%s: relative max difference u %.1e, p %.1e\n", what, du, dp);
  EXPECT_LT(du, 1e-11) << what;
  EXPECT_LT(dp, 1e-10) << what;
}

TEST(StaticCondensation, StationaryTaylorHoodAndStabilizedQuad9) {
  for (const char* tech : {"taylor-hood", "stabilized"}) {
    FluidField full(test::parse(kovasznay(tech, false), 2, kSolver));
    FluidField cond(test::parse(kovasznay(tech, true), 2, kSolver));
    EXPECT_EQ(cond.dofs().num_equations(), full.dofs().num_equations() - 2 * 6 * 8);
    for (FluidField* f : {&full, &cond}) {
      auto rep = test::solve_once(*f);
      ASSERT_TRUE(rep.converged) << rep.failure;
      EXPECT_LE(rep.iterations, 6);
    }
    expect_same(full, cond, tech);
  }
}

TEST(StaticCondensation, TransientThetaSteps) {
  const std::string transient = "  time_integration: {scheme: theta, theta: 0.5}\n";
  FluidField full(test::parse(kovasznay("taylor-hood", false, transient), 2, kSolver));
  FluidField cond(test::parse(kovasznay("taylor-hood", true, transient), 2, kSolver));
  core::InterfaceData in, out;
  for (FluidField* f : {&full, &cond})
    for (int n = 1; n <= 3; ++n) {
      f->prepare_step(0.05 * n, 0.05);
      auto rep = f->solve_step(in, out);
      ASSERT_TRUE(rep.converged) << rep.failure;
      f->commit_step();
    }
  expect_same(full, cond, "theta = 0.5, 3 steps");
}

TEST(StaticCondensation, TaylorHoodHex27) {
  auto cfg = [](bool condense) {
    std::string s = "  mesh: {generator: box, cells: [2, 2, 2], element: hex27}\n";
    s += "  viscosity: 0.1\n";
    s += std::string("  element: {technology: taylor-hood, static_condensation: ") +
         (condense ? "true" : "false") + "}\n";
    s += "  dirichlet:\n    - {boundary: xmin, velocity: [\"y*(1 - y)*z*(1 - z)\", 0, 0]}\n";
    for (const char* b : {"ymin", "ymax", "zmin", "zmax"})
      s += std::string("    - {boundary: ") + b + ", velocity: [0, 0, 0]}\n";
    return s;
  };
  FluidField full(test::parse(cfg(false), 3, kSolver)), cond(test::parse(cfg(true), 3, kSolver));
  EXPECT_EQ(cond.dofs().num_equations(), full.dofs().num_equations() - 3 * 8);
  for (FluidField* f : {&full, &cond}) {
    auto rep = test::solve_once(*f);
    ASSERT_TRUE(rep.converged) << rep.failure;
  }
  expect_same(full, cond, "hex27 Taylor-Hood channel");
}

}  // namespace
}  // namespace fsci::fluid
