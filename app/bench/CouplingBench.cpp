#include "app/bench/CouplingBench.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "app/bench/BenchRunner.hpp"
#include "app/bench/StudyPlan.hpp"
#include "core/config/Config.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::app {

namespace fs = std::filesystem;

const char* const kBenchCouplingHelp =
    "usage: fsci bench coupling SCENE.yaml [options]\n"
    "\n"
    "Runs a coupled scene with every coupling algorithm (monolithic; Dirichlet-Neumann serial\n"
    "with acceleration none, constant, aitken, iqn-ils, iqn-imvj; parallel with iqn-ils and\n"
    "iqn-imvj) and prints one table: iterations per step, field solves, wall time relative to\n"
    "the monolithic run, difference of the final state from it. Writes DIR/coupling-<scene>.csv\n"
    "and .md and PNG plots (python3 with matplotlib: scripts/plot_coupling_bench.py).\n"
    "\n"
    "options:\n"
    "  --steps N             run N time steps of the scene (default: all)\n"
    "  --sweep KEY=v1,v2,..  repeat for each value of one config key\n"
    "  --set KEY=VALUE       override for every run (repeatable)\n"
    "  --only a,b,..         run only these variants (names as in the table)\n"
    "  --out DIR             where the table and plots go (default bench/results)\n"
    "  --runs DIR            where the runs' output folders go (default out/bench/<scene>)\n";

namespace {

// The varied key of this study: the coupling algorithm, each value a bundle of overrides.
StudyKey algorithm_key() {
  const std::string dn = "coupling.algorithm=dirichlet-neumann";
  auto dn_with = [&](const char* scheme, const char* acc) {
    return std::vector<std::string>{dn, std::string("coupling.scheme=") + scheme,
                                    std::string("coupling.acceleration=") + acc};
  };
  return {"algorithm",
          {{"monolithic", {"coupling.algorithm=monolithic"}},
           {"dn-none", dn_with("serial", "none")},
           {"dn-constant", dn_with("serial", "constant")},
           {"dn-aitken", dn_with("serial", "aitken")},
           {"dn-iqn-ils", dn_with("serial", "iqn-ils")},
           {"dn-iqn-imvj", dn_with("serial", "iqn-imvj")},
           {"dn-parallel-iqn-ils", dn_with("parallel", "iqn-ils")},
           {"dn-parallel-iqn-imvj", dn_with("parallel", "iqn-imvj")}}};
}

// Columns that describe the state (not the solver's effort): compared with the monolithic run.
bool is_state_column(const std::string& c) {
  static const std::set<std::string> skip = {"step",
                                             "time",
                                             "iterations",
                                             "wall_time",
                                             "coupling_iterations",
                                             "coupling_residual",
                                             "field_solves",
                                             "fluid_iterations",
                                             "dofs"};
  return !skip.count(c) && c.find("iterations") == std::string::npos;
}

std::string num(double v, const char* fmt_ = "{:.3g}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(fmt_), v) : std::string("-");
}

}  // namespace

