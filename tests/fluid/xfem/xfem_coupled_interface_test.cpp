// The XFEM fluid as a coupled field (the contract the coupling core uses, core/field/Field.hpp):
// a surface handed over as XfemConfig::coupled_surface is embedded like a config body, takes its
// positions and velocities from solve_step's input, and returns the consistent nodal forces on
// its own nodes (eq. 50). Asserted, for both methods:
//  - a coupled circle that the test translates rigidly (positions and velocities from U t) gives
//    step by step the same fluid volume, DOF set and force as the same circle given as a config
//    body with the prescribed translation velocity (to round-off: the same cut, the same data);
//  - the nodal forces sum to the force on the surface to round-off (conservation);
//  - an open polyline (a flag whose two ends lie inside a rigid circle) is closed by the chord
//    between its ends (SurfaceClosure) and then gives the same fluid volume and force as the
//    closed polygon given as a config body next to the circle; the surface the field reports is
//    the open one, node for node as handed over;
//  - SurfaceClosure on its own: the closing face and its mid node, forces folded back to the
//    ends, refusal of two open chains and of an open 3D surface.
#include <gtest/gtest.h>

#include <cmath>

#include "XfemTestUtil.hpp"

namespace fsci::fluid::xfem {
namespace {

std::string channel(const std::string& method, const std::string& scheme,
                    const std::string& bodies) {
  std::string s =
      "  mesh: {generator: rectangle, upper: [2, 1], cells: [32, 16], element: quad4}\n";
  s += "  viscosity: 0.01\n";
  s += "  time_integration: {scheme: " + scheme + "}\n";
  s += "  dirichlet:\n    - {boundary: xmin, velocity: ['4*y*(1 - y)', 0]}\n";
  s += "    - {boundary: ymin, velocity: [0, 0]}\n    - {boundary: ymax, velocity: [0, 0]}\n";
  s += "  embedded:\n    method: " + method + "\n";
  if (!bodies.empty()) s += "    bodies:\n" + bodies;
  return s;
}

// Newton to 1e-9: the multiplier's Newton converges linearly at the end on cut quad meshes
// (XfemParams.hpp: the ghost penalty's |u| and tau are not linearized).
const std::string kSolver = "  newton: {residual_tolerance: 1.0e-9, relative_tolerance: 1.0e-12}";

XfemConfig parse_coupled(const std::string& yaml) {
  core::Config cfg =
      core::Config::from_string("fluid:\n" + yaml + "\nsolver:\n" + kSolver, "test.yaml");
  core::FieldContext ctx;
  ctx.dimension = 2;
  ctx.coupled = true;
  ctx.solver = cfg.root().child("solver");
  XfemConfig c = parse_xfem_config(cfg.root().child("fluid"), ctx);
  cfg.check_unknown_keys();
  return c;
}

// A polyline surface of line2 faces through `pts` (in order), closed or open.
core::InterfaceSurface polyline(const std::vector<std::array<double, 2>>& pts, bool closed) {
  core::InterfaceSurface s;
  s.face_type = core::CellType::line2;
  const int n = static_cast<int>(pts.size());
  s.reference.resize(3, n);
  for (int k = 0; k < n; ++k) {
    s.nodes.push_back(100 + k);  // the partner's numbering, not the fluid's
    s.reference.col(k) << pts[k][0], pts[k][1], 0.0;
  }
  for (int k = 0; k + 1 < n + (closed ? 1 : 0); ++k) {
    s.faces.push_back(k);
    s.faces.push_back((k + 1) % n);
  }
  s.current = s.reference;
  return s;
}

void translating(const std::string& method) {
  const int segments = 40;
  const double r = 0.15, cx = 0.6, cy = 0.5, U = 0.5, dt = 0.05;
  XfemFluidField prescribed(test::parse(
      channel(method, "bdf2",
              "      - {name: b, shape: circle, center: [0.6, 0.5], radius: 0.15, segments: 40, "
              "velocity: [0.5, 0], force: {}}\n"),
      2, kSolver));
  // The same polyline (vertices on the circle, counter-clockwise: outward normal to the right).
  std::vector<std::array<double, 2>> pts;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * M_PI * k / segments;
    pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  XfemConfig cc = parse_coupled(channel(method, "bdf2", ""));
  cc.coupled_surface = polyline(pts, true);
  XfemFluidField coupled(std::move(cc));
  ASSERT_NE(coupled.interface_surface(), nullptr);
  ASSERT_EQ(coupled.interface_surface()->num_nodes(), segments);
  const Eigen::Matrix3Xd X = coupled.interface_surface()->reference;
  for (int k = 1; k <= 4; ++k) {
    const double t = k * dt;
    core::InterfaceData none, in, out_p, out_c;
    prescribed.prepare_step(t, dt);
    auto rp = prescribed.solve_step(none, out_p);
    ASSERT_TRUE(rp.converged) << method << " " << rp.failure;
    coupled.prepare_step(t, dt);
    in.positions = X;
    in.positions.row(0).array() += U * t;
    in.velocities = Eigen::Matrix3Xd::Zero(3, segments);
    in.velocities.row(0).setConstant(U);
    auto rc = coupled.solve_step(in, out_c);
    ASSERT_TRUE(rc.converged) << method << " " << rc.failure;
    EXPECT_EQ(rc.iterations, rp.iterations) << k;
    EXPECT_EQ(coupled.num_active_nodes(), prescribed.num_active_nodes()) << k;
    EXPECT_NEAR(coupled.cut_mesh().fluid_volume(), prescribed.cut_mesh().fluid_volume(), 1e-13);
    const auto Fp = prescribed.body_force(0);
    const auto Fc = coupled.body_force(coupled.coupled_body());
    const double scale = std::hypot(Fp[0], Fp[1]);
    ASSERT_GT(scale, 0.0);
    EXPECT_NEAR(Fc[0], Fp[0], 1e-9 * scale) << method << " step " << k;
    EXPECT_NEAR(Fc[1], Fp[1], 1e-9 * scale) << method << " step " << k;
    // Conservation: the consistent nodal forces sum to the surface's force.
    ASSERT_EQ(out_c.forces.cols(), segments);
    const Eigen::Vector3d sum = out_c.forces.rowwise().sum();
    EXPECT_NEAR(sum[0], Fc[0], 1e-12 * scale);
    EXPECT_NEAR(sum[1], Fc[1], 1e-12 * scale);
    // The reported surface is where the input put it.
    EXPECT_NEAR((coupled.interface_surface()->current - in.positions).norm(), 0.0, 1e-15);
    prescribed.commit_step();
    coupled.commit_step();
  }
}

TEST(XfemCoupledInterface, TranslatingSurfaceMatchesPrescribedBodyMultiplier) {
  translating("lagrange-multiplier");
}
TEST(XfemCoupledInterface, TranslatingSurfaceMatchesPrescribedBodyNitsche) {
  translating("nitsche");
}

void open_flag(const std::string& method) {
  // The flag [0.6, 1.3] x [0.45, 0.55]; its left edge x = 0.6 lies inside the circle (centre
  // (0.5, 0.5), radius 0.15). Wet part: bottom, tip, top, counter-clockwise around the flag.
  const std::vector<std::array<double, 2>> wet = {{0.6, 0.45}, {0.95, 0.45}, {1.3, 0.45},
                                                  {1.3, 0.55}, {0.95, 0.55}, {0.6, 0.55}};
  const std::string circle =
      "      - {name: cylinder, shape: circle, center: [0.5, 0.5], radius: 0.15, segments: 64, "
      "force: {}}\n";
  XfemFluidField closed(test::parse(
      channel(method, "stationary",
              circle +
                  "      - {name: flag, shape: polygon, points: [[0.6, 0.45], [0.95, 0.45], "
                  "[1.3, 0.45], [1.3, 0.55], [0.95, 0.55], [0.6, 0.55]], force: {prefix: f_}}\n"),
      2, kSolver));
  XfemConfig cc = parse_coupled(channel(method, "stationary", circle));
  cc.coupled_surface = polyline(wet, false);
  XfemFluidField coupled(std::move(cc));
  ASSERT_EQ(coupled.interface_surface()->num_nodes(), 6);
  ASSERT_EQ(coupled.interface_surface()->num_faces(), 5);
  EXPECT_EQ(coupled.interface_surface()->nodes.front(), 100);
  core::InterfaceData none, in, out_p, out_c;
  ASSERT_TRUE(test::solve_once(closed).converged);
  coupled.prepare_step(0.0, 1.0);
  in.positions = coupled.interface_surface()->reference;
  in.velocities = Eigen::Matrix3Xd::Zero(3, 6);
  auto rc = coupled.solve_step(in, out_c);
  ASSERT_TRUE(rc.converged) << rc.failure;
  EXPECT_NEAR(coupled.cut_mesh().fluid_volume(), closed.cut_mesh().fluid_volume(), 1e-13);
  for (int b = 0; b < 2; ++b) {
    const auto Fp = closed.body_force(b);
    const auto Fc = coupled.body_force(b == 0 ? 0 : coupled.coupled_body());
    const double scale = std::hypot(Fp[0], Fp[1]);
    EXPECT_NEAR(Fc[0], Fp[0], 1e-9 * scale) << method << " body " << b;
    EXPECT_NEAR(Fc[1], Fp[1], 1e-9 * scale) << method << " body " << b;
    if (b == 1) {
      const Eigen::Vector3d sum = out_c.forces.rowwise().sum();
      EXPECT_NEAR(sum[0], Fc[0], 1e-12 * scale);
      EXPECT_NEAR(sum[1], Fc[1], 1e-12 * scale);
      EXPECT_GT(Fc[0], 0.0);  // the flow drags the flag downstream
    }
  }
}

TEST(XfemCoupledInterface, OpenSurfaceClosedInsideAnotherBodyMultiplier) {
  open_flag("lagrange-multiplier");
}
TEST(XfemCoupledInterface, OpenSurfaceClosedInsideAnotherBodyNitsche) {
  open_flag("nitsche");
}

// The closure itself: a line3 chain gets one line3 face from its last end to its first with a
// new mid node between them; values there are the ends' mean and forces found there go back to
// the ends (the total is kept). Refused: two open chains; an open 3D surface.
TEST(SurfaceClosure, ClosesOneChainAndRefusesWhatItCannotClose) {
  core::InterfaceSurface s;
  s.face_type = core::CellType::line3;
  s.nodes = {7, 8, 9, 10, 11};
  s.reference.resize(3, 5);
  s.reference << 0, 1, 2, 0.5, 1.5, 0, 0, 1, 0, 0.5, 0, 0, 0, 0, 0;
  s.faces = {0, 1, 3, 1, 2, 4};  // 0 -> 1 -> 2, mid nodes 3 and 4
  s.current = s.reference;
  SurfaceClosure c(s, 2);
  ASSERT_TRUE(c.added());
  EXPECT_EQ(c.closed().num_faces(), 3);
  EXPECT_EQ(c.closed().num_nodes(), 6);
  EXPECT_EQ(std::vector<int>(c.closed().faces.end() - 3, c.closed().faces.end()),
            (std::vector<int>{2, 0, 5}));
  Eigen::Matrix3Xd x = s.reference, v = Eigen::Matrix3Xd::Zero(3, 5), vc;
  x.row(1).array() += 0.25;
  v.col(2) << 2, 0, 0;
  c.update(x, v, vc);
  EXPECT_NEAR((c.closed().current.col(5) - Eigen::Vector3d(1, 0.75, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((vc.col(5) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-15);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 6);
  f.col(5) << 1, 2, 0;
  f.col(1) << 0, 1, 0;
  const Eigen::Matrix3Xd fo = c.fold_forces(f);
  ASSERT_EQ(fo.cols(), 5);
  EXPECT_NEAR((fo.rowwise().sum() - f.rowwise().sum()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(fo(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(fo(0, 2), 0.5, 1e-15);

  // Two open chains.
  core::InterfaceSurface two = polyline({{0, 0}, {1, 0}, {2, 0}, {3, 0}}, false);
  two.faces = {0, 1, 2, 3};
  EXPECT_THROW(SurfaceClosure(two, 2), std::invalid_argument);
  // 3D: one triangle is open; a tetrahedron's surface is closed.
  core::InterfaceSurface tri;
  tri.face_type = core::CellType::tri3;
  tri.nodes = {0, 1, 2, 3};
  tri.reference = Eigen::Matrix3Xd::Zero(3, 4);
  tri.reference << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  tri.faces = {0, 2, 1};
  tri.current = tri.reference;
  EXPECT_THROW(SurfaceClosure(tri, 3), std::invalid_argument);
  tri.faces = {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2};
  SurfaceClosure closed3(tri, 3);
  EXPECT_FALSE(closed3.added());
}

}  // namespace
}  // namespace fsci::fluid::xfem
