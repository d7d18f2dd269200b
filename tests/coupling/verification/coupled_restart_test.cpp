// A coupled run restarted from its checkpoint reproduces the uninterrupted run's monitor.csv
// value for value (wall time aside): the checkpoint holds both fields (the ALE fluid with its
// mesh displacement history), the predictor's history and IQN-ILS's secant columns (with
// reuse over steps the history changes every later step's iterates, so a restart that dropped
// it would show up in coupling_iterations and in the last digits of every value).
#include <gtest/gtest.h>

#include "core/io/Checkpoint.hpp"
#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

using fsci::test::run_app;
using fsci::test::scratch_dir;

TEST(CoupledRestart, IqnIlsRestartReproducesTheMonitor) {
  const auto dir = scratch_dir("coupled_restart");
  const std::string scene = std::string(FSCI_SOURCE_DIR) + "/configs/added-mass.yaml";
  const std::string sets =
      " -q --set coupling.acceleration=iqn-ils --set coupling.reuse_steps=4"
      " --set fields.structure.bodies[0].material.density=1 --set output.checkpoint_every=100";
  const auto ref = run_app("run '" + scene + "' -o ref --steps 6" + sets, dir);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const auto first = run_app("run '" + scene + "' -o rst --steps 3" + sets, dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto cp = fsci::core::Checkpoint::read((dir / "rst" / "checkpoint.h5").string());
  EXPECT_EQ(cp.step, 3);
  EXPECT_TRUE(cp.vectors.count("coupling/acceleration/V"));
  EXPECT_TRUE(cp.vectors.count("fluid/mesh_displacement_n"));
  const auto second = run_app("run '" + scene + "' -o rst --restart --steps 3" + sets, dir);
  ASSERT_EQ(second.exit_code, 0) << second.err;

  const auto a = fsci::core::read_csv((dir / "ref" / "monitor.csv").string());
  const auto b = fsci::core::read_csv((dir / "rst" / "monitor.csv").string());
  ASSERT_EQ(a.rows.size(), 6u);
  ASSERT_EQ(b.rows.size(), a.rows.size());
  ASSERT_EQ(a.header, b.header);
  for (size_t c = 0; c < a.header.size(); ++c) {
    if (a.header[c] == "wall_time") continue;
    for (size_t r = 0; r < a.rows.size(); ++r)
      EXPECT_EQ(a.rows[r][c], b.rows[r][c]) << a.header[c] << " step " << r + 1;
  }
  // The coupling history is complete too (every iteration's residual, each step once).
  const auto ca = fsci::core::read_csv((dir / "ref" / "coupling.csv").string());
  const auto cb = fsci::core::read_csv((dir / "rst" / "coupling.csv").string());
  EXPECT_EQ(ca.values("residual"), cb.values("residual"));
}
