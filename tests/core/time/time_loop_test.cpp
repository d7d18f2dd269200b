// The time loop's cut-backs and a restart after one: the restarted loop takes the steps the
// uninterrupted run took (the dt grown back from the checkpoint's reduced step), not the
// nominal dt.
#include <gtest/gtest.h>

#include <vector>

#include "core/time/TimeLoop.hpp"

namespace fsci::core {
namespace {

// Only the first step is hard: from t = 0, steps longer than 0.15 fail.
class HardStart final : public TimeStepper {
 public:
  StepOutcome try_step(int, double t, double dt) override {
    ++attempts;
    StepOutcome o;
    o.converged = !(t == 0.0 && dt > 0.15);
    o.failure = o.converged ? "" : "too long a first step";
    return o;
  }
  void restore() override {}
  void accept(int step, double t_new, double dt) override { accepted.push_back({step, t_new, dt}); }
  struct Step {
    int step;
    double t, dt;
  };
  std::vector<Step> accepted;
  int attempts = 0;
};

TimeLoopParams params() {
  TimeLoopParams p;
  p.end = 2.0;
  p.dt = 0.4;
  p.max_cutbacks = 3;
  p.cutback_factor = 0.5;
  return p;
}

TEST(TimeLoop, CutBackThenGrowBack) {
  HardStart s;
  const auto r = run_time_loop(params(), s);
  ASSERT_TRUE(r.completed) << r.failure;
  EXPECT_EQ(r.cutbacks, 2);
  // 0.4 and 0.2 fail, 0.1 passes; then 0.2, then the nominal 0.4 to the end.
  const std::vector<double> dts = {0.1, 0.2, 0.4, 0.4, 0.4, 0.4, 0.1};
  ASSERT_EQ(s.accepted.size(), dts.size());
  for (size_t k = 0; k < dts.size(); ++k) EXPECT_NEAR(s.accepted[k].dt, dts[k], 1e-12) << k;
  EXPECT_EQ(s.accepted.back().t, 2.0);
  EXPECT_DOUBLE_EQ(next_dt(params(), 0.1), 0.2);
  EXPECT_DOUBLE_EQ(next_dt(params(), 0.4), 0.4);
}

TEST(TimeLoop, RestartAfterCutBackContinuesLikeTheUninterruptedRun) {
  HardStart ref;
  run_time_loop(params(), ref);
  // Restart from the checkpoint after step 1 (t = 0.1, its dt 0.1).
  const auto cp = ref.accepted[0];
  HardStart rst;
  const auto r = run_time_loop(params(), rst, cp.step, cp.t, "core.time", next_dt(params(), cp.dt));
  ASSERT_TRUE(r.completed);
  ASSERT_EQ(rst.accepted.size(), ref.accepted.size() - 1);
  for (size_t k = 0; k < rst.accepted.size(); ++k) {
    EXPECT_EQ(rst.accepted[k].step, ref.accepted[k + 1].step);
    EXPECT_EQ(rst.accepted[k].t, ref.accepted[k + 1].t) << k;
    EXPECT_EQ(rst.accepted[k].dt, ref.accepted[k + 1].dt) << k;
  }
  // With the nominal dt instead (the former restart), the second step would reach t = 0.5.
  HardStart nominal;
  run_time_loop(params(), nominal, cp.step, cp.t);
  EXPECT_NEAR(nominal.accepted[0].t, 0.5, 1e-12);
  EXPECT_NEAR(ref.accepted[1].t, 0.3, 1e-12);
}

}  // namespace
}  // namespace fsci::core
