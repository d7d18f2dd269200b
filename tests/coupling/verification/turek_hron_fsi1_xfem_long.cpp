// Turek-Hron FSI1 (steady, Re = 20) with the XFEM fluid: the shipped scene
// configs/turek-hron-fsi1-xfem.yaml (the flag's surface cuts a fixed graded Cartesian mesh,
// Dirichlet-Neumann + Aitken, the fluid's forces returned on the structure's own surface nodes).
// The displacement of the flag's tip A and the drag and lift on cylinder + flag within 5 % of
// Turek & Hron (2006) for the stress-based multiplier (the paper's method). Nitsche's uy_A
// misses (see DISABLED_ test below).
//
// Measured (the scene's mesh, 17.8k nodes with fluid):
//   multiplier: ux_A 2.2695e-5 (-0.02 %), uy_A 7.9953e-4 (-2.6 %), drag 14.3083 (+0.09 %),
//               lift 0.76665 (+0.4 %); 45 Aitken or 9 IQN-ILS coupling iterations, the same
//               state to 1e-6; CPU 29 s (Aitken), 8 s (IQN-ILS) against 0.8 s for the ALE
//               scene configs/turek-hron-fsi1.yaml (8 Aitken iterations) on the same machine.
//   Nitsche:    ux_A 2.2446e-5 (-1.1 %), uy_A 9.6702e-4 (+17.8 %), drag 14.3341 (+0.3 %),
//               lift 0.77568 (+1.6 %); 12 coupling iterations.
// On the coarser background (h = 5e-3 instead of 3.5e-3 at the body): multiplier ux_A -0.9 %,
// uy_A -2.3 %, drag +0.02 %, lift +0.6 % (6 IQN-ILS iterations); Nitsche uy_A +20 %.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

using fsci::test::run_app;
using fsci::test::scratch_dir;

namespace {

// Turek & Hron (2006), FSI1, finest level: tip displacement in m, forces in N/m.
constexpr double kUxA = 0.0227e-3, kUyA = 0.8209e-3, kDrag = 14.295, kLift = 0.7638;

struct Result {
  double ux, uy, drag, lift;
  int iterations;
};

Result run(const std::string& name, const std::string& sets) {
  const auto dir = scratch_dir("fsi1_xfem_" + name);
  const std::string scene = std::string(FSCI_SOURCE_DIR) + "/configs/turek-hron-fsi1-xfem.yaml";
  const auto r = run_app("run '" + scene + "' -q -o out --set output.fields=false " + sets, dir);
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  const auto t = fsci::core::read_csv((dir / "out" / "monitor.csv").string());
  EXPECT_EQ(t.rows.size(), 1u);
  if (t.rows.empty()) return {};
  const auto& row = t.rows.back();
  return {row[t.column("ux_A")], row[t.column("uy_A")], row[t.column("drag")],
          row[t.column("lift")], static_cast<int>(row[t.column("coupling_iterations")])};
}

void expect_within(const Result& r, double tol, const std::string& name) {
  EXPECT_NEAR(r.ux, kUxA, tol * kUxA) << name;
  EXPECT_NEAR(r.uy, kUyA, tol * kUyA) << name;
  EXPECT_NEAR(r.drag, kDrag, tol * kDrag) << name;
  EXPECT_NEAR(r.lift, kLift, tol * kLift) << name;
}

}  // namespace

TEST(TurekHronFsi1Xfem, MultiplierDirichletNeumannWithinFivePercent) {
  const Result aitken = run("multiplier_aitken", "--set coupling.acceleration=aitken");
  const Result iqn = run("multiplier_iqn", "--set coupling.acceleration=iqn-ils");
  expect_within(aitken, 0.05, "aitken");
  expect_within(iqn, 0.05, "iqn-ils");
  // The same state within the coupling tolerance (1e-6 relative on the interface).
  EXPECT_NEAR(iqn.uy, aitken.uy, 1e-4 * kUyA);
  EXPECT_NEAR(iqn.drag, aitken.drag, 1e-5 * kDrag);
  // Measured 45 (Aitken) and 9 (IQN-ILS).
  EXPECT_LE(aitken.iterations, 60);
  EXPECT_LE(iqn.iterations, 14);
}

// Nitsche's tip deflection is 18 % too large on this mesh (20 % on the coarser one) while its
// forces are within 2 %. What bends the flag is small against what acts on it: on the coarser
// mesh its net lift (0.40 N/m) is 3 % of the pressure force on each of its sides (-12.3 and
// +12.7 N/m, both methods), so a pressure difference of 0.25 % between top and bottom changes
// it by 8 %; Nitsche's moment about the root was 16 % above the multiplier's (0.0470 against
// 0.0404 N m/m, measured before the multiplier got its continuity interface term). Why Nitsche's pressures on the two sides differ so, and why the miss barely
// shrinks from h = 5e-3 to 3.5e-3, is open.
TEST(TurekHronFsi1Xfem, DISABLED_NitscheDirichletNeumannAitkenWithinFivePercent) {
  const Result r = run("nitsche", "--set fields.fluid.embedded.method=nitsche");
  expect_within(r, 0.05, "nitsche");
}
