// Bad input to `fields.fluid` stops in parse_fluid_config with a message that names the file,
// line and column and what was expected; good input parses into the documented values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "../FluidTestUtil.hpp"
#include "core/io/Checkpoint.hpp"

namespace fsci::fluid {
namespace {

using testing::HasSubstr;

const std::string kMesh =
    "  mesh: {generator: rectangle, upper: [2, 1], cells: [4, 2], element: quad9}\n";

std::string error_of(const std::string& yaml, int dim = 2) {
  try {
    test::parse(yaml, dim);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FluidConfig, UnknownBoundaryTag) {
  const std::string msg = error_of(kMesh +
                                   "  viscosity: 0.01\n"
                                   "  dirichlet:\n"
                                   "    - {boundary: xmni, velocity: [1, 0]}\n");
  EXPECT_THAT(msg, HasSubstr("test.yaml:5:"));
  EXPECT_THAT(msg, HasSubstr("boundary 'xmni' does not exist in the fluid mesh"));
  EXPECT_THAT(msg, HasSubstr("xmax, xmin, ymax, ymin"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'xmin'?"));
}

TEST(FluidConfig, NegativeViscosity) {
  const std::string msg = error_of(kMesh + "  viscosity: -0.01\n");
  EXPECT_THAT(msg, HasSubstr("test.yaml:3:"));
  EXPECT_THAT(msg, HasSubstr("viscosity"));
  EXPECT_THAT(msg, HasSubstr("must be > 0"));
}

TEST(FluidConfig, InflowExpressionDoesNotParse) {
  const std::string msg = error_of(kMesh +
                                   "  viscosity: 0.01\n"
                                   "  constants: {U_m: 0.3, H: 0.41}\n"
                                   "  dirichlet:\n"
                                   "    - boundary: xmin\n"
                                   "      velocity: [\"4*U_m*y*(H - y)/H^^2\", 0]\n");
  EXPECT_THAT(msg, HasSubstr("test.yaml:7:18:"));
  EXPECT_THAT(msg, HasSubstr("fluid.dirichlet[0].velocity[0]"));
  EXPECT_THAT(msg, HasSubstr("expression '4*U_m*y*(H - y)/H^^2' does not parse"));
  EXPECT_THAT(msg, HasSubstr("found '^' at position 18"));
}

TEST(FluidConfig, UnknownVariableInExpression) {
  const std::string msg = error_of(kMesh +
                                   "  viscosity: 0.01\n"
                                   "  dirichlet:\n"
                                   "    - {boundary: xmin, velocity: [\"4*Um*y\", 0]}\n");
  EXPECT_THAT(msg, HasSubstr("test.yaml:5:"));
  EXPECT_THAT(msg, HasSubstr("'4*Um*y' does not parse"));
  EXPECT_THAT(msg, HasSubstr("Um"));
}

TEST(FluidConfig, OtherMistakes) {
  EXPECT_THAT(error_of(kMesh + "  viscosity: 0.01\n  dynamic_viscosity: 0.01\n"),
              HasSubstr("give only one of 'viscosity' and 'dynamic_viscosity'"));
  EXPECT_THAT(error_of(kMesh + "  viscosity: 0.01\n"
                               "  dirichlet:\n    - {boundary: xmin, velocity: [1, 0, 0]}\n"),
              HasSubstr("expected a list of 2 components"));
  EXPECT_THAT(error_of("  mesh: {generator: rectangle, cells: [2, 2], element: quad4}\n"
                       "  viscosity: 0.01\n  element: {technology: taylor-hood}\n"),
              HasSubstr("taylor-hood needs quadratic velocity cells"));
  EXPECT_THAT(error_of(kMesh + "  viscosity: 0.01\n  forces:\n    - {boundary: ymax}\n"),
              HasSubstr("has velocity components that neither a dirichlet entry nor the "
                        "interface prescribes"));
  EXPECT_THAT(error_of(kMesh + "  viscosity: 0.01\n  interface: ymaxx\n"),
              HasSubstr("interface 'ymaxx' is not a face set of the fluid mesh"));
  EXPECT_THAT(error_of(kMesh + "  viscosity: 0.01\n  interface: [ymax, ymax]\n"),
              HasSubstr("face set 'ymax' listed twice"));
  EXPECT_THAT(error_of(kMesh + "  viscosity: 0.01\n"
                               "  points:\n    - {name: p1, position: [3, 0.5]}\n"),
              HasSubstr("the point lies outside the fluid mesh"));
  EXPECT_THAT(error_of(kMesh + "  viscosity: 0.01\n  time_integration: {scheme: crank}\n"),
              HasSubstr("must be one of: stationary, theta, bdf2"));
  EXPECT_THAT(error_of(kMesh + "  viscosity: 0.01\n  stabilization: {pspg: false}\n"),
              HasSubstr("equal-order elements need pspg: true"));
  EXPECT_THAT(error_of(kMesh + "  viscosity: 0.01\n"
                               "  traction:\n    - {boundary: xmax, value: [free, 0]}\n"),
              HasSubstr("'free' is only allowed for Dirichlet"));
}

TEST(FluidConfig, DefaultsAndValues) {
  FluidConfig c = test::parse(kMesh +
                                  "  density: 2.0\n  viscosity: 0.01\n"
                                  "  element: {technology: taylor-hood}\n"
                                  "  time_integration: {scheme: theta}\n"
                                  "  dirichlet:\n    - {boundary: xmin, velocity: [y, free]}\n",
                              2);
  EXPECT_DOUBLE_EQ(c.viscosity, 0.02);  // mu = rho nu
  EXPECT_EQ(c.technology, ElementTechnology::taylor_hood);
  EXPECT_FALSE(c.stabilization.pspg);  // Taylor-Hood: no stabilization unless asked
  EXPECT_EQ(c.scheme, TimeScheme::theta);
  EXPECT_DOUBLE_EQ(c.theta, 0.5);
  ASSERT_EQ(c.dirichlet.size(), 1u);
  EXPECT_TRUE(c.dirichlet[0].value[0].has_value());
  EXPECT_FALSE(c.dirichlet[0].value[1].has_value());
  EXPECT_EQ(c.dirichlet[0].nodes.size(), 5u);  // 2 quad9 cells along x = 0
}

TEST(FluidConfig, ShippedScenesParse) {
  for (const char* f :
       {"configs/dfg-2d-1.yaml", "configs/dfg-2d-2.yaml", "configs/cavity-re100.yaml"}) {
    SCOPED_TRACE(f);
    EXPECT_NO_THROW(test::parse_scene(f));
  }
}

// A transient run restarted from a checkpoint file continues bit for bit.
TEST(FluidCheckpoint, BitwiseRestart) {
  const std::string yaml =
      "  mesh: {generator: rectangle, upper: [2, 1], cells: [8, 4], element: quad9}\n"
      "  viscosity: 0.01\n"
      "  element: {technology: taylor-hood}\n"
      "  time_integration: {scheme: bdf2}\n"
      "  dirichlet:\n"
      "    - {boundary: xmin, velocity: [\"4*y*(1 - y)*min(1, 5*t)\", 0]}\n"
      "    - {boundary: ymin, velocity: [0, 0]}\n"
      "    - {boundary: ymax, velocity: [0, 0]}\n";
  auto run = [&](FluidField& f, int from, int to) {
    core::InterfaceData in, out;
    for (int n = from; n <= to; ++n) {
      f.prepare_step(n * 0.05, 0.05);
      ASSERT_TRUE(f.solve_step(in, out).converged);
      f.commit_step();
    }
  };
  FluidField a(test::parse(yaml, 2));
  run(a, 1, 6);
  FluidField b(test::parse(yaml, 2));
  run(b, 1, 3);
  core::Checkpoint cp;
  b.save(cp);
  std::filesystem::create_directories(FSCI_TEST_TMP);
  const std::string path = std::string(FSCI_TEST_TMP) + "/fluid_restart.h5";
  cp.write(path);
  FluidField c(test::parse(yaml, 2));
  c.load(core::Checkpoint::read(path));
  run(c, 4, 6);
  ASSERT_EQ(a.state().size(), c.state().size());
  for (int i = 0; i < a.state().size(); ++i) ASSERT_EQ(a.state()[i], c.state()[i]) << i;
}

// The XDMF output writes velocity and pressure for every node (Taylor-Hood pressure interpolated
// to the mid-side nodes: for the linear field p = x + y it is exact).
TEST(FluidOutput, XdmfAndNodalPressure) {
  FluidField f(
      test::parse("  mesh: {generator: rectangle, cells: [2, 2], element: quad9}\n"
                  "  viscosity: 0.1\n  element: {technology: taylor-hood}\n"
                  "  initial: {pressure: \"x + y\"}\n",
                  2));
  const auto p = f.nodal_pressure();
  for (int n = 0; n < f.mesh().num_nodes(); ++n)
    EXPECT_NEAR(p[n], f.mesh().node(n)[0] + f.mesh().node(n)[1], 1e-14);
  const std::string dir = std::string(FSCI_TEST_TMP) + "/fluid_xdmf";
  std::filesystem::create_directories(dir);
  f.open_output(dir, false, 0.0);
  f.write_output(0.0);
  f.write_output(1.0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/fluid.xdmf"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/fluid.h5"));
  const auto cols = f.monitor_columns();
  EXPECT_EQ(cols.back(), "fluid_iterations");
}

}  // namespace
}  // namespace fsci::fluid
