#pragma once
// The structure field: finite-deformation elastodynamics of one or more bodies (total
// Lagrangian, DOFs of all bodies numbered together), statics as load stepping, dynamics with
// generalized-alpha (GeneralizedAlpha.hpp), Dirichlet values with time functions, dead and
// follower loads, body force, the FSI coupling load on an interface face set, and registered
// Newton contributions (contact; core/nonlinear/NewtonContribution.hpp) inside the same Newton
// loop.
//
// Calling order per time (or load) step, as core::Field prescribes:
//   prepare_step(t_new, dt)              boundary values and dead loads at t_new, predictor
//                                        (prescribed-value increments: tangent predictor;
//                                        statics with load increments only: load predictor)
//   solve_step(input, output)            input.forces on the interface nodes (may be empty);
//                                        Newton; output = interface positions and velocities
//   commit_step() | reject_step()
//   monitor(row), write_output(t)
// Monolithic coupling instead calls, inside its own Newton loop, set_interface_forces(),
// update_pattern() (true: rebuild the global pattern from tangent()), evaluate(r, A_dd) with r
// the structure's segment of the global residual and A_dd its block of the global matrix
// (core::BlockMatrix::block), and apply_increment(dx); the residual's derivative with respect to
// the interface forces is -interface_force_weight() on the interface DOFs. The DOF map names
// the index sets "dirichlet", "interface" and "interior" (free DOFs off the interface).
// Contributions are registered with add_contribution() before the first step; the field runs
// the ContributionSet loops (begin_step in prepare_step, evaluate after its own assembly,
// recover in apply_increment, commit/reject/save/load with the step). They need the field's own
// tangent (they combine its rows): a field with contributions evaluates into tangent() only.
//
// Residual over the free equations (all vectors over all DOFs, restricted at the end):
//   statics:   R = f(d) - f_ext(t) - f_Gamma                                       + R_c
//   dynamics:  R = M a_{n+1-alpha_m} + (1-alpha_f) f(d_{n+1}) + alpha_f f(d_n)
//                  - (1-alpha_f)(f_ext + f_Gamma)_{n+1} - alpha_f (f_ext + f_Gamma)_n + R_c
// where f(d) = f_int(d) - f_follower(d), and R_c is what the contributions add to the complete
// residual with the weights weight_new = 1 - alpha_f, weight_old = alpha_f (statics: 1, 0).
// The consistent initial acceleration of set_state() does not include them.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/fem/CellPattern.hpp"
#include "core/fem/DofMap.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/field/Field.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/la/MatrixBlock.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/mesh/Mesh.hpp"
#include "core/mesh/PointLocator.hpp"
#include "core/nonlinear/ContributionSet.hpp"
#include "core/nonlinear/NewtonSolver.hpp"
#include "structure/GeneralizedAlpha.hpp"
#include "structure/StructureConfig.hpp"

namespace fsci::core {
class XdmfWriter;
}

namespace fsci::structure {

class StructureField final : public core::Field {
 public:
  explicit StructureField(StructureConfig cfg);
  ~StructureField() override;
  StructureField(const StructureField&) = delete;
  StructureField& operator=(const StructureField&) = delete;

  // ---- core::Field ----
  std::string name() const override { return "structure"; }
  void prepare_step(double t_new, double dt) override;
  core::SolveReport solve_step(const core::InterfaceData& input,
                               core::InterfaceData& output) override;
  void commit_step() override;
  void reject_step() override;
  std::vector<std::string> monitor_columns() const override;
  int num_dofs() const override { return dofs_.num_dofs(); }
  void monitor(std::map<std::string, double>& row) const override;
  void open_output(const std::string& dir, bool resume, double resume_time) override;
  void write_output(double t) override;
  void save(core::Checkpoint& cp) const override;
  void load(const core::Checkpoint& cp) override;

  // Solves the prepared step with the current interface forces (stand-alone runs).
  core::SolveReport solve();

