#pragma once
// The machinery of the `fsci bench` studies: one scene run several times with different config
// overrides, each run a child process of this executable (`fsci run SCENE -q -o DIR --set ...`,
// so a run that crashes, diverges or runs out of memory cannot take the study down with it, and
// its peak memory is the child's own, from wait4), then one table of the runs printed and
// written as CSV and Markdown, and PNG plots drawn by a matplotlib script under scripts/. A
// study (StudyPlan.hpp: the varied keys; CouplingBench.cpp, AccuracyBench.cpp) supplies the
// variants, the columns it computes from each run's monitor.csv, and its plot script.
//
//   std::vector<BenchVariant> v = {{"monolithic", {"coupling.algorithm=monolithic"}}, ...};
//   auto runs = run_variants(scene, v, out_dir, {common_overrides, steps, repeat});
//   BenchTable t = ...;  print_table(std::cout, t); write_csv(...); write_markdown(...);
//   run_plot_script("plot_coupling_bench.py", args);
#include <iosfwd>
#include <string>
#include <vector>

#include "core/io/CsvMonitor.hpp"

namespace fsci::app {

struct BenchVariant {
  std::string name;
  std::vector<std::string> overrides;  // "key=value"
  std::string dir;                     // its output folder's name (default: from the name)
};

struct BenchRun {
  BenchVariant variant;
  std::string dir;             // the run's output folder
  int exit_code = -1;          // of the child: 0 ok, 1 bad input, 2 failed, other: crashed
  std::string reason;          // why it failed (from run.log or stderr), empty when it did not
  double process_seconds = 0;  // wall time of the whole child process (minimum over repeats)
  double peak_memory_mb = 0;   // the child's peak resident set (largest over repeats)
  int repeats = 0;             // how often it ran
  core::CsvTable monitor;      // its monitor.csv (possibly partial for a failed run)
  bool ok() const { return exit_code == 0; }
};

struct BenchRunOptions {
  std::vector<std::string> common;  // overrides of every run (before the variant's own)
  int steps = 0;                    // > 0: stop each run after that many time steps
  int repeat = 1;                   // run each variant this often; keep the fastest time
  bool echo = true;                 // a progress line per run on stderr
};

// Runs every variant (in order, one at a time: timings stay comparable). A repeat after a
// failed run is skipped (the failure is the row).
std::vector<BenchRun> run_variants(const std::string& scene, const std::vector<BenchVariant>& v,
                                   const std::string& out_dir, const BenchRunOptions& options);

struct BenchTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  // printed under the table (Markdown: a list)
};

void print_table(std::ostream& os, const BenchTable& t);
void write_csv(const std::string& path, const BenchTable& t);
void write_markdown(const std::string& path, const BenchTable& t);

// Runs `python3 scripts/<script> args...`; false (with a warning printed) when Python,
// matplotlib or the script is missing or fails.
bool run_plot_script(const std::string& script, const std::vector<std::string>& args);

// The sum of a monitor column over the rows (NaN-free), its maximum, its last row's value
// (NaN when the column or the rows are missing).
double column_sum(const core::CsvTable& t, const std::string& col);
double column_max(const core::CsvTable& t, const std::string& col);
double column_last(const core::CsvTable& t, const std::string& col);

// Path of the running executable.
std::string self_executable();

}  // namespace fsci::app
