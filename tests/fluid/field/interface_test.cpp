// The fluid's coupling interface (`interface: <face sets>`): the surface it describes, the
// interface velocity as Dirichlet data from solve_step's input, and the consistent nodal forces
// it returns.
//  - DFG 2D-1 with the cylinder as interface (input velocity zero) is the same solve as with
//    the no-slip Dirichlet entry; the returned nodal forces sum to the drag/lift monitor.
//  - Fluid at rest under gravity below a free surface: the forces on the bottom are the
//    consistent nodal forces of the hydrostatic pressure (a line3 face: p h (1, 4, 1) / 6).
//  - A cavity whose lid is the interface, driven by per-node input velocities, equals the
//    cavity with the same lid velocity as a Dirichlet expression; the DOFs hold the input.
//  - The Stokes initial guess runs once in the first step, not again in a second coupling
//    iteration of that step.
#include <gtest/gtest.h>

#include <cmath>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid {
namespace {

std::string dfg(bool cylinder_as_interface) {
  return std::string(R"(
  mesh: {generator: dfg-channel, level: 0, element: quad9}
  density: 1.0
  viscosity: 1.0e-3
  constants: {U_m: 0.3, H: 0.41}
  element: {technology: taylor-hood}
  nonlinear: {stokes_initial_guess: true}
  dirichlet:
    - {boundary: inflow, velocity: ["4*U_m*y*(H - y)/H^2", 0]}
    - {boundary: walls, velocity: [0, 0]})") +
         (cylinder_as_interface ? "\n  interface: cylinder"
                                : "\n    - {boundary: cylinder, velocity: [0, 0]}") +
         R"(
  forces:
    - {boundary: cylinder, reference_velocity: 0.2, reference_length: 0.1}
)";
}

TEST(FluidInterface, CylinderAsInterfaceGivesTheReactionForces) {
  FluidField a(test::parse(dfg(false), 2));
  FluidField b(test::parse(dfg(true), 2));
  ASSERT_EQ(a.interface_surface(), nullptr);
  const core::InterfaceSurface* s = b.interface_surface();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->tags, std::vector<std::string>{"cylinder"});
  EXPECT_EQ(s->face_type, core::CellType::line3);
  EXPECT_EQ(s->nodes, b.mesh().face_set_nodes("cylinder"));
  ASSERT_EQ(a.dofs().num_equations(), b.dofs().num_equations());

  ASSERT_TRUE(test::solve_once(a).converged);
  b.prepare_step(0.0, 1.0);
  core::InterfaceData in, out;
  in.velocities = Eigen::Matrix3Xd::Zero(3, s->num_nodes());
  in.positions = s->reference;
  ASSERT_TRUE(b.solve_step(in, out).converged);
  b.commit_step();
  EXPECT_EQ((a.state() - b.state()).cwiseAbs().maxCoeff(), 0.0) << "the same solve";

  ASSERT_EQ(out.forces.cols(), s->num_nodes());
  const Eigen::Vector3d sum = out.forces.rowwise().sum();
  std::map<std::string, double> row;
  b.monitor(row);
  std::printf("interface force sum (%.10f, %.10f), monitor drag %.10f lift %.10f\n", sum[0], sum[1],
              row["drag"], row["lift"]);
  EXPECT_NEAR(sum[0], row["drag"], 1e-13 * std::abs(row["drag"]));
  EXPECT_NEAR(sum[1], row["lift"], 1e-13 * std::abs(row["drag"]));
  EXPECT_EQ(out.forces.row(2).cwiseAbs().maxCoeff(), 0.0);
  // DFG 2D-1 on the coarsest mesh: c_D within 1 % of 5.57954 (Schäfer & Turek 1996).
  EXPECT_NEAR(row["c_d"], 5.57954, 0.01 * 5.57954);
}

// A 1 x 1 box of fluid at rest (rho = 2, g = 3 down), walls no-slip, the top open (do-nothing:
// p = 0 there), the bottom the interface: p = rho g (1 - y), so the bottom carries p = 6 and
// the fluid pushes each bottom face of width h down with the consistent forces p h (1, 4, 1)/6.
TEST(FluidInterface, HydrostaticForcesAreConsistentNodalForces) {
  FluidField f(test::parse(R"(
  mesh: {generator: rectangle, lower: [0, 0], upper: [1, 1], cells: [4, 4], element: quad9}
  density: 2.0
  dynamic_viscosity: 0.5
  element: {technology: taylor-hood}
  body_force: [0, "-2*3"]
  dirichlet:
    - {boundary: xmin, velocity: [0, 0]}
    - {boundary: xmax, velocity: [0, 0]}
  interface: ymin
)",
                           2));
  f.prepare_step(0.0, 1.0);
  core::InterfaceData in, out;
  ASSERT_TRUE(f.solve_step(in, out).converged);
  const core::InterfaceSurface& s = *f.interface_surface();
  const double p = 6.0, h = 0.25;
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(s.num_nodes());
  for (int e = 0; e < s.num_faces(); ++e) {
    const double w[3] = {1.0 / 6, 1.0 / 6, 4.0 / 6};  // line3: ends, then the mid node
    for (int a = 0; a < 3; ++a) expected[s.faces[3 * e + a]] -= p * h * w[a];
  }
  for (int k = 0; k < s.num_nodes(); ++k) {
    // The corner nodes are no-slip wall nodes too: their x force is the wall's share.
    EXPECT_NEAR(out.forces(1, k), expected[k], 1e-12) << "node at x = " << s.reference(0, k);
    if (s.reference(0, k) > 1e-12 && s.reference(0, k) < 1 - 1e-12) {
      EXPECT_NEAR(out.forces(0, k), 0.0, 1e-12);
    }
  }
  EXPECT_NEAR(out.forces.row(1).sum(), -p * 1.0, 1e-12);
}

