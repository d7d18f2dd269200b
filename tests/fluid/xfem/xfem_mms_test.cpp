// Manufactured-solution convergence of the XFEM fluid with an embedded curved boundary: the
// Kovasznay flow (Kovasznay 1948, Proc. Camb. Phil. Soc. 44; exact steady Navier-Stokes,
// Re = 40) on [-0.5, 1] x [-0.5, 1.5] outside an embedded circle (centre (0.25, 0.5), radius
// 0.3, a polyline of 8 segments per cell width) that cuts the Cartesian Q1 mesh arbitrarily.
// Exact velocity on the outer boundary except x = 1 (exact traction there) and on the circle
// (the embedded Dirichlet condition, from the nodal values of the exact velocity). Symmetric
// viscous form: the multiplier approximates the Cauchy stress -p I + 2 mu eps(u) (eq. 1, 22),
// which only the symmetric form's flux matches where the interface does not move rigidly
// (with the Laplacian form the multiplier gives L2 rates of 1.6-1.7 here). Optimal rates for
// p = 1 (Burman & Hansbo 2012; Massing et al. 2014): velocity L2 2, H1 1, asserted between the
// two finest meshes for the stress-based multiplier and for Nitsche (observed: 1.97 / 1.00 for
// both between 24 and 48 cells; pressure L2 1.93 and 1.90).
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "XfemTestUtil.hpp"

namespace fsci::fluid::xfem {
namespace {

constexpr double kRe = 40.0;
const double kLam = kRe / 2 - std::sqrt(kRe * kRe / 4 + 4 * std::numbers::pi * std::numbers::pi);

void u_exact(const double* x, double* u) {
  const double e = std::exp(kLam * x[0]), k = 2 * std::numbers::pi;
  u[0] = 1 - e * std::cos(k * x[1]);
  u[1] = kLam / k * e * std::sin(k * x[1]);
}
void gu_exact(const double* x, double* g) {
  const double e = std::exp(kLam * x[0]), k = 2 * std::numbers::pi;
  g[0] = -kLam * e * std::cos(k * x[1]);
  g[1] = k * e * std::sin(k * x[1]);
  g[2] = kLam * kLam / k * e * std::sin(k * x[1]);
  g[3] = kLam * e * std::cos(k * x[1]);
}
double p_exact(const double* x) {
  return 0.5 * (1 - std::exp(2 * kLam * x[0]));
}

std::string config(const std::string& method, int nx) {
  char lam[64];
  std::snprintf(lam, sizeof lam, "%.17g", kLam);
  const std::string L(lam);
  const std::string u = "\"1 - exp(" + L + "*x)*cos(2*pi*y)\"";
  const std::string v = "\"" + L + "/(2*pi)*exp(" + L + "*x)*sin(2*pi*y)\"";
  const int ny = nx * 4 / 3;
  const int segments = static_cast<int>(8 * 2 * std::numbers::pi * 0.3 * nx / 1.5);
  std::string s =
      "  mesh: {generator: rectangle, lower: [-0.5, -0.5], upper: [1.0, 1.5], cells: [" +
      std::to_string(nx) + ", " + std::to_string(ny) + "], element: quad4}\n";
  const std::string nu = std::to_string(1.0 / kRe);
  s += "  viscosity: " + nu + "\n";
  s += "  element: {viscous_form: symmetric}\n";
  s += "  dirichlet:\n";
  for (const char* b : {"xmin", "ymin", "ymax"})
    s += std::string("    - {boundary: ") + b + ", velocity: [" + u + ", " + v + "]}\n";
  // (2 mu eps(u) - p I) e_x at x = 1.
  s += "  traction:\n    - {boundary: xmax, value: [\"2*" + nu + "*(-(" + L + ")*exp(" + L +
       "*x)*cos(2*pi*y)) - 0.5*(1 - exp(2*" + L + "*x))\", \"" + nu + "*(2*pi + (" + L +
       ")^2/(2*pi))*exp(" + L + "*x)*sin(2*pi*y)\"]}\n";
  s += "  embedded:\n    method: " + method + "\n    bodies:\n";
  s += "      - {name: disc, shape: circle, center: [0.25, 0.5], radius: 0.3, segments: " +
       std::to_string(segments) + ", surface_velocity: [" + u + ", " + v + "]}\n";
  return s;
}

void study(const std::string& method) {
  std::vector<test::Errors> e;
  for (int n : {12, 24, 48}) {
    XfemFluidField f(test::parse(config(method, n), 2));
    auto rep = test::solve_once(f);
    ASSERT_TRUE(rep.converged) << rep.failure;
    EXPECT_LE(rep.iterations, 8);
    e.push_back(test::errors<2>(f, u_exact, gu_exact, p_exact));
    std::printf("%s n=%d: |u|L2 %.3e |u|H1 %.3e |p|L2 %.3e (%d Newton, %d cut cells)\n",
                method.c_str(), n, e.back().u_l2, e.back().u_h1, e.back().p_l2, rep.iterations,
                f.cut_mesh().statistics().cut_cells);
  }
  for (size_t k = 1; k < e.size(); ++k)
    std::printf("  rates: u L2 %.2f  u H1 %.2f  p L2 %.2f\n", test::rate(e[k - 1].u_l2, e[k].u_l2),
                test::rate(e[k - 1].u_h1, e[k].u_h1), test::rate(e[k - 1].p_l2, e[k].p_l2));
  EXPECT_GT(test::rate(e[1].u_l2, e[2].u_l2), 1.8);
  EXPECT_GT(test::rate(e[1].u_h1, e[2].u_h1), 0.9);
  EXPECT_GT(test::rate(e[1].p_l2, e[2].p_l2), 0.9);
}

TEST(XfemMms, KovasznayStressMultiplier) {
  study("lagrange-multiplier");
}
TEST(XfemMms, KovasznayNitsche) {
  study("nitsche");
}

}  // namespace
}  // namespace fsci::fluid::xfem
