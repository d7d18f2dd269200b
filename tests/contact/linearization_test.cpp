// The assembled linearization of the contact pair against central differences: the contact
// stiffness d/dd sum_j z_j (D_j n_j, -M_jl n_j) (integrator, normals' chain rule, scatter into
// the tangent) and the weighted gap derivatives dG_j/dd, on bent non-matching interfaces in
// 2D (line2, line3) and 3D (quad4, tri3); in 3D also the pass without Dual points against the
// Dual pass (MortarOptions::dual_linearization).
#include <gtest/gtest.h>

#include <random>

#include "TwoBlocks.hpp"
#include "contact/ContactPair.hpp"

namespace fsci::contact {
namespace {

using core::CellType;

struct Case {
  int dim;
  CellType type;
};

class Linearization : public ::testing::TestWithParam<Case> {};

TEST_P(Linearization, ContactStiffnessAndGapDerivatives) {
  const Case c = GetParam();
  test::TwoBlocksSpec spec;
  spec.dim = c.dim;
  spec.type = c.type;
  spec.gap = 0.01;
  spec.bend = 0.04;
  spec.lower = {4, 1, 3};
  spec.upper = {3, 1, 2};
  const core::Mesh mesh = test::two_blocks(spec);
  core::DofMap dofs;
  dofs.add_field({"u", c.dim});
  dofs.distribute(mesh);
  dofs.number_equations();
  ContactPair cp;
  cp.params.name = "test";
  cp.params.slave = "upper/" + test::side(c.dim, false);
  cp.params.master = "lower/" + test::side(c.dim, true);
  cp.setup(mesh, dofs);
  const int n = dofs.num_dofs();
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u01(-1, 1);
  Eigen::VectorXd u(n);
  for (int i = 0; i < n; ++i) u[i] = 0.005 * u01(gen);
  for (double& z : cp.z) z = 1.0 + 0.5 * u01(gen);
  MortarOptions opt;

  // f(u) = sum_j z_j b_j(u) and G(u) at fixed z.
  auto eval = [&](const Eigen::VectorXd& x, Eigen::VectorXd& f, std::vector<double>& G) {
    cp.update(x, 0.0);
    cp.search(1.0, cp.cand_offsets, cp.cand_master);
    cp.integrate_values(opt, 0.0);
    f.setZero(n);
    for (int j = 0; j < cp.slave.num_nodes(); ++j) {
      for (int i = 0; i < c.dim; ++i)
        f[cp.slave.dofs[j][i]] += cp.z[j] * cp.data.D[j] * cp.force_normal[j][i];
      for (const auto& [l, m] : cp.data.M[j])
        for (int i = 0; i < c.dim; ++i)
          f[cp.master.dofs[l][i]] -= cp.z[j] * m * cp.force_normal[j][i];
    }
    G = cp.data.G;
  };
  Eigen::VectorXd f0;
  std::vector<double> G0;
  eval(u, f0, G0);
  ASSERT_GT(f0.norm(), 0.0);
  core::SparseMatrix J;
  std::vector<std::vector<int>> cols(n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) cols[j].push_back(i);
  J.set_pattern(n, cols);
  LinearizationInput lin;
  lin.dofs = &dofs;
  lin.z = &cp.z;
  lin.force_normal = &cp.force_normal;
  lin.force_normal_dn = &cp.normals.dn;
  std::vector<char> all(cp.slave.num_faces(), 1);
  cp.integrator->linearize(cp.input(opt), lin, all, &J, cp.data);
  const Eigen::MatrixXd Jd = Eigen::MatrixXd(J.eigen());
  const auto dG = cp.data.dG;
  if (c.dim == 3) {
    // The 3D pass without Dual points (linearize_pair_3d) gives the Dual pass's tangent and gap
    // derivatives to round-off: 1e-12 of the largest entry.
    MortarOptions dual = opt;
    dual.dual_linearization = true;
    core::SparseMatrix Jdual;
    Jdual.set_pattern(n, cols);
    MortarNodeData data = cp.data;
    cp.integrator->linearize(cp.input(dual), lin, all, &Jdual, data);
    const Eigen::MatrixXd Jr = Eigen::MatrixXd(Jdual.eigen());
    ASSERT_GT(Jr.lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_LE((Jd - Jr).lpNorm<Eigen::Infinity>(), 1e-12 * Jr.lpNorm<Eigen::Infinity>());
    double gmax = 0, gdiff = 0;
    for (int j = 0; j < cp.slave.num_nodes(); ++j) {
      ASSERT_EQ(dG[j].size(), data.dG[j].size()) << "node " << j;
      for (size_t q = 0; q < dG[j].size(); ++q) {
        ASSERT_EQ(dG[j][q].first, data.dG[j][q].first);
        gmax = std::max(gmax, std::abs(data.dG[j][q].second));
        gdiff = std::max(gdiff, std::abs(dG[j][q].second - data.dG[j][q].second));
      }
    }
    ASSERT_GT(gmax, 0.0);
    EXPECT_LE(gdiff, 1e-12 * gmax);
  }

  const double h = 1e-6;
  double fscale = f0.lpNorm<Eigen::Infinity>(), gscale = 0;
  for (double D : cp.data.D) gscale = std::max(gscale, D);
  Eigen::VectorXd fp, fm;
  std::vector<double> Gp, Gm;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd x = u;
    x[k] += h;
    eval(x, fp, Gp);
    x[k] -= 2 * h;
    eval(x, fm, Gm);
    const Eigen::VectorXd fd = (fp - fm) / (2 * h);
    for (int i = 0; i < n; ++i)
      ASSERT_NEAR(Jd(i, k), fd[i], 1e-6 * fscale) << "df_" << i << "/du_" << k;
    for (int j = 0; j < cp.slave.num_nodes(); ++j) {
      double ad = 0;
      for (const auto& [dof, v] : dG[j])
        if (dof == k) ad = v;
      ASSERT_NEAR(ad, (Gp[j] - Gm[j]) / (2 * h), 1e-6 * gscale) << "dG_" << j << "/du_" << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Faces, Linearization,
                         ::testing::Values(Case{2, CellType::quad4}, Case{2, CellType::quad9},
                                           Case{3, CellType::hex8}, Case{3, CellType::tet4}),
                         [](const auto& info) {
                           return std::string(core::cell_name(info.param.type));
                         });

}  // namespace
}  // namespace fsci::contact
