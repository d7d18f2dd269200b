// The time loop's stop request (SIGINT/SIGTERM, core/util/StopSignal.hpp): polled between steps;
// a converged step in progress is kept, a failed one rolled back, and no further step starts.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <vector>

#include "core/time/TimeLoop.hpp"

namespace {

// A stepper whose steps converge except those listed in `fail`, and which asks to stop once
// `stop_after_calls` try_step calls have been made.
class ScriptedStepper : public fsci::core::TimeStepper {
 public:
  int stop_after_calls = 1 << 30;
  std::vector<int> fail;  // step numbers that do not converge
  int calls = 0, restores = 0;
  std::vector<int> accepted;

  fsci::core::StepOutcome try_step(int step, double, double) override {
    ++calls;
    fsci::core::StepOutcome out;
    out.converged = std::find(fail.begin(), fail.end(), step) == fail.end();
    out.iterations = 1;
    if (!out.converged) out.failure = "scripted failure";
    return out;
  }
  void restore() override { ++restores; }
  void accept(int step, double, double) override { accepted.push_back(step); }
  int stop_requested() const override { return calls >= stop_after_calls ? SIGINT : 0; }
};

}  // namespace

TEST(TimeLoopStop, StepInProgressIsFinishedAndNoFurtherStepStarts) {
  fsci::core::TimeLoopParams p;
  p.end = 1.0;
  p.dt = 0.1;
  ScriptedStepper s;
  s.stop_after_calls = 3;  // the signal arrives during step 3
  const auto r = fsci::core::run_time_loop(p, s);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.stop_signal, SIGINT);
  EXPECT_EQ(r.last_step, 3);
  EXPECT_NEAR(r.last_time, 0.3, 1e-12);
  EXPECT_EQ(s.calls, 3);
  EXPECT_EQ(s.accepted, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(s.restores, 0);
}

TEST(TimeLoopStop, FailedStepIsRolledBackInsteadOfCutBack) {
  fsci::core::TimeLoopParams p;
  p.end = 1.0;
  p.dt = 0.1;
  p.max_cutbacks = 5;  // without the stop request step 3 would be retried with dt / 2
  ScriptedStepper s;
  s.fail = {3};
  s.stop_after_calls = 3;
  const auto r = fsci::core::run_time_loop(p, s);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.stop_signal, SIGINT);
  EXPECT_EQ(r.last_step, 2);
  EXPECT_NEAR(r.last_time, 0.2, 1e-12);
  EXPECT_EQ(s.calls, 3);
  EXPECT_EQ(s.restores, 1);
  EXPECT_EQ(r.cutbacks, 0) << "a stop request is not a reason to cut dt";
}

// A step stopped from inside (a Newton that polls the signal reports it unconverged) is a stop,
// not a failure, even without cut-backs: exit 130/143 with the last good state, not exit 2.
TEST(TimeLoopStop, StepStoppedFromInsideIsAStopNotAFailure) {
  fsci::core::TimeLoopParams p;
  p.end = 1.0;
  p.dt = 0.1;
  ScriptedStepper s;
  s.fail = {4};
  s.stop_after_calls = 4;
  const auto r = fsci::core::run_time_loop(p, s);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.stop_signal, SIGINT);
  EXPECT_EQ(r.last_step, 3);
  EXPECT_EQ(s.restores, 1);
  EXPECT_NE(r.failure.find("rolled back to step 3"), std::string::npos) << r.failure;
}

TEST(TimeLoopStop, StopBeforeTheFirstStepRunsNone) {
  fsci::core::TimeLoopParams p;
  p.end = 1.0;
  p.dt = 0.5;
  ScriptedStepper s;
  s.stop_after_calls = 0;
  const auto r = fsci::core::run_time_loop(p, s, 4, 0.0);
  EXPECT_EQ(r.stop_signal, SIGINT);
  EXPECT_EQ(s.calls, 0);
  EXPECT_EQ(r.last_step, 4);
}

TEST(TimeLoopStop, NoRequestRunsToTheEnd) {
  fsci::core::TimeLoopParams p;
  p.end = 1.0;
  p.dt = 0.25;
  ScriptedStepper s;
  const auto r = fsci::core::run_time_loop(p, s);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.stop_signal, 0);
  EXPECT_EQ(r.last_step, 4);
}
