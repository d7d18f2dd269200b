// The added-mass study (configs/added-mass.yaml): the structure density is swept with the
// fluid's fixed at 1. The plain Dirichlet-Neumann iteration converges for a heavy wall and
// diverges for a light one - exit code 2, a message naming the added-mass effect and the
// remedies; Aitken and IQN-ILS converge for every ratio, Aitken with more iterations as the wall
// gets lighter (Causin, Gerbeau & Nobile 2005; Foerster, Wall & Ramm 2007); the monolithic
// algorithm at ratio 1: tests/coupling/monolithic/monolithic_test.cpp. The full sweep with every algorithm is `fsci bench coupling configs/added-mass.yaml
// --sweep fields.structure.bodies[0].material.density=1000,100,10,1,0.1`
// (bench/results/coupling-added-mass.md).
#include <gtest/gtest.h>

#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

using fsci::test::run_app;
using fsci::test::scratch_dir;

namespace {

const std::string kScene = std::string(FSCI_SOURCE_DIR) + "/configs/added-mass.yaml";

struct Outcome {
  int exit_code;
  std::string log;
  double mean_iterations = 0;
};

Outcome run(const std::string& name, double density, const std::string& sets, int steps = 3) {
  const auto dir = scratch_dir("added_mass_" + name);
  const auto r =
      run_app("run '" + kScene + "' -q -o out --steps " + std::to_string(steps) +
                  " --set fields.structure.bodies[0].material.density=" + std::to_string(density) +
                  " " + sets,
              dir);
  Outcome o{r.exit_code, fsci::test::read_text(dir / "out" / "run.log") + r.err};
  if (r.exit_code == 0) {
    const auto t = fsci::core::read_csv((dir / "out" / "monitor.csv").string());
    for (double v : t.values("coupling_iterations")) o.mean_iterations += v / t.rows.size();
  }
  return o;
}

}  // namespace

TEST(AddedMass, PlainIterationDivergesForALightWall) {
  const Outcome heavy = run("none_heavy", 1000.0, "--set coupling.acceleration=none");
  EXPECT_EQ(heavy.exit_code, 0) << heavy.log;
  const Outcome light = run("none_light", 1.0, "--set coupling.acceleration=none");
  EXPECT_EQ(light.exit_code, 2) << light.log;
  EXPECT_NE(light.log.find("coupling diverged"), std::string::npos) << light.log;
  EXPECT_NE(light.log.find("added-mass effect"), std::string::npos) << light.log;
  EXPECT_NE(light.log.find("aitken or iqn-ils, or coupling.algorithm: monolithic"),
            std::string::npos)
      << light.log;
}

TEST(AddedMass, AcceleratedIterationsConvergeForEveryRatio) {
  // Measured mean iterations per step (3 steps), Aitken / IQN-ILS: 4.3 / 4 at rho_s = 1000,
  // 24 / 8.3 at 1, 50 / 9.7 at 0.1.
  double last_aitken = 0;
  for (double density : {1000.0, 1.0, 0.1}) {
    const Outcome a = run("aitken", density, "--set coupling.acceleration=aitken");
    const Outcome q = run("iqn", density, "--set coupling.acceleration=iqn-ils");
    EXPECT_EQ(a.exit_code, 0) << density << a.log;
    EXPECT_EQ(q.exit_code, 0) << density << q.log;
    EXPECT_LE(q.mean_iterations, a.mean_iterations) << density;
    EXPECT_GT(a.mean_iterations, last_aitken) << density;  // more as the wall gets lighter
    EXPECT_LE(q.mean_iterations, 12) << density;
    last_aitken = a.mean_iterations;
  }
}
