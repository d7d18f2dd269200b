#include "app/bench/AccuracyBench.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/bench/BenchRunner.hpp"
#include "app/bench/StudyAnalysis.hpp"
#include "app/bench/StudyPlan.hpp"
#include "core/config/Config.hpp"
#include "core/log/Log.hpp"
#include "coupling/Scene.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::app {

namespace fs = std::filesystem;

const char* const kBenchAccuracyHelp =
    "usage: fsci bench accuracy SCENE.yaml --vary KEY=V1,V2,... [options]\n"
    "\n"
    "Runs the scene for every combination of the varied config keys and prints one table:\n"
    "per run the choices, the cost (wall time, DOFs, Newton and coupling iterations, peak\n"
    "memory) and the error of each monitored quantity (the last step's monitor values)\n"
    "against its reference: a --reference value, else the scene's `reference:` block, else\n"
    "the finest run (most DOFs, then most steps); the table says which. Along a mesh key\n"
    "(level, cells, refine, cells_per_quarter, radial_cells, ...) or a time key (time.dt,\n"
    "time.steps) it gives the observed order of each quantity and the Richardson value; the\n"
    "runs on the Pareto front of error against cost are marked. Every run is a child process\n"
    "(`fsci run -q` with output.fields=false), one at a time: a run that fails or crashes is a\n"
    "row with its reason, the others complete. Every run's config is validated first: bad\n"
    "input exits 1 before anything runs. Writes DIR/accuracy-<scene>.csv, .md and .png (error\n"
    "against cost, log-log; python3 with matplotlib: scripts/plot_accuracy_bench.py).\n"
    "\n"
    "options:\n"
    "  --vary KEY=V1,V2,..    a config key (dotted path as for --set) and its values; repeat\n"
    "                         for more keys (their product is run). KEY1+KEY2=a1+b1,a2+b2\n"
    "                         varies two keys together; [..] and quotes keep commas in a value\n"
    "  --zip                  pair the keys' i-th values instead of their product\n"
    "  --reference COL=VALUE  the reference value of a monitor column (repeatable)\n"
    "  --target COL=TOL       recommend the cheapest run with |relative error| <= TOL\n"
    "  --columns C1,C2,..     the monitor columns to evaluate (default: all quantities)\n"
    "  --cost wall|dofs       what cheapest and the Pareto front minimize (default wall)\n"
    "  --repeat N             run each combination N times, keep the fastest (default 1)\n"
    "  --steps N              stop each run after N time steps\n"
    "  --set KEY=VALUE        override for every run (repeatable)\n"
    "  -o, --output DIR       where the table and plot go (default bench/results)\n"
    "  --runs DIR             where the runs' folders go (default out/bench/accuracy-<scene>)\n"
    "  --name NAME            file names DIR/NAME.csv, .md, .png (default accuracy-<scene>)\n";

namespace {

struct Options {
  std::string scene, out_dir = "bench/results", runs_dir, name, cost = "wall";
  std::vector<StudyKey> keys;
  bool zip = false;
  std::vector<std::pair<std::string, double>> references, targets;
  std::vector<std::string> sets, columns;
  int repeat = 1, steps = 0;
};

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

bool parse_count(const std::string& s, int& v) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  v = std::stoi(s);
  return v >= 1;
}

std::pair<std::string, double> column_value(const std::string& opt, const std::string& arg) {
  const auto eq = arg.find('=');
  double v = 0;
  if (eq == std::string::npos || eq == 0 || !parse_double(arg.substr(eq + 1), v))
    throw StudyError(opt + " needs COLUMN=NUMBER (got '" + arg + "')");
  return {arg.substr(0, eq), v};
}

