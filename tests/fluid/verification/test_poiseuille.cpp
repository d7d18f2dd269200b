// Pressure-driven Poiseuille flow in [0,2] x [0,1], an exact Navier-Stokes solution that
// Taylor-Hood Q2/Q1 represents exactly: u = G/(2 mu) y (1 - y), v = 0, p = G (2 - x), with
// G = 0.3, mu = 0.1. It is driven only by the traction of the natural boundary condition of
// each viscous form, so it checks tractions, both natural conditions and the reaction forces
// to round-off:
//  - laplacian form, mu du/dn - p n = h: h = (p_in, 0) at x = 0 and do-nothing (h = 0) at x = 2;
//  - symmetric form, (2 mu eps(u) - p I) n = h: h = (p_in, -mu u_y) at x = 0 and (0, mu u_y) at
//    x = 2 (the tangential part of the true traction).
// Force of the fluid on the bottom wall y = 0: F = -int sigma n ds = (G/2 * 2, -int p dx)
// = (0.3, -0.6) for both forms.
#include <gtest/gtest.h>

#include <algorithm>

#include "../FluidTestUtil.hpp"
#include "core/la/BlockSystem.hpp"

namespace fsci::fluid {
namespace {

std::string config(const std::string& form, const std::string& tech, const std::string& element) {
  std::string s =
      "  mesh: {generator: rectangle, upper: [2, 1], cells: [4, 3], element: " + element +
      "}\n"
      "  viscosity: 0.1\n"
      "  element: {technology: " +
      tech + ", viscous_form: " + form +
      "}\n"
      "  dirichlet:\n"
      "    - {boundary: ymin, velocity: [0, 0]}\n"
      "    - {boundary: ymax, velocity: [0, 0]}\n"
      "  forces:\n    - {boundary: ymin, prefix: bottom_}\n";
  if (form == "laplacian")
    s += "  traction:\n    - {boundary: xmin, value: [0.6, 0]}\n";
  else
    s += "  traction:\n    - {boundary: xmin, value: [0.6, \"-0.15*(1 - 2*y)\"]}\n"
         "    - {boundary: xmax, value: [0, \"0.15*(1 - 2*y)\"]}\n";
  return s;
}

void check(const std::string& form, const std::string& tech, const std::string& element,
           double tol) {
  FluidField f(test::parse(config(form, tech, element), 2));
  auto rep = test::solve_once(f);
  ASSERT_TRUE(rep.converged) << rep.failure;
  const auto u = f.nodal_velocity();
  const auto p = f.nodal_pressure();
  double eu = 0, ep = 0;
  for (int n = 0; n < f.mesh().num_nodes(); ++n) {
    const double* X = f.mesh().node(n);
    eu = std::max({eu, std::abs(u[2 * n] - 1.5 * X[1] * (1 - X[1])), std::abs(u[2 * n + 1])});
    ep = std::max(ep, std::abs(p[n] - 0.3 * (2 - X[0])));
  }
  EXPECT_LT(eu, tol);
  EXPECT_LT(ep, tol);
  const auto F = f.force("bottom_");
  EXPECT_NEAR(F[0], 0.3, tol);
  EXPECT_NEAR(F[1], -0.6, tol);
}

TEST(Poiseuille, LaplacianFormDoNothingExact) {
  check("laplacian", "taylor-hood", "quad9", 1e-11);
}
TEST(Poiseuille, SymmetricFormTractionExact) {
  check("symmetric", "taylor-hood", "quad9", 1e-11);
}
TEST(Poiseuille, TaylorHoodTrianglesExact) {
  check("symmetric", "taylor-hood", "tri6", 1e-11);
}
// Equal-order Q2/Q2: the residual-based terms vanish for the exact solution, so it is exact too.
TEST(Poiseuille, StabilizedQuad9Exact) {
  check("laplacian", "stabilized", "quad9", 1e-10);
}

// The fluid assembled into its block of a monolithic system (behind another block) equals its
// own residual and Jacobian entry for entry; the velocity and pressure index sets partition the
// equations, and PSPG fills the pressure-pressure block.
TEST(Blocks, FluidBlockOfAGlobalSystemEqualsItsOwnJacobian) {
  FluidField f(test::parse(config("laplacian", "stabilized", "quad4"), 2));
  ASSERT_TRUE(test::solve_once(f).converged);
  Eigen::VectorXd r;
  f.evaluate(r, &f.jacobian());
  const int n = f.num_equations();
  core::BlockLayout L;
  L.add("other", 7);
  L.add("fluid", n);
  core::BlockMatrix A(L);
  core::SparseMatrix other;
  core::SparsityBuilder ob(7);
  for (int i = 0; i < 7; ++i) ob.add_entry(i, i);
  ob.build(other);
  A.add_pattern("other", "other", other);
  A.add_pattern("fluid", "fluid", f.jacobian());
  A.build_pattern();
  core::BlockVector R(L);
  A.set_zero();
  f.evaluate(R.block("fluid"), A.block("fluid", "fluid"));
  EXPECT_EQ((R.block("fluid") - r).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(R.block("other").cwiseAbs().maxCoeff(), 0.0);
  const core::SparseMatrixType Jf = A.extract(1, 1);
  EXPECT_EQ((Jf - f.jacobian().eigen()).norm(), 0.0);
  EXPECT_EQ(Jf.nonZeros(), f.jacobian().nonzeros());
  const auto& ve = f.velocity_equations();
  const auto& pe = f.pressure_equations();
  EXPECT_EQ(ve.size() + pe.size(), static_cast<size_t>(n));
  std::vector<int> all(ve);
  all.insert(all.end(), pe.begin(), pe.end());
  std::sort(all.begin(), all.end());
  for (int e = 0; e < n; ++e) ASSERT_EQ(all[e], e);
  const Eigen::MatrixXd J(f.jacobian().eigen());
  double pp = 0;
  for (int i : pe)
    for (int j : pe) pp += std::abs(J(i, j));
  EXPECT_GT(pp, 0.0);  // PSPG gives a nonzero A_pp
}

}  // namespace
}  // namespace fsci::fluid
