// Generalized-alpha on an undamped linear cantilever (quad9, clamped at x = 0), checked against
// the exact modal solution of the semi-discrete system M d'' + K d = 0:
//  - second order in time for rho_inf = 1, 0.8, 0.5 and Newmark (beta 1/4, gamma 1/2), first
//    order for Newmark with gamma = 0.6 (numerical damping costs accuracy);
//  - rho_inf = 1 conserves the energy 1/2 v^T M v + W exactly (trapezoidal rule);
//  - rho_inf < 1 damps the highest mode by ~rho_inf per step (omega dt >> 1) while the first
//    mode keeps its amplitude to < 1% over a period.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <numbers>

#include "../support/TestSupport.hpp"

namespace fsci::structure {
namespace {

StructureConfig cantilever(bool dynamic, const IntegratorConfig& integ) {
  StructureConfig c = test::base_config(2);
  c.dynamic = dynamic;
  c.integrator = integ;
  c.newton.abs_residual = 1e-13;
  c.newton.rel_residual = 1e-14;
  c.bodies.push_back(test::make_body(core::make_rectangle(0, 0, 4, 1, 8, 2, core::CellType::quad9),
                                     MaterialModel::linear, 100.0, 0.3, 1.0));
  c.dirichlet.push_back(test::clamp("xmin", {0, 1}));
  return c;
}

struct Modes {
  Eigen::MatrixXd K, M, phi;  // over equations; phi M-orthonormal
  Eigen::VectorXd omega;
};

Modes modes() {
  StructureField st(cantilever(false, {}));
  Eigen::VectorXd r;
  st.evaluate(r, &st.tangent());
  Modes m;
  m.K = Eigen::MatrixXd(st.tangent().eigen());
  const int neq = st.num_equations();
  m.M = Eigen::MatrixXd::Zero(neq, neq);
  const auto& Mall = st.mass_matrix().eigen();
  for (int c = 0; c < Mall.outerSize(); ++c)
    for (core::SparseMatrixType::InnerIterator it(Mall, c); it; ++it) {
      const int er = st.dof_map().equation(static_cast<int>(it.row()));
      const int ec = st.dof_map().equation(c);
      if (er >= 0 && ec >= 0) m.M(er, ec) = it.value();
    }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(m.K, m.M);
  m.phi = es.eigenvectors();
  m.omega = es.eigenvalues().cwiseSqrt();
  return m;
}

Eigen::VectorXd to_dofs(const StructureField& f, const Eigen::VectorXd& eqv) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(f.dof_map().num_dofs());
  for (int dof = 0; dof < f.dof_map().num_dofs(); ++dof)
    if (f.dof_map().equation(dof) >= 0) d[dof] = eqv[f.dof_map().equation(dof)];
  return d;
}

Eigen::VectorXd to_equations(const StructureField& f, const Eigen::VectorXd& d) {
  Eigen::VectorXd e(f.num_equations());
  for (int dof = 0; dof < f.dof_map().num_dofs(); ++dof)
    if (f.dof_map().equation(dof) >= 0) e[f.dof_map().equation(dof)] = d[dof];
  return e;
}

void step(StructureField& f, double dt) {
  f.prepare_step(f.time() + dt, dt);
  const auto rep = f.solve();
  ASSERT_TRUE(rep.converged) << rep.failure;
  f.commit_step();
}

// Energy-norm error of (d, v) after one period of mode 0 started from its shape, relative to
// the energy-norm of the initial state: sqrt(e_d^T K e_d + e_v^T M e_v) (at t = T the exact
// state is the initial one; the velocity error carries the phase error linearly).
double period_error(const Modes& m, const IntegratorConfig& integ, int steps) {
  StructureField f(cantilever(true, integ));
  const double eps = 0.01;
  const Eigen::VectorXd d0 = eps * m.phi.col(0);
  f.set_state(to_dofs(f, d0), Eigen::VectorXd::Zero(f.dof_map().num_dofs()));
  const double T = 2 * std::numbers::pi / m.omega[0];
  for (int s = 0; s < steps; ++s) step(f, T / steps);
  const Eigen::VectorXd ed = to_equations(f, f.displacement()) - d0;
  const Eigen::VectorXd ev = to_equations(f, f.velocity());
  return std::sqrt(ed.dot(m.K * ed) + ev.dot(m.M * ev)) / std::sqrt(d0.dot(m.K * d0));
}

double observed_rate(const Modes& m, const IntegratorConfig& integ, const char* label) {
  const double e1 = period_error(m, integ, 32), e2 = period_error(m, integ, 64);
  const double rate = std::log2(e1 / e2);
  std::printf("%s: error after one period %.3e (32 steps), %.3e (64 steps), rate %.3f\n", label, e1,
              e2, rate);
  return rate;
}

TEST(GeneralizedAlpha, SecondOrderInTime) {
  const Modes m = modes();
  IntegratorConfig ga;
  for (double rho : {1.0, 0.8, 0.5}) {
    ga.rho_inf = rho;
    const std::string label = "generalized-alpha rho_inf=" + std::to_string(rho);
    EXPECT_NEAR(observed_rate(m, ga, label.c_str()), 2.0, 0.15) << label;
  }
  IntegratorConfig nm;
  nm.scheme = IntegratorScheme::newmark;
  EXPECT_NEAR(observed_rate(m, nm, "newmark beta=1/4 gamma=1/2"), 2.0, 0.15);
  nm.gamma = 0.6;
  nm.beta = 0.25 * (nm.gamma + 0.5) * (nm.gamma + 0.5);
  EXPECT_NEAR(observed_rate(m, nm, "newmark gamma=0.6"), 1.0, 0.15);
}

TEST(GeneralizedAlpha, CoefficientsFromRhoInf) {
  const auto g = GeneralizedAlpha::chung_hulbert(0.5);
  EXPECT_NEAR(g.alpha_m, 0.0, 1e-15);
  EXPECT_NEAR(g.alpha_f, 1.0 / 3, 1e-15);
  EXPECT_NEAR(g.gamma, 0.5 + 1.0 / 3, 1e-15);
  EXPECT_NEAR(g.beta, 0.25 * (4.0 / 3) * (4.0 / 3), 1e-15);
  const auto t = GeneralizedAlpha::chung_hulbert(1.0);
  EXPECT_NEAR(t.alpha_m, 0.5, 1e-15);
  EXPECT_NEAR(t.alpha_f, 0.5, 1e-15);
  EXPECT_NEAR(t.beta, 0.25, 1e-15);
  EXPECT_NEAR(t.gamma, 0.5, 1e-15);
}

// rho_inf = 1 on a multi-mode free vibration: total energy constant to solver tolerance.
TEST(GeneralizedAlpha, EnergyConservedForRhoInfOne) {
  const Modes m = modes();
  IntegratorConfig ga;
  ga.rho_inf = 1.0;
  StructureField f(cantilever(true, ga));
  const int nm = static_cast<int>(m.omega.size());
  const Eigen::VectorXd d0 = 0.01 * (m.phi.col(0) + 0.5 * m.phi.col(3) + 0.2 * m.phi.col(nm - 1));
  const Eigen::VectorXd v0 = 0.01 * m.omega[1] * m.phi.col(1);
  f.set_state(to_dofs(f, d0), to_dofs(f, v0));
  const double E0 = f.kinetic_energy() + f.strain_energy();
  const double dt = 2 * std::numbers::pi / m.omega[0] / 10;
  double max_dev = 0, min_ke = 1e300, max_ke = 0;
  for (int s = 0; s < 100; ++s) {
    step(f, dt);
    const double ke = f.kinetic_energy();
    min_ke = std::min(min_ke, ke);
    max_ke = std::max(max_ke, ke);
    max_dev = std::max(max_dev, std::abs(ke + f.strain_energy() - E0) / E0);
  }
  std::printf("rho_inf=1: E0 = %.6e, max |E - E0|/E0 over 100 steps = %.2e (kinetic %.3e..%.3e)\n",
              E0, max_dev, min_ke, max_ke);
  EXPECT_LT(max_dev, 1e-9);
  EXPECT_GT(max_ke, 0.5 * E0);  // the energy really moves between kinetic and strain
}

// Modal amplitude q = phi^T M d of mode k after each of `steps` steps started from its shape,
// and the total energy after the last step relative to the initial one.
std::vector<double> modal_history(const Modes& m, double rho, int k, double dt, int steps,
                                  double* energy_ratio = nullptr) {
  IntegratorConfig ga;
  ga.rho_inf = rho;
  StructureField f(cantilever(true, ga));
  f.set_state(to_dofs(f, 0.01 * m.phi.col(k)), Eigen::VectorXd::Zero(f.dof_map().num_dofs()));
  const double E0 = f.kinetic_energy() + f.strain_energy();
  std::vector<double> q = {0.01};
  for (int s = 0; s < steps; ++s) {
    step(f, dt);
    q.push_back(m.phi.col(k).dot(m.M * to_equations(f, f.displacement())));
  }
  if (energy_ratio) *energy_ratio = (f.kinetic_energy() + f.strain_energy()) / E0;
  return q;
}

TEST(GeneralizedAlpha, DampsHighFrequencies) {
  const Modes m = modes();
  const int top = static_cast<int>(m.omega.size()) - 1;
  const double T1 = 2 * std::numbers::pi / m.omega[0];
  // omega dt >> 1 for the highest mode, where the spectral radius is rho_inf. The optimal
  // parameters make the three roots coincide at -rho_inf (a Jordan block), so q_n ~ n^2
  // rho_inf^n: the per-step ratio over steps 20..50 is divided by (50/20)^(2/30).
  const double dt = T1 / 4;
  std::printf("highest mode: omega_max dt = %.1f\n", m.omega[top] * dt);
  ASSERT_GT(m.omega[top] * dt, 300.0);
  for (double rho : {0.8, 0.5}) {
    double energy = 0;
    const auto q = modal_history(m, rho, top, dt, 50, &energy);
    const double per_step = std::pow(std::abs(q[50] / q[20]), 1.0 / 30);
    const double corrected = per_step / std::pow(50.0 / 20.0, 2.0 / 30);
    std::printf(
        "rho_inf=%.1f: highest mode |q| after 20/50 steps %.3e / %.3e, per step %.4f "
        "(%.4f without the n^2 factor), energy after 50 steps %.2e of the initial\n",
        rho, std::abs(q[20]), std::abs(q[50]), per_step, corrected, energy);
    EXPECT_NEAR(corrected, rho, 0.01);
    EXPECT_LT(energy, 1e-4);  // four orders of magnitude in 50 steps
    // The first mode, resolved with 40 steps per period, keeps > 99% of its amplitude.
    const auto q1 = modal_history(m, rho, 0, T1 / 40, 40);
    std::printf("rho_inf=%.1f: first mode amplitude after one period %.5f\n", rho, q1[40] / q1[0]);
    EXPECT_GT(q1[40] / q1[0], 0.99);
  }
  double energy = 0;
  modal_history(m, 1.0, top, dt, 50, &energy);
  std::printf("rho_inf=1.0: highest mode energy after 50 steps %.12f of the initial\n", energy);
  EXPECT_NEAR(energy, 1.0, 1e-9);  // no numerical dissipation
}

// Initial fields from the config: a free body (no supports; the effective tangent holds the
// mass) with a uniform initial velocity translates rigidly, d = d_0 + v_0 t, with the kinetic
// energy 1/2 rho V |v_0|^2; a Dirichlet value moving as "0.3*t" starts with velocity 0.3.
TEST(GeneralizedAlpha, InitialConditionsFromConfig) {
  StructureConfig c = test::base_config(2);
  c.dynamic = true;
  c.integrator.rho_inf = 0.6;
  c.bodies.push_back(test::make_body(core::make_rectangle(0, 0, 2, 1, 4, 2, core::CellType::quad9),
                                     MaterialModel::neo_hooke, 10.0, 0.3, 2.0));
  c.initial_velocity = VectorFunction::constant(Eigen::Vector3d(1.0, -0.5, 0));
  c.initial_displacement = VectorFunction(std::array<ScalarFunction, 3>{
      ScalarFunction(core::Expression("0.1")), ScalarFunction(0.0), ScalarFunction(0.0)});
  StructureField f(std::move(c));
  EXPECT_NEAR(f.kinetic_energy(), 0.5 * 2.0 * 2.0 * 1.25, 1e-12);
  EXPECT_LT(f.acceleration().cwiseAbs().maxCoeff(), 1e-12);
  const double dt = 0.1;
  for (int s = 0; s < 5; ++s) step(f, dt);
  const Eigen::MatrixXd U = f.nodal(f.displacement());
  for (int n = 0; n < f.mesh().num_nodes(); ++n) {
    EXPECT_NEAR(U(n, 0), 0.1 + 1.0 * 0.5, 1e-12);
    EXPECT_NEAR(U(n, 1), -0.5 * 0.5, 1e-12);
  }
  EXPECT_NEAR(f.kinetic_energy(), 2.5, 1e-11);

  StructureConfig m = cantilever(true, {});
  DirichletConfig pull;
  pull.boundary = {0, "xmax", true};
  pull.components = {0};
  pull.values.emplace_back(core::Expression("0.3*t"));
  m.dirichlet.push_back(pull);
  StructureField g(std::move(m));
  for (int n : g.boundary_nodes({0, "xmax", true}))
    EXPECT_NEAR(g.velocity()[g.dof(n, 0)], 0.3, 1e-9);
}

}  // namespace
}  // namespace fsci::structure
