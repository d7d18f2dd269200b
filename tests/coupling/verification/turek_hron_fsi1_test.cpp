// Turek-Hron FSI1 (steady, Re = 20) with the shipped scene configs/turek-hron-fsi1.yaml on the
// level-0 meshes: the displacement of the flag's tip A and the drag and lift on cylinder +
// flag within 2 % of Turek & Hron (2006), with Dirichlet-Neumann + Aitken and Dirichlet-Neumann
// + IQN-ILS, both at the same state within the coupling tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

using fsci::test::run_app;
using fsci::test::scratch_dir;

namespace {

// Turek & Hron (2006), FSI1, finest level (reference/turek-hron-fsi.md): tip displacement in
// m, forces in N/m.
constexpr double kUxA = 0.0227e-3, kUyA = 0.8209e-3, kDrag = 14.295, kLift = 0.7638;

struct Result {
  double ux, uy, drag, lift;
  int iterations;
};

Result run(const std::string& name, const std::string& sets) {
  const auto dir = scratch_dir("fsi1_" + name);
  const std::string scene = std::string(FSCI_SOURCE_DIR) + "/configs/turek-hron-fsi1.yaml";
  const auto r = run_app("run '" + scene + "' -q -o out --set output.fields=false " + sets, dir);
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  const auto t = fsci::core::read_csv((dir / "out" / "monitor.csv").string());
  EXPECT_EQ(t.rows.size(), 1u);
  if (t.rows.empty()) return {};
  const auto& row = t.rows.back();
  return {row[t.column("ux_A")], row[t.column("uy_A")], row[t.column("drag")],
          row[t.column("lift")], static_cast<int>(row[t.column("coupling_iterations")])};
}

void expect_reference(const Result& r, const std::string& name) {
  EXPECT_NEAR(r.ux, kUxA, 0.02 * kUxA) << name;
  EXPECT_NEAR(r.uy, kUyA, 0.02 * kUyA) << name;
  EXPECT_NEAR(r.drag, kDrag, 0.02 * kDrag) << name;
  EXPECT_NEAR(r.lift, kLift, 0.02 * kLift) << name;
}

}  // namespace

TEST(TurekHronFsi1, DirichletNeumannWithinTwoPercent) {
  const Result aitken = run("aitken", "--set coupling.acceleration=aitken");
  const Result iqn = run("iqn", "--set coupling.acceleration=iqn-ils");
  expect_reference(aitken, "aitken");
  expect_reference(iqn, "iqn-ils");
  // The same state within the coupling tolerance (1e-6 relative on the interface).
  EXPECT_NEAR(iqn.uy, aitken.uy, 1e-5 * kUyA);
  EXPECT_NEAR(iqn.ux, aitken.ux, 1e-4 * kUxA);
  EXPECT_NEAR(iqn.drag, aitken.drag, 1e-5 * kDrag);
  EXPECT_NEAR(iqn.lift, aitken.lift, 1e-4 * kLift);
  // Measured: 8 (Aitken) and 5 (IQN-ILS) coupling iterations.
  EXPECT_LE(aitken.iterations, 10);
  EXPECT_LE(iqn.iterations, 7);
}
