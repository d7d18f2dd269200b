#pragma once
// Runs a shipped scene (configs/<scene>) through the fsci executable with extra command-line
// arguments and reads its monitor.csv and coupling.csv back: the fixture of the coupled-scene
// tests (tests/coupling/monolithic/*.cpp).
#include <string>
#include <vector>

#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

namespace fsci::test {

struct SceneRun {
  int exit_code = -1;
  std::string err;
  core::CsvTable monitor, residuals;  // monitor.csv, coupling.csv (read when exit code is 0)
};

// Runs configs/<scene> in a fresh scratch folder named <name>, fields not written.
inline SceneRun run_scene(const std::string& scene, const std::string& name,
                          const std::string& args) {
  const auto dir = scratch_dir(name);
  const auto r = run_app("run '" + std::string(FSCI_SOURCE_DIR) + "/configs/" + scene +
                             "' -q -o out --set output.fields=false " + args,
                         dir);
  SceneRun out;
  out.exit_code = r.exit_code;
  out.err = r.err;
  if (r.exit_code == 0) {
    out.monitor = core::read_csv((dir / "out" / "monitor.csv").string());
    out.residuals = core::read_csv((dir / "out" / "coupling.csv").string());
  }
  return out;
}

// The value of `column` in the last row.
inline double last(const core::CsvTable& t, const std::string& column) {
  return t.rows.back()[t.column(column)];
}

// The relative coupling residuals of step 1, iteration by iteration (coupling.csv).
inline std::vector<double> first_step_residuals(const core::CsvTable& t) {
  std::vector<double> r;
  for (const auto& row : t.rows)
    if (row[t.column("step")] == 1) r.push_back(row[t.column("residual")]);
  return r;
}

}  // namespace fsci::test
