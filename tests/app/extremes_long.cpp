// The extremes table (issue 12): every case of the structure's and the fluid's extremes with its
// result, the value it must have and how it ended, written to bench/results/extremes.md. The
// fast cases with their assertions are in tests/structure/verification/extremes_test.cpp and
// tests/fluid/verification/test_extremes.cpp; here each case only must end cleanly: converged
// and finite, or stopped with a message — never a NaN, a hang or a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <fstream>
#include <sstream>

#include "fluid/verification/GhiaCavity.hpp"
#include "fluid/verification/Poiseuille.hpp"
#include "fluid/verification/TaylorGreen.hpp"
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
  // 3D: a 20 x 1 x 1 linear cantilever (nu = 0), Timoshenko's beam; cubes and cells of aspect
  // ratio 100, hex27 and hex8 (hex8 locks in bending when long and thin: the set-up warns).
  const double beam3 = timoshenko_tip_3d(20, 1, 1e5, 10);
  struct Beam3 {
    std::array<int, 3> n;
    CellType type;
    double distortion;
  };
  for (const Beam3& c :
       {Beam3{{40, 2, 2}, CellType::hex27, 0}, Beam3{{8, 40, 1}, CellType::hex27, 0},
        Beam3{{80, 4, 4}, CellType::hex8, 0}, Beam3{{160, 8, 8}, CellType::hex8, 0},
        Beam3{{8, 40, 1}, CellType::hex8, 0}, Beam3{{20, 2, 2}, CellType::hex27, 0.3},
        Beam3{{40, 4, 4}, CellType::hex27, 0.3}, Beam3{{80, 4, 4}, CellType::hex8, 0.3},
        Beam3{{160, 8, 8}, CellType::hex8, 0.3}}) {
    Outcome o = slender_cantilever_3d(20, c.n, c.type, c.distortion);
    o.value = -o.value;
    const double aspect = std::max({20.0 / c.n[0], 1.0 / c.n[1], 1.0 / c.n[2]}) /
                          std::min({20.0 / c.n[0], 1.0 / c.n[1], 1.0 / c.n[2]});
    Row r = structure_row(c.distortion > 0 ? "distorted cells, 3D (cantilever 20×1×1)"
                                           : "cell aspect ratio, 3D (cantilever 20×1×1)",
                          c.distortion > 0
                              ? fmt::format("vertices moved ≤ {:g} h ({}×{}×{})", c.distortion,
                                            c.n[0], c.n[1], c.n[2])
                              : fmt::format("{:g} ({}×{}×{})", aspect, c.n[0], c.n[1], c.n[2]),
                          std::string(fsci::core::cell_name(c.type)), o, beam3,
                          fmt::format("{:.6g} (Timoshenko)", beam3));
    if (c.type == CellType::hex8 && aspect >= 10)
      r.outcome += "; locks in bending — the set-up warns: use quadratic cells";
    rows.push_back(r);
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
  // Time step against the decay time of the Taylor-Green vortex (Q2/Q1 16 x 16).
  for (const std::string scheme : {"bdf2", "theta 0.5"})
    for (double f : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1}) {
      const int steps = f < 1e-3 ? 3 : 10;
      const auto r = fsci::fluid::extremes::taylor_green(
          f, steps, scheme == "bdf2" ? "{scheme: bdf2}" : "{scheme: theta, theta: 0.5}", 16);
      rows.push_back(Row{
          "dt / τ (Taylor–Green, τ = 1/(2ν), 16×16)", fmt::format("{:g} × {} steps", f, steps),
          "quad9 taylor-hood " + scheme,
          r.converged ? fmt::format("L2 error u {:.1e}, p {:.1e} (relative); decay error {:.1e}",
                                    r.u_error, r.p_error, r.decay_error)
                      : "—",
          "exact (decay e^(−2νt))", "", std::to_string(r.iterations),
          r.converged ? "converged" : "stopped: " + r.failure});
      EXPECT_TRUE(r.converged) << scheme << " " << f;
    }
  // The lid-driven cavity at Re = 1000 against Ghia et al.: at once, and with a continuation in
  // the lid speed (the remedy the failure names).
  std::vector<double> coarse;
  for (auto [cells, steps] :
       {std::pair{32, 1}, std::pair{32, 2}, std::pair{32, 5}, std::pair{64, 2}}) {
    const auto r = fsci::fluid::extremes::cavity_re1000(cells, steps);
    std::string vs;
    if (cells == 32 && r.converged) coarse = r.samples;
    if (cells == 64 && r.converged && coarse.size() == r.samples.size()) {
      double d = 0;
      for (size_t k = 0; k < coarse.size(); ++k)
        d = std::max(d, std::abs(coarse[k] - r.samples[k]));
      vs = fmt::format("; max difference from 32×32 {:.2e}", d);
    }
    rows.push_back(
        Row{"cavity Re = 1000 (Ghia et al. 1982)",
            steps == 1 ? "at once" : fmt::format("lid ramped over {} steps", steps),
            fmt::format("quad9 taylor-hood {}×{}", cells, cells),
            r.converged ? fmt::format("max deviation {:.2e}{}", r.max_deviation, vs) : "—",
            "Ghia's centrelines (5 decimals)", "", std::to_string(r.iterations),
            r.converged ? "converged" : "stopped: " + r.failure});
    EXPECT_TRUE(r.converged || !r.failure.empty());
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
  // A '|' inside a cell (a norm in a failure message) would end it.
  auto cell = [](std::string t) {
    for (size_t i = t.find('|'); i != std::string::npos; i = t.find('|', i + 2))
      t.replace(i, 1, "\\|");
    return t;
  };
  for (auto r : rows) {
    for (std::string* c : {&r.group, &r.parameter, &r.element, &r.result, &r.expected, &r.deviation,
                           &r.iterations, &r.outcome})
      *c = cell(*c);
    md << "| " << r.group << " | " << r.parameter << " | " << r.element << " | " << r.result
       << " | " << r.expected << " | " << r.deviation << " | " << r.iterations << " | " << r.outcome
       << " |\n";
  }
  md << fmt::format("\nAll {} cases in {:.0f} s.\n", rows.size(), seconds);
  std::ofstream(std::string(FSCI_SOURCE_DIR) + "/bench/results/extremes.md") << md.str();
  std::printf("%s", md.str().c_str());
}