// Throws StudyError for bad options; false when the help was asked for.
bool parse_options(const std::vector<std::string>& args, Options& o) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw StudyError(a + " needs a value");
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      return false;
    } else if (a == "--vary") {
      o.keys.push_back(parse_vary(next()));
    } else if (a == "--zip") {
      o.zip = true;
    } else if (a == "--reference") {
      o.references.push_back(column_value(a, next()));
    } else if (a == "--target") {
      o.targets.push_back(column_value(a, next()));
      if (!(o.targets.back().second > 0)) throw StudyError("--target needs a tolerance > 0");
    } else if (a == "--columns") {
      o.columns = split_top_level(next(), ',');
    } else if (a == "--cost") {
      o.cost = next();
      if (o.cost != "wall" && o.cost != "dofs")
        throw StudyError("--cost is wall or dofs (got '" + o.cost + "')");
    } else if (a == "--repeat") {
      if (!parse_count(next(), o.repeat))
        throw StudyError("--repeat needs a positive whole number");
    } else if (a == "--steps") {
      if (!parse_count(next(), o.steps)) throw StudyError("--steps needs a positive whole number");
    } else if (a == "--set" || a == "-s") {
      o.sets.push_back(next());
    } else if (a == "-o" || a == "--output" || a == "--out") {
      o.out_dir = next();
    } else if (a == "--runs") {
      o.runs_dir = next();
    } else if (a == "--name") {
      o.name = next();
    } else if (!a.empty() && a[0] == '-') {
      throw StudyError("unknown option '" + a + "' for 'fsci bench accuracy'");
    } else if (o.scene.empty()) {
      o.scene = a;
    } else {
      throw StudyError("more than one scene file given ('" + o.scene + "' and '" + a + "')");
    }
  }
  if (o.scene.empty()) throw StudyError("no scene file given");
  if (o.keys.empty()) throw StudyError("nothing to vary: give --vary KEY=V1,V2,...");
  return true;
}

// Monitor columns that count the solver's effort, not the state.
bool is_bookkeeping(const std::string& c) {
  return c == "iterations" || c == "wall_time" || c == "dofs" || c == "coupling_residual" ||
         c == "field_solves" || (c.size() > 11 && c.ends_with("_iterations"));
}

// How a key's value measures refinement: h = 2^-level, 1/cells (the first entry of a list),
// 1/steps, dt. Of a compound key the first part that refines.
enum class Refine { none, level, inverse, step };

Refine refine_kind(const std::string& key) {
  for (const auto& part : split_top_level(key, '+')) {
    const auto dot = part.rfind('.');
    const std::string last = dot == std::string::npos ? part : part.substr(dot + 1);
    if (part == "time.dt") return Refine::step;
    if (part == "time.steps") return Refine::inverse;
    if (last == "level") return Refine::level;
    for (const char* c : {"cells", "refine", "cells_per_quarter", "radial_cells",
                          "cells_along_side", "cells_through_thickness", "cells_around",
                          "cells_around_tube", "cells_radial", "cells_length"})
      if (last == c) return Refine::inverse;
  }
  return Refine::none;
}

double refine_h(const std::string& key, const std::string& label, Refine kind) {
  // The refining part of a compound value, its first number.
  const auto names = split_top_level(key, '+');
  const auto parts =
      names.size() > 1 ? split_top_level(label, '+') : std::vector<std::string>{label};
  for (size_t j = 0; j < names.size() && j < parts.size(); ++j) {
    if (refine_kind(names[j]) != kind) continue;
    std::string s = parts[j];
    const auto b = s.find_first_of("-+.0123456789");
    if (b == std::string::npos) return 0;
    s = s.substr(b, s.find_first_of(",]} ", b) - b);
    double v = 0;
    if (!parse_double(s, v) || (kind != Refine::level && !(v > 0))) return 0;
    return kind == Refine::level ? std::pow(2.0, -v) : kind == Refine::inverse ? 1 / v : v;
  }
  return 0;
}

// The column name of a varied key: its last path segment (each part of a compound key), or
// the whole path when two keys would share it.
std::vector<std::string> short_names(const std::vector<StudyKey>& keys) {
  std::vector<std::string> out;
  for (const auto& k : keys) {
    std::string s;
    for (const auto& part : split_top_level(k.name, '+')) {
      const auto dot = part.rfind('.');
      s += (s.empty() ? "" : "+") + (dot == std::string::npos ? part : part.substr(dot + 1));
    }
    out.push_back(s);
  }
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = i + 1; j < out.size(); ++j)
      if (out[i] == out[j]) out[i] = keys[i].name, out[j] = keys[j].name;
  return out;
}

