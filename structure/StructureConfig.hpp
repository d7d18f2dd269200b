#pragma once
// Everything the structure field needs, parsed and checked: meshes built, face sets resolved,
// expressions compiled. Phase 1 (parse_structure_config in StructureFieldFactory.hpp) fills it
// from `fields.structure` and raises every input error; phase 2 (make_structure_field) builds
// the field from it and cannot fail on user input. Tests may also fill it directly.
//
// Config reference: docs/config/structure.md.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/config/InputError.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/mesh/Mesh.hpp"
#include "core/nonlinear/NewtonSolver.hpp"
#include "structure/LoadFunction.hpp"
#include "structure/elements/SolidKernel.hpp"
#include "structure/materials/Material.hpp"

namespace fsci::structure {

struct BodyConfig {
  std::string name = "body";
  core::Mesh mesh;
  MaterialParams material;
  Technology technology = Technology::standard;
  int quadrature_degree = -1;  // -1: default per cell type (elements/QuadratureDegrees.hpp)
  core::SourceLocation where;
};

// A set of nodes of one body: a face set, or a node set.
struct BoundaryRef {
  int body = 0;
  std::string name;
  bool is_face_set = true;
};

struct DirichletConfig {
  BoundaryRef boundary;
  std::vector<int> components;         // 0 = x, 1 = y, 2 = z
  std::vector<ScalarFunction> values;  // one per component: prescribed displacement(X, t)
  core::SourceLocation where;
};

enum class NeumannType { dead_traction, follower_pressure };

struct NeumannConfig {
  BoundaryRef boundary;  // a face set
  NeumannType type = NeumannType::dead_traction;
  VectorFunction traction;  // dead traction t_0(X, t) per unit reference area
  ScalarFunction pressure;  // follower pressure p(X, t) (acts against the outward normal)
  core::SourceLocation where;
};

enum class IntegratorScheme { generalized_alpha, newmark };

struct IntegratorConfig {
  IntegratorScheme scheme = IntegratorScheme::generalized_alpha;
  double rho_inf = 1.0;             // generalized-alpha
  double beta = 0.25, gamma = 0.5;  // Newmark
};

enum class MonitorQuantity {
  displacement,
  velocity,
  acceleration,
  position,
  reaction,
  kinetic_energy,
  strain_energy,
  total_energy,
  newton_iterations
};

struct MonitorConfig {
  std::string name;
  MonitorQuantity quantity = MonitorQuantity::displacement;
  int component = 0;
  // Where: a point (interpolated), or a boundary (average of the nodes; sum for reactions);
  // neither for the global quantities (energies, iterations).
  std::optional<std::array<double, 3>> point;
  std::optional<BoundaryRef> boundary;
};

enum class StressRecovery { cell, nodal, both };

struct OutputConfig {
  bool displacement = true, velocity = true, acceleration = false;
  bool stress = true, von_mises = true;
  StressRecovery recovery = StressRecovery::both;
};

struct StructureConfig {
  int dim = 2;
  bool dynamic = false;
  std::vector<BodyConfig> bodies;
  std::vector<DirichletConfig> dirichlet;
  std::vector<NeumannConfig> neumann;
  VectorFunction body_force;  // per unit reference volume
  VectorFunction gravity;     // acceleration g(X, t); times each body's density
  VectorFunction initial_displacement, initial_velocity;
  IntegratorConfig integrator;
  std::vector<BoundaryRef> interface;  // the coupling surface: face sets of one face type
  std::vector<MonitorConfig> monitors;
  OutputConfig output;
  core::LinearSolverParams linear;
  bool linear_solver_given = false;  // false: CHOLMOD if the tangent is symmetric, else UMFPACK
  core::NewtonParams newton;
  double t_start = 0.0;
  // When prescribed displacements change over a step, start Newton from the linearized
  // response to that change (d_f = -K_ff^-1 K_fc dd_c at the last state) instead of moving
  // only the prescribed nodes, which for large increments inverts the cells next to them.
  // In statics, a step that changes only loads starts from the linearized response to the
  // load increment instead, solved with the factorization the last step ended with (saves
  // one tangent assembly and factorization per step).
  bool tangent_predictor = true;
};

}  // namespace fsci::structure
