#include "app/bench/BenchRunner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

extern char** environ;

namespace fsci::app {

namespace fs = std::filesystem;

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("fsci") : p.string();
}

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The failure reason a run left: run.log's "run failed: ..." line, else stderr's last line.
std::string failure_reason(const fs::path& dir) {
  const std::string log = read_file(dir / "run.log");
  const auto pos = log.rfind("run failed: ");
  if (pos != std::string::npos) {
    const auto end = log.find('\n', pos);
    return log.substr(pos + 12, end == std::string::npos ? std::string::npos : end - pos - 12);
  }
  std::string err = read_file(dir / "bench.stderr");
  while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
  const auto nl = err.rfind('\n');
  return nl == std::string::npos ? err : err.substr(nl + 1);
}

// The child's exit code (128 + signal when killed, -1 when it could not start) and its peak
// resident set in MB.
struct ChildExit {
  int code = -1;
  double peak_mb = 0;
};

ChildExit spawn_and_wait(const std::vector<std::string>& args, const fs::path& out,
                         const fs::path& err) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ChildExit e;
  if (rc != 0) return e;
  int status = 0;
  rusage ru{};
  if (wait4(pid, &status, 0, &ru) < 0) return e;
  e.code =
      WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  e.peak_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: kilobytes
  return e;
}

}  // namespace

std::vector<BenchRun> run_variants(const std::string& scene, const std::vector<BenchVariant>& vs,
                                   const std::string& out_dir, const BenchRunOptions& opt) {
  std::vector<BenchRun> runs;
  const std::string exe = self_executable();
  for (const auto& v : vs) {
    BenchRun r;
    r.variant = v;
    std::string safe = v.dir.empty() ? v.name : v.dir;
    for (char& c : safe)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
    const fs::path dir = fs::path(out_dir) / safe;
    r.dir = dir.string();
    std::vector<std::string> args = {exe, "run", scene, "-q", "-o", dir.string()};
    if (opt.steps > 0) args.insert(args.end(), {"--steps", std::to_string(opt.steps)});
    for (const auto& o : opt.common) args.insert(args.end(), {"--set", o});
    for (const auto& o : v.overrides) args.insert(args.end(), {"--set", o});
    if (opt.echo) std::cerr << "bench: " << v.name << " ..." << std::flush;
    for (int k = 0; k < std::max(1, opt.repeat); ++k) {
      fs::remove_all(dir);
      fs::create_directories(dir);
      const auto t0 = std::chrono::steady_clock::now();
      const ChildExit e = spawn_and_wait(args, dir / "bench.stdout", dir / "bench.stderr");
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.exit_code = e.code;
      r.process_seconds = k == 0 ? s : std::min(r.process_seconds, s);
      r.peak_memory_mb = std::max(r.peak_memory_mb, e.peak_mb);
      r.repeats = k + 1;
      if (!r.ok()) break;
    }
    if (!r.ok()) r.reason = failure_reason(dir);
    if (r.exit_code > 2)
      r.reason = "crashed (exit " + std::to_string(r.exit_code) + ") " + r.reason;
    if (r.exit_code < 0) r.reason = "could not start " + exe;
    if (fs::exists(dir / "monitor.csv")) {
      try {
        r.monitor = core::read_csv((dir / "monitor.csv").string());
      } catch (const std::exception& e) {
        if (r.reason.empty()) r.reason = std::string("unreadable monitor.csv: ") + e.what();
      }
    }
    if (opt.echo)
      std::cerr << " " << (r.ok() ? "ok" : "failed (exit " + std::to_string(r.exit_code) + ")")
                << ", " << std::fixed << std::setprecision(2) << r.process_seconds << " s"
                << std::defaultfloat << "\n";
    runs.push_back(std::move(r));
  }
  return runs;
}

