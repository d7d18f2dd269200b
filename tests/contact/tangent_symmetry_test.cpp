// Why the contact tangent is unsymmetric (and CHOLMOD does not apply): the consistent
// linearization of the contact force sum_j z_j (D_j n_j, -M_jl n_j) is itself unsymmetric,
// not only the condensed system. On the bent non-matching interfaces of linearization_test.cpp
// (z_j = 1 +- 0.5, random displacements of 0.005) the skew part of the contact stiffness
// K_c is as large as K_c itself: ||K_c - K_c^T||_F / ||K_c||_F = 1.32 (quad4 cells, line2
// faces), 1.16 (quad9), 1.01 (hex8, quad4 faces), 1.09 (tet4) when this test was written;
// asserted above 0.5. The directional derivatives of D_j, M_jl and n_j with
// respect to the slave and master displacements enter K_c's rows j (force) but its columns
// through different chains; a symmetric K_c would need them to coincide, which they do not
// for a curved, non-matching interface (only where the normals and the mortar matrices are
// frozen, i.e. in a linearization that is no longer consistent).
#include <gtest/gtest.h>

#include <random>

#include "TwoBlocks.hpp"
#include "contact/ContactPair.hpp"

namespace fsci::contact {
namespace {

using core::CellType;

double skew_ratio(int dim, CellType type) {
  test::TwoBlocksSpec spec;
  spec.dim = dim;
  spec.type = type;
  spec.gap = 0.01;
  spec.bend = 0.04;
  spec.lower = {4, 1, 3};
  spec.upper = {3, 1, 2};
  const core::Mesh mesh = test::two_blocks(spec);
  core::DofMap dofs;
  dofs.add_field({"u", dim});
  dofs.distribute(mesh);
  dofs.number_equations();
  ContactPair cp;
  cp.params.name = "test";
  cp.params.slave = "upper/" + test::side(dim, false);
  cp.params.master = "lower/" + test::side(dim, true);
  cp.setup(mesh, dofs);
  const int n = dofs.num_dofs();
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u01(-1, 1);
  Eigen::VectorXd u(n);
  for (int i = 0; i < n; ++i) u[i] = 0.005 * u01(gen);
  for (double& z : cp.z) z = 1.0 + 0.5 * u01(gen);
  MortarOptions opt;
  cp.update(u, 0.0);
  cp.search(1.0, cp.cand_offsets, cp.cand_master);
  cp.integrate_values(opt, 0.0);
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
  const Eigen::MatrixXd K = Eigen::MatrixXd(J.eigen());
  return (K - K.transpose()).norm() / K.norm();
}

TEST(ContactTangent, ConsistentContactStiffnessIsUnsymmetric) {
  for (auto [dim, type] : {std::pair{2, CellType::quad4}, std::pair{2, CellType::quad9},
                           std::pair{3, CellType::hex8}, std::pair{3, CellType::tet4}}) {
    const double r = skew_ratio(dim, type);
    std::printf("%s faces: skew ratio %.3f\n", std::string(core::cell_name(type)).c_str(), r);
    EXPECT_GT(r, 0.5) << core::cell_name(type);
  }
}

}  // namespace
}  // namespace fsci::contact