std::string cavity(bool lid_as_interface, bool stokes = false) {
  return std::string(R"(
  mesh: {generator: rectangle, lower: [0, 0], upper: [1, 1], cells: [8, 8], element: quad9}
  density: 1.0
  dynamic_viscosity: 0.1
  element: {technology: taylor-hood}
  pressure_fix: {position: [0.5, 0.0], value: 0}
  nonlinear: {stokes_initial_guess: )") +
         (stokes ? "true" : "false") + R"(}
  dirichlet:
    - {boundary: xmin, velocity: [0, 0]}
    - {boundary: xmax, velocity: [0, 0]}
    - {boundary: ymin, velocity: [0, 0]})" +
         (lid_as_interface ? "\n  interface: ymax"
                           : "\n    - {boundary: ymax, velocity: [\"16*x^2*(1 - x)^2\", 0]}") +
         "\n";
}

TEST(FluidInterface, PrescribedInterfaceVelocityIsImposed) {
  FluidField a(test::parse(cavity(false), 2));
  FluidField b(test::parse(cavity(true), 2));
  ASSERT_TRUE(test::solve_once(a).converged);
  const core::InterfaceSurface& s = *b.interface_surface();
  core::InterfaceData in, out;
  in.velocities = Eigen::Matrix3Xd::Zero(3, s.num_nodes());
  for (int k = 0; k < s.num_nodes(); ++k) {
    const double x = s.reference(0, k);
    in.velocities(0, k) = 16 * x * x * (1 - x) * (1 - x);
  }
  b.prepare_step(0.0, 1.0);
  ASSERT_TRUE(b.solve_step(in, out).converged);
  for (int k = 0; k < s.num_nodes(); ++k)
    for (int i = 0; i < 2; ++i)
      EXPECT_EQ(b.state()[b.dofs().dof(0, s.nodes[k], i)], in.velocities(i, k));
  EXPECT_LT((a.state() - b.state()).cwiseAbs().maxCoeff(), 1e-12);
  // The lid drags the fluid along +x: the fluid pulls the lid back.
  EXPECT_LT(out.forces.row(0).sum(), 0.0);
  // A second solve with the same input (a converged coupling iteration) keeps the state, up
  // to at most one more Newton increment (the first solve stopped at |r| <= 1e-10 |r0|).
  const Eigen::VectorXd x1 = b.state();
  ASSERT_TRUE(b.solve_step(in, out).converged);
  EXPECT_LE(b.last_newton().iterations, 1);
  EXPECT_LT((b.state() - x1).cwiseAbs().maxCoeff(), 1e-9 * x1.cwiseAbs().maxCoeff());
}

TEST(FluidInterface, StokesGuessOnlyOnceInTheFirstStep) {
  FluidField f(test::parse(cavity(true, /*stokes=*/true), 2));
  const core::InterfaceSurface& s = *f.interface_surface();
  core::InterfaceData in, out;
  in.velocities = Eigen::Matrix3Xd::Zero(3, s.num_nodes());
  for (int k = 0; k < s.num_nodes(); ++k) {
    const double x = s.reference(0, k);
    in.velocities(0, k) = 16 * x * x * (1 - x) * (1 - x);
  }
  f.prepare_step(0.0, 1.0);
  ASSERT_TRUE(f.solve_step(in, out).converged);
  const int first = f.last_newton().iterations;
  // Second coupling iteration of the same step with the same input: the converged state
  // stands (a Stokes re-solve would have thrown it away and Newton would iterate again).
  ASSERT_TRUE(f.solve_step(in, out).converged);
  std::printf("Newton iterations: first solve %d, second %d\n", first, f.last_newton().iterations);
  EXPECT_GE(first, 2);
  EXPECT_LE(f.last_newton().iterations, 1);
}

}  // namespace
}  // namespace fsci::fluid
