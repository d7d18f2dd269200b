// Physics input checked once at the start time (issue 12): an expression that is NaN or Inf at
// some of the points where a field evaluates it (a traction "1/(y - 52)" on a face through
// y = 52) is reported at its key with the point and the value, exit 1, before any assembly
// (was "residual is not finite at iteration 0"); time.dt far below a field's physical time
// scale is warned about with the numbers, or rejected below a stated fraction of it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/RunApp.hpp"

namespace fs = std::filesystem;
using fsci::test::run_app;
using fsci::test::scratch_dir;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {
const std::string kCook = std::string(FSCI_SOURCE_DIR) + "/configs/cooks-membrane.yaml";
const std::string kCantilever = std::string(FSCI_SOURCE_DIR) + "/configs/cantilever-dynamics.yaml";
const std::string kCavity = std::string(FSCI_SOURCE_DIR) + "/configs/cavity-re100.yaml";
const std::string kDfg2 = std::string(FSCI_SOURCE_DIR) + "/configs/dfg-2d-2.yaml";
}  // namespace

// Cook's right edge runs from (48, 44) to (48, 60); with 16 quad9 cells it has a node at y = 52.
TEST(StartValues, TractionThatIsInfiniteAtABoundaryNodeNamesKeyPointAndValue) {
  const fs::path d = scratch_dir("start_traction");
  auto r = run_app(
      "check '" + kCook + "' --set 'fields.structure.neumann[0].value=[0, \"1/(y - 52)\"]'", d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.structure.neumann[0].value[1]"));
  EXPECT_THAT(r.err, HasSubstr("'1/(y - 52)' evaluates to inf at (48, 52) at t = 0"));
  EXPECT_THAT(r.err, HasSubstr("on face set 'right' of body 'membrane'"));
  // NaN at the Gauss points below y = 50 as well as at the nodes.
  r = run_app(
      "check '" + kCook + "' --set 'fields.structure.neumann[0].value=[\"sqrt(y - 50)\", 0]'", d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.structure.neumann[0].value[0]"));
  EXPECT_THAT(r.err, HasSubstr("evaluates to NaN at (48, 44)"));
  // Finite at every point at t = 0 (the time is part of the check): accepted.
  r = run_app("check '" + kCook + "' --set 'fields.structure.neumann[0].value=[0, \"t/(y + 1)\"]'",
              d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(StartValues, PrescribedDisplacementAndVolumeData) {
  const fs::path d = scratch_dir("start_dirichlet");
  // The clamped edge x = 0 runs from y = 0 to 44: log(y) is -inf at its lowest node.
  auto r = run_app("check '" + kCook + "' --set 'fields.structure.dirichlet[0].value=log(y)'", d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.structure.dirichlet[0].value"));
  EXPECT_THAT(r.err, HasSubstr("evaluates to -inf at (0, 0)"));
  EXPECT_THAT(r.err, HasSubstr("at a node of face set 'left' of body 'membrane'"));
  r = run_app("check '" + kCantilever + "' --set 'fields.structure.body_force=[0, \"1/(x - 5)\"]'",
              d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.structure.body_force[1]"));
  EXPECT_THAT(r.err, HasSubstr("inside a body"));
}

TEST(StartValues, FluidBoundaryVelocityAndPressureFix) {
  const fs::path d = scratch_dir("start_fluid");
  auto r = run_app(
      "check '" + kCavity + "' --set 'fields.fluid.dirichlet[0].velocity=[\"sqrt(x - 0.5)\", 0]'",
      d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.fluid.dirichlet[0].velocity[0]"));
  EXPECT_THAT(r.err, HasSubstr("'sqrt(x - 0.5)' evaluates to NaN at (0, 1) at t = 0"));
  EXPECT_THAT(r.err, HasSubstr("at a node of boundary 'ymax'"));
  r = run_app("check '" + kCavity + "' --set 'fields.fluid.pressure_fix.value=1/(x - 0.5)'", d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.fluid.pressure_fix.value"));
  EXPECT_THAT(r.err, HasSubstr("at the pressure_fix position"));
}

// The cantilever: E = 1e4, nu = 0.3, rho = 1 -> c = 116; quad9 cells 0.5 wide -> h/c = 4.3e-3.
TEST(StartValues, TimeStepFarBelowTheStructuresWaveTransitTime) {
  const fs::path d = scratch_dir("start_dt_structure");
  auto r = run_app("check '" + kCantilever + "'", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("time scale")));
  // 1e-8 is 2.3e-6 of h/c: a warning with the numbers, the run is allowed.
  r = run_app("check '" + kCantilever + "' --set time.end=1e-7 --set time.dt=1e-8", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("dt = 1e-08 is 2.3e-06 of the structure's time scale"));
  EXPECT_THAT(r.err, HasSubstr("h/c = 0.5 / 116"));
  EXPECT_THAT(r.err, HasSubstr("4.3e+05 steps"));
  // 1e-14 is 2.3e-12 of it: rejected at time.dt.
  r = run_app("check '" + kCantilever + "' --set time.end=1e-12 --set time.dt=1e-14", d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("time.dt"));
  EXPECT_THAT(r.err, HasSubstr("below the 1e-10 at which"));
  // Statics have no time scale: a tiny load step is fine.
  r = run_app("check '" + kCook + "' --set time.end=1e-12 --set time.steps=3", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("time scale")));
}

// DFG 2D-2: U = 1.5 at the inflow (reached after the ramp at t = 1), h of the finest cell near
// the cylinder; nu = 1e-3.
TEST(StartValues, TimeStepFarBelowTheFluidsConvectiveTime) {
  const fs::path d = scratch_dir("start_dt_fluid");
  auto r = run_app("check '" + kDfg2 + "' --set time.dt=1e-7", d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("of the fluid's time scale (convective time h/U"));
  EXPECT_THAT(r.err, HasSubstr("/ 1.5"));
  // Over [0, 1e-11] the ramped inflow has not started: the viscous time is the scale.
  r = run_app("check '" + kDfg2 + "' --set time.end=1e-11 --set time.dt=1e-16", d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fluid's time scale"));
}

// The XFEM fluid's embedded bodies: a velocity(t) that is infinite at the start time, and a
// surface_velocity(x, y, z, t) that is NaN on part of the circle (r = 0.05 around (0.2, 0.2)).
TEST(StartValues, EmbeddedBodyVelocities) {
  const fs::path d = scratch_dir("start_xfem");
  const std::string scene = std::string(FSCI_SOURCE_DIR) + "/configs/dfg-2d-1-xfem.yaml";
  auto r = run_app(
      "check '" + scene + "' --set 'fields.fluid.embedded.bodies[0].velocity=[\"1/t\", 0]'", d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.fluid.embedded.bodies[0].velocity[0]"));
  EXPECT_THAT(r.err, HasSubstr("'1/t' evaluates to inf"));
  EXPECT_THAT(r.err, HasSubstr("at the centre of body 'cylinder'"));
  r = run_app("check '" + scene +
                  "' --set 'fields.fluid.embedded.bodies[0].surface_velocity=[0, \"sqrt(y - "
                  "0.2)\"]'",
              d);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fields.fluid.embedded.bodies[0].surface_velocity[1]"));
  EXPECT_THAT(r.err, HasSubstr("evaluates to NaN"));
  EXPECT_THAT(r.err, HasSubstr("on the surface of body 'cylinder'"));
  // Finite everywhere at t = 0: accepted.
  r = run_app("check '" + scene +
                  "' --set 'fields.fluid.embedded.bodies[0].surface_velocity=[0, \"t*(y - 0.2)\"]'",
              d);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}