  // ---- geometry and numbering ----
  int dim() const { return dim_; }
  bool dynamic() const { return cfg_.dynamic; }
  // All bodies in one mesh: blocks, face sets and node sets named "<body>/<name>".
  const core::Mesh& mesh() const { return mesh_; }
  const core::DofMap& dof_map() const { return dofs_; }
  int num_bodies() const { return static_cast<int>(cfg_.bodies.size()); }
  int node_offset(int body) const { return node_offset_[body]; }
  // Nodes (combined numbering) of a body's face set or node set.
  std::vector<int> boundary_nodes(const BoundaryRef& b) const;
  int dof(int node, int component) const { return dofs_.dof(0, node, component); }
  const StructureConfig& config() const { return cfg_; }

  // ---- state (vectors over all DOFs) ----
  double time() const { return t_; }
  const Eigen::VectorXd& displacement() const { return d_; }
  const Eigen::VectorXd& velocity() const { return v_; }
  const Eigen::VectorXd& acceleration() const { return a_; }
  // Per node, dim components (zeros for nodes without DOFs).
  Eigen::MatrixXd nodal(const Eigen::VectorXd& dof_vector) const;
  // Replaces the committed state (e.g. a mode shape); dynamics recomputes a consistent
  // acceleration a = M^-1 (f_ext - f(d)).
  void set_state(const Eigen::VectorXd& d, const Eigen::VectorXd& v);

  // ---- coupling ----
  // The `interface` face sets (core/field/InterfaceSurface.hpp), nullptr without; `current` =
  // reference + displacement after every solve_step(), commit, reject and load.
  const core::InterfaceSurface* interface_surface() const override {
    return cfg_.interface.empty() ? nullptr : &surface_;
  }
  const std::vector<int>& interface_nodes() const { return interface_nodes_; }
  // Consistent nodal forces, one column per interface node (rows x, y, z).
  void set_interface_forces(const Eigen::Matrix3Xd& forces);
  void interface_state(core::InterfaceData& out) const;
  double interface_force_weight() const { return cfg_.dynamic ? 1.0 - alpha_.alpha_f : 1.0; }

  // ---- monolithic access: residual and tangent A_dd at the current state ----
  int num_equations() const { return dofs_.num_equations(); }
  core::SparseMatrix& tangent() { return K_; }  // the field's pattern, for reuse
  // Residual over the free equations into r (overwritten; size num_equations()) and, unless
  // A_dd is empty, the tangent ADDED into A_dd: the field's own matrix or its block of a global
  // one, whose pattern contains tangent()'s (the matrix's owner zeroes it).
  void evaluate(Eigen::Ref<Eigen::VectorXd> r, const core::MatrixBlock& A_dd);
  // The field's own system (its Newton loop): r resized, A_dd zeroed first. With A_dd ==
  // &tangent() a pending pattern change of a contribution is applied first.
  void evaluate(Eigen::VectorXd& r, core::SparseMatrix* A_dd);
  // Rebuilds tangent()'s pattern if a contribution asks for it; true if the pattern changed (a
  // monolithic owner then rebuilds its global pattern before assembling).
  bool update_pattern();
  void apply_increment(const Eigen::VectorXd& dx, double scale = 1.0);
  bool symmetric_tangent() const;

  // Registers a Newton term: rebuilds the pattern, and moves the automatic linear solver
  // choice from CHOLMOD to UMFPACK when the term makes the tangent unsymmetric.
  void add_contribution(std::shared_ptr<core::NewtonContribution> c) override;
  const core::ContributionSet& contributions() const { return contributions_; }
  // What a contribution sees of the current state (valid until the state changes).
  core::NewtonContext newton_context() const;

  // ---- diagnostics ----
  double kinetic_energy() const;  // 1/2 v^T M v
  double strain_energy() const;   // int Psi dV at the current displacement
  const core::NewtonResult& last_newton() const { return newton_result_; }
  // Residual at the constrained DOFs after the last evaluation: the support reactions.
  const Eigen::VectorXd& full_residual() const { return R_; }
  const core::SparseMatrix& mass_matrix() const { return M_all_; }  // over all DOFs
  const GeneralizedAlpha& integrator() const { return alpha_; }
  const core::LinearSolver& linear_solver() const { return newton_->linear_solver(); }
  // Cauchy stress per cell (9 values, row-major 3 x 3, volume average) and von Mises.
  void cell_stress(std::vector<double>& sigma, std::vector<double>& von_mises) const;
  // The value a monitor would report (tests use it directly).
  double monitor_value(const MonitorConfig& m) const;

