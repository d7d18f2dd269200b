// A stop request during a long Newton step takes effect within one iteration (issue 12): the
// structure's Newton polls the signal after each convergence test, the step in progress is
// rolled back, the checkpoint is that of the last accepted step, and the run exits 130 — it does
// not finish the step first.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "core/io/Checkpoint.hpp"
#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::read_text;
using fsci::test::scratch_dir;

namespace {

size_t count(const std::string& text, const std::string& what, size_t from = 0) {
  size_t n = 0;
  for (size_t at = text.find(what, from); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

}  // namespace

TEST(Signals, SigintDuringANewtonStepRollsItBackWithinAnIteration) {
  const fs::path dir = scratch_dir("signal_newton");
  // Cook's membrane, the full load in two steps on a finer mesh: each step takes many Newton
  // iterations of a fraction of a second (-v logs every iteration).
  const std::string scene = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";
  std::vector<std::string> args = {FSCI_APP, "run",
                                   scene,    "-v",
                                   "-o",     (dir / "out").string(),
                                   "--set",  "time.steps=2",
                                   "--set",  "fields.structure.bodies[0].mesh.cells=64"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string err_file = (dir / "stderr").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fo = open((dir / "stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fo < 0 || fe < 0 || dup2(fo, 1) < 0 || dup2(fe, 2) < 0) _exit(126);
    execv(FSCI_APP, argv.data());
    _exit(127);
  }
  // Step 1 accepted, and step 2 past its second iteration.
  const std::string progress = "fsci.time: step     1";
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const std::string e = read_text(err_file);
    const size_t at = e.find(progress);
    if (at != std::string::npos && count(e, "iteration  2:", at) >= 1) break;
    ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(180)) << e;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);

  const std::string err = read_text(err_file);
  const size_t signal_at = err.find("fsci: interrupt (SIGINT)");
  const size_t stop_at = err.find("stopped by SIGINT at iteration");
  ASSERT_NE(signal_at, std::string::npos) << err;
  ASSERT_NE(stop_at, std::string::npos) << "Newton did not stop on the signal:\n" << err;
  // Between the signal and the stop at most the iteration that was running is logged.
  EXPECT_LE(count(err.substr(signal_at, stop_at - signal_at), ": iteration "), 1u) << err;
  EXPECT_NE(err.find("step 2 at t = 0.5 rolled back"), std::string::npos) << err;
  EXPECT_EQ(err.find("fsci.time: step     2"), std::string::npos)
      << "the step was finished instead of rolled back:\n"
      << err;
  EXPECT_NE(err.find("interrupted by SIGINT after step 1 at t = 0.5"), std::string::npos) << err;
  const auto cp = fsci::core::Checkpoint::read((dir / "out" / "checkpoint.h5").string());
  EXPECT_EQ(cp.step, 1);
  EXPECT_EQ(cp.time, 0.5);
  const auto m = fsci::core::read_csv((dir / "out" / "monitor.csv").string());
  EXPECT_EQ(m.rows.size(), 1u);
}
