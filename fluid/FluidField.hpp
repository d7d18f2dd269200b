#pragma once
// The fluid field: incompressible Navier-Stokes on a fixed (body-fitted) mesh, stationary or
// transient (one-step-theta, BDF2), Newton or Picard, with Dirichlet, traction and do-nothing
// boundaries, a body force, reaction forces on named boundaries and point probes.
//
// Calling order (core::Field):
//   FluidField f(parse_fluid_config(node, ctx));    // DOFs, pattern, tabulations, solvers
//   f.open_output(dir, resume, t)
//   per step: f.prepare_step(t_new, dt); f.solve_step(in, out); f.commit_step() | reject_step();
//             f.monitor(row); f.write_output(t_new)
//   f.save(cp) / f.load(cp) for a bitwise restart.
// A stationary problem is one step with the stationary scheme (dt unused); several steps form
// a continuation in the Dirichlet data (e.g. ramped with t).
//
// Time discretization (velocity u, pressure p at t_n+1; h collects the history):
//   stationary        0
//   one-step-theta    (u - u_n)/(theta dt) - (1-theta)/theta du_n/dt   (paper eq. 23; the first
//                      step is backward Euler unless start: direct; du/dt is stored each step)
//   BDF2              (3u - 4u_n + u_n-1)/(2 dt) for constant dt, the variable-step formula
//                      otherwise; the first step is backward Euler
// All Dirichlet data, tractions and body forces are evaluated at t_n+1.
//
// Enclosed flows (velocity prescribed on the whole boundary, pressure pinned at one node): the
// interpolated boundary velocity generally has a small net flux eps = int div u_h = O(h^2) (on
// tet4 it does; on box-aligned hex8 it happens to vanish), so the discrete continuity equations
// are incompatible and pinning a node would put all of eps there as a point source, which the
// PSPG pressure Laplacian (tau ~ h^2) turns into a pressure spike growing like 1/h that pollutes
// the whole boundary layer (Bochev & Lehoucq, "On the finite element solution of the pure
// Neumann problem", SIAM Review 47, 2005). The field therefore solves div u_h = eps/|Omega|
// weakly (the zero-mean Lagrange-multiplier solution, whose multiplier is known from the data),
// which makes the pinned row redundant; the Jacobian is unchanged because eps depends only on
// the Dirichlet values.
//
// Static condensation (element.static_condensation, StaticCondensation.hpp): the cell-centre
// velocity DOFs of quad9/hex27 get no equation; evaluate() returns the condensed residual and
// Jacobian and every increment recovers the centre values, so Newton's iterates are those of
// the full system.
//
// Coupling (`interface` in the config): the velocity on the interface face sets' nodes is
// Dirichlet data, taken from solve_step's input.velocities (one column per surface node;
// zero until given, kept when an input has none; an explicit dirichlet entry on a shared node
// wins); input.positions are recorded as the surface's current coordinates (a fixed mesh does
// not move; an ALE mesh follows them, below). solve_step returns output.forces: the consistent
// nodal forces the fluid exerts on the interface nodes, the negative momentum residual at their
// velocity DOFs (with the time term, body force and tractions of the step), whose sum is the
// force monitor of the same boundary.
//
// Monolithic access: the residual and Jacobian over free equations, written into the target
// evaluate() is given (the field's own jacobian(), or its block of a global core::BlockMatrix);
// the velocity and pressure equations are index sets of the DOF map ("velocity", "pressure",
// also "dirichlet"), what a block preconditioner splits the fluid block by. For the monolithic
// FSI coupling also the interface's element blocks, the shape derivatives and the mesh motion
// (FluidFieldMonolithic.cpp; coupling/monolithic/Monolithic.hpp).
//
// ALE (`mesh_motion: ale`, fluid/ale/MeshMotion.hpp): solve_step() first moves the interface
// nodes to the given positions and the interior by the mesh motion, checks every cell (an
// inverted one fails the step with its location, nothing is assembled on it), and takes the
// grid velocity w = alpha0 d_m - h_m from the mesh displacement with the same time scheme as
// the velocity (so w is the discrete time derivative the scheme applies to u: a uniform flow
// stays uniform on any mesh motion, the discrete geometric conservation of the convective ALE
// form). The kernels then integrate over the current configuration with the convective
// velocity u - w; the interface velocity is w there (or the given velocities).
#include <Eigen/Dense>
#include <memory>

