// A failed step says what to try (issue 12): Cook's membrane at nu = 0.4999 with quad9 cells in
// 10 load steps inverts a cell in Newton's first step (exit 2); the message names the cause and
// the remedies, and the first remedy (time.adapt: true) runs it to the end, to the tip deflection
// of the locking-free F-bar quad4 within 2 %.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/CsvMonitor.hpp"
#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using ::testing::HasSubstr;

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
