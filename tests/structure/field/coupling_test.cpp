// The field's coupling side:
//  - the tangent A_dd the monolithic mode uses equals finite differences of the residual
//    (dynamic, Neo-Hooke, F-bar, follower pressure: every term of the effective tangent);
//  - consistent nodal forces given through solve_step on the interface reproduce the same
//    dead traction given as a Neumann condition; the output is positions and velocities;
//  - a registered Newton contribution that ties two bodies with springs extends the pattern,
//    enters residual and tangent in the same Newton loop, and gives the exact series-spring
//    answer;
//  - discrete_state_changed() returning true forbids convergence for that iteration.
// (A contribution with an active set and condensed multipliers: contribution_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>

#include "../support/TestSupport.hpp"
#include "core/fem/Quadrature.hpp"
#include "structure/elements/LoadKernels.hpp"

namespace fsci::structure {
namespace {

using core::CellType;

TEST(StructureCoupling, TangentIsDerivativeOfResidual) {
  StructureConfig c = test::base_config(2);
  c.dynamic = true;
  c.integrator.rho_inf = 0.7;
  c.bodies.push_back(test::make_body(core::make_rectangle(0, 0, 2, 1, 3, 2, CellType::quad4),
                                     MaterialModel::neo_hooke, 5.0, 0.45, 1.5, Technology::fbar));
  c.dirichlet.push_back(test::clamp("xmin", {0, 1}));
  NeumannConfig p;
  p.boundary = {0, "ymax", true};
  p.type = NeumannType::follower_pressure;
  p.pressure = ScalarFunction(core::Expression("0.3 + 0.1*x"));
  c.neumann.push_back(p);
  StructureField f(std::move(c));
  f.prepare_step(0.1, 0.1);
  // A deformed state inside the step.
  Eigen::VectorXd dx = Eigen::VectorXd::LinSpaced(f.num_equations(), -0.05, 0.08);
  f.apply_increment(dx, 1.0);
  Eigen::VectorXd r, rp, rm;
  f.evaluate(r, &f.tangent());
  const Eigen::MatrixXd A(f.tangent().eigen());
  const double h = 1e-6;
  double err = 0;
  for (int j = 0; j < f.num_equations(); ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(f.num_equations());
    e[j] = h;
    f.apply_increment(e, 1.0);
    f.evaluate(rp, nullptr);
    f.apply_increment(e, -2.0);
    f.evaluate(rm, nullptr);
    f.apply_increment(e, 1.0);
    err = std::max(err, ((rp - rm) / (2 * h) - A.col(j)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(err, 1e-6 * A.cwiseAbs().maxCoeff());
  EXPECT_GT((A - A.transpose()).cwiseAbs().maxCoeff(), 1e-3) << "F-bar/follower: unsymmetric";
  EXPECT_NEAR(f.interface_force_weight(), 1.0 - 0.7 / 1.7, 1e-15);
}

TEST(StructureCoupling, InterfaceForcesActLikeTheirTraction) {
  auto config = [](bool with_traction) {
    StructureConfig c = test::base_config(2);
    c.bodies.push_back(test::make_body(core::make_rectangle(0, 0, 4, 1, 8, 2, CellType::quad9),
                                       MaterialModel::stvk, 50.0, 0.3));
    c.dirichlet.push_back(test::clamp("xmin", {0, 1}));
    c.interface = {BoundaryRef{0, "xmax", true}};
    if (with_traction) {
      NeumannConfig n;
      n.boundary = {0, "xmax", true};
      n.traction = VectorFunction::constant(Eigen::Vector3d(0.5, -1.0, 0));
      c.neumann.push_back(n);
    }
    return c;
  };
  StructureField a(config(true)), b(config(false));
  // Consistent nodal forces of the same traction on b's interface nodes, as a coupling
  // (Neumann operator) would compute them.
  const auto& nodes = b.interface_nodes();
  Eigen::Matrix3Xd forces = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(nodes.size()));
  const core::CellBlock& faces = *b.mesh().find_face_set("body/xmax");
  const auto tab = core::tabulate(CellType::line3, core::quadrature(CellType::line3, 4));
  for (int e = 0; e < faces.num_cells(); ++e) {
    double X[6], fe[6] = {};
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 2; ++i) X[k * 2 + i] = b.mesh().node(faces.cell(e)[k])[i];
    SurfaceLoadKernel<CellType::line3>::dead_traction(
        tab, X, [](const double*, double* t) { t[0] = 0.5, t[1] = -1.0; }, 1.0, fe);
    for (int k = 0; k < 3; ++k) {
      const auto col = std::find(nodes.begin(), nodes.end(), faces.cell(e)[k]) - nodes.begin();
      forces(0, col) += fe[2 * k];
      forces(1, col) += fe[2 * k + 1];
    }
  }
  a.prepare_step(1.0, 1.0);
  ASSERT_TRUE(a.solve().converged);
  core::InterfaceData in, out;
  in.forces = forces;
  b.prepare_step(1.0, 1.0);
  ASSERT_TRUE(b.solve_step(in, out).converged);
  EXPECT_LT((a.displacement() - b.displacement()).cwiseAbs().maxCoeff(),
            1e-12 * a.displacement().cwiseAbs().maxCoeff());
  ASSERT_EQ(out.positions.cols(), static_cast<Eigen::Index>(nodes.size()));
  for (size_t k = 0; k < nodes.size(); ++k)
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(out.positions(i, static_cast<Eigen::Index>(k)),
                  b.mesh().node(nodes[k])[i] + b.displacement()[b.dof(nodes[k], i)], 1e-15);
  EXPECT_EQ(out.velocities.cwiseAbs().maxCoeff(), 0.0);  // statics
  EXPECT_GT(out.positions.row(1).cwiseAbs().maxCoeff(), 0.0);
}

// The interface surface of two face sets: nodes sorted and unique, the faces' connectivity
// by index into them (the same nodes as the face sets), reference coordinates, and current =
// reference + displacement after a solve.
TEST(StructureCoupling, InterfaceSurfaceOfTwoFaceSets) {
  StructureConfig c = test::base_config(2);
  c.bodies.push_back(test::make_body(core::make_rectangle(0, 0, 4, 1, 8, 2, CellType::quad9),
                                     MaterialModel::stvk, 50.0, 0.3, 0.0, Technology::standard,
                                     "flag"));
  c.dirichlet.push_back(test::clamp("xmin", {0, 1}));
  c.interface = {BoundaryRef{0, "xmax", true}, BoundaryRef{0, "ymax", true}};
  NeumannConfig n;
  n.boundary = {0, "ymax", true};
  n.traction = VectorFunction::constant(Eigen::Vector3d(0, -0.2, 0));
  c.neumann.push_back(n);
  StructureField f(std::move(c));
  const core::InterfaceSurface* s = f.interface_surface();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->tags, (std::vector<std::string>{"xmax", "ymax"}));
  EXPECT_EQ(s->face_type, CellType::line3);
  EXPECT_EQ(s->num_faces(), 2 + 8);
  EXPECT_EQ(s->num_nodes(), 5 + 17 - 1);  // the corner (4, 1) is shared
  EXPECT_TRUE(std::is_sorted(s->nodes.begin(), s->nodes.end()));
  EXPECT_EQ(std::adjacent_find(s->nodes.begin(), s->nodes.end()), s->nodes.end());
  EXPECT_EQ(f.interface_nodes(), s->nodes);
  int face = 0;
  for (const char* name : {"flag/xmax", "flag/ymax"}) {
    const core::CellBlock& fs = *f.mesh().find_face_set(name);
    for (int e = 0; e < fs.num_cells(); ++e, ++face)
      for (int a = 0; a < 3; ++a) EXPECT_EQ(s->nodes[s->faces[face * 3 + a]], fs.cell(e)[a]);
  }
  for (int k = 0; k < s->num_nodes(); ++k)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s->reference(i, k), f.mesh().node(s->nodes[k])[i]);
  EXPECT_EQ(s->current, s->reference);
  f.prepare_step(1.0, 1.0);
  core::InterfaceData in, out;
  ASSERT_TRUE(f.solve_step(in, out).converged);
  EXPECT_EQ(s->current, out.positions);
  EXPECT_LT(s->current.row(1).minCoeff(), 0.9) << "the loaded flag bent down";
  // Without an interface there is no surface.
  StructureConfig d = test::base_config(2);
  d.bodies.push_back(test::make_body(core::make_rectangle(0, 0, 1, 1, 1, 1, CellType::quad4),
                                     MaterialModel::linear, 1.0, 0.3));
  EXPECT_EQ(StructureField(std::move(d)).interface_surface(), nullptr);
}

// Springs between the right edge of body "a" and the left edge of body "b" (x components),
// stiffness k times each node's edge weight, so a uniform stress passes through uniformly.
class TieSprings final : public core::NewtonContribution {
 public:
  TieSprings(std::vector<std::array<int, 2>> pairs, std::vector<double> k) : pairs_(pairs), k_(k) {}
  std::string name() const override { return "springs"; }
  void extend_pattern(core::SparsityBuilder& b, const core::NewtonContext& ctx) override {
    const core::DofMap& dofs = ctx.dofs;
    for (const auto& p : pairs_) {
      const int e[2] = {dofs.equation(dofs.dof(0, p[0], 0)), dofs.equation(dofs.dof(0, p[1], 0))};
      b.add(std::span<const int>(e, 2));
    }
    ++pattern_calls;
    want_rebuild = false;
  }
  void evaluate(const core::NewtonContext& s, Eigen::VectorXd& f, core::SparseMatrix* K) override {
    ++evaluations;
    for (size_t i = 0; i < pairs_.size(); ++i) {
      const int da = s.dofs.dof(0, pairs_[i][0], 0), db = s.dofs.dof(0, pairs_[i][1], 0);
      const double force = s.weight_new * k_[i] * (s.x[db] - s.x[da]);
      f[da] -= force;
      f[db] += force;
      if (!K) continue;
      const int ea = s.dofs.equation(da), eb = s.dofs.equation(db);
      const double kk = s.weight_new * k_[i];
      K->add_entry(ea, ea, kk);
      K->add_entry(eb, eb, kk);
      K->add_entry(ea, eb, -kk);
      K->add_entry(eb, ea, -kk);
    }
  }
  // "Changed" in the first two evaluations (as an active set that moves twice).
  bool discrete_state_changed() const override { return evaluations <= 2; }
  bool needs_new_pattern(const core::NewtonContext&) override { return want_rebuild; }
  void add_pair(std::array<int, 2> p, double k) {
    pairs_.push_back(p);
    k_.push_back(k);
  }
  int pattern_calls = 0, evaluations = 0;
  bool want_rebuild = false;

