// The ALE fluid's time integration on moving meshes.
//  - Discrete geometric conservation: a uniform flow stays uniform to round-off on a mesh whose
//    interior nodes move arbitrarily (Foerster, Wall & Ramm, "On the geometric conservation law
//    in transient flow calculations on deforming domains", IJNMF 50, 2006: the convective ALE
//    form with the grid velocity from the scheme's own time derivative of the mesh motion),
//    for backward Euler, Crank-Nicolson and BDF2, equal-order and Taylor-Hood.
//  - The grid velocity enters the convection: Poiseuille flow in a channel that translates
//    rigidly with velocity V is, seen from the mesh, the steady Poiseuille solution plus V; the
//    nodal values must equal V + u_Poiseuille at every step (u - w makes the convective term
//    vanish as on a fixed mesh; without w it would not).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fluid/FluidTestUtil.hpp"

using namespace fsci;

namespace {

constexpr double kPi = std::numbers::pi;

std::string scheme_yaml(const std::string& scheme) {
  if (scheme == "bdf2") return "time_integration: {scheme: bdf2}\n";
  if (scheme == "cn") return "time_integration: {scheme: theta, theta: 0.5}\n";
  return "time_integration: {scheme: theta, theta: 1.0}\n";
}

// A smooth but non-affine motion of the interior nodes (zero on the boundary of [0,2] x [0,1]).
Eigen::VectorXd wobble(const core::Mesh& m, double t) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(2 * m.num_nodes());
  for (int n = 0; n < m.num_nodes(); ++n) {
    const double x = m.node(n)[0], y = m.node(n)[1];
    const double b = std::sin(kPi * x / 2) * std::sin(kPi * y);
    d[2 * n] = 0.15 * b * std::sin(3 * t + 2 * y);
    d[2 * n + 1] = 0.1 * b * std::cos(2 * t + x) * std::sin(kPi * x);
  }
  return d;
}

}  // namespace

class UniformFlow : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(UniformFlow, StaysUniformOnAMovingMesh) {
  const auto [scheme, tech] = GetParam();
  const std::string yaml =
      "  mesh: {generator: rectangle, lower: [0, 0], upper: [2, 1], cells: [6, 4], element: "
      "quad9}\n"
      "  density: 1.0\n  viscosity: 0.01\n  mesh_motion: ale\n"
      "  element: {technology: " +
      tech + "}\n" + "  " + scheme_yaml(scheme) +
      "  initial: {velocity: [1.0, 0.3]}\n"
      "  dirichlet:\n"
      "    - {boundary: xmin, velocity: [1.0, 0.3]}\n"
      "    - {boundary: ymin, velocity: [1.0, 0.3]}\n"
      "    - {boundary: ymax, velocity: [1.0, 0.3]}\n";
  fluid::FluidField f(fluid::test::parse(yaml, 2));
  const double dt = 0.05;
  for (int step = 1; step <= 8; ++step) {
    f.prepare_step(step * dt, dt);
    std::string why;
    ASSERT_TRUE(f.move_mesh(wobble(f.mesh(), step * dt), &why)) << why;
    core::InterfaceData in, out;
    const auto rep = f.solve_step(in, out);
    ASSERT_TRUE(rep.converged) << rep.failure;
    f.commit_step();
  }
  const auto u = f.nodal_velocity();
  const auto p = f.nodal_pressure();
  double eu = 0, ep = 0;
  for (int n = 0; n < f.mesh().num_nodes(); ++n) {
    eu = std::max({eu, std::abs(u[2 * n] - 1.0), std::abs(u[2 * n + 1] - 0.3)});
    ep = std::max(ep, std::abs(p[n]));
  }
  EXPECT_LT(eu, 1e-12) << scheme << " " << tech;
  EXPECT_LT(ep, 1e-10) << scheme << " " << tech;
  // The mesh really moved.
  EXPECT_GT(f.mesh_displacement().cwiseAbs().maxCoeff(), 0.05);
}

INSTANTIATE_TEST_SUITE_P(
    Schemes, UniformFlow,
    ::testing::Values(std::pair{std::string("be"), std::string("stabilized")},
                      std::pair{std::string("cn"), std::string("stabilized")},
                      std::pair{std::string("bdf2"), std::string("stabilized")},
                      std::pair{std::string("bdf2"), std::string("taylor-hood")}));

TEST(AleFluid, TranslatingChannelSeesSteadyPoiseuille) {
  // Channel [0, 2] x [0, 1], Poiseuille u = (4 y (1 - y), 0), p = -8 nu rho x + const; the
  // whole mesh (boundary included) moves with V = (0.3, 0.2): the flow relative to the mesh is
  // steady, the lab-frame velocity at a grid point is V + u_P(X).
  const double nu = 0.1, Vx = 0.3, Vy = 0.2;
  const std::string yaml =
      "  mesh: {generator: rectangle, lower: [0, 0], upper: [2, 1], cells: [4, 3], element: "
      "quad9}\n"
      "  density: 1.0\n  viscosity: 0.1\n  mesh_motion: ale\n"
      "  time_integration: {scheme: bdf2}\n"
      "  initial: {velocity: [\"0.3 + 4*y*(1 - y)\", 0.2]}\n"
      "  dirichlet:\n"
      "    - {boundary: xmin, velocity: [\"0.3 + 4*y*(1 - y)\", 0.2]}\n"
      "    - {boundary: ymin, velocity: [0.3, 0.2]}\n"
      "    - {boundary: ymax, velocity: [0.3, 0.2]}\n";
  // The Dirichlet data are functions of the reference coordinates (the grid point's), which is
  // what a boundary moving with the mesh sees.
  fluid::FluidField f(fluid::test::parse(yaml, 2));
  const double dt = 0.1;
  const core::Mesh& m = f.mesh();
  for (int step = 1; step <= 5; ++step) {
    f.prepare_step(step * dt, dt);
    Eigen::VectorXd d(2 * m.num_nodes());
    for (int n = 0; n < m.num_nodes(); ++n)
      d[2 * n] = Vx * step * dt, d[2 * n + 1] = Vy * step * dt;
    ASSERT_TRUE(f.move_mesh(d));
    core::InterfaceData in, out;
    ASSERT_TRUE(f.solve_step(in, out).converged);
    f.commit_step();
  }
  const auto u = f.nodal_velocity();
  double eu = 0;
  for (int n = 0; n < m.num_nodes(); ++n) {
    const double y = m.node(n)[1];
    eu = std::max({eu, std::abs(u[2 * n] - Vx - 4 * y * (1 - y)), std::abs(u[2 * n + 1] - Vy)});
  }
  EXPECT_LT(eu, 1e-10);
  // The pressure drop is that of Poiseuille: dp/dx = -8 nu rho.
  const auto p = f.nodal_pressure();
  for (int n = 0; n < m.num_nodes(); ++n) EXPECT_NEAR(p[n], -8 * nu * (m.node(n)[0] - 2.0), 1e-9);
}
