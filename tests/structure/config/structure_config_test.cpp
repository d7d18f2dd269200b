// Phase 1 of the structure field: what parse_structure_config reads from `fields.structure`
// and the InputErrors for bad input, each naming file:line and what was expected (an inverted
// element, a missing material parameter, a Dirichlet set that does not exist, nu >= 0.5, an
// expression that does not parse, F-bar on quadratic cells, CHOLMOD with an unsymmetric
// tangent, a monitor point outside the mesh, a dynamic body without density).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config/Config.hpp"
#include "structure/StructureFieldFactory.hpp"

namespace fsci::structure {
namespace {

core::FieldContext context(const core::ConfigNode& root) {
  core::FieldContext ctx;
  ctx.dimension = root.get_int("dimension");
  ctx.config_dir = FSCI_TEST_TMP;
  if (root.has("solver")) ctx.solver = root.child("solver");
  return ctx;
}

StructureConfig parse(const std::string& text) {
  const auto cfg = core::Config::from_string(text, "test.yaml");
  const auto root = cfg.root();
  auto c = parse_structure_config(root.child("fields").child("structure"), context(root));
  return c;
}

// Parses, expects an InputError whose message has `what` and points at line `line`.
void expect_error(const std::string& text, const std::string& what, int line) {
  try {
    parse(text);
    ADD_FAILURE() << "no error for: " << what;
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    std::printf("  -> %s\n", msg.c_str());
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_EQ(e.where().file, "test.yaml") << msg;
    EXPECT_EQ(e.where().line, line) << msg;
  }
}

// Line numbers below count from the first line of kScene (1-based).
const std::string kScene = R"(dimension: 2
fields:
  structure:
    analysis: dynamic
    bodies:
      - name: plate
        mesh: {generator: rectangle, lower: [0, 0], upper: [2, 1], cells: [4, 2], element: quad4}
        material: {model: neo-hooke, youngs_modulus: 10.0, poisson_ratio: 0.3, density: 2.0}
        technology: fbar
    dirichlet:
      - {boundary: xmin, components: [x, y], value: 0}
      - {boundary: xmax, components: [x], value: "0.1*t*y"}
    neumann:
      - {boundary: ymax, type: follower-pressure, value: "2*t"}
      - {boundary: ymin, type: dead-traction, value: [0, -1.5]}
    body_force: [0, "-9.81*x"]
    gravity: [0, -1]
    initial: {velocity: [0, "0.5*x"]}
    integrator: {scheme: generalized-alpha, rho_inf: 0.8}
    interface: ymax
    monitor:
      - {name: uy_tip, quantity: displacement, component: y, point: [2, 0.5]}
      - {name: fx, quantity: reaction, component: x, boundary: xmin}
      - {name: ke, quantity: kinetic_energy}
    output: {fields: [displacement, von_mises], stress_recovery: cell}
)";

TEST(StructureConfig, ParsesTheSection) {
  const StructureConfig c = parse(kScene);
  EXPECT_EQ(c.dim, 2);
  EXPECT_TRUE(c.dynamic);
  ASSERT_EQ(c.bodies.size(), 1u);
  EXPECT_EQ(c.bodies[0].name, "plate");
  EXPECT_EQ(c.bodies[0].mesh.num_cells(), 8);
  EXPECT_EQ(c.bodies[0].technology, Technology::fbar);
  EXPECT_EQ(c.bodies[0].material.model, MaterialModel::neo_hooke);
  EXPECT_DOUBLE_EQ(c.bodies[0].material.density, 2.0);
  ASSERT_EQ(c.dirichlet.size(), 2u);
  EXPECT_EQ(c.dirichlet[0].components, (std::vector<int>{0, 1}));
  const double X[3] = {2.0, 0.5, 0.0};
  EXPECT_DOUBLE_EQ(c.dirichlet[1].values[0](X, 0.5), 0.1 * 0.5 * 0.5);
  ASSERT_EQ(c.neumann.size(), 2u);
  EXPECT_EQ(c.neumann[0].type, NeumannType::follower_pressure);
  EXPECT_DOUBLE_EQ(c.neumann[0].pressure(X, 0.25), 0.5);
  EXPECT_DOUBLE_EQ(c.neumann[1].traction(X, 0.0)[1], -1.5);
  EXPECT_DOUBLE_EQ(c.body_force(X, 0.0)[1], -9.81 * 2.0);
  EXPECT_DOUBLE_EQ(c.gravity(X, 0.0)[1], -1.0);
  EXPECT_DOUBLE_EQ(c.initial_velocity(X, 0.0)[1], 1.0);
  EXPECT_NEAR(c.integrator.rho_inf, 0.8, 1e-15);
  ASSERT_EQ(c.interface.size(), 1u);
  EXPECT_EQ(c.interface[0].name, "ymax");
  ASSERT_EQ(c.monitors.size(), 3u);
  EXPECT_EQ(c.monitors[0].quantity, MonitorQuantity::displacement);
  EXPECT_EQ(c.monitors[1].quantity, MonitorQuantity::reaction);
  EXPECT_EQ(c.monitors[2].quantity, MonitorQuantity::kinetic_energy);
  EXPECT_FALSE(c.output.velocity);
  EXPECT_TRUE(c.output.von_mises);
  EXPECT_EQ(c.output.recovery, StressRecovery::cell);
  EXPECT_FALSE(c.linear_solver_given);
  // Phase 2 builds it; F-bar and follower pressure make the tangent unsymmetric.
  auto f = make_structure_field(parse(kScene));
  EXPECT_FALSE(f->symmetric_tangent());
  EXPECT_STREQ(f->linear_solver().name(), "umfpack");
  EXPECT_EQ(f->interface_nodes().size(), 5u);
  const auto cols = f->monitor_columns();
  EXPECT_EQ(cols,
            (std::vector<std::string>{"uy_tip", "fx", "ke", "kinetic_energy", "strain_energy"}));
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

TEST(StructureConfig, MissingMaterialParameter) {
  expect_error(replace(kScene, "youngs_modulus: 10.0, ", ""), "youngs_modulus", 8);
}

TEST(StructureConfig, DirichletSetDoesNotExist) {
  expect_error(replace(kScene, "{boundary: xmin, components", "{boundary: lef, components"),
               "no face set or node set named 'lef' (available: body 'plate': face sets xmax, "
               "xmin, ymax, ymin",
               11);
}

TEST(StructureConfig, InvertedElement) {
  // Two quads; the second is numbered clockwise (negative Jacobian).
  std::filesystem::create_directories(FSCI_TEST_TMP);
  std::ofstream(std::string(FSCI_TEST_TMP) + "/inverted.msh") << R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
2
1 1 "left"
2 2 "plate"
$EndPhysicalNames
$Entities
0 1 1 0
1 0 0 0 0 1 0 1 1 0
1 0 0 0 2 1 0 1 2 0
$EndEntities
$Nodes
1 6 1 6
2 1 0 6
1
2
3
4
5
6
0 0 0
1 0 0
2 0 0
0 1 0
1 1 0
2 1 0
$EndNodes
$Elements
2 3 1 3
1 1 1 1
1 1 4
2 1 3 2
2 1 2 5 4
3 2 5 6 3
$EndElements
)";
  expect_error(replace(kScene,
                       "mesh: {generator: rectangle, lower: [0, 0], upper: [2, 1], cells: [4, 2], "
                       "element: quad4}",
                       "mesh: {file: inverted.msh}"),
               "inverted", 7);
}

TEST(StructureConfig, PoissonRatioHalf) {
  expect_error(replace(kScene, "poisson_ratio: 0.3", "poisson_ratio: 0.5"),
               "poisson_ratio must lie in (-1, 0.5)", 8);
}

TEST(StructureConfig, ExpressionDoesNotParse) {
  expect_error(replace(kScene, "value: \"2*t\"", "value: \"2*t +\""), "position", 14);
}

TEST(StructureConfig, FbarNeedsLinearCells) {
  expect_error(replace(kScene, "element: quad4", "element: quad9"),
               "fbar is implemented for quad4 and hex8 cells only", 9);
}

TEST(StructureConfig, CholmodNeedsSymmetricTangent) {
  expect_error(kScene + "solver:\n  structure: {linear: {type: cholmod}}\n",
               "cholmod needs a symmetric tangent", 27);
}

// solver.linear.ordering: a word of the list (docs/config/README.md, Orderings), per field or
// shared; anything else is an error at its line.
TEST(StructureConfig, LinearSolverOrdering) {
  EXPECT_EQ(parse(kScene).linear.ordering, core::Ordering::automatic);
  EXPECT_EQ(parse(kScene + "solver:\n  linear: {ordering: nesdis}\n").linear.ordering,
            core::Ordering::nesdis);
  EXPECT_EQ(parse(kScene + "solver:\n  linear: {ordering: amd}\n  structure: {linear: "
                           "{ordering: metis}}\n")
                .linear.ordering,
            core::Ordering::metis);
  expect_error(kScene + "solver:\n  linear: {ordering: nested}\n", "nesdis", 27);
}

TEST(StructureConfig, MonitorPointOutsideMesh) {
  expect_error(replace(kScene, "point: [2, 0.5]", "point: [2.5, 0.5]"), "outside", 22);
}

TEST(StructureConfig, DynamicNeedsDensity) {
  expect_error(replace(kScene, ", density: 2.0", ""), "density", 8);
}

TEST(StructureConfig, ComponentNotInDimension) {
  expect_error(replace(kScene, "components: [x], value", "components: [z], value"),
               "component 'z' must be one of: x, y", 12);
}

TEST(StructureConfig, InterfaceListOfFaceSets) {
  const StructureConfig c = parse(replace(kScene, "interface: ymax", "interface: [ymax, xmax]"));
  ASSERT_EQ(c.interface.size(), 2u);
  EXPECT_EQ(c.interface[1].name, "xmax");
  const StructureConfig d =
      parse(replace(kScene, "interface: ymax", "interface: [{body: plate, boundary: ymin}]"));
  ASSERT_EQ(d.interface.size(), 1u);
  EXPECT_EQ(d.interface[0].name, "ymin");
  expect_error(replace(kScene, "interface: ymax", "interface: [ymax, ymax]"), "listed twice", 20);
  expect_error(replace(kScene, "interface: ymax", "interface: [ymax, top]"),
               "no face set named 'top'", 20);
}

TEST(StructureConfig, UnknownKeyIsReported) {
  const auto cfg = core::Config::from_string(replace(kScene, "technology: fbar", "technolgy: fbar"),
                                             "test.yaml");
  const auto root = cfg.root();
  parse_structure_config(root.child("fields").child("structure"), context(root));
  try {
    cfg.check_unknown_keys();
    ADD_FAILURE() << "no error for a misspelt key";
  } catch (const core::InputError& e) {
    std::printf("  -> %s\n", e.what());
    EXPECT_EQ(e.where().line, 9);
    EXPECT_NE(std::string(e.what()).find("technology"), std::string::npos);
  }
}

}  // namespace
}  // namespace fsci::structure
