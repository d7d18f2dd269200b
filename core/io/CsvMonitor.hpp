#pragma once
// `monitor.csv`: one header row of column names, then one row per time (or load) step; the
// first two columns are always `step` and `time`. Each row is flushed when written so a killed
// run loses nothing. Numbers are written with 17 significant digits (round-trip exact).
// On restart, the file is reopened and rows with step > the checkpoint's step are dropped.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace fsci::core {

class CsvMonitor {
 public:
  CsvMonitor() = default;
  // columns: names after step and time.
  CsvMonitor(const std::string& path, const std::vector<std::string>& columns,
             int resume_after_step = -1);
  ~CsvMonitor();
  CsvMonitor(CsvMonitor&&) noexcept;
  CsvMonitor& operator=(CsvMonitor&&) noexcept;

  // Values by column name; missing columns are written empty, unknown names throw.
  void write_row(int step, double time, const std::map<std::string, double>& values);
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::FILE* file_ = nullptr;
  std::vector<std::string> columns_;
};

// Reads a monitor CSV back (tests, restart, scripts): header and rows of numbers (empty -> NaN).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 if absent
  std::vector<double> values(const std::string& name) const;
};
CsvTable read_csv(const std::string& path);

}  // namespace fsci::core
