// Input the physics cannot accept is rejected up front, naming the key and the reason (issue 12):
// a Young's modulus of 1e308 (reported as "UMFPACK numeric factorization: singular matrix"), a
// --restart from another scene's checkpoint (exit 2, and config.yaml overwritten), a --restart
// past time.end (said nothing).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::read_text;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using ::testing::HasSubstr;

namespace {
const std::string kCook = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";
const std::string kCantilever = std::string(FSCI_SOURCE_DIR) + "/configs/cantilever-dynamics.yaml";
}  // namespace

TEST(PhysicsInput, AbsurdMagnitudesAreRejectedAtTheirKey) {
  const fs::path d = scratch_dir("physics_magnitude");
  auto r = run_app(
      "check '" + kCook + "' --set fields.structure.bodies[0].material.youngs_modulus=1e308", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("fields.structure.bodies[0].material.youngs_modulus"));
  EXPECT_THAT(r.err, HasSubstr("values beyond 1e100 in magnitude are not accepted"));
  r = run_app("check '" + kCook + "' --set fields.structure.bodies[0].material.youngs_modulus=.nan",
              d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("expected a number, got '.nan'"));
}

TEST(PhysicsInput, RestartFromAnotherScenesCheckpointIsBadInputAndOverwritesNothing) {
  const fs::path d = scratch_dir("physics_other_scene");
  auto r = run_app("run '" + kCook + "' -q -o out", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string config_before = read_text(d / "out" / "config.yaml");
  r = run_app("run '" + kCantilever + "' -q -o out --restart", d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is a checkpoint of scene 'cooks-membrane', not of "
                               "'cantilever-dynamics'"));
  EXPECT_EQ(read_text(d / "out" / "config.yaml"), config_before);
}

TEST(PhysicsInput, RestartOfAFinishedRunSaysSo) {
  const fs::path d = scratch_dir("physics_restart_end");
  auto r = run_app("run '" + kCook + "' -q -o out", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_app("run '" + kCook + "' -q -o out --restart", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the checkpoint is at step 10, t = 1, the end time of the scene"));
  EXPECT_THAT(r.err, HasSubstr("--set time.end=2"));
}

TEST(PhysicsInput, PointsOutsideTheMeshAreRejected) {
  const fs::path d = scratch_dir("physics_points");
  const std::string cavity = std::string(FSCI_SOURCE_DIR) + "/configs/cavity-re100.yaml";
  auto r =
      run_app("check '" + cavity + "' --set 'fields.fluid.pressure_fix.position=[0.5, -0.5]'", d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("fields.fluid.pressure_fix.position"));
  EXPECT_THAT(r.err, HasSubstr("the point lies outside the fluid mesh"));
  r = run_app("check '" + cavity + "'", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;  // the shipped point on the wall is inside
  const std::string dfg = std::string(FSCI_SOURCE_DIR) + "/configs/dfg-2d-1.yaml";
  r = run_app("check '" + dfg + "' --set 'fields.fluid.points[0].position=[0.2, 0.2]'", d);
  EXPECT_EQ(r.exit_code, 1);  // the centre of the cylinder
  EXPECT_THAT(r.err, HasSubstr("the point lies outside the fluid mesh"));
}
