// A failed step, or a set-up that would mislead, says what to try (issue 12). Cook's membrane at
// nu = 0.4999 with quad9 cells in 10 load steps inverts a cell in Newton's first step (exit 2);
// the message names the cause and the remedies, and the first remedy (time.adapt: true) runs it
// to the end, to the tip deflection of the locking-free F-bar quad4 within 2 %. Long, thin linear
// cells warn of shear locking; a stationary flow at Re = 1000 names the continuation.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(Remedy, AFailedStepNamesTheCauseAndTheRemedyThatWorks) {
  const fs::path dir = scratch_dir("remedy");
  const std::string cook =
      "run '" + std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml' -q";
  const std::string set =
      " --set fields.structure.bodies[0].material.poisson_ratio=0.4999 --set output.fields=false";
  auto r = run_app(cook + " -o failed" + set, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("element inverted"));
  EXPECT_THAT(r.err, HasSubstr("remedy: retry a failed step with a smaller dt: time.adapt: true"));
  EXPECT_THAT(r.err, HasSubstr("a cell inverted: smaller load steps"));

  r = run_app(cook + " -o adapted --set time.adapt=true" + set, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_app(cook + " -o fbar --set time.adapt=true" + set +
                  " --set fields.structure.bodies[0].mesh.element=quad4"
                  " --set fields.structure.bodies[0].technology=fbar",
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double q9 =
      fsci::core::read_csv((dir / "adapted" / "monitor.csv").string()).values("uy_tip").back();
  const double q4f =
      fsci::core::read_csv((dir / "fbar" / "monitor.csv").string()).values("uy_tip").back();
  std::printf("nu = 0.4999: quad9 16x16 %.5f, quad4 F-bar 16x16 %.5f\n", q9, q4f);
  EXPECT_NEAR(q9, q4f, 0.02 * q4f);
}

// Linear cells much longer than thick lock in bending (tests/structure/verification/
// extremes_test.cpp: a hex8 cantilever with cells of aspect ratio 100 deflects 76 % too little):
// the set-up says so with the remedy; cubes and quadratic cells do not warn.
TEST(Remedy, LongThinLinearCellsWarnOfShearLocking) {
  const fs::path dir = scratch_dir("remedy_aspect");
  const std::string beam = "check '" + std::string(FSCI_SOURCE_DIR) + "/configs/beam-3d.yaml'";
  auto r = run_app(beam, dir);  // 20 x 2 x 2 cells on 10 x 1 x 1: cubes
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("shear locking")));
  const std::string flat = " --set 'fields.structure.bodies[0].mesh.cells=[4, 25, 2]'";
  r = run_app(beam + flat, dir);  // cells 2.5 x 0.04 x 0.5
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.structure.bodies[0]: cells of aspect ratio up to 62.5"));
  EXPECT_THAT(r.err, HasSubstr("shear locking, with or without F-bar"));
  EXPECT_THAT(r.err, HasSubstr("use quadratic cells (quad9, hex27, tri6, tet10)"));
  r = run_app(beam + flat +
                  " --set fields.structure.bodies[0].mesh.element=hex27"
                  " --set fields.structure.bodies[0].technology=standard",
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("shear locking")));
}

// The lid-driven cavity at Re = 1000 solved at once: Newton from the Stokes solution diverges
// (exit 2) and the failure names the continuation; the continuation it names (the lid speed
// times t over 2 steps) converges (tests/fluid/verification/test_extremes.cpp compares it with
// Ghia et al.).
TEST(Remedy, AStationaryFlowAtHighReynoldsNumberNamesTheContinuation) {
  const fs::path dir = scratch_dir("remedy_cavity");
  const std::string cavity = "run '" + std::string(FSCI_SOURCE_DIR) +
                             "/configs/cavity-re100.yaml' -q --set fields.fluid.viscosity=1e-3"
                             " --set output.fields=false";
  auto r = run_app(cavity + " -o at_once", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("a stationary solve at Re = U L / nu = 1e+03"));
  EXPECT_THAT(r.err, HasSubstr("continue in the driving data (scale the prescribed velocity by t"));
  r = run_app(cavity + " -o continued --set 'fields.fluid.dirichlet[0].velocity=[t, 0]'" +
                  " --set time.steps=2",
              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto u = fsci::core::read_csv((dir / "continued" / "monitor.csv").string());
  EXPECT_EQ(u.values("u_center").size(), 2u);
}
