// The element Jacobian is the exact derivative of the element residual: J dx is compared with
// central differences of r for every supported cell type, both element technologies, both
// viscous forms, with time terms, body force and all stabilization terms, on distorted
// (curved) cells. tau is made independent of u (tau_convective = false) because the Jacobian
// deliberately omits d tau / d u; everything else must match to ~1e-7 relative.
#include <gtest/gtest.h>

#include <random>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid {
namespace {

struct Case {
  const char* element;
  const char* technology;
  const char* form;
  int dim;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.element << "/" << c.technology << "/" << c.form;
}

class JacobianTest : public ::testing::TestWithParam<Case> {};

TEST_P(JacobianTest, MatchesFiniteDifferences) {
  const Case cs = GetParam();
  const std::string mesh =
      cs.dim == 2 ? std::string(
                        "  mesh: {generator: rectangle, upper: [1.0, 0.8], cells: [2, 2], "
                        "element: ") +
                        cs.element + "}\n"
                  : std::string(
                        "  mesh: {generator: box, upper: [1.0, 0.8, 0.9], cells: [1, 1, "
                        "2], element: ") +
                        cs.element + "}\n";
  const std::string zero = cs.dim == 2 ? "[0, 0]" : "[0, 0, 0]";
  const std::string body =
      cs.dim == 2 ? "[\"sin(x)*y\", \"x*x - y\"]" : "[\"sin(x)*y\", \"x*x - y\", \"z*x\"]";
  const std::string yaml = mesh + "  density: 1.3\n  viscosity: 0.05\n" +
                           "  element: {technology: " + cs.technology +
                           ", viscous_form: " + cs.form + "}\n" +
                           "  stabilization: {supg: true, pspg: true, grad_div: true}\n"
                           "  time_integration: {scheme: bdf2}\n"
                           "  body_force: " +
                           body +
                           "\n"
                           "  dirichlet:\n    - {boundary: xmin, velocity: " +
                           zero + "}\n";
  FluidConfig cfg = test::parse(yaml, cs.dim);
  // Distort every node (curved cells, non-constant Jacobians).
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (auto& x : cfg.mesh.coords) x += 0.04 * U(gen);
  for (int n = 0; n < cfg.mesh.num_nodes(); ++n)
    if (cfg.dim == 2) cfg.mesh.node(n)[2] = 0.0;
  FluidField f(std::move(cfg));
  f.prepare_step(0.1, 0.1);  // backward Euler step: time terms with a history
  f.kernel_parameters().tau_convective = false;

  const int n = f.num_dofs();
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = U(gen);
  f.set_state(x);
  Eigen::VectorXd r0;
  f.evaluate(r0, &f.jacobian());
  const Eigen::MatrixXd J = Eigen::MatrixXd(f.jacobian().eigen());

  const int ne = f.dofs().num_equations();
  std::vector<int> dof_of_eq(ne);
  for (int d = 0; d < n; ++d)
    if (f.dofs().equation(d) >= 0) dof_of_eq[f.dofs().equation(d)] = d;
  Eigen::VectorXd dx(ne);
  for (int e = 0; e < ne; ++e) dx[e] = U(gen);
  const double h = 1e-6;
  Eigen::VectorXd xp = x, xm = x, rp, rm;
  for (int e = 0; e < ne; ++e) {
    xp[dof_of_eq[e]] += h * dx[e];
    xm[dof_of_eq[e]] -= h * dx[e];
  }
  f.set_state(xp);
  f.evaluate(rp, nullptr);
  f.set_state(xm);
  f.evaluate(rm, nullptr);
  const Eigen::VectorXd fd = (rp - rm) / (2 * h);
  const Eigen::VectorXd jd = J * dx;
  EXPECT_LT((fd - jd).norm(), 1e-7 * jd.norm()) << "|J dx| = " << jd.norm();
  EXPECT_GT(jd.norm(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(
    AllCells, JacobianTest,
    ::testing::Values(
        Case{"tri3", "stabilized", "laplacian", 2}, Case{"tri6", "stabilized", "symmetric", 2},
        Case{"quad4", "stabilized", "laplacian", 2}, Case{"quad4", "stabilized", "symmetric", 2},
        Case{"quad9", "stabilized", "laplacian", 2}, Case{"quad9", "stabilized", "symmetric", 2},
        Case{"quad9", "taylor-hood", "laplacian", 2}, Case{"tri6", "taylor-hood", "symmetric", 2},
        Case{"tet4", "stabilized", "laplacian", 3}, Case{"tet10", "taylor-hood", "symmetric", 3},
        Case{"hex8", "stabilized", "symmetric", 3}, Case{"hex27", "stabilized", "laplacian", 3},
        Case{"hex27", "taylor-hood", "laplacian", 3}));

// Newton converges quadratically on a cavity-type problem at Re = 50, Picard linearly, and
// both reach the same solution.
TEST(Linearization, NewtonQuadraticPicardLinearSameSolution) {
  const std::string base =
      "  mesh: {generator: rectangle, cells: [6, 6], element: quad9}\n"
      "  viscosity: 0.02\n"
      "  element: {technology: taylor-hood}\n"
      "  pressure_fix: {position: [0, 0]}\n"
      "  dirichlet:\n"
      "    - {boundary: ymax, velocity: [\"16*x*x*(1-x)*(1-x)\", 0]}\n"
      "    - {boundary: xmin, velocity: [0, 0]}\n"
      "    - {boundary: xmax, velocity: [0, 0]}\n"
      "    - {boundary: ymin, velocity: [0, 0]}\n";
  const std::string solver = "  newton: {max_iterations: 60, residual_tolerance: 1.0e-11}\n";
  FluidField fn(test::parse(base + "  nonlinear: {linearization: newton}\n", 2, solver));
  FluidField fp(test::parse(base + "  nonlinear: {linearization: picard}\n", 2, solver));
  ASSERT_TRUE(test::solve_once(fn).converged);
  ASSERT_TRUE(test::solve_once(fp).converged);
  const auto& rn = fn.last_newton().residual_norms;
  const auto& rp = fp.last_newton().residual_norms;
  EXPECT_LE(fn.last_newton().iterations, 6);
  EXPECT_GT(fp.last_newton().iterations, fn.last_newton().iterations + 3);
  // Quadratic: the best observed order over iterations above the round-off floor.
  double best = 0;
  for (size_t k = 1; k + 1 < rn.size(); ++k)
    if (rn[k + 1] > 1e-12 * rn[0])
      best = std::max(best, std::log(rn[k + 1] / rn[k]) / std::log(rn[k] / rn[k - 1]));
  EXPECT_GT(best, 1.8);
  // Picard: linear contraction, every step reduces the residual by a similar factor < 1.
  EXPECT_LT(rp[rp.size() - 2] / rp[rp.size() - 3], 0.7);
  EXPECT_LT((fn.state() - fp.state()).norm(), 1e-8 * fn.state().norm());
}

}  // namespace
}  // namespace fsci::fluid
