// Restart: a run killed (SIGKILL) midway and restarted from its last checkpoint ends in the same
// state as a run never stopped — bitwise, for every state vector and every monitor value.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "core/io/Checkpoint.hpp"
#include "core/io/CsvMonitor.hpp"
#include "support/ChildRun.hpp"
#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::count_lines;
using fsci::test::expect_bitwise_equal_checkpoints;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using fsci::test::spawn_app;
using fsci::test::wait_exit;

namespace {

const std::string kScene = std::string(FSCI_SOURCE_DIR) + "/configs/cantilever-dynamics.yaml";
// 2500 small steps: long enough to be killed midway, short enough for the default suite.
const std::vector<std::string> kSet = {"time.dt=0.005", "output.every=100",
                                       "output.checkpoint_every=20"};

std::string set_args() {
  std::string s;
  for (const auto& a : kSet) s += " --set " + a;
  return s;
}

}  // namespace

TEST(Restart, KilledRunRestartsToTheSameFinalState) {
  const fs::path dir = scratch_dir("restart_kill");
  auto ref = run_app("run '" + kScene + "' -q -o ref" + set_args(), dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;

  // Start the same run and kill it once a few checkpoints have been written.
  std::vector<std::string> args = {"run", kScene, "-q", "-o", (dir / "killed").string()};
  for (const auto& a : kSet) {
    args.push_back("--set");
    args.push_back(a);
  }
  const pid_t pid = spawn_app(args);
  ASSERT_GE(pid, 0);
  const fs::path monitor = dir / "killed" / "monitor.csv";
  const auto start = std::chrono::steady_clock::now();
  while (count_lines(monitor) < 400 &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGKILL);
  ASSERT_EQ(wait_exit(pid), -SIGKILL) << "the run finished before it could be killed";
  const int rows_at_kill = count_lines(monitor) - 1;
  const auto cp_at_kill = fsci::core::Checkpoint::read((dir / "killed" / "checkpoint.h5").string());
  EXPECT_GT(cp_at_kill.step, 0);
  EXPECT_LT(cp_at_kill.step, 2500);

  auto rst = run_app("run '" + kScene + "' -q -o killed --restart" + set_args(), dir);
  ASSERT_EQ(rst.exit_code, 0) << rst.err;
  EXPECT_NE(fsci::test::read_text(dir / "killed" / "run.log").find("restarting from step"),
            std::string::npos);

  EXPECT_EQ(fsci::core::Checkpoint::read((dir / "ref" / "checkpoint.h5").string()).step, 2500);
  expect_bitwise_equal_checkpoints(dir / "ref" / "checkpoint.h5", dir / "killed" / "checkpoint.h5");

  // The monitor has every step exactly once, with the same values (wall time aside).
  const auto ma = fsci::core::read_csv((dir / "ref" / "monitor.csv").string());
  const auto mb = fsci::core::read_csv((dir / "killed" / "monitor.csv").string());
  ASSERT_EQ(ma.rows.size(), 2500u);
  ASSERT_EQ(mb.rows.size(), ma.rows.size()) << "killed after " << rows_at_kill << " rows";
  for (const char* col : {"step", "time", "uy_tip", "vy_tip", "kinetic_energy"}) {
    const auto ca = ma.values(col), cb = mb.values(col);
    ASSERT_EQ(ca.size(), cb.size()) << col;
    for (size_t i = 0; i < ca.size(); ++i) ASSERT_EQ(ca[i], cb[i]) << col << " row " << i;
  }
}

// Cook's membrane under a load that reaches its full value at t = 0.15 ((t/0.15)^2), nominal
// dt = 0.4, at most 5 Newton iterations: the first step is cut back twice (0.4 and 0.2 fail,
// 0.1 passes), dt then grows back to 0.2 and 0.4. A run stopped after that first step and
// restarted must take the same steps (0.2 next, not the nominal 0.4) and reproduce the
// uninterrupted monitor exactly (statics: the load predictor's factorization is part of the
// checkpoint).
TEST(Restart, AfterACutBackContinuesLikeTheUninterruptedRun) {
  const fs::path dir = scratch_dir("restart_cutback");
  std::string scene = fsci::test::read_text(FSCI_SOURCE_DIR "/configs/cooks-membrane.yaml");
  const std::string time_line = "time: {end: 1.0, steps: 10}";
  const auto at = scene.find(time_line);
  ASSERT_NE(at, std::string::npos);
  scene.replace(at, time_line.size(), "time: {end: 1.0, dt: 0.4, max_cutbacks: 3}");
  fsci::test::write_text(dir / "cut.yaml", scene);
  const std::string set =
      " --set 'fields.structure.neumann[0].value=[0, \"0.0625*(t < 0.15 ? (t/0.15)^2 : 1)\"]'"
      " --set fields.structure.bodies[0].mesh.cells=4"
      " --set solver.structure.newton.max_iterations=5 --set output.fields=false";
  auto ref = run_app("run cut.yaml -q -o ref" + set, dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  auto part = run_app("run cut.yaml -q -o part --set time.end=0.1" + set, dir);
  ASSERT_EQ(part.exit_code, 0) << part.err;
  auto rst = run_app("run cut.yaml -o part --restart" + set, dir);
  ASSERT_EQ(rst.exit_code, 0) << rst.err;
  EXPECT_NE((rst.out + rst.err).find("with dt = 0.2"), std::string::npos) << rst.out << rst.err;

  const auto ma = fsci::core::read_csv((dir / "ref" / "monitor.csv").string());
  const auto mb = fsci::core::read_csv((dir / "part" / "monitor.csv").string());
  const auto times = ma.values("time");
  ASSERT_EQ(times.size(), 4u);  // 0.1, 0.3, 0.7, 1.0
  EXPECT_NEAR(times[0], 0.1, 1e-12);
  EXPECT_NEAR(times[1], 0.3, 1e-12);
  ASSERT_EQ(mb.rows.size(), ma.rows.size());
  for (const char* col : {"step", "time", "iterations", "uy_tip", "ux_tip", "reaction_y"}) {
    const auto ca = ma.values(col), cb = mb.values(col);
    ASSERT_EQ(ca.size(), cb.size()) << col;
    for (size_t i = 0; i < ca.size(); ++i) EXPECT_EQ(ca[i], cb[i]) << col << " row " << i;
  }
}

TEST(Restart, WithoutCheckpointIsBadInput) {
  const fs::path dir = scratch_dir("restart_none");
  auto r = run_app("run '" + kScene + "' -q -o nothing --restart", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no checkpoint"), std::string::npos) << r.err;
}