std::string num(double v, const char* f) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("-");
}

struct SceneFacts {
  std::string name;
  std::vector<std::string> quantities;  // monitor columns that describe the state
  std::optional<coupling::SceneReference> reference;
};

// Every run's config is valid, and the first run's fields can be built (their monitor columns
// are the study's quantities; the config's reference columns are checked against them).
SceneFacts check_study(const Options& o, const std::vector<StudyPoint>& points) {
  SceneFacts facts;
  for (size_t i = 0; i < points.size(); ++i) {
    std::vector<std::string> sets = o.sets;
    sets.push_back("output.fields=false");
    sets.insert(sets.end(), points[i].variant.overrides.begin(), points[i].variant.overrides.end());
    try {
      const core::Config cfg = core::Config::load(o.scene, sets);
      const coupling::Scene scene = coupling::build_scene(cfg, i == 0);
      if (i == 0) {
        facts.name = scene.name;
        facts.reference = scene.reference;
        for (const auto& c : coupling::monitor_columns(scene))
          if (!is_bookkeeping(c)) facts.quantities.push_back(c);
      }
    } catch (const core::InputError& e) {
      throw StudyError("the run " + points[i].variant.name + " is not valid:\n" + e.what());
    }
  }
  auto known = [&](const std::string& opt, const std::string& c) {
    for (const auto& q : facts.quantities)
      if (q == c) return;
    std::string list;
    for (const auto& q : facts.quantities) list += (list.empty() ? "" : ", ") + q;
    throw StudyError(opt + " " + c + ": the scene monitors no quantity '" + c +
                     "'; its quantities: " + (list.empty() ? "none" : list));
  };
  for (const auto& [c, v] : o.references) known("--reference", c);
  for (const auto& [c, v] : o.targets) known("--target", c);
  for (const auto& c : o.columns) known("--columns", c);
  return facts;
}

}  // namespace

