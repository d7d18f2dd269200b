// Manufactured-solution convergence in 2D: the Kovasznay flow (Kovasznay 1948, "Laminar flow
// behind a two-dimensional grid", Proc. Camb. Phil. Soc. 44), an exact steady Navier-Stokes
// solution without body force,
//   u = 1 - e^{lx} cos(2 pi y),  v = l/(2 pi) e^{lx} sin(2 pi y),  p = (1 - e^{2lx})/2,
//   l = Re/2 - sqrt(Re^2/4 + 4 pi^2),  nu = 1/Re,  Re = 40,  on [-0.5, 1] x [-0.5, 1.5],
// with the exact velocity on the whole boundary and the pressure fixed at one corner.
// Optimal rates: p = 1: |e_u|_L2 ~ h^2, |e_u|_H1 ~ h, |e_p|_L2 ~ h (equal order; observed
// closer to h^1.5); p = 2: h^3, h^2, h^2. Rates are measured between the two finest meshes.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid {
namespace {

constexpr double kRe = 40.0;
const double kLam = kRe / 2 - std::sqrt(kRe * kRe / 4 + 4 * std::numbers::pi * std::numbers::pi);

void u_exact(const double* x, double, double* u) {
  const double e = std::exp(kLam * x[0]), k = 2 * std::numbers::pi;
  u[0] = 1 - e * std::cos(k * x[1]);
  u[1] = kLam / k * e * std::sin(k * x[1]);
}
void gu_exact(const double* x, double, double* g) {
  const double e = std::exp(kLam * x[0]), k = 2 * std::numbers::pi;
  g[0] = -kLam * e * std::cos(k * x[1]);
  g[1] = k * e * std::sin(k * x[1]);
  g[2] = kLam * kLam / k * e * std::sin(k * x[1]);
  g[3] = kLam * e * std::cos(k * x[1]);
}
double p_exact(const double* x, double) {
  return 0.5 * (1 - std::exp(2 * kLam * x[0]));
}

std::string config(const std::string& element, const std::string& tech, int nx, int ny) {
  char lam[64];
  std::snprintf(lam, sizeof lam, "%.17g", kLam);
  const std::string L(lam);
  const std::string u = "\"1 - exp(" + L + "*x)*cos(2*pi*y)\"";
  const std::string v = "\"" + L + "/(2*pi)*exp(" + L + "*x)*sin(2*pi*y)\"";
  std::string s =
      "  mesh: {generator: rectangle, lower: [-0.5, -0.5], upper: [1.0, 1.5], cells: [" +
      std::to_string(nx) + ", " + std::to_string(ny) + "], element: " + element + "}\n";
  s += "  viscosity: " + std::to_string(1.0 / kRe) + "\n";
  s += "  element: {technology: " + tech + "}\n";
  s += "  pressure_fix: {position: [-0.5, -0.5], value: \"0.5*(1 - exp(2*" + L + "*x))\"}\n";
  s += "  nonlinear: {stokes_initial_guess: true}\n";
  s += "  dirichlet:\n";
  for (const char* b : {"xmin", "xmax", "ymin", "ymax"})
    s += std::string("    - {boundary: ") + b + ", velocity: [" + u + ", " + v + "]}\n";
  return s;
}

struct Study {
  std::vector<test::Errors> e;
  std::vector<int> iterations;
};

Study run(const std::string& element, const std::string& tech, std::vector<int> nx) {
  Study s;
  for (int n : nx) {
    FluidField f(test::parse(config(element, tech, n, n * 4 / 3), 2));
    auto rep = test::solve_once(f);
    EXPECT_TRUE(rep.converged) << rep.failure;
    s.iterations.push_back(rep.iterations);
    s.e.push_back(test::errors<2>(f, u_exact, gu_exact, p_exact, 0.0));
    std::printf("%s %s n=%d: |u|L2 %.3e |u|H1 %.3e |p|L2 %.3e (%d Newton)\n", element.c_str(),
                tech.c_str(), n, s.e.back().u_l2, s.e.back().u_h1, s.e.back().p_l2, rep.iterations);
  }
  for (size_t k = 1; k < s.e.size(); ++k)
    std::printf("  rates: u L2 %.2f  u H1 %.2f  p L2 %.2f\n",
                test::rate(s.e[k - 1].u_l2, s.e[k].u_l2), test::rate(s.e[k - 1].u_h1, s.e[k].u_h1),
                test::rate(s.e[k - 1].p_l2, s.e[k].p_l2));
  return s;
}

void expect_rates(const Study& s, double ru, double rg, double rp_min, double rp_max) {
  const auto& a = s.e[s.e.size() - 2];
  const auto& b = s.e.back();
  EXPECT_NEAR(test::rate(a.u_l2, b.u_l2), ru, 0.15);
  EXPECT_NEAR(test::rate(a.u_h1, b.u_h1), rg, 0.15);
  const double rp = test::rate(a.p_l2, b.p_l2);
  EXPECT_GE(rp, rp_min);
  EXPECT_LE(rp, rp_max);
}

TEST(Kovasznay, StabilizedQuad4) {
  auto s = run("quad4", "stabilized", {12, 24, 48});
  expect_rates(s, 2.0, 1.0, 0.85, 2.15);
}

TEST(Kovasznay, StabilizedTri3) {
  auto s = run("tri3", "stabilized", {12, 24, 48});
  expect_rates(s, 2.0, 1.0, 0.85, 2.15);
}

TEST(Kovasznay, StabilizedQuad9) {
  auto s = run("quad9", "stabilized", {6, 12, 24});
  expect_rates(s, 3.0, 2.0, 1.85, 3.15);
}

TEST(Kovasznay, StabilizedTri6) {
  auto s = run("tri6", "stabilized", {6, 12, 24});
  expect_rates(s, 3.0, 2.0, 1.85, 3.15);
}

TEST(Kovasznay, TaylorHoodQuad9) {
  auto s = run("quad9", "taylor-hood", {6, 12, 24});
  expect_rates(s, 3.0, 2.0, 1.85, 2.3);
  for (int it : s.iterations) EXPECT_LE(it, 6);
}

TEST(Kovasznay, TaylorHoodTri6) {
  auto s = run("tri6", "taylor-hood", {6, 12, 24});
  expect_rates(s, 3.0, 2.0, 1.85, 2.3);
}

}  // namespace
}  // namespace fsci::fluid
