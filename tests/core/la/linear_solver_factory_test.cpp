// make_linear_solver and the config words: every kind maps to its word and back, and the
// solver made for a kind reports that word.
#include <gtest/gtest.h>

#include <string>

#include "core/la/LinearSolver.hpp"

namespace fsci::core {
namespace {

TEST(LinearSolverFactory, NamesRoundTrip) {
  const LinearSolverKind kinds[] = {LinearSolverKind::umfpack,  LinearSolverKind::cholmod,
                                    LinearSolverKind::klu,      LinearSolverKind::sparse_lu,
                                    LinearSolverKind::bicgstab, LinearSolverKind::gmres,
                                    LinearSolverKind::cg};
  const char* words[] = {"umfpack", "cholmod", "klu", "sparse-lu", "bicgstab", "gmres", "cg"};
  for (int i = 0; i < 7; ++i) {
    EXPECT_STREQ(linear_solver_name(kinds[i]), words[i]);
    LinearSolverKind k = LinearSolverKind::umfpack;
    ASSERT_TRUE(linear_solver_kind_from_name(words[i], k)) << words[i];
    EXPECT_EQ(k, kinds[i]) << words[i];
    LinearSolverParams p;
    p.kind = kinds[i];
    auto s = make_linear_solver(p);
    ASSERT_NE(s, nullptr);
    EXPECT_STREQ(s->name(), words[i]);
  }
}

TEST(LinearSolverFactory, UnknownWordIsRejectedAndLeavesKindAlone) {
  for (const char* w : {"", "UMFPACK", "sparse_lu", "lu", "cg "}) {
    LinearSolverKind k = LinearSolverKind::klu;
    EXPECT_FALSE(linear_solver_kind_from_name(w, k)) << '"' << w << '"';
    EXPECT_EQ(k, LinearSolverKind::klu);
  }
}

}  // namespace
}  // namespace fsci::core