int bench_coupling(const std::vector<std::string>& args) {
  std::string scene, out_dir = "bench/results", runs_dir, only;
  std::optional<StudyKey> sweep;
  std::vector<std::string> sets;
  int steps = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&]() -> const std::string* { return i + 1 < args.size() ? &args[++i] : nullptr; };
    if (a == "-h" || a == "--help") {
      std::cout << kBenchCouplingHelp;
      return 0;
    } else if (a == "--steps") {
      const std::string* v = next();
      if (!v || v->empty() || v->size() > 9 ||
          v->find_first_not_of("0123456789") != std::string::npos || std::stoi(*v) < 1) {
        std::cerr << "error: --steps needs a positive whole number\n\n" << kBenchCouplingHelp;
        return 1;
      }
      steps = std::stoi(*v);
    } else if (a == "--sweep") {
      const std::string* v = next();
      try {
        if (!v) throw StudyError("--sweep needs KEY=v1,v2,...");
        sweep = parse_vary(*v);
      } catch (const StudyError& e) {
        std::cerr << "error: " << e.what() << "\n\n" << kBenchCouplingHelp;
        return 1;
      }
    } else if (a == "--set" || a == "-s") {
      const std::string* v = next();
      if (!v) {
        std::cerr << "error: --set needs KEY=VALUE\n";
        return 1;
      }
      sets.push_back(*v);
    } else if (a == "--only") {
      const std::string* v = next();
      if (!v) {
        std::cerr << "error: --only needs a list of variant names\n";
        return 1;
      }
      only = *v;
    } else if (a == "--out" || a == "--output" || a == "-o") {
      const std::string* v = next();
      if (!v) {
        std::cerr << "error: --out needs a folder\n";
        return 1;
      }
      out_dir = *v;
    } else if (a == "--runs") {
      const std::string* v = next();
      if (!v) {
        std::cerr << "error: --runs needs a folder\n";
        return 1;
      }
      runs_dir = *v;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "error: unknown option '" << a << "' for 'fsci bench coupling'\n\n"
                << kBenchCouplingHelp;
      return 1;
    } else if (scene.empty()) {
      scene = a;
    } else {
      std::cerr << "error: more than one scene file given\n";
      return 1;
    }
  }
  if (scene.empty()) {
    std::cerr << "error: no scene file given\n\n" << kBenchCouplingHelp;
    return 1;
  }
  // The scene must be valid and coupled before anything runs.
  std::string name;
  try {
    core::Config cfg = core::Config::load(scene, sets);
    const core::ConfigNode root = cfg.root();
    name = root.get_string("scene");
    if (!root.has("coupling")) {
      std::cerr << scene
                << ": the scene has no 'coupling' section; 'fsci bench coupling' "
                   "compares coupling algorithms\n";
      return 1;
    }
  } catch (const core::InputError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  if (runs_dir.empty()) runs_dir = (fs::path("out") / "bench" / name).string();
  // The study: the algorithms (those of --only), for each value of the --sweep key.
  StudyKey algorithms = algorithm_key();
  if (!only.empty()) {
    const auto only_list = split_top_level(only, ',');
    std::erase_if(algorithms.values, [&](const StudyValue& v) {
      return std::find(only_list.begin(), only_list.end(), v.label) == only_list.end();
    });
  }
  if (algorithms.values.empty()) {
    std::cerr << "error: --only names no known variant\n";
    return 1;
  }
  std::vector<StudyKey> keys = {algorithms};
  if (sweep) keys.insert(keys.begin(), *sweep);
  std::vector<StudyPoint> points = combine(keys, false);
  std::vector<BenchVariant> variants;
  for (auto& p : points) {
    // Named as before the study machinery: algorithm[@sweep value].
    p.variant.name = sweep ? p.labels[1] + "@" + p.labels[0] : p.labels[0];
    variants.push_back(p.variant);
  }

  BenchTable table;
  table.title =
      "Coupling algorithms on " + name + (steps > 0 ? fmt::format(" ({} steps)", steps) : "");
  table.header = {"algorithm",
                  "status",
                  "steps",
                  "iterations/step",
                  "max",
                  "field solves/step",
                  "wall time [s]",
                  "time / monolithic",
                  "final-state difference",
                  "note"};
  if (sweep) table.header.insert(table.header.begin(), sweep->name);
  std::vector<std::string> plot_args = {"--out",
                                        (fs::path(out_dir) / ("coupling-" + name)).string()};
  const auto runs = run_variants(scene, variants, runs_dir, {sets, steps, 1, true});
  const size_t per_group = algorithms.values.size();
  for (size_t g = 0; g * per_group < runs.size(); ++g) {
    // The monolithic run of this sweep value is the baseline of its group.
    const BenchRun* mono = nullptr;
    for (size_t k = g * per_group; k < (g + 1) * per_group; ++k)
      if (points[k].labels.back() == "monolithic" && runs[k].ok()) mono = &runs[k];
    const double mono_time = mono ? column_sum(mono->monitor, "wall_time") : NAN;
    for (size_t k = g * per_group; k < (g + 1) * per_group; ++k) {
      const auto& r = runs[k];
      const auto& m = r.monitor;
      const size_t n = m.rows.size();
      const double its = n ? column_sum(m, "coupling_iterations") / n : NAN;
      const double solves = n ? column_sum(m, "field_solves") / n : NAN;
      const double wt = column_sum(m, "wall_time");
      std::string diff = "-";
      if (mono && r.ok() && &r != mono && n && !mono->monitor.rows.empty()) {
        double worst = 0;
        std::string which;
        for (const auto& c : m.header) {
          if (!is_state_column(c)) continue;
          const int j = mono->monitor.column(c);
          if (j < 0) continue;
          const double a = m.rows.back()[m.column(c)], b = mono->monitor.rows.back()[j];
          const double d = std::abs(a - b) / std::max(std::abs(b), 1e-300);
          if (std::isfinite(d) && d >= worst) worst = d, which = c;
        }
        diff = which.empty() ? "-" : fmt::format("{:.1e} ({})", worst, which);
      }
      std::vector<std::string> row = {points[k].labels.back(),
                                      r.ok() ? "ok" : fmt::format("failed ({})", r.exit_code),
                                      std::to_string(n),
                                      num(its, "{:.2f}"),
                                      num(column_max(m, "coupling_iterations"), "{:.0f}"),
                                      num(solves, "{:.2f}"),
                                      num(wt, "{:.3g}"),
                                      mono && r.ok() ? num(wt / mono_time, "{:.2f}") : "-",
                                      diff,
                                      r.reason};
      if (sweep) row.insert(row.begin(), points[k].labels[0]);
      table.rows.push_back(row);
      plot_args.push_back("--run");
      plot_args.push_back(r.variant.name + "=" + r.dir);
    }
  }
  table.notes = {
      "iterations: coupling iterations per time step (monolithic: Newton iterations of "
      "the coupled system)",
      "field solves: calls of a field solver per step (Dirichlet-Neumann: fluid + "
      "structure solves; monolithic: coupled linear solves)",
      "wall time: the time steps of the run (monitor column wall_time), ratio to the "
      "monolithic run with the same settings",
      "final-state difference: the largest relative difference of the last step's "
      "monitor values from the monolithic run (and which column)"};
  if (sweep) {
    plot_args.push_back("--sweep");
    plot_args.push_back(sweep->name);
  }
  print_table(std::cout, table);
  const fs::path base = fs::path(out_dir) / ("coupling-" + name);
  write_csv(base.string() + ".csv", table);
  write_markdown(base.string() + ".md", table);
  std::cout << "\nwritten: " << base.string() << ".csv, .md\n";
  if (run_plot_script("plot_coupling_bench.py", plot_args))
    std::cout << "plots: " << base.string() << "-residuals.png, -iterations.png"
              << (sweep ? ", -sweep.png" : "") << "\n";
  return 0;
}

}  // namespace fsci::app