#include "core/fem/DofMap.hpp"
#include "core/field/Field.hpp"
#include "core/la/MatrixBlock.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/nonlinear/NewtonSolver.hpp"
#include "fluid/CellBlocks.hpp"
#include "fluid/FluidConfig.hpp"

namespace fsci::core {
class PointLocator;
class XdmfWriter;
}  // namespace fsci::core

namespace fsci::fluid {

class FluidAssembler;
class StaticCondensation;

class FluidField : public core::Field {
 public:
  explicit FluidField(FluidConfig config);
  ~FluidField() override;
  FluidField(const FluidField&) = delete;
  FluidField& operator=(const FluidField&) = delete;

  // core::Field
  std::string name() const override { return "fluid"; }
  void prepare_step(double t_new, double dt) override;
  core::SolveReport solve_step(const core::InterfaceData& input,
                               core::InterfaceData& output) override;
  void commit_step() override;
  void reject_step() override;
  std::vector<std::string> monitor_columns() const override;
  void monitor(std::map<std::string, double>& row) const override;
  void open_output(const std::string& dir, bool resume, double resume_time) override;
  void write_output(double t) override;
  void save(core::Checkpoint& cp) const override;
  void load(const core::Checkpoint& cp) override;
  const core::InterfaceSurface* interface_surface() const override {
    return cfg_.interface.empty() ? nullptr : &surface_;
  }

  // Typed access (tests, monolithic coupling).
  const FluidConfig& config() const { return cfg_; }
  const core::Mesh& mesh() const { return cfg_.mesh; }
  const core::DofMap& dofs() const { return dofs_; }
  int num_dofs() const override { return dofs_.num_dofs(); }
  const Eigen::VectorXd& state() const { return x_; }  // all DOFs, current iterate
  void set_state(const Eigen::VectorXd& x) { x_ = x; }
  double time() const { return t_new_; }
  // Residual over the free equations at the current iterate into r (overwritten; size
  // num_equations()) and, unless J is empty, the Jacobian ADDED into J: the field's own
  // jacobian() or its block of a global matrix whose pattern contains jacobian()'s (the
  // matrix's owner zeroes it).
  void evaluate(Eigen::Ref<Eigen::VectorXd> r, const core::MatrixBlock& J);
  // The field's own system (as Newton sees it): r resized, J zeroed first.
  void evaluate(Eigen::VectorXd& r, core::SparseMatrix* J);
  int num_equations() const { return dofs_.num_equations(); }
  core::SparseMatrix& jacobian() { return J_; }
  // Kernel parameters of the current step (tests may switch tau_convective off).
  KernelParams& kernel_parameters() { return kp_; }
  // Equations of the velocity and pressure DOFs (with static condensation: without the
  // cell-centre velocities), sorted.
  const std::vector<int>& velocity_equations() const { return vel_eqs_; }
  const std::vector<int>& pressure_equations() const { return p_eqs_; }
  // Nodal fields (pressure interpolated to the non-vertex nodes for Taylor-Hood).
  std::vector<double> nodal_velocity() const;  // dim per node
  std::vector<double> nodal_pressure() const;
  // Forces of the monitor with this prefix at the last committed step (x, y, z).
  std::array<double, 3> force(const std::string& prefix = "") const;
  // Reaction force on the nodes at the current iterate (computed now).
  std::array<double, 3> reaction_force(const std::vector<int>& nodes) const;
  // The force on each interface node at the current iterate (3 x surface nodes).
  Eigen::Matrix3Xd interface_forces() const;
  const core::NewtonResult& last_newton() const { return last_newton_; }

  // ---- ALE ----
  bool ale() const { return cfg_.mesh_motion == MeshMotionKind::ale; }
  // The mesh in the current configuration (the reference mesh on a fixed mesh).
  const core::Mesh& current_mesh() const { return ale() ? current_mesh_ : cfg_.mesh; }
  // Node displacement of the mesh, dim per node (d[node * dim + i]).
  const Eigen::VectorXd& mesh_displacement() const { return dm_; }
  // Moves the mesh to d (a prescribed motion; the coupling goes through solve_step) and sets
  // the grid velocity of the prepared step. False, with the reason, when a cell inverts.
  bool move_mesh(const Eigen::VectorXd& d, std::string* why = nullptr);

