// Adaptive time stepping (time.adapt): dt grows after steps that converge easily, stays after
// hard ones, is cut back when a step fails, never exceeds dt_max; the dt the loop plans next is
// handed to the stepper before accept() (checkpoints hold it), and a restart from it takes the
// same steps as the uninterrupted run.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/time/TimeLoop.hpp"

namespace fsci::core {
namespace {

// A model of Newton on a nonlinear problem: a step of length dt takes ceil(dt / 0.1) iterations
// and fails beyond dt = 0.5.
class Graded final : public TimeStepper {
 public:
  StepOutcome try_step(int, double, double dt) override {
    StepOutcome o;
    o.iterations = static_cast<int>(std::ceil(dt / 0.1 - 1e-9));
    o.converged = dt <= 0.5 + 1e-12;
    if (!o.converged) o.failure = "too long a step";
    tried.push_back(dt);
    return o;
  }
  void restore() override {}
  void planned_dt(double dt) override { planned = dt; }
  void accept(int, double t, double dt) override {
    accepted.push_back(dt);
    times.push_back(t);
    plans.push_back(planned);
  }
  std::vector<double> tried, accepted, times, plans;
  double planned = 0;
};

TimeLoopParams adaptive(int easy) {
  TimeLoopParams p;
  p.end = 3.0;
  p.dt = 0.1;
  p.easy_iterations = easy;
  p.grow_factor = 2.0;
  p.dt_max = 1.0;
  p.max_cutbacks = 3;
  return p;
}

void expect_steps(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_GE(got.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << "step " << k;
}

TEST(AdaptiveTimeStep, GrowsWhileEasyAndHoldsWhenHard) {
  Graded s;
  const auto r = run_time_loop(adaptive(2), s);
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_EQ(r.cutbacks, 0);
  // 0.1 (1 iteration) and 0.2 (2) are easy: doubled; 0.4 takes 4: held.
  expect_steps(s.accepted, {0.1, 0.2, 0.4, 0.4, 0.4});
  EXPECT_NEAR(s.times.back(), 3.0, 0);
  // 3 = 0.1 + 0.2 + 6 * 0.4 + 0.3 (the last step ends on time.end).
  EXPECT_EQ(s.accepted.size(), 9u);
  EXPECT_NEAR(s.accepted.back(), 0.3, 1e-12);
}

TEST(AdaptiveTimeStep, AFailedStepIsCutBackAndGrowsAgain) {
  Graded s;
  const auto r = run_time_loop(adaptive(10), s);  // every converged step counts as easy
  ASSERT_TRUE(r.completed) << r.failure;
  // 0.1, 0.2, 0.4 accepted; 0.8 fails, cut to 0.4, accepted; 0.8 fails again ...
  expect_steps(s.tried, {0.1, 0.2, 0.4, 0.8, 0.4, 0.8, 0.4});
  expect_steps(s.accepted, {0.1, 0.2, 0.4, 0.4, 0.4});
  EXPECT_GT(r.cutbacks, 0);
  for (double dt : s.tried) EXPECT_LE(dt, 1.0);
}

TEST(AdaptiveTimeStep, NeverAboveDtMax) {
  TimeLoopParams p = adaptive(10);
  p.dt_max = 0.3;
  Graded s;
  ASSERT_TRUE(run_time_loop(p, s).completed);
  expect_steps(s.accepted, {0.1, 0.2, 0.3, 0.3});
  EXPECT_DOUBLE_EQ(next_dt(p, 0.2, 1), 0.3);
  EXPECT_DOUBLE_EQ(next_dt(p, 0.3, 99), 0.3);
  EXPECT_DOUBLE_EQ(next_dt(p, 0.1, 99), 0.1);
}

TEST(AdaptiveTimeStep, ARestartFromThePlannedDtTakesTheSameSteps) {
  Graded ref;
  run_time_loop(adaptive(2), ref);
  // The checkpoint after step 2 (t = 0.3) holds the dt planned then (0.4).
  ASSERT_NEAR(ref.plans[1], 0.4, 1e-12);
  Graded rst;
  const auto r = run_time_loop(adaptive(2), rst, 2, ref.times[1], "core.time", ref.plans[1]);
  ASSERT_TRUE(r.completed);
  ASSERT_EQ(rst.accepted.size() + 2, ref.accepted.size());
  for (size_t k = 0; k < rst.accepted.size(); ++k) {
    EXPECT_EQ(rst.accepted[k], ref.accepted[k + 2]) << k;
    EXPECT_EQ(rst.times[k], ref.times[k + 2]) << k;
  }
}

TEST(AdaptiveTimeStep, FixedSteppingIsUnchanged) {
  TimeLoopParams p;
  p.end = 1.0;
  p.dt = 0.25;
  Graded s;
  ASSERT_TRUE(run_time_loop(p, s).completed);
  expect_steps(s.accepted, {0.25, 0.25, 0.25, 0.25});
  expect_steps(s.plans, {0.25, 0.25, 0.25, 0.25});
}

}  // namespace
}  // namespace fsci::core
