// Manufactured-solution convergence in 3D: the Beltrami flow of Ethier & Steinman 1994 ("Exact
// fully 3D Navier-Stokes solutions for benchmarking", IJNMF 19), a = pi/4, d = pi/2, on
// [-1, 1]^3, taken at t = 0 as a steady solution with the body force f = nu d^2 u that replaces
// its time derivative (u_t = -nu d^2 u); nu = 1, exact velocity on the whole boundary, pressure
// fixed at a corner. The test first checks that the pressure formula is consistent with the
// Beltrami property p = -|u|^2/2 (so the exact data used below are right).
// Expected rates: hex8 and tet4 stabilized: L2 2, H1 1, pressure L2 between 1 and 2 (observed
// 1.73 and 1.62; the P1 residual misses the viscous term, an O(h) consistency error of PSPG);
// hex27 and tet10 Taylor-Hood: L2 3, H1 2, pressure L2 2.
// On tet4 the interpolated boundary velocity has a net flux of O(h^2) (0.24, 0.060, 0.015 for
// n = 4, 8, 16); with the pressure pinned at one node this used to become a point source there
// and the pressure L2 rate fell to 0.5. The field now makes the continuity equations
// compatible (FluidField.hpp); EnclosedFlowPinIndependent checks that the pin then only sets
// the pressure level.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid {
namespace {

constexpr double kA = std::numbers::pi / 4, kD = std::numbers::pi / 2;

void u_ex(const double* X, double, double* u) {
  const double x = X[0], y = X[1], z = X[2], a = kA, d = kD;
  u[0] =
      -a * (std::exp(a * x) * std::sin(a * y + d * z) + std::exp(a * z) * std::cos(a * x + d * y));
  u[1] =
      -a * (std::exp(a * y) * std::sin(a * z + d * x) + std::exp(a * x) * std::cos(a * y + d * z));
  u[2] =
      -a * (std::exp(a * z) * std::sin(a * x + d * y) + std::exp(a * y) * std::cos(a * z + d * x));
}
void gu_ex(const double* X, double t, double* g) {
  const double h = 1e-5;
  for (int j = 0; j < 3; ++j) {
    double xp[3] = {X[0], X[1], X[2]}, xm[3] = {X[0], X[1], X[2]}, up[3], um[3];
    xp[j] += h;
    xm[j] -= h;
    u_ex(xp, t, up);
    u_ex(xm, t, um);
    for (int i = 0; i < 3; ++i) g[i * 3 + j] = (up[i] - um[i]) / (2 * h);
  }
}
double p_ex(const double* X, double) {
  const double x = X[0], y = X[1], z = X[2], a = kA, d = kD;
  return -a * a / 2 *
         (std::exp(2 * a * x) + std::exp(2 * a * y) + std::exp(2 * a * z) +
          2 * std::sin(a * x + d * y) * std::cos(a * z + d * x) * std::exp(a * (y + z)) +
          2 * std::sin(a * y + d * z) * std::cos(a * x + d * y) * std::exp(a * (z + x)) +
          2 * std::sin(a * z + d * x) * std::cos(a * y + d * z) * std::exp(a * (x + y)));
}

const char* kU = "-a*(exp(a*x)*sin(a*y + d*z) + exp(a*z)*cos(a*x + d*y))";
const char* kV = "-a*(exp(a*y)*sin(a*z + d*x) + exp(a*x)*cos(a*y + d*z))";
const char* kW = "-a*(exp(a*z)*sin(a*x + d*y) + exp(a*y)*cos(a*z + d*x))";

std::string config(const std::string& element, const std::string& tech, int n,
                   const std::string& pin = "-1, -1, -1") {
  const std::string N = std::to_string(n);
  std::string s = "  mesh: {generator: box, lower: [-1, -1, -1], upper: [1, 1, 1], cells: [" + N +
                  ", " + N + ", " + N + "], element: " + element + "}\n";
  s += "  viscosity: 1.0\n  constants: {a: 0.78539816339744831, d: 1.5707963267948966}\n";
  s += "  element: {technology: " + tech + "}\n";
  s += "  pressure_fix: {position: [" + pin +
       "], value: \"-a*a/2*(exp(2*a*x) + exp(2*a*y) + "
       "exp(2*a*z) + 2*sin(a*x + d*y)*cos(a*z + d*x)*exp(a*(y + z)) + 2*sin(a*y + d*z)*cos(a*x "
       "+ d*y)*exp(a*(z + x)) + 2*sin(a*z + d*x)*cos(a*y + d*z)*exp(a*(x + y)))\"}\n";
  s += std::string("  body_force: [\"d*d*(") + kU + ")\", \"d*d*(" + kV + ")\", \"d*d*(" + kW +
       ")\"]\n  dirichlet:\n";
  for (const char* b : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"})
    s += std::string("    - {boundary: ") + b + ", velocity: [\"" + kU + "\", \"" + kV + "\", \"" +
         kW + "\"]}\n";
  return s;
}

TEST(Beltrami, ExactDataConsistent) {
  for (double x : {-0.7, 0.1, 0.9})
    for (double y : {-0.3, 0.5})
      for (double z : {-0.9, 0.2}) {
        const double X[3] = {x, y, z};
        double u[3];
        u_ex(X, 0, u);
        EXPECT_NEAR(p_ex(X, 0), -0.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), 1e-12);
      }
}

// ru, rg: expected velocity L2 and H1 rates (+-0.15); rp: lower bound of the pressure L2 rate.
void study(const std::string& element, const std::string& tech, std::vector<int> ns, double ru,
           double rg, double rp) {
  std::vector<test::Errors> e;
  for (int n : ns) {
    FluidField f(test::parse(config(element, tech, n), 3));
    auto rep = test::solve_once(f);
    ASSERT_TRUE(rep.converged) << rep.failure;
    e.push_back(test::errors<3>(f, u_ex, gu_ex, p_ex, 0.0, 6));
    std::printf("%s %s n=%d (%d DOFs): |u|L2 %.3e |u|H1 %.3e |p|L2 %.3e (%d Newton)\n",
                element.c_str(), tech.c_str(), n, f.num_dofs(), e.back().u_l2, e.back().u_h1,
                e.back().p_l2, rep.iterations);
  }
  const auto& a = e[e.size() - 2];
  const auto& b = e.back();
  std::printf("  rates: u L2 %.2f  u H1 %.2f  p L2 %.2f\n", test::rate(a.u_l2, b.u_l2),
              test::rate(a.u_h1, b.u_h1), test::rate(a.p_l2, b.p_l2));
  EXPECT_NEAR(test::rate(a.u_l2, b.u_l2), ru, 0.15);
  EXPECT_NEAR(test::rate(a.u_h1, b.u_h1), rg, 0.15);
  EXPECT_GT(test::rate(a.p_l2, b.p_l2), rp);
}

TEST(Beltrami, StabilizedHex8) {
  study("hex8", "stabilized", {8, 16}, 2.0, 1.0, 1.5);
}
TEST(Beltrami, StabilizedTet4) {
  study("tet4", "stabilized", {8, 16}, 2.0, 1.0, 1.5);
}
TEST(Beltrami, TaylorHoodHex27) {
  study("hex27", "taylor-hood", {2, 4, 8}, 3.0, 2.0, 1.7);
}
TEST(Beltrami, TaylorHoodTet10) {
  study("tet10", "taylor-hood", {2, 4}, 3.0, 2.0, 1.7);
}

// Enclosed flow on tet4, where the discrete boundary flux is not zero: moving the pinned
// pressure node from one corner to another must change the pressure only by a constant (before
// the compatibility correction the two fields differed by O(1) near the pins).
TEST(Beltrami, EnclosedFlowPinIndependent) {
  std::vector<double> p[2];
  const char* pins[2] = {"-1, -1, -1", "1, -1, -1"};
  for (int k = 0; k < 2; ++k) {
    FluidField f(test::parse(config("tet4", "stabilized", 4, pins[k]), 3));
    auto rep = test::solve_once(f);
    ASSERT_TRUE(rep.converged) << rep.failure;
    p[k] = f.nodal_pressure();
  }
  const double shift = p[1][0] - p[0][0];
  double dmax = 0, pmax = 0;
  for (size_t i = 0; i < p[0].size(); ++i) {
    dmax = std::max(dmax, std::abs(p[1][i] - p[0][i] - shift));
    pmax = std::max(pmax, std::abs(p[0][i]));
  }
  EXPECT_LT(dmax, 1e-9 * pmax) << "pressure fields differ by more than a constant";
}

}  // namespace
}  // namespace fsci::fluid