 private:
  struct Block;
  struct SurfaceLoad;
  struct DirichletDof {
    int dof;
    const ScalarFunction* value;
    Eigen::Vector3d X;
  };
  class NewtonAdapter;

  StructureConfig cfg_;
  int dim_ = 2;
  core::Mesh mesh_;
  std::vector<int> node_offset_;
  core::DofMap dofs_;
  std::vector<Block> blocks_;
  std::vector<SurfaceLoad> follower_, dead_;
  std::vector<DirichletDof> dirichlet_;
  core::InterfaceSurface surface_;
  std::vector<int> interface_nodes_;  // = surface_.nodes
  core::ContributionSet contributions_;
  int newton_iteration_ = 0;  // of the evaluation in progress (-1: a predictor)
  bool dead_loads_time_dependent_ = false;
  GeneralizedAlpha alpha_;

  core::SparseMatrix K_, M_eq_, M_all_;
  core::SubmatrixMap mass_map_;  // M_eq_ into the evaluate() target
  std::unique_ptr<core::NewtonSolver> newton_;
  std::unique_ptr<NewtonAdapter> adapter_;
  core::NewtonResult newton_result_;

  double t_ = 0.0, t_new_ = 0.0, dt_ = 1.0;
  bool step_prepared_ = false;
  Eigen::VectorXd d_, v_, a_, dn_, vn_, an_;
  Eigen::VectorXd fstate_, fstate_n_, fext_, fext_n_, fcoup_, fcoup_n_, R_, work_;
  mutable std::optional<core::PointLocator> locator_;
  std::unique_ptr<core::XdmfWriter> writer_;
  // Set by the assembly when an element inverts (det F <= 0) during an evaluation.
  std::string inverted_message_;
  // Tangent predictor: increments of the prescribed DOFs and the product K_fc dd_c.
  const Eigen::VectorXd* predictor_dd_ = nullptr;
  Eigen::VectorXd* predictor_y_ = nullptr;
  Eigen::VectorXd pred_dd_, pred_y_, pred_r_, pred_x_, d_start_;
  // The linear solver holds the factorization of the last converged solve() (load predictor),
  // of the tangent at d_factored_; a checkpoint stores that state so a restart refactorizes
  // the same matrix and continues bitwise.
  bool factor_current_ = false;
  Eigen::VectorXd d_factored_;
  // Refactorize the tangent at the checkpoint's d_factored_ (statics with the load predictor).
  void restore_factorization(const Eigen::VectorXd& d_factored);

  // setup (StructureField.cpp)
  void build_mesh_and_dofs();
  void build_blocks();
  void build_loads();
  bool build_pattern();  // true if the pattern changed
  void initialize_state();
  void apply_dirichlet(double t);
  // Returns false when no prescribed value changes over the step (nothing done).
  bool tangent_predictor();
  // Statics with changed loads: d = d_n + K^-1 (f_ext + f_Gamma - f(d_n)) with the factorization
  // of the last converged step's final Newton iteration (no assembly, no factorization).
  void load_predictor();
  // assembly (StructureAssembly.cpp)
  // The couplings of the field's cells (by equation: the tangent; by DOF: the mass).
  void add_cell_couplings(core::SparsityBuilder& builder, core::ScatterBy by) const;
  void assemble_state_forces(Eigen::VectorXd& f, const core::MatrixBlock& K, double k_scale);
  void assemble_dead_loads(double t, Eigen::VectorXd& f) const;
  void assemble_mass();
  void consistent_acceleration();
  // Re-start the contributions at the beginning of the step (begin_step), with the predictor's
  // change of the displacement d_ - dn_ recovered.
  void begin_contributions_step();
  void update_interface_surface();
};

}  // namespace fsci::structure
