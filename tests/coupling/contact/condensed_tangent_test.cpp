// The condensed tangent of a contact scene is unsymmetric, which is why contact scenes solve
// with UMFPACK (contact/MortarContact.hpp, docs/config/contact.md): on the converged contact
// patch scene (configs/contact-patch-2d.yaml) the structure's own tangent is symmetric to
// round-off, while the condensed one, whose active slave rows hold the weighted-gap constraint
// and the tangential equilibrium instead of the rows of the transposed force columns, has a
// skew part of the order of the matrix itself (||J - J^T||_F / ||J||_F, measured 0.42 when this
// test was written; asserted above 0.1).
#include <gtest/gtest.h>

#include <string>

#include "ContactRun.hpp"

namespace fsci {
namespace {

double skew_ratio(const Eigen::SparseMatrix<double>& J) {
  const Eigen::SparseMatrix<double> Jt = J.transpose();
  return (J - Jt).norm() / J.norm();
}

TEST(CondensedTangent, UnsymmetricWhereTheStructuresIsSymmetric) {
  const std::string config = std::string(FSCI_SOURCE_DIR) + "/configs/contact-patch-2d.yaml";
  test::ContactRun run(core::Config::load(config));
  // At the start no node is active (zero gaps, zero multipliers): the structure's tangent.
  Eigen::VectorXd r;
  run.field->evaluate(r, &run.field->tangent());
  const double structure = skew_ratio(run.field->tangent().eigen());
  ASSERT_TRUE(run.run());
  ASSERT_GT(run.contact->active_nodes(), 0);
  run.field->evaluate(r, &run.field->tangent());
  const double condensed = skew_ratio(run.field->tangent().eigen());
  std::printf("skew ratio: structure %.2e, condensed with contact %.3f\n", structure, condensed);
  EXPECT_LT(structure, 1e-14);
  EXPECT_GT(condensed, 0.1);
  EXPECT_FALSE(run.contact->symmetric());
}

}  // namespace
}  // namespace fsci
