// The monolithic coupling without shape derivatives (coupling.monolithic.shape_derivatives:
// false) on Turek-Hron FSI1: the inexact Newton converges linearly (measured contraction about
// 0.78 per iteration, some 100 iterations to 1e-8) to the state of the exact one. A study, not
// a unit test: about 30 s.
#include <gtest/gtest.h>

#include <cmath>

#include "support/SceneRun.hpp"

using fsci::test::first_step_residuals;
using fsci::test::last;
using fsci::test::run_scene;
using fsci::test::SceneRun;

namespace {

// Turek & Hron (2006), FSI1, finest level (their table; tip displacement in m, forces in N/m).
constexpr double kUxA = 0.0227e-3, kUyA = 0.8209e-3, kDrag = 14.295, kLift = 0.7638;

}  // namespace

TEST(Monolithic, WithoutShapeDerivativesLinearToTheSameState) {
  const SceneRun exact = run_scene("turek-hron-fsi1.yaml", "monolithic_fsi1_sd",
                                   "--set coupling.algorithm=monolithic");
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  const SceneRun inexact = run_scene("turek-hron-fsi1.yaml", "monolithic_fsi1_nosd",
                                     "--set coupling.algorithm=monolithic"
                                     " --set coupling.monolithic.shape_derivatives=false"
                                     " --set coupling.monolithic.max_iterations=200");
  ASSERT_EQ(inexact.exit_code, 0) << inexact.err;
  EXPECT_GT(last(inexact.monitor, "coupling_iterations"),
            last(exact.monitor, "coupling_iterations") + 2);
  // Linear: the late contraction factors stay roughly constant and well above quadratic.
  const auto r = first_step_residuals(inexact.residuals);
  ASSERT_GE(r.size(), 6u);
  const size_t n = r.size();
  const double q1 = r[n - 2] / r[n - 3], q2 = r[n - 3] / r[n - 4];
  EXPECT_GT(q1, 1e-3);
  EXPECT_LT(q1, 1.0);
  EXPECT_NEAR(std::log(q1), std::log(q2), std::log(10.0));
  EXPECT_NEAR(last(inexact.monitor, "uy_A"), last(exact.monitor, "uy_A"), 1e-6 * kUyA);
  EXPECT_NEAR(last(inexact.monitor, "drag"), last(exact.monitor, "drag"), 1e-6 * kDrag);
}
