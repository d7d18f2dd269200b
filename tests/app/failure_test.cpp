// A run that fails midway: exit code 2, a message saying in which step and why, and the last
// accepted state kept on disk (monitor rows, fields and a checkpoint of that step).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/Checkpoint.hpp"
#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::read_text;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using testing::HasSubstr;
using testing::Not;

namespace {

// Cook's membrane with a load that explodes after t = 0.6 (exp(40 (t - 0.6))): steps 1-6
// converge, step 7 inverts an element. No cut-backs, so the run must stop there.
const std::string kScene = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";
const std::string kLoad =
    " --set 'fields.structure.neumann[0].value=[0, \"0.0625*t*exp(40*(t-0.6))\"]'";

int count_lines(const fs::path& p) {
  std::ifstream f(p);
  int n = 0;
  std::string line;
  while (std::getline(f, line)) ++n;
  return n;
}

}  // namespace

TEST(Failure, DivergingRunExitsTwoAndKeepsLastGoodState) {
  const fs::path dir = scratch_dir("failure_diverge");
  auto r = run_app("run '" + kScene + "' -o out" + kLoad, dir);
  EXPECT_EQ(r.exit_code, 2);
  const std::string all = r.out + r.err;
  EXPECT_THAT(all, HasSubstr("step 7 from t = 0.6"));  // where
  EXPECT_THAT(all, HasSubstr("element inverted"));     // why
  EXPECT_THAT(all, HasSubstr("last good state: step 6 at t = 0.6"));
  // The log file says the same (nothing lost when the console is not kept).
  EXPECT_THAT(read_text(dir / "out" / "run.log"), HasSubstr("last good state: step 6"));

  // Monitor: header + the six accepted steps, no NaN written.
  const std::string mon = read_text(dir / "out" / "monitor.csv");
  EXPECT_EQ(count_lines(dir / "out" / "monitor.csv"), 7);
  EXPECT_THAT(mon, Not(HasSubstr("nan")));
  // Checkpoint of the last good step, from which the run can be continued (e.g. with a
  // smaller step).
  auto cp = fsci::core::Checkpoint::read((dir / "out" / "checkpoint.h5").string());
  EXPECT_EQ(cp.step, 6);
  EXPECT_NEAR(cp.time, 0.6, 1e-12);
}

TEST(Failure, CutBacksAreTriedBeforeGivingUp) {
  const fs::path dir = scratch_dir("failure_cutback");
  auto r = run_app("run '" + kScene + "' -o out --set time.max_cutbacks=2" + kLoad, dir);
  EXPECT_EQ(r.exit_code, 2);
  const std::string all = r.out + r.err;
  EXPECT_THAT(all, HasSubstr("run failed"));
  EXPECT_THAT(all, HasSubstr("last good state: step"));
  auto cp = fsci::core::Checkpoint::read((dir / "out" / "checkpoint.h5").string());
  EXPECT_GE(cp.step, 6);  // the cut steps may get further than t = 0.6
  EXPECT_GE(cp.time, 0.6 - 1e-12);
}