int bench_accuracy(const std::vector<std::string>& args) {
  Options o;
  std::vector<StudyPoint> points;
  std::vector<std::string> names;  // of the varied keys, as the table shows them
  SceneFacts facts;
  core::configure_logging(core::ConsoleLevel::quiet);
  try {
    if (!parse_options(args, o)) {
      std::cout << kBenchAccuracyHelp;
      return 0;
    }
    points = combine(o.keys, o.zip);
    names = short_names(o.keys);
    for (auto& p : points) {
      p.variant.name.clear();
      for (size_t j = 0; j < names.size(); ++j)
        p.variant.name += (j ? "," : "") + names[j] + "=" + p.labels[j];
    }
    facts = check_study(o, points);
  } catch (const StudyError& e) {
    std::cerr << "error: " << e.what() << "\n";
    if (std::string(e.what()).find("is not valid") == std::string::npos)
      std::cerr << "\n" << kBenchAccuracyHelp;
    return 1;
  }
  const std::vector<std::string> quantities = o.columns.empty() ? facts.quantities : o.columns;
  const std::string base_name = o.name.empty() ? "accuracy-" + facts.name : o.name;
  if (o.runs_dir.empty()) o.runs_dir = (fs::path("out") / "bench" / base_name).string();

  // The refinement key: the first varied key that is a mesh size or a time step.
  int refine = -1;
  Refine kind = Refine::none;
  for (size_t j = 0; j < o.keys.size() && refine < 0; ++j)
    if ((kind = refine_kind(o.keys[j].name)) != Refine::none) refine = static_cast<int>(j);

  std::vector<BenchVariant> variants;
  for (size_t i = 0; i < points.size(); ++i) {
    variants.push_back(points[i].variant);
    variants.back().dir = fmt::format("run{:02d}", i + 1);
  }
  BenchRunOptions ro{o.sets, o.steps, o.repeat, true};
  ro.common.push_back("output.fields=false");  // the study measures the solve, not the disk
  const std::vector<BenchRun> runs = run_variants(o.scene, variants, o.runs_dir, ro);

  std::vector<StudyRow> rows(runs.size());
  bool coupled = false;
  for (size_t i = 0; i < runs.size(); ++i) {
    const BenchRun& r = runs[i];
    StudyRow& s = rows[i];
    s.ok = r.ok() && !r.monitor.rows.empty();
    s.index = points[i].index;
    s.dofs = column_last(r.monitor, "dofs");
    s.steps = static_cast<double>(r.monitor.rows.size());
    s.cost = o.cost == "dofs" ? s.dofs : r.process_seconds;
    if (refine >= 0) s.h = refine_h(o.keys[refine].name, points[i].labels[refine], kind);
    for (const auto& q : quantities) s.q.push_back(column_last(r.monitor, q));
    coupled = coupled || r.monitor.column("coupling_iterations") >= 0;
  }
  const int finest = finest_run(rows);

  // Each quantity's reference: the command line, the config's block, or the finest run.
  std::vector<QuantityStudy> studies;
  std::vector<std::string> notes;
  for (size_t k = 0; k < quantities.size(); ++k) {
    const std::string& q = quantities[k];
    double ref = NAN;
    bool exact = true;
    std::string said;
    for (const auto& [c, v] : o.references)
      if (c == q) ref = v, said = fmt::format("{:.12g} (command line)", v);
    const coupling::ReferenceValue* cv = facts.reference ? facts.reference->find(q) : nullptr;
    if (said.empty() && cv)
      ref = cv->value,
      said = fmt::format("{:.12g} (the scene's reference: block; {})", cv->value, cv->source);
    if (said.empty()) {
      exact = false;
      if (finest >= 0) {
        ref = rows[finest].q[k];
        said = fmt::format(
            "{:.12g}, the finest run #{} (most DOFs, then most steps); its own "
            "error is 0 and it is left off the Pareto front",
            ref, finest + 1);
      } else {
        said = "none (no run completed)";
      }
    }
    notes.push_back("reference for " + q + ": " + said);
    studies.push_back(analyse_quantity(rows, static_cast<int>(k), ref, exact, refine, finest));
  }

  BenchTable t;
  t.title = "Accuracy and cost on " + facts.name;
  t.header = {"run"};
  for (const auto& n : names) t.header.push_back(n);
  for (const char* h : {"status", "dofs", "wall [s]", "newton"}) t.header.push_back(h);
  if (coupled) t.header.push_back("coupling");
  t.header.push_back("memory [MB]");
  for (const auto& q : quantities) {
    t.header.push_back(q);
    t.header.push_back("err(" + q + ")");
    if (refine >= 0) {
      t.header.push_back("order(" + q + ")");
      t.header.push_back("richardson(" + q + ")");
    }
  }
  t.header.push_back("pareto");
  t.header.push_back("reason");
  for (size_t i = 0; i < runs.size(); ++i) {
    const BenchRun& r = runs[i];
    const auto& m = r.monitor;
    std::vector<std::string> row = {std::to_string(i + 1)};
    for (const auto& l : points[i].labels) row.push_back(l);
    row.push_back(r.ok() ? "ok" : fmt::format("failed ({})", r.exit_code));
    row.push_back(num(rows[i].dofs, "{:.0f}"));
    row.push_back(num(r.process_seconds, "{:.3g}"));
    double newton = 0;
    if (m.column("coupling_iterations") >= 0) {
      for (const auto& c : m.header)
        if (c != "coupling_iterations" && c.ends_with("_iterations")) newton += column_sum(m, c);
    } else {
      newton = column_sum(m, "iterations");
    }
    row.push_back(m.rows.empty() ? "-" : num(newton, "{:.0f}"));
    if (coupled) row.push_back(num(column_sum(m, "coupling_iterations"), "{:.0f}"));
    row.push_back(num(r.peak_memory_mb, "{:.0f}"));
    std::string front;
    for (size_t k = 0; k < quantities.size(); ++k) {
      const QuantityStudy& s = studies[k];
      row.push_back(rows[i].ok ? num(rows[i].q[k], "{:.10g}") : "-");
      row.push_back(static_cast<int>(i) == s.reference_run ? "reference"
                                                           : num(s.error[i], "{:+.3e}"));
      if (refine >= 0) {
        row.push_back(num(s.order[i], "{:.2f}"));
        row.push_back(num(s.richardson[i], "{:.10g}"));
      }
      if (s.pareto[i]) front += (front.empty() ? "" : " ") + quantities[k];
    }
    row.push_back(front.empty() ? "-" : front);
    row.push_back(r.reason);
    t.rows.push_back(row);
  }

  notes.push_back(fmt::format(
      "runs: child processes `fsci run -q` (output.fields=false), one at a time; wall time = the "
      "whole process (set-up, steps, monitor), the minimum over {} repeat(s); memory = the "
      "child's peak resident set; newton = Newton iterations summed over the steps{}",
      o.repeat, coupled ? " (fields' own), coupling = coupling iterations summed" : ""));
  notes.push_back(
      "err = (q - reference) / |reference| of the last step's value (q - reference "
      "when the reference is 0)");
  if (refine >= 0)
    notes.push_back(
        "order, richardson: along " + o.keys[refine].name + " (h = " +
        (kind == Refine::level  ? std::string("2^-level")
         : kind == Refine::step ? "dt"
                                : "1/value") +
        ") between runs that differ only in it: with a given reference p = ln(e_coarse/e_fine) / "
        "ln(h_coarse/h_fine), against the finest run from three successive values (constant "
        "ratio r); richardson = q + (q - q_coarse) / (r^p - 1) with p from the three values "
        "ending at the run (not from the reference)");
  notes.push_back(std::string("pareto: the quantities for which no other run is both at most as "
                              "costly and at most as wrong (cost: ") +
                  (o.cost == "dofs" ? "DOFs" : "wall time") + ")");
  std::string keys_said;
  for (size_t j = 0; j < names.size(); ++j)
    if (names[j] != o.keys[j].name)
      keys_said += (keys_said.empty() ? "" : ", ") + names[j] + " = " + o.keys[j].name;
  if (!keys_said.empty()) notes.insert(notes.begin(), "varied: " + keys_said);
  std::vector<std::string> recommendations;
  for (const auto& [c, tol] : o.targets) {
    size_t k = 0;
    while (k < quantities.size() && quantities[k] != c) ++k;
    if (k == quantities.size()) continue;  // not among --columns: checked above
    const int best = cheapest_meeting(rows, studies[k], tol);
    if (best < 0) {
      recommendations.push_back(fmt::format("target |err({})| <= {:.3g}: no run meets it", c, tol));
      continue;
    }
    recommendations.push_back(fmt::format(
        "target |err({})| <= {:.3g}: run #{} ({}): error {:+.2e}, {:.3g} s, {:.0f} DOFs", c, tol,
        best + 1, points[best].variant.name, studies[k].error[best], runs[best].process_seconds,
        rows[best].dofs));
  }
  t.notes = notes;
  for (const auto& r : recommendations) t.notes.push_back("recommendation: " + r);

  print_table(std::cout, t);
  const fs::path base = fs::path(o.out_dir) / base_name;
  write_csv(base.string() + ".csv", t);
  write_markdown(base.string() + ".md", t);
  std::cout << "\nwritten: " << base.string() << ".csv, .md\n";
  std::vector<std::string> plot = {"--csv",   base.string() + ".csv",
                                   "--out",   base.string() + ".png",
                                   "--cost",  o.cost == "dofs" ? "dofs" : "wall [s]",
                                   "--title", t.title};
  std::string key_list;
  for (const auto& n : names) key_list += (key_list.empty() ? "" : ";") + n;
  plot.insert(plot.end(), {"--keys", key_list});
  if (refine >= 0) plot.insert(plot.end(), {"--refine", names[refine]});
  if (run_plot_script("plot_accuracy_bench.py", plot))
    std::cout << "plot: " << base.string() << ".png\n";
  return 0;
}

}  // namespace fsci::app
