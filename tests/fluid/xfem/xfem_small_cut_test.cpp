// Small cuts: a rectangular body whose left side sits a distance eps h to the right of a mesh
// line, so a whole column of cells keeps a fluid sliver of fraction eps (and a full-length
// interface piece), eps = 1e-1 ... 1e-8. With the face ghost penalty (both methods) and, for the
// stress-based multiplier, the fictitious-part weight of the stress equation, the Jacobian's
// 1-norm condition number estimate (Hager's method on its LU factors) and the solution stay
// bounded as eps -> 0 (Burman & Hansbo 2012; Massing et al. 2014): asserted as cond(eps) <=
// 20 cond(0.1), no growth between 1e-4 and 1e-8, and |u|, |p| within 2 x their eps = 0.1
// values. Measured: multiplier 3.1e4 -> 4.5e5 (saturated from 1e-4 on), Nitsche 4.6e4 ->
// 1.5e5. Without the stabilizations the estimate grows like 1/eps (the multiplier with weight
// 0 and no ghost penalty: 2e7 at 1e-2, 2e15 at 1e-6, where Newton no longer converges).
#include <gtest/gtest.h>

#include <Eigen/SparseLU>
#include <cstdio>

#include "XfemTestUtil.hpp"

namespace fsci::fluid::xfem {
namespace {

// Hager's estimate of ||A^-1||_1 (Higham, "Accuracy and stability of numerical algorithms",
// Alg. 15.4), times ||A||_1.
double condition_estimate(const core::SparseMatrixType& A) {
  Eigen::SparseLU<core::SparseMatrixType> lu;
  lu.compute(A);
  const int n = static_cast<int>(A.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n, 1.0 / n), y, xi, z;
  double est = 0;
  for (int it = 0; it < 5; ++it) {
    y = lu.solve(x);
    est = y.lpNorm<1>();
    xi = y.unaryExpr([](double v) { return v >= 0 ? 1.0 : -1.0; });
    z = lu.transpose().solve(xi);
    int j;
    if (z.cwiseAbs().maxCoeff(&j) <= z.dot(x)) break;
    x.setZero();
    x[j] = 1;
  }
  double anorm = 0;
  for (int c = 0; c < A.outerSize(); ++c) {
    double s = 0;
    for (core::SparseMatrixType::InnerIterator it(A, c); it; ++it) s += std::abs(it.value());
    anorm = std::max(anorm, s);
  }
  return anorm * est;
}

struct Sample {
  double cond, umax, pmax;
  int iterations;
};

Sample run(const std::string& method, double eps, const std::string& extra = "",
           bool must_converge = true) {
  const double h = 1.0 / 16, x0 = 5 * h + eps * h;
  char body[256];
  std::snprintf(body, sizeof body,
                "{name: block, shape: polygon, points: [[%.17g, 0.31], [0.8, 0.31], [0.8, 0.69], "
                "[%.17g, 0.69]]}",
                x0, x0);
  std::string s = "  mesh: {generator: rectangle, cells: [16, 16], element: quad4}\n";
  s += "  viscosity: 0.1\n";
  s += "  element: {viscous_form: symmetric}\n";
  s += "  dirichlet:\n    - {boundary: xmin, velocity: [\"4*y*(1 - y)\", 0]}\n";
  s += "    - {boundary: ymin, velocity: [0, 0]}\n    - {boundary: ymax, velocity: [0, 0]}\n";
  s += "  traction:\n    - {boundary: xmax, value: [0, 0]}\n";
  s += "  embedded:\n    method: " + method + "\n" + extra + "    bodies:\n      - " + body + "\n";
  XfemFluidField f(test::parse(s, 2));
  auto rep = test::solve_once(f);
  if (must_converge) {
    EXPECT_TRUE(rep.converged) << rep.failure;
  }
  Sample r;
  r.iterations = rep.iterations;
  r.cond = condition_estimate(f.assemble_jacobian().eigen());
  r.umax = r.pmax = 0;
  for (double v : f.nodal_velocity()) r.umax = std::max(r.umax, std::abs(v));
  for (double v : f.nodal_pressure()) r.pmax = std::max(r.pmax, std::abs(v));
  std::printf("%s %s eps %.0e: cond %.3e |u| %.4f |p| %.4f (%d Newton)\n", method.c_str(),
              extra.empty() ? "" : "(unstabilized)", eps, r.cond, r.umax, r.pmax, r.iterations);
  return r;
}

void check(const std::string& method) {
  const Sample ref = run(method, 0.1);
  double c4 = 0;
  for (double eps : {1e-2, 1e-4, 1e-6, 1e-8}) {
    const Sample s = run(method, eps);
    EXPECT_LT(s.cond, 20 * ref.cond) << eps;
    EXPECT_LT(s.umax, 2 * ref.umax) << eps;
    EXPECT_LT(s.pmax, 2 * ref.pmax) << eps;
    if (eps == 1e-4) c4 = s.cond;
    if (eps == 1e-8) {
      EXPECT_LT(s.cond, 1.1 * c4);
    }
  }
}

TEST(XfemSmallCuts, StressMultiplierStaysBounded) {
  check("lagrange-multiplier");
}
TEST(XfemSmallCuts, NitscheStaysBounded) {
  check("nitsche");
}

TEST(XfemSmallCuts, WithoutStabilizationTheConditionNumberGrows) {
  const std::string off = "    fictitious_weight: 0\n    ghost_penalty: {enabled: false}\n";
  const Sample a = run("lagrange-multiplier", 1e-2, off, false);
  const Sample b = run("lagrange-multiplier", 1e-6, off, false);
  EXPECT_GT(b.cond, 100 * a.cond);
}

}  // namespace
}  // namespace fsci::fluid::xfem