 private:
  std::vector<std::array<int, 2>> pairs_;
  std::vector<double> k_;
};

TEST(StructureCoupling, ContributionTiesTwoBodies) {
  const double E = 200.0, L = 1.0, H = 1.0, sigma = 3.0, k = 40.0;
  const int ny = 4;
  StructureConfig c = test::base_config(2);
  for (int i = 0; i < 2; ++i) {
    core::Mesh m = core::make_rectangle(1.5 * i, 0, 1.5 * i + L, H, 3, ny, CellType::quad4);
    c.bodies.push_back(test::make_body(std::move(m), MaterialModel::linear, E, 0.0, 0.0,
                                       Technology::standard, i == 0 ? "a" : "b"));
    c.dirichlet.push_back(test::clamp("ymin", {1}, i));
  }
  c.dirichlet.push_back(test::clamp("xmin", {0}, 0));
  NeumannConfig n;
  n.boundary = {1, "xmax", true};
  n.traction = VectorFunction::constant(Eigen::Vector3d(sigma, 0, 0));
  c.neumann.push_back(n);
  StructureField f(std::move(c));
  // Pair the nodes at equal y; weights h/2 at the ends, h inside.
  std::vector<std::array<int, 2>> pairs;
  std::vector<double> ks;
  for (int na : f.boundary_nodes({0, "xmax", true}))
    for (int nb : f.boundary_nodes({1, "xmin", true}))
      if (std::abs(f.mesh().node(na)[1] - f.mesh().node(nb)[1]) < 1e-12) {
        pairs.push_back({na, nb});
        const double y = f.mesh().node(na)[1];
        ks.push_back(k * H / ny * ((y < 1e-12 || y > H - 1e-12) ? 0.5 : 1.0));
      }
  ASSERT_EQ(pairs.size(), static_cast<size_t>(ny + 1));
  const auto nnz_before = f.tangent().nonzeros();
  auto springs = std::make_shared<TieSprings>(pairs, ks);
  f.add_contribution(springs);
  EXPECT_EQ(f.tangent().nonzeros(), nnz_before + 2 * static_cast<int64_t>(pairs.size()));
  EXPECT_EQ(springs->pattern_calls, 1);
  // Ask for a new pattern (as contact does when pairs may have changed): rebuilt at the next
  // evaluation; the same pairs give the same pattern, so its id and the solver's symbolic
  // analysis stay.
  springs->want_rebuild = true;
  const auto id_before = f.tangent().pattern_id();
  f.prepare_step(1.0, 1.0);
  const auto rep = f.solve();
  ASSERT_TRUE(rep.converged) << rep.failure;
  // Linear problem: the residual vanishes after 1 iteration, but the second evaluation
  // reported a changed discrete state, so Newton had to iterate once more.
  EXPECT_EQ(rep.iterations, 2);
  EXPECT_EQ(springs->evaluations, 3);
  EXPECT_EQ(f.last_newton().state_changed, (std::vector<char>{1, 1, 0}));
  EXPECT_EQ(springs->pattern_calls, 2);
  EXPECT_EQ(f.tangent().pattern_id(), id_before);
  EXPECT_EQ(f.linear_solver().stats().symbolic_count, 1);
  // Series: bar a (sigma L / E), springs (sigma / k), bar b (sigma L / E).
  const double expected = 2 * sigma * L / E + sigma / k;
  for (int nb : f.boundary_nodes({1, "xmax", true}))
    EXPECT_NEAR(f.displacement()[f.dof(nb, 0)], expected, 1e-12 * expected);
  EXPECT_EQ(f.num_bodies(), 2);
  EXPECT_EQ(f.node_offset(1), 4 * (ny + 1));
  f.commit_step();
  // A pair that changes the pattern (a spring between two nodes not yet coupled): new id, one
  // more symbolic analysis.
  const int na = f.boundary_nodes({0, "xmax", true}).front();
  const int nb = f.boundary_nodes({1, "xmin", true}).back();
  springs->add_pair({na, nb}, 1e-3);
  springs->want_rebuild = true;
  f.prepare_step(2.0, 1.0);
  ASSERT_TRUE(f.solve().converged);
  EXPECT_NE(f.tangent().pattern_id(), id_before);
  EXPECT_EQ(f.linear_solver().stats().symbolic_count, 2);
}

}  // namespace
}  // namespace fsci::structure
