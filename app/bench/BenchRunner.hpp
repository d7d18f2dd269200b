#pragma once
// The machinery of the `fsci bench` studies: one scene run several times with different config
// overrides, each run a child process of this executable (`fsci run SCENE -q -o DIR --set ...`,
// so a run that crashes or diverges cannot take the study down with it), then one table of the
// runs printed and written as CSV and Markdown, and PNG plots drawn by a matplotlib script
// under scripts/. A study (coupling: CouplingBench.cpp; accuracy: issue 13) supplies the
// variants, the columns it computes from each run's monitor.csv, and its plot script.
//
//   std::vector<BenchVariant> v = {{"monolithic", {"coupling.algorithm=monolithic"}}, ...};
//   auto runs = run_variants(scene, v, out_dir, common_overrides, steps);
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
};

struct BenchRun {
  BenchVariant variant;
  std::string dir;             // the run's output folder
  int exit_code = -1;          // of the child: 0 ok, 1 bad input, 2 failed, other: crashed
  std::string reason;          // why it failed (from run.log or stderr), empty when it did not
  double process_seconds = 0;  // wall time of the whole child process
  core::CsvTable monitor;      // its monitor.csv (possibly partial for a failed run)
  bool ok() const { return exit_code == 0; }
};

// Runs every variant (in order, one at a time: timings stay comparable). `steps` > 0 limits
// each run to that many time steps.
std::vector<BenchRun> run_variants(const std::string& scene, const std::vector<BenchVariant>& v,
                                   const std::string& out_dir,
                                   const std::vector<std::string>& common_overrides, int steps,
                                   bool echo = true);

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

// The sum of a monitor column over the rows (NaN-free), its mean and maximum.
double column_sum(const core::CsvTable& t, const std::string& col);
double column_max(const core::CsvTable& t, const std::string& col);

// Path of the running executable.
std::string self_executable();

}  // namespace fsci::app
