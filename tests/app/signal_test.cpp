// Signals: SIGINT or SIGTERM sent to a running `fsci run` finishes the current step, writes a
// checkpoint of it, flushes run.log and the monitor, says so and exits 130 / 143; the run
// restarts from that checkpoint to the same final state as a run never stopped. A second SIGINT
// stops at once.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "core/io/Checkpoint.hpp"
#include "core/io/CsvMonitor.hpp"
#include "support/ChildRun.hpp"
#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::expect_bitwise_equal_checkpoints;
using fsci::test::read_text;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using fsci::test::spawn_app;
using fsci::test::wait_exit;
using fsci::test::wait_for_rows;

namespace {

const std::string kScene = std::string(FSCI_SOURCE_DIR) + "/configs/cantilever-dynamics.yaml";
// 2500 small steps: long enough to be stopped midway, short enough for the default suite.
const std::vector<std::string> kSet = {"time.dt=0.005", "output.every=100",
                                       "output.checkpoint_every=200"};

std::string set_args() {
  std::string s;
  for (const auto& a : kSet) s += " --set " + a;
  return s;
}

// Starts `fsci run` of the scene (kSet, then `more_sets`) into dir/name, stdout and stderr to
// dir/name.stdout|stderr.
pid_t start_run(const fs::path& dir, const std::string& name,
                const std::vector<std::string>& more_sets = {}) {
  std::vector<std::string> args = {"run", kScene, "-o", (dir / name).string()};
  std::vector<std::string> sets = kSet;
  sets.insert(sets.end(), more_sets.begin(), more_sets.end());
  for (const auto& a : sets) {
    args.push_back("--set");
    args.push_back(a);
  }
  return spawn_app(args, dir / (name + ".stdout"), dir / (name + ".stderr"));
}

// The checkpoint of a stopped run is the last step in its monitor: no step is lost.
void expect_checkpoint_of_last_row(const fs::path& run) {
  const auto cp = fsci::core::Checkpoint::read((run / "checkpoint.h5").string());
  const auto m = fsci::core::read_csv((run / "monitor.csv").string());
  ASSERT_FALSE(m.rows.empty());
  const auto steps = m.values("step");
  EXPECT_EQ(cp.step, static_cast<int>(steps.back()));
  EXPECT_EQ(cp.step, static_cast<int>(m.rows.size()));
  EXPECT_GT(cp.step, 0);
  EXPECT_LT(cp.step, 2500) << "the run ended before the signal arrived";
  EXPECT_EQ(cp.time, m.values("time").back());
}

}  // namespace

TEST(Signals, SigintCheckpointsTheLastStepAndTheRestartEndsLikeAnUninterruptedRun) {
  const fs::path dir = scratch_dir("signal_int");
  auto ref = run_app("run '" + kScene + "' -q -o ref" + set_args(), dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;

  const pid_t pid = start_run(dir, "stopped");
  ASSERT_GT(pid, 0);
  wait_for_rows(dir / "stopped" / "monitor.csv", 300);
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  const std::string err = read_text(dir / "stopped.stderr");
  EXPECT_NE(err.find("interrupted by SIGINT"), std::string::npos) << err;
  EXPECT_NE(err.find("--restart"), std::string::npos) << err;
  expect_checkpoint_of_last_row(dir / "stopped");
  const std::string log = read_text(dir / "stopped" / "run.log");
  EXPECT_NE(log.find("interrupted by SIGINT"), std::string::npos);
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.back(), '\n') << "run.log cut mid-line";

  auto rst = run_app("run '" + kScene + "' -q -o stopped --restart" + set_args(), dir);
  ASSERT_EQ(rst.exit_code, 0) << rst.err;
  EXPECT_EQ(fsci::core::Checkpoint::read((dir / "ref" / "checkpoint.h5").string()).step, 2500);
  expect_bitwise_equal_checkpoints(dir / "ref" / "checkpoint.h5",
                                   dir / "stopped" / "checkpoint.h5");
  const auto ma = fsci::core::read_csv((dir / "ref" / "monitor.csv").string());
  const auto mb = fsci::core::read_csv((dir / "stopped" / "monitor.csv").string());
  ASSERT_EQ(mb.rows.size(), ma.rows.size());
  for (const char* col : {"step", "time", "uy_tip"}) {
    const auto ca = ma.values(col), cb = mb.values(col);
    for (size_t i = 0; i < ca.size(); ++i) ASSERT_EQ(ca[i], cb[i]) << col << " row " << i;
  }
}

TEST(Signals, SigtermCheckpointsTheLastStepAndExits143) {
  const fs::path dir = scratch_dir("signal_term");
  const pid_t pid = start_run(dir, "stopped");
  ASSERT_GT(pid, 0);
  wait_for_rows(dir / "stopped" / "monitor.csv", 100);
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 143);
  const std::string err = read_text(dir / "stopped.stderr");
  EXPECT_NE(err.find("interrupted by SIGTERM"), std::string::npos) << err;
  expect_checkpoint_of_last_row(dir / "stopped");
}

TEST(Signals, SecondSigintStopsAtOnce) {
  const fs::path dir = scratch_dir("signal_twice");
  // A finer mesh: Newton iterations of about a second (Newton stops at the end of the one the
  // first signal arrives in), so the second signal arrives while the first is being handled.
  const pid_t pid = start_run(dir, "stopped", {"fields.structure.bodies[0].mesh.cells=[400, 40]"});
  ASSERT_GT(pid, 0);
  wait_for_rows(dir / "stopped" / "monitor.csv", 1);
  kill(pid, SIGINT);
  // Standard signals do not queue: send the second only once the first has been handled.
  const fs::path err_file = dir / "stopped.stderr";
  const auto start = std::chrono::steady_clock::now();
  while (read_text(err_file).find("interrupt (SIGINT)") == std::string::npos &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  const std::string err = read_text(err_file);
  EXPECT_NE(err.find("second interrupt"), std::string::npos) << err;
  EXPECT_EQ(err.find("interrupted by SIGINT after step"), std::string::npos)
      << "the run finished its step instead of stopping at once:\n"
      << err;
}
