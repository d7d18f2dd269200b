// CsvMonitor and read_csv (see CsvMonitor.hpp).
//
// Resume: the old file is read, its header must equal the new one (a changed column list would
// silently shift values under the wrong names), rows with step <= resume_after_step are kept,
// a partial last line (a run killed mid-write) is dropped, and the result replaces the file
// through a temporary + rename so a crash during resume cannot lose the kept rows.
#include "core/io/CsvMonitor.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/config/InputError.hpp"

namespace fsci::core {

namespace {

std::string header_line(const std::vector<std::string>& columns) {
  std::string h = "step,time";
  for (const auto& c : columns) h += "," + c;
  return h;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void strip_cr(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}

std::string errno_text() {
  return std::strerror(errno);
}

// Whole lines of a text file; `complete_last` tells whether the file ended with a newline.
std::vector<std::string> read_lines(const std::string& path, bool* complete_last) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "': " + errno_text());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  if (complete_last) *complete_last = text.empty() || text.back() == '\n';
  return lines;
}

void write_all(std::FILE* f, const std::string& s, const std::string& path) {
  if (!s.empty() && std::fwrite(s.data(), 1, s.size(), f) != s.size())
    throw std::runtime_error("cannot write '" + path + "': " + errno_text());
}

}  // namespace

CsvMonitor::CsvMonitor(const std::string& path, const std::vector<std::string>& columns,
                       int resume_after_step)
    : columns_(columns) {
  for (size_t i = 0; i < columns_.size(); ++i) {
    const std::string& c = columns_[i];
    if (c.empty() || c.find_first_of(",\n\r\"") != std::string::npos)
      throw std::invalid_argument("monitor column name '" + c +
                                  "' must be non-empty and contain no comma, quote or newline");
    if (c == "step" || c == "time")
      throw std::invalid_argument("monitor column '" + c + "' is implicit; do not list it");
    for (size_t j = 0; j < i; ++j)
      if (columns_[j] == c) throw std::invalid_argument("monitor column '" + c + "' is repeated");
  }
  const std::string header = header_line(columns_);

  std::string kept = header + "\n";
  if (resume_after_step >= 0) {
    std::ifstream probe(path);
    if (probe) {
      probe.close();
      bool complete_last = true;
      std::vector<std::string> lines = read_lines(path, &complete_last);
      if (!complete_last && !lines.empty()) lines.pop_back();
      if (!lines.empty()) {
        std::string old_header = lines[0];
        strip_cr(old_header);
        if (old_header != header)
          throw InputError({path, 1, 0},
                           "the monitor columns changed since the run being resumed: "
                           "the file has '" +
                               old_header + "', this run writes '" + header + "'");
        for (size_t i = 1; i < lines.size(); ++i) {
          std::string line = lines[i];
          strip_cr(line);
          if (line.empty()) continue;
          long long step = 0;
          const char* b = line.data();
          const char* e = b + line.size();
          const auto [ptr, ec] = std::from_chars(b, e, step);
          if (ec != std::errc() || (ptr != e && *ptr != ','))
            throw InputError({path, static_cast<int>(i + 1), 1},
                             "expected an integer step number at the start of the row");
          if (step > resume_after_step) break;  // rows are in step order; later ones go
          kept += line + "\n";
        }
      }
    }
  }

  // Write header (and kept rows) to a temporary, then rename over the target.
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot create '" + tmp + "': " + errno_text());
  try {
    write_all(f, kept, tmp);
  } catch (...) {
    std::fclose(f);
    throw;
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write '" + tmp + "': " + errno_text());
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + errno_text());

  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw std::runtime_error("cannot open '" + path + "' for appending: " + errno_text());
}

CsvMonitor::~CsvMonitor() {
  if (file_) std::fclose(file_);
}

CsvMonitor::CsvMonitor(CsvMonitor&& o) noexcept : file_(o.file_), columns_(std::move(o.columns_)) {
  o.file_ = nullptr;
}

CsvMonitor& CsvMonitor::operator=(CsvMonitor&& o) noexcept {
  if (this != &o) {
    if (file_) std::fclose(file_);
    file_ = o.file_;
    columns_ = std::move(o.columns_);
    o.file_ = nullptr;
  }
  return *this;
}

void CsvMonitor::write_row(int step, double time, const std::map<std::string, double>& values) {
  if (!file_) throw std::logic_error("CsvMonitor::write_row on a monitor that has no file");
  for (const auto& [name, v] : values) {
    bool known = false;
    for (const auto& c : columns_) known = known || c == name;
    if (!known) {
      std::string list;
      for (const auto& c : columns_) list += (list.empty() ? "" : ", ") + c;
      throw std::invalid_argument("monitor has no column '" + name +
                                  "' (columns: " + (list.empty() ? "(none)" : list) + ")");
    }
  }
  char buf[64];
  std::string row = std::to_string(step);
  std::snprintf(buf, sizeof buf, ",%.17g", time);
  row += buf;
  for (const auto& c : columns_) {
    row += ',';
    auto it = values.find(c);
    if (it == values.end()) continue;
    std::snprintf(buf, sizeof buf, "%.17g", it->second);
    row += buf;
  }
  row += '\n';
  if (std::fwrite(row.data(), 1, row.size(), file_) != row.size() || std::fflush(file_) != 0)
    throw std::runtime_error("cannot write monitor row: " + errno_text());
}

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> CsvTable::values(const std::string& name) const {
  const int c = column(name);
  if (c < 0) throw std::out_of_range("CSV table has no column '" + name + "'");
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[static_cast<size_t>(c)]);
  return out;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) throw InputError({path, 0, 0}, "cannot open CSV file: " + errno_text());
  probe.close();
  const std::vector<std::string> lines = read_lines(path, nullptr);
  CsvTable t;
  if (lines.empty()) throw InputError({path, 1, 0}, "empty CSV file (expected a header row)");
  std::string h = lines[0];
  strip_cr(h);
  t.header = split(h);
  for (size_t i = 1; i < lines.size(); ++i) {
    std::string line = lines[i];
    strip_cr(line);
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != t.header.size())
      throw InputError({path, static_cast<int>(i + 1), 0},
                       "row has " + std::to_string(fields.size()) + " fields, the header has " +
                           std::to_string(t.header.size()));
    std::vector<double> row;
    row.reserve(fields.size());
    int col = 1;
    for (const auto& f : fields) {
      if (f.empty()) {
        row.push_back(std::numeric_limits<double>::quiet_NaN());
      } else {
        // strtod (not from_chars) so "nan", "inf" and "-inf" as printf writes them parse too.
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(f.c_str(), &end);
        if (end != f.c_str() + f.size())
          throw InputError({path, static_cast<int>(i + 1), col},
                           "expected a number, got '" + f + "'");
        row.push_back(v);
      }
      col += static_cast<int>(f.size()) + 1;
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace fsci::core
