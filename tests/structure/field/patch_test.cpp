// Patch tests on distorted meshes, every element type: a homogeneous deformation u = (F - I) X
// is reproduced to round-off
//  (a) with all boundary nodes prescribed (linear elasticity and Neo-Hooke, large strain),
//  (b) with rollers on the min-sides and the dead traction t_0 = P N on the max-sides
//      (Neo-Hooke; checks the Neumann path),
//  (c) with a follower pressure on the max-sides (Neo-Hooke; pure dilatation with
//      kappa/2 (J - 1/J) = -p; checks the follower load and the unsymmetric solver path),
// and for F-bar (quad4, hex8), where the volumetric sampling at the centroid must not spoil
// homogeneous states.
#include <gtest/gtest.h>

#include "../support/TestSupport.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::structure {
namespace {

using core::CellType;
using test::base_config;

core::Mesh patch_mesh(CellType t, unsigned seed) {
  const int dim = core::cell_dim(t);
  core::Mesh m = dim == 2 ? core::make_rectangle(0, 0, 1, 1, 4, 4, t)
                          : core::make_box({0, 0, 0}, {1, 1, 1}, {3, 3, 3}, t);
  test::distort_interior_vertices(m, dim == 2 ? 0.25 : 1.0 / 3, 0.25, seed);
  return m;
}

Eigen::Matrix3d deformation(int dim) {
  Eigen::Matrix3d F;
  F << 1.12, 0.07, -0.05, -0.04, 0.93, 0.06, 0.03, -0.08, 1.05;
  if (dim == 2) F.row(2) << 0, 0, 1, F.col(2) << 0, 0, 1;
  return F;
}

// Max |u_h - u_exact| over all nodes, relative to max |u_exact|.
double nodal_error(const StructureField& f,
                   const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& u) {
  const Eigen::MatrixXd U = f.nodal(f.displacement());
  double err = 0, scale = 0;
  for (int n = 0; n < f.mesh().num_nodes(); ++n) {
    const Eigen::Vector3d X(f.mesh().node(n)[0], f.mesh().node(n)[1], f.mesh().node(n)[2]);
    const Eigen::Vector3d ue = u(X);
    for (int i = 0; i < f.dim(); ++i) {
      err = std::max(err, std::abs(U(n, i) - ue[i]));
      scale = std::max(scale, std::abs(ue[i]));
    }
  }
  return err / scale;
}

void dirichlet_patch(CellType t, MaterialModel model, Technology tech) {
  const int dim = core::cell_dim(t);
  StructureConfig c = base_config(dim);
  c.bodies.push_back(test::make_body(patch_mesh(t, 11), model, 3.0, 0.3, 0.0, tech));
  const Eigen::Matrix3d F = deformation(dim);
  auto u = [F](const Eigen::Vector3d& X) -> Eigen::Vector3d {
    return (F - Eigen::Matrix3d::Identity()) * X + Eigen::Vector3d(0.1, -0.2, 0.05);
  };
  for (const auto& s : test::side_names(dim)) c.dirichlet.push_back(test::prescribe(s, dim, u));
  StructureField f(std::move(c));
  test::run_steps(f, 1, 1.0);
  EXPECT_LT(nodal_error(f, u), 1e-12) << core::cell_name(t) << " " << material_model_name(model);
  // The residual at the free equations is at round-off; the reactions balance.
  EXPECT_LT(f.last_newton().residual_norms.back(), 1e-11);
}

class PatchTest : public ::testing::TestWithParam<CellType> {};

TEST_P(PatchTest, PrescribedBoundary) {
  dirichlet_patch(GetParam(), MaterialModel::linear, Technology::standard);
  dirichlet_patch(GetParam(), MaterialModel::neo_hooke, Technology::standard);
  if (technology_supported(GetParam(), Technology::fbar))
    dirichlet_patch(GetParam(), MaterialModel::neo_hooke, Technology::fbar);
}

// Rollers on the min-sides, dead traction P N on the max-sides: F = diag(1.15, 0.9, 1.08).
TEST_P(PatchTest, DeadTraction) {
  const CellType t = GetParam();
  const int dim = core::cell_dim(t);
  for (Technology tech : {Technology::standard, Technology::fbar}) {
    if (!technology_supported(t, tech)) continue;
    StructureConfig c = base_config(dim);
    const NeoHooke nh = NeoHooke::from({3.0, 0.3});
    c.bodies.push_back(
        test::make_body(patch_mesh(t, 12), MaterialModel::neo_hooke, 3.0, 0.3, 0.0, tech));
    const Eigen::Vector3d stretch(1.15, 0.9, dim == 3 ? 1.08 : 1.0);
    const auto names = test::side_names(dim);
    for (int i = 0; i < dim; ++i) c.dirichlet.push_back(test::clamp(names[2 * i], {i}));
    // P = F S(F) of the homogeneous state, evaluated with the law itself.
    Eigen::Vector3d P;
    if (dim == 2) {
      Tensor2<2> F = stretch.head<2>().asDiagonal(), S;
      nh.stress<2>(F, S);
      P.head<2>() = (F * S).diagonal();
      P[2] = 0;
    } else {
      Tensor2<3> F = stretch.asDiagonal(), S;
      nh.stress<3>(F, S);
      P = (F * S).diagonal();
    }
    for (int i = 0; i < dim; ++i) {
      NeumannConfig n;
      n.boundary = {0, names[2 * i + 1], true};
      n.type = NeumannType::dead_traction;
      Eigen::Vector3d tr = Eigen::Vector3d::Zero();
      tr[i] = P[i];
      n.traction = VectorFunction::constant(tr);
      c.neumann.push_back(n);
    }
    StructureField f(std::move(c));
    test::run_steps(f, 2, 1.0);
    auto u = [&](const Eigen::Vector3d& X) -> Eigen::Vector3d {
      return (stretch.array() - 1.0).matrix().cwiseProduct(X);
    };
    EXPECT_LT(nodal_error(f, u), 1e-11) << core::cell_name(t);
  }
}

// Follower pressure p on the max-sides, rollers on the min-sides: pure dilatation J = s^3
// (s^2 in plane strain... with F_33 = 1, J = s^2) with Cauchy pressure kappa/2 (J - 1/J) = -p.
TEST_P(PatchTest, FollowerPressure) {
  const CellType t = GetParam();
  const int dim = core::cell_dim(t);
  StructureConfig c = base_config(dim);
  const double E = 3.0, nu = 0.3;
  c.bodies.push_back(test::make_body(patch_mesh(t, 13), MaterialModel::neo_hooke, E, nu));
  const auto names = test::side_names(dim);
  for (int i = 0; i < dim; ++i) c.dirichlet.push_back(test::clamp(names[2 * i], {i}));
  const double p = 0.4;
  for (int i = 0; i < dim; ++i) {
    NeumannConfig n;
    n.boundary = {0, names[2 * i + 1], true};
    n.type = NeumannType::follower_pressure;
    n.pressure = ScalarFunction(core::Expression("0.4*t"));
    c.neumann.push_back(n);
  }
  StructureField f(std::move(c));
  EXPECT_STREQ(f.linear_solver().name(), "umfpack");
  test::run_steps(f, 2, 1.0);
  // In 2D plane strain the state is F = diag(s, s, 1): sigma_11 = sigma_22 = -p but the
  // Neo-Hooke isochoric part is not zero then, so solve the in-plane balance for s by Newton.
  const NeoHooke nh = NeoHooke::from({E, nu});
  double s = 1.0;
  for (int it = 0; it < 50; ++it) {
    auto sig = [&](double st) {
      if (dim == 2) {
        Tensor2<2> F = st * Tensor2<2>::Identity(), S;
        nh.stress<2>(F, S);
        return (F * S * F.transpose())(0, 0) / (st * st) + p;
      }
      Tensor2<3> F = st * Tensor2<3>::Identity(), S;
      nh.stress<3>(F, S);
      return (F * S * F.transpose())(0, 0) / (st * st * st) + p;
    };
    const double g = sig(s), dg = (sig(s + 1e-7) - sig(s - 1e-7)) / 2e-7;
    s -= g / dg;
    if (std::abs(g) < 1e-15) break;
  }
  EXPECT_LT(s, 1.0);
  auto u = [s](const Eigen::Vector3d& X) -> Eigen::Vector3d { return (s - 1.0) * X; };
  EXPECT_LT(nodal_error(f, u), 1e-10) << core::cell_name(t);
}

INSTANTIATE_TEST_SUITE_P(AllCells, PatchTest,
                         ::testing::Values(CellType::tri3, CellType::tri6, CellType::quad4,
                                           CellType::quad8, CellType::quad9, CellType::tet4,
                                           CellType::tet10, CellType::hex8, CellType::hex20,
                                           CellType::hex27),
                         [](const auto& info) { return std::string(core::cell_name(info.param)); });

}  // namespace
}  // namespace fsci::structure
