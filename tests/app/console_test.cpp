// Console conventions: the result summary on stdout (also with -q), logs and progress on stderr,
// run.log holds every console line (including those logged while the scene is set up), and the
// progress line never shows "ETA 0.0 s".
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::read_text;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

const std::string kScene = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) v.push_back(l);
  return v;
}

}  // namespace

TEST(Console, ResultOnStdoutLogsAndProgressOnStderr) {
  const fs::path dir = scratch_dir("console_normal");
  auto r = run_app("run '" + kScene + "' -o out", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("done: 10 steps, t = 1\n"));
  EXPECT_THAT(r.out, HasSubstr("last step: uy_tip = "));
  EXPECT_THAT(r.out, Not(HasSubstr("[info]")));
  EXPECT_THAT(r.err, Not(HasSubstr("last step:")));
  EXPECT_THAT(r.err, HasSubstr("fsci.time: step    10"));
  // Progress: an ETA with significant digits while running, "done" on the last step.
  EXPECT_THAT(r.err, Not(HasSubstr("ETA 0.0 s")));
  EXPECT_THAT(r.err, HasSubstr("ETA "));
  std::string last_progress;
  for (const auto& l : lines(r.err))
    if (l.find("fsci.time: step") != std::string::npos) last_progress = l;
  EXPECT_THAT(last_progress, HasSubstr("done"));

  // run.log has every console line, from the first (the field's set-up) on, and the result.
  const std::string log = read_text(dir / "out" / "run.log");
  const auto console = lines(r.err);
  ASSERT_FALSE(console.empty());
  for (const auto& l : console) {
    const auto colon = l.find("] ");
    if (l.empty() || l[0] != '[' || colon == std::string::npos) continue;
    EXPECT_THAT(log, HasSubstr(l.substr(colon + 2))) << "console line missing from run.log";
  }
  EXPECT_THAT(log, HasSubstr("last step: uy_tip = "));
  EXPECT_LT(log.find("structure: 1 body"), log.find("fsci: scene 'cooks-membrane'"));
}

TEST(Console, QuietKeepsTheResult) {
  const fs::path dir = scratch_dir("console_quiet");
  auto r = run_app("run '" + kScene + "' -q -o out", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("last step: uy_tip = "));
  EXPECT_EQ(r.err, "");
  // Quiet is for the console only: run.log still has the progress.
  EXPECT_THAT(read_text(dir / "out" / "run.log"), HasSubstr("fsci.time: step    10"));
}