void print_table(std::ostream& os, const BenchTable& t) {
  std::vector<size_t> w(t.header.size(), 0);
  for (size_t c = 0; c < t.header.size(); ++c) w[c] = t.header[c].size();
  for (const auto& r : t.rows)
    for (size_t c = 0; c < r.size() && c < w.size(); ++c)
      w[c] = std::max(w[c], std::min<size_t>(r[c].size(), 60));
  if (!t.title.empty()) os << t.title << "\n\n";
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t c = 0; c < w.size(); ++c) {
      std::string s = c < cells.size() ? cells[c] : "";
      if (s.size() > 60) s = s.substr(0, 57) + "...";
      os << (c ? "  " : "") << std::left << std::setw(static_cast<int>(w[c])) << s;
    }
    os << "\n";
  };
  line(t.header);
  std::vector<std::string> dash;
  for (size_t c = 0; c < w.size(); ++c) dash.push_back(std::string(w[c], '-'));
  line(dash);
  for (const auto& r : t.rows) line(r);
  for (const auto& n : t.notes) os << "  " << n << "\n";
}

namespace {
std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

void write_csv(const std::string& path, const BenchTable& t) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream f(path);
  for (size_t c = 0; c < t.header.size(); ++c) f << (c ? "," : "") << csv_cell(t.header[c]);
  f << "\n";
  for (const auto& r : t.rows) {
    for (size_t c = 0; c < r.size(); ++c) f << (c ? "," : "") << csv_cell(r[c]);
    f << "\n";
  }
}

void write_markdown(const std::string& path, const BenchTable& t) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream f(path);
  if (!t.title.empty()) f << "# " << t.title << "\n\n";
  auto row = [&](const std::vector<std::string>& cells) {
    f << "|";
    for (const auto& c : cells) {
      std::string s;  // a '|' inside a cell is escaped (Markdown tables)
      for (char ch : c) s += ch == '|' ? std::string("\\|") : std::string(1, ch);
      f << " " << s << " |";
    }
    f << "\n";
  };
  row(t.header);
  f << "|";
  for (size_t c = 0; c < t.header.size(); ++c) f << "---|";
  f << "\n";
  for (const auto& r : t.rows) row(r);
  if (!t.notes.empty()) {
    f << "\n";
    for (const auto& n : t.notes) f << "- " << n << "\n";
  }
}

bool run_plot_script(const std::string& script, const std::vector<std::string>& args) {
  // The script lives in the source tree: next to the build's source dir, or found relative to
  // the executable (build/<preset>/app/fsci) or the working directory.
  std::vector<fs::path> candidates = {
      fs::path(FSCI_SOURCE_DIR) / "scripts" / script,
      fs::path(self_executable()).parent_path() / "../../../scripts" / script,
      fs::path("scripts") / script};
  fs::path found;
  for (const auto& c : candidates)
    if (fs::exists(c)) {
      found = c;
      break;
    }
  if (found.empty()) {
    std::cerr << "bench: plot script scripts/" << script << " not found; no plots\n";
    return false;
  }
  // Debian's interpreter first: python3-matplotlib installs there, while a python3 earlier on
  // the PATH (pyenv, a virtualenv) may not have it.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::vector<std::string> cmd = {python, found.string()};
  cmd.insert(cmd.end(), args.begin(), args.end());
  const std::string tag = "fsci-plot-" + std::to_string(getpid());
  const fs::path tmp = fs::temp_directory_path();
  const int rc = spawn_and_wait(cmd, tmp / (tag + ".stdout"), tmp / (tag + ".stderr")).code;
  if (rc != 0) {
    std::cerr << "bench: the plot script failed (exit " << rc
              << "; needs python3-matplotlib, scripts/install-deps.sh installs it): "
              << read_file(tmp / (tag + ".stderr")) << "\n";
  }
  std::error_code ec;
  fs::remove(tmp / (tag + ".stdout"), ec);
  fs::remove(tmp / (tag + ".stderr"), ec);
  return rc == 0;
}

double column_sum(const core::CsvTable& t, const std::string& col) {
  const int c = t.column(col);
  double s = 0;
  if (c < 0) return std::nan("");
  for (const auto& r : t.rows)
    if (std::isfinite(r[c])) s += r[c];
  return s;
}

double column_max(const core::CsvTable& t, const std::string& col) {
  const int c = t.column(col);
  if (c < 0) return std::nan("");
  double m = -INFINITY;
  for (const auto& r : t.rows)
    if (std::isfinite(r[c])) m = std::max(m, r[c]);
  return m;
}

double column_last(const core::CsvTable& t, const std::string& col) {
  const int c = t.column(col);
  if (c < 0 || t.rows.empty()) return std::nan("");
  return t.rows.back()[c];
}

}  // namespace fsci::app
