// time.adapt on a real scene (issue 12): Cook's membrane loaded up to its full traction, with an
// initial dt of 0.05: steps that Newton solves in at most 3 iterations let dt double, up to
// dt_max = 0.4; the run ends at the load of the fixed-step run; checkpoints hold the planned dt,
// and a run stopped after 3 steps and restarted takes exactly the steps of the uninterrupted one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/Checkpoint.hpp"
#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using ::testing::HasSubstr;

namespace {
const std::string kCook = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";
const std::string kSet =
    " --set time.dt=0.05 --set 'time.adapt={easy_iterations: 3, grow_factor: 2, dt_max: 0.4}'"
    " --set fields.structure.bodies[0].mesh.cells=4 --set output.fields=false"
    " --set output.checkpoint_every=1";
}  // namespace

TEST(AdaptiveTime, GrowsTheStepAndRestartsOnTheSameSteps) {
  const fs::path dir = scratch_dir("adaptive_time");
  auto ref = run_app("run '" + kCook + "' -q -o ref" + kSet, dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const auto ma = fsci::core::read_csv((dir / "ref" / "monitor.csv").string());
  const auto t = ma.values("time");
  const auto it = ma.values("iterations");
  ASSERT_GE(t.size(), 3u);
  EXPECT_LT(t.size(), 20u) << "dt did not grow (20 steps of 0.05)";
  EXPECT_NEAR(t.back(), 1.0, 1e-12);
  // Each step after an easy one (<= 3 iterations) is twice as long, up to 0.4; else as long.
  std::vector<double> h(t.size());
  for (size_t k = 0; k < t.size(); ++k) h[k] = t[k] - (k > 0 ? t[k - 1] : 0.0);
  EXPECT_NEAR(h[0], 0.05, 1e-12);
  for (size_t k = 0; k + 2 < t.size(); ++k) {  // the last step ends on time.end
    const double want = it[k] <= 3 ? std::min(2 * h[k], 0.4) : h[k];
    EXPECT_NEAR(h[k + 1], want, 1e-9) << "step " << k + 2;
  }
  // The tip deflection of the fixed-step run (10 steps) to the Newton tolerance.
  auto fixed = run_app("run '" + kCook +
                           "' -q -o fixed --set fields.structure.bodies[0].mesh.cells=4 "
                           "--set output.fields=false",
                       dir);
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  const auto mf = fsci::core::read_csv((dir / "fixed" / "monitor.csv").string());
  EXPECT_NEAR(ma.values("uy_tip").back(), mf.values("uy_tip").back(),
              1e-8 * std::abs(mf.values("uy_tip").back()));

  auto part = run_app("run '" + kCook + "' -q -o part --steps 3" + kSet, dir);
  ASSERT_EQ(part.exit_code, 0) << part.err;
  const auto cp = fsci::core::Checkpoint::read((dir / "part" / "checkpoint.h5").string());
  ASSERT_EQ(cp.step, 3);
  ASSERT_TRUE(cp.scalars.count("time/dt_next"));
  EXPECT_GT(cp.scalars.at("time/dt_next"), 0.05);
  auto rst = run_app("run '" + kCook + "' -o part --restart" + kSet, dir);
  ASSERT_EQ(rst.exit_code, 0) << rst.err;
  const auto mb = fsci::core::read_csv((dir / "part" / "monitor.csv").string());
  ASSERT_EQ(mb.rows.size(), ma.rows.size());
  for (const char* col : {"step", "time", "iterations", "uy_tip"}) {
    const auto ca = ma.values(col), cb = mb.values(col);
    for (size_t i = 0; i < ca.size(); ++i) EXPECT_EQ(ca[i], cb[i]) << col << " row " << i;
  }
}

TEST(AdaptiveTime, BadSettingsNameTheKey) {
  const fs::path dir = scratch_dir("adaptive_time_bad");
  auto r = run_app("check '" + kCook + "' --set 'time.adapt={dt_max: 0.01}'", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("time.adapt.dt_max"));
  EXPECT_THAT(r.err, HasSubstr("below the initial time step 0.1"));
  r = run_app("check '" + kCook + "' --set 'time.adapt={grow_factor: 1}'", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("time.adapt.grow_factor"));
  r = run_app("check '" + kCook + "' --set time.adapt=true", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}