  // ---- monolithic access (coupling/monolithic/Monolithic.hpp) ----
  // The coupled Newton owns the iterate: it moves the mesh (set_mesh_motion), evaluates the
  // residual and Jacobian over the free equations (evaluate), the residual rows of the
  // interface (-interface_forces()) and the element blocks below, and applies increments.
  // Throws std::invalid_argument with the reason when this configuration cannot be coupled so.
  void check_monolithic() const;
  // Global DOFs of the interface velocities, entry k * dim + i for interface node k, and
  // whether each takes the coupling's velocity (0 where a dirichlet entry owns the DOF).
  std::vector<int> interface_dofs() const;
  std::vector<char> interface_dofs_coupled() const;
  const MeshMotion& mesh_motion() const { return *mesh_motion_; }
  MeshMotion& mesh_motion() { return *mesh_motion_; }
  // d(grid velocity) / d(mesh displacement) in the prepared step: alpha0 (0 when stationary).
  double grid_velocity_factor() const { return has_hist_ ? kp_.alpha0 : 0.0; }
  // Moves the mesh to d (dim per node), sets the interface velocity to the grid velocity there
  // and the interface surface to its new position; false with the reason when a cell inverts.
  bool set_mesh_motion(const Eigen::VectorXd& d, std::string* why);
  // x <- x + scale dx on the free equations.
  void apply_increment(const Eigen::VectorXd& dx, double scale);
  // Element Jacobians of the cells next to the interface (their interface rows and columns).
  void interface_cell_jacobians(CellBlocks& out) const;
  // Shape derivatives of every cell (FluidAssembler::cell_shape_derivatives).
  void shape_derivatives(CellBlocks& out) const;

 private:
  class System;
  FluidConfig cfg_;
  core::Mesh current_mesh_;  // ALE: the reference mesh moved by dm_ (the assembler's mesh)
  core::DofMap dofs_;
  std::unique_ptr<StaticCondensation> condensation_;  // element.static_condensation
  std::unique_ptr<FluidAssembler> assembler_;
  std::unique_ptr<core::NewtonSolver> newton_;
  std::unique_ptr<System> system_;
  std::unique_ptr<core::PointLocator> locator_;
  std::unique_ptr<core::XdmfWriter> writer_;
  core::SparseMatrix J_;
  KernelParams kp_;

  struct BcDof {
    int dof, node;
    const core::Expression* value;
  };
  std::vector<BcDof> bc_dofs_;
  std::vector<int> free_dofs_;  // equation -> global DOF
  std::vector<int> vel_eqs_, p_eqs_;
  std::vector<std::vector<std::pair<int, int>>> force_cells_;  // per force monitor
  // Coupling: the surface, its Dirichlet DOFs (DOF, surface column, component), the values
  // (3 x surface nodes) and the cells touching it (for the interface forces).
  struct InterfaceDof {
    int dof, column, component;
  };
  core::InterfaceSurface surface_;
  std::vector<InterfaceDof> iface_dofs_;
  Eigen::Matrix3Xd iface_velocity_;
  std::vector<std::pair<int, int>> iface_cells_;
  // Enclosed flow: int q_k per equation (zero for velocity equations) and |Omega|; empty if the
  // flow is not enclosed.
  Eigen::VectorXd pressure_weights_;
  double volume_ = 0;

  Eigen::VectorXd x_, x_n_, x_nm1_, udot_n_, hist_;
  bool has_hist_ = false;
  double t_n_ = 0, t_new_ = 0, dt_ = 0, dt_prev_ = 0;
  int steps_done_ = 0;
  bool stokes_mode_ = false;
  bool stokes_pending_ = false;  // the Stokes initial guess is still to be done (first step)
  int picard_left_ = 0;
  core::NewtonResult last_newton_;

  // ALE: mesh motion, mesh displacement d_m (now, at t_n, t_n-1), grid velocity at t_n, the
  // history h_m of its time derivative, and the grid velocity over the DOFs (velocity entries).
  std::unique_ptr<MeshMotion> mesh_motion_;
  Eigen::VectorXd dm_, dm_n_, dm_nm1_, wm_n_, hm_, grid_velocity_;
  // x_ at the interface DOFs from iface_velocity_.
  void set_interface_values();
  std::vector<std::array<double, 3>> forces_;  // per monitor, last committed step
  std::vector<double> point_values_;
  int last_iterations_ = 0;

  void apply_dirichlet(double t);
  void compute_monitors();
  // Momentum residual over all DOFs of the listed cells at the current iterate, with the
  // tractions: what the reaction forces are read from.
  void reaction_residual(const std::vector<std::pair<int, int>>& cells,
                         Eigen::VectorXd& r_all) const;
  KernelParams kernel_params() const;
};

}  // namespace fsci::fluid
