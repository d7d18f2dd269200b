#pragma once
// The parsed `fields.fluid` section (docs/config/fluid.md): everything the fluid field needs,
// checked. parse_fluid_config() raises every InputError (unknown boundary, bad number, an
// expression that does not parse, a point outside the mesh) before anything is assembled;
// make_fluid_field() (FluidFieldFactory.hpp) then builds the field from it.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/expr/Expression.hpp"
#include "core/field/FieldContext.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/mesh/Mesh.hpp"
#include "core/nonlinear/NewtonSolver.hpp"
#include "fluid/FluidParams.hpp"
#include "fluid/ale/MeshMotion.hpp"

namespace fsci::fluid {

// u = value on the nodes of a face set or node set; a component without a value is free.
struct DirichletCondition {
  std::string boundary;
  std::vector<int> nodes;                              // sorted, unique
  std::vector<std::optional<core::Expression>> value;  // dim entries
};

// Neumann data h on a face set (the natural condition of the viscous form).
struct TractionCondition {
  std::string boundary;
  std::vector<core::Expression> value;  // dim entries
};

// Force on a Dirichlet boundary from the consistent reaction forces; monitor columns
// <prefix>drag, <prefix>lift (3D also <prefix>side) and <prefix>c_d, <prefix>c_l (<prefix>c_s).
// Coefficients c = 2 F / (rho U^2 L depth) (depth = 1 in 2D).
struct ForceMonitor {
  std::string boundary, prefix;
  std::vector<int> nodes;
  double reference_velocity = 1.0, reference_length = 1.0, depth = 1.0;
};

enum class PointQuantity { pressure, velocity_x, velocity_y, velocity_z };

struct PointMonitor {
  std::string name;
  std::array<double, 3> position{0, 0, 0};
  PointQuantity quantity = PointQuantity::pressure;
};

// The mesh: fixed (Eulerian), or ALE, following the coupling interface (fluid/ale/).
enum class MeshMotionKind { fixed, ale };

// What the interface's Dirichlet velocity is on an ALE mesh: the grid velocity of the
// interface nodes (mesh: u = w on the moving wall, consistent with the fluid's time scheme),
// or the velocities the coupling passes (given: the structure's).
enum class InterfaceVelocity { mesh, given };

struct FluidConfig {
  core::Mesh mesh;
  int dim = 2;
  double density = 1.0;
  double viscosity = 1.0;  // dynamic mu
  ElementTechnology technology = ElementTechnology::stabilized;
  ViscousForm viscous_form = ViscousForm::laplacian;
  int quadrature_degree = 0;         // 0: automatic (2p + 1)
  bool static_condensation = false;  // condense cell-centre velocity DOFs (quad9, hex27)
  StabilizationParams stabilization;
  TimeScheme scheme = TimeScheme::stationary;
  double theta = 1.0;
  bool start_with_backward_euler = true;  // theta < 1 and BDF2: first step backward Euler
  Linearization linearization = Linearization::newton;
  int picard_iterations = 0;  // Picard iterations before Newton in each solve
  bool stokes_initial_guess = false;

  std::vector<DirichletCondition> dirichlet;
  std::vector<TractionCondition> traction;
  std::vector<core::Expression> body_force;        // empty: none
  std::vector<core::Expression> initial_velocity;  // empty: zero
  std::optional<core::Expression> initial_pressure;
  // Pressure fixed at the pressure node nearest to `position` (enclosed flows).
  std::optional<std::array<double, 3>> pressure_fix_position;
  core::Expression pressure_fix_value;

  // The coupling surface: face sets whose velocity is Dirichlet data given by solve_step's
  // input (zero until given; with ALE, the grid velocity of its nodes, see interface_velocity)
  // and whose nodes the ALE mesh motion moves; solve_step returns the consistent nodal forces on
  // their nodes.
  std::vector<std::string> interface;
  std::vector<int> interface_nodes;  // sorted, unique
  MeshMotionKind mesh_motion = MeshMotionKind::fixed;
  MeshMotionParams ale;
  InterfaceVelocity interface_velocity = InterfaceVelocity::mesh;

  std::vector<ForceMonitor> forces;
  std::vector<PointMonitor> points;
  std::vector<std::string> output_fields = {"velocity", "pressure"};

  core::NewtonParams newton;
  core::LinearSolverParams linear;
  double t_start = 0.0;
};

FluidConfig parse_fluid_config(const core::ConfigNode& node, const core::FieldContext& ctx);

}  // namespace fsci::fluid
