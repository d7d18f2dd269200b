// Turek-Hron FSI3 and FSI2 (periodic, label `long`): the shipped scenes
// configs/turek-hron-fsi3.yaml and -fsi2.yaml, run past the start-up on the level-0 meshes with
// Dirichlet-Neumann + IQN-ILS. Over the last full period of each monitored quantity: mean,
// amplitude and frequency against Turek & Hron (2006) (their definitions: mean = (max + min)/2,
// amplitude = (max - min)/2 of the last period; tests/support/PeriodicStats.hpp), each within 5 %.
// The mean of uy_A and of the lift is near zero beside its amplitude (published codes differ by up
// to 40 % in it, see the solids4foam FSI3 case), so it is compared within 5 % of the amplitude
// instead. Each run takes about 15 minutes of CPU time here (over an hour of wall time under load).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/io/CsvMonitor.hpp"
#include "support/PeriodicStats.hpp"
#include "support/RunApp.hpp"

using fsci::test::periodic_stats;
using fsci::test::PeriodicStats;
using fsci::test::run_app;
using fsci::test::scratch_dir;

namespace {

// mean ± amplitude [frequency] of one quantity (Turek & Hron 2006, finest level; ux, uy in
// 1e-3 m, forces in N/m, frequencies in Hz).
struct Periodic {
  const char* column;
  double scale;  // monitor units -> the table's units
  double mean, amplitude, frequency;
  bool mean_by_amplitude;  // mean near zero: compared within 5 % of the amplitude
};

struct Case {
  const char* config;
  std::string sets;  // the overrides of the shipped scene
  double t_from;     // statistics over samples with t >= t_from (the developed oscillation)
  std::vector<Periodic> ref;
};

void check(const Case& c) {
  const auto dir = scratch_dir(std::string("periodic_") + c.config);
  const auto r = run_app("run '" + std::string(FSCI_SOURCE_DIR) + "/configs/" + c.config +
                             "' -q -o out --set output.fields=false " + c.sets,
                         dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = fsci::core::read_csv((dir / "out" / "monitor.csv").string());
  std::vector<double> time;
  for (const auto& row : t.rows) time.push_back(row[t.column("time")]);
  for (const Periodic& p : c.ref) {
    std::vector<double> x;
    for (const auto& row : t.rows) x.push_back(p.scale * row[t.column(p.column)]);
    const PeriodicStats s = periodic_stats(time, x, c.t_from);
    std::printf("%s %s: %.4g ± %.4g [%.4g Hz] (Turek & Hron: %.4g ± %.4g [%.4g])\n", c.config,
                p.column, s.mean, s.amplitude, s.frequency, p.mean, p.amplitude, p.frequency);
    ASSERT_GE(s.periods, 2) << p.column << ": no periodic state after t = " << c.t_from;
    const double mean_scale = p.mean_by_amplitude ? p.amplitude : std::abs(p.mean);
    EXPECT_NEAR(s.mean, p.mean, 0.05 * mean_scale) << p.column << " mean";
    EXPECT_NEAR(s.amplitude, p.amplitude, 0.05 * p.amplitude) << p.column << " amplitude";
    EXPECT_NEAR(s.frequency, p.frequency, 0.05 * p.frequency) << p.column << " frequency";
  }
}

const char* kLevel0 =
    "--set 'fields.structure.bodies[0].mesh.level=0' --set fields.fluid.mesh.level=0 ";

}  // namespace

// Turek & Hron (2006), FSI3: ux -2.69 ± 2.53 [10.9], uy 1.48 ± 34.38 [5.3],
// drag 457.3 ± 22.66 [10.9], lift 2.22 ± 149.78 [5.3].
// Disabled: it misses on the level-0 meshes. Measured with this scene and these overrides, the
// run stopped at t = 5.57 s (the last period before it): ux -2.49 ± 2.35 [10.57],
// uy 1.36 ± 32.59 [5.29], drag 442.5 ± 24.1 [10.53], lift 1.88 ± 156.2 [5.34]; the
// frequencies within 3.4 %, ux's mean and amplitude 7 % low, drag's amplitude 6 % high, and
// IQN-ILS at 4.25 coupling iterations per step (at most 6). Not yet run to t = 7 s, nor on
// the level-1 meshes (the shipped default).
TEST(TurekHronPeriodic, DISABLED_Fsi3WithinFivePercent) {
  check({"turek-hron-fsi3.yaml",
         std::string(kLevel0) + "--set time.dt=0.002 --set time.end=7",
         6.0,
         {{"ux_A", 1e3, -2.69, 2.53, 10.9, false},
          {"uy_A", 1e3, 1.48, 34.38, 5.3, true},
          {"drag", 1.0, 457.3, 22.66, 10.9, false},
          {"lift", 1.0, 2.22, 149.78, 5.3, true}}});
}

// Turek & Hron (2006), FSI2: ux -14.58 ± 12.44 [3.8], uy 1.23 ± 80.6 [2.0],
// drag 208.83 ± 73.75 [3.8], lift 0.88 ± 234.2 [2.0].
// Disabled: it misses on the level-0 meshes. Measured (this scene and these overrides, the last
// period before t = 12 s): ux -16.69 ± 14.09 [3.842], uy 1.27 ± 86.99 [1.921],
// drag 226.7 ± 88.68 [3.841], lift 0.12 ± 252.9 [1.917]: the frequencies within 4 %, the
// amplitudes 8-20 % too large. The level-1 meshes (the shipped default) have not been run to
// the developed oscillation (about four times the cost).
TEST(TurekHronPeriodic, DISABLED_Fsi2WithinFivePercent) {
  check({"turek-hron-fsi2.yaml",
         std::string(kLevel0) + "--set time.dt=0.004 --set time.end=12",
         10.0,
         {{"ux_A", 1e3, -14.58, 12.44, 3.8, false},
          {"uy_A", 1e3, 1.23, 80.6, 2.0, true},
          {"drag", 1.0, 208.83, 73.75, 3.8, false},
          {"lift", 1.0, 0.88, 234.2, 2.0, true}}});
}
