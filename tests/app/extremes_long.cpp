// The extremes table (issue 12): every case of the structure's and the fluid's extremes with its
// result, the value it must have and how it ended, written to bench/results/extremes.md. The
// fast cases with their assertions are in tests/structure/verification/extremes_test.cpp and
// tests/fluid/verification/test_extremes.cpp; here each case only must end cleanly: converged
// and finite, or stopped with a message — never a NaN, a hang or a crash.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "fluid/verification/Poiseuille.hpp"
#include "spdlog/fmt/fmt.h"
#include "structure/verification/Extremes.hpp"
#include "support/RunApp.hpp"

namespace {

using namespace fsci::structure::extremes;
using fsci::structure::Technology;

struct Row {
  std::string group, parameter, element, result, expected, deviation, iterations, outcome;
};

std::string pct(double v, double ref) {
  return fmt::format("{:+.2f} %", 100 * (v - ref) / ref);
}

Row structure_row(const std::string& group, const std::string& parameter,
                  const std::string& element, const Outcome& o, double expected,
                  const std::string& expected_text) {
  Row r{group, parameter, element, "", expected_text, "", std::to_string(o.iterations), ""};
  EXPECT_TRUE(o.converged || !o.failure.empty()) << group << " " << parameter;
  if (!std::isfinite(expected)) r.expected = "— (the reference stopped)";
  if (!o.converged) {
    r.result = "—";
    r.outcome = "stopped: " + o.failure;
    return r;
  }
  EXPECT_TRUE(std::isfinite(o.value)) << group << " " << parameter;
  r.result = fmt::format("{:.6g}", o.value);
  r.deviation = std::isfinite(expected) ? pct(o.value, expected) : "";
  r.outcome = "converged";
  return r;
}

}  // namespace

TEST(ExtremesTable, WritesBenchResultsExtremesMd) {
  std::vector<Row> rows;
  const auto t0 = std::chrono::steady_clock::now();

  // Poisson ratio: Cook's membrane 16 x 16, quad9 is the reference at each ratio.
  for (double nu : {0.0, 0.3, 0.45, 0.49, 0.499, 0.4999}) {
    const std::string p = fmt::format("ν = {}", nu);
    const Outcome ref = cook(CellType::quad9, 16, Technology::standard, nu);
    rows.push_back(
        structure_row("Poisson ratio (Cook's 16×16)", p, "quad9", ref, ref.value, "reference"));
    const Outcome q4 = cook(CellType::quad4, 16, Technology::standard, nu);
    Row r = structure_row("Poisson ratio (Cook's 16×16)", p, "quad4", q4, ref.value,
                          fmt::format("{:.6g} (quad9)", ref.value));
    if (nu >= 0.49) r.outcome += "; locks — the run warns: use technology: fbar or quadratic cells";
    rows.push_back(r);
    rows.push_back(structure_row("Poisson ratio (Cook's 16×16)", p, "quad4 F-bar",
                                 cook(CellType::quad4, 16, Technology::fbar, nu), ref.value,
                                 fmt::format("{:.6g} (quad9)", ref.value)));
  }
  // Young's modulus over six orders, the load scaled alike.
  const Outcome e1 = cook(CellType::quad9, 8, Technology::standard, 0.3);
  for (double s : {1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3})
    rows.push_back(structure_row("Young's modulus, load ∝ E (Cook's 8×8)",
                                 fmt::format("E = {:g} × 1.0985", s), "quad9",
                                 cook(CellType::quad9, 8, Technology::standard, 0.3, 1.0985 * s),
                                 e1.value, fmt::format("{:.6g} (E × 1)", e1.value)));
  // Aspect ratio: a 20 × 1 linear cantilever, Timoshenko's beam.
  const double beam = timoshenko_tip(20, 1, 1e5, 0.3, 10);
  for (auto [nx, ny] : {std::pair{80, 4}, std::pair{40, 8}, std::pair{16, 20}, std::pair{8, 40}}) {
    Outcome o = slender_cantilever(20, nx, ny);
    o.value = -o.value;
    rows.push_back(structure_row("cell aspect ratio (cantilever 20×1)",
                                 fmt::format("{:g} ({}×{})", (20.0 / nx) / (1.0 / ny), nx, ny),
                                 "quad9", o, beam, fmt::format("{:.6g} (Timoshenko)", beam)));
  }
  // Distorted cells.
  const Outcome regular = cook(CellType::quad9, 8, Technology::standard, 0.3);
  for (double d : {0.1, 0.2, 0.3, 0.4})
    rows.push_back(structure_row("distorted cells (Cook's 8×8)",
                                 fmt::format("vertices moved ≤ {:g} h", d), "quad9",
                                 cook(CellType::quad9, 8, Technology::standard, 0.3, 1.0985, d),
                                 regular.value, fmt::format("{:.6g} (regular)", regular.value)));
  // Time step against the P-wave transit time of a cell.
  for (double f : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1})
    rows.push_back(structure_row("dt / (h/c) (sudden load, 3 steps)", fmt::format("{:g}", f),
                                 "quad9 gen.-α", sudden_load(f), 1.0, "1 (u = a0 t²/2)"));
  // Reynolds number: Poiseuille flow, exact for Q2 velocities.
  for (const std::string tech : {"taylor-hood", "stabilized"})
    for (double re : {1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3}) {
      const auto r = fsci::fluid::extremes::poiseuille_solve(re, tech);
      Row row{"Reynolds number (Poiseuille, 4×3)",
              fmt::format("Re = {:g}", re),
              "quad9 " + tech,
              r.converged ? fmt::format("max error: u {:.1e}, p/p(0) {:.1e}", r.u_error, r.p_error)
                          : "—",
              "exact",
              "",
              std::to_string(r.iterations),
              r.converged ? "converged" : "stopped"};
      EXPECT_TRUE(r.converged) << tech << " Re " << re;
      rows.push_back(row);
    }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::ostringstream md;
  md << "# Stability at the extremes\n\n"
     << "Written by `tests/app/extremes_long.cpp` (`ctest --test-dir build/ci -L long -R "
        "ExtremesTable`); the fast cases are asserted in the default suite "
        "(`tests/structure/verification/extremes_test.cpp`, "
        "`tests/fluid/verification/test_extremes.cpp`). Every case must converge to the value "
        "in the *expected* column or stop with a message; none may give a NaN, hang or crash. "
        "Iterations: Newton iterations summed over the steps.\n\n"
     << "| group | parameter | element | result | expected | deviation | iterations | outcome "
        "|\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    md << "| " << r.group << " | " << r.parameter << " | " << r.element << " | " << r.result
       << " | " << r.expected << " | " << r.deviation << " | " << r.iterations << " | " << r.outcome
       << " |\n";
  md << fmt::format("\nAll {} cases in {:.0f} s.\n", rows.size(), seconds);
  std::ofstream(std::string(FSCI_SOURCE_DIR) + "/bench/results/extremes.md") << md.str();
  std::printf("%s", md.str().c_str());
}
