#pragma once
// The XFEM fluid: incompressible Navier-Stokes on a fixed background mesh cut by embedded
// interfaces (the paper, section 3). Heaviside enrichment with the fluid on one side (eq. 26-27):
// every node keeps its velocity and pressure DOFs (DOF numbers do not depend on the cut), the
// DOFs of nodes whose support holds no fluid are pinned (no equation), and only the fluid part
// of every cell is integrated. The embedded Dirichlet condition u = d_dot is imposed by the
// stress-based Lagrange multiplier (fluid/xfem/StressMultiplier.hpp) or by Nitsche's method
// (fluid/xfem/NitscheInterface.hpp), with the face ghost penalty (XfemParams.hpp) on cut cells.
//
// Calling order (core::Field; as fluid/FluidField.hpp):
//   XfemFluidField f(parse_xfem_config(node, ctx));   // DOFs, fixed-mesh data, first cut
//   per step: f.prepare_step(t_new, dt)   moves the bodies to t_new, re-cuts, rebuilds the DOF
//                                         set (pattern when it changed), gives newly physical
//                                         nodes history values (HistoryTransfer), predicts
//             f.solve_step(in, out)       coupled: takes the interface positions and velocities
//                                         (in.positions/velocities, columns = the nodes of
//                                         interface_surface()), re-cuts, extends the history to
//                                         nodes new against t_n; then Newton; `out.forces`:
//                                         consistent nodal forces on the coupled surface's nodes
//                                         (eq. 50), empty when not coupled
//             f.commit_step() | reject_step();  f.monitor(row); f.write_output(t)
// Coupled (XfemConfig::coupled_surface set by the coupling): the structure's interface surface,
// in the structure's numbering, is embedded after the config's bodies (closed by
// SurfaceClosure when it is an open polyline) and is this field's interface_surface(), so the
// coupling maps matching nodes (the identity). The fluid knows only the surface, not the
// structure. prepare_step() cuts with the surface where the last solve left it.
// Time integration, linearization and boundary conditions on the mesh boundary as in the
// body-fitted fluid. Monitors per body with a force entry: <prefix>drag, lift (side), c_d, c_l
// (c_s); and the balance of every step: fluid_volume (|Omega+|), mass_defect (int div u_h over
// Omega+), active_nodes.
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "core/fem/DofMap.hpp"
#include "core/field/Field.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/nonlinear/NewtonSolver.hpp"
#include "fluid/TimeHistory.hpp"
#include "fluid/cut/CutMesh.hpp"
#include "fluid/xfem/CutCellRules.hpp"
#include "fluid/xfem/EmbeddedInterface.hpp"
#include "fluid/xfem/StressMultiplier.hpp"
#include "fluid/xfem/SurfaceClosure.hpp"
#include "fluid/xfem/XfemConfig.hpp"

namespace fsci::core {
class PointLocator;
class XdmfWriter;
}  // namespace fsci::core

namespace fsci::fluid {
class FluidAssembler;
}

namespace fsci::fluid::xfem {

class XfemAssembler;
class HistoryTransfer;

class XfemFluidField : public core::Field {
 public:
  explicit XfemFluidField(XfemConfig config);
  ~XfemFluidField() override;
  XfemFluidField(const XfemFluidField&) = delete;
  XfemFluidField& operator=(const XfemFluidField&) = delete;

  // core::Field
  std::string name() const override { return "fluid"; }
  void prepare_step(double t_new, double dt) override;
  core::SolveReport solve_step(const core::InterfaceData& input,
                               core::InterfaceData& output) override;
  void commit_step() override;
  void reject_step() override;
  // The coupled structure's surface (current = the positions of the last solve_step), or nullptr.
  const core::InterfaceSurface* interface_surface() const override {
    return coupled_ >= 0 ? &coupled_surface_ : nullptr;
  }
  std::vector<std::string> monitor_columns() const override;
  int num_dofs() const override { return dofs_.num_dofs(); }
  void monitor(std::map<std::string, double>& row) const override;
  void open_output(const std::string& dir, bool resume, double resume_time) override;
  void write_output(double t) override;
  void save(core::Checkpoint& cp) const override;
  void load(const core::Checkpoint& cp) override;

  // Typed access (tests, benches).
  const XfemConfig& config() const { return cfg_; }
  const core::Mesh& mesh() const { return cfg_.fluid.mesh; }
  const core::DofMap& dofs() const { return dofs_; }
  const cut::CutMesh& cut_mesh() const { return *cut_; }
  const Eigen::VectorXd& state() const { return x_; }
  const core::NewtonResult& last_newton() const { return last_newton_; }
  bool node_active(int n) const { return active_[n] != 0; }
  int num_active_nodes() const;
  // Force of the fluid on body b at the current iterate (x, y, z); the coupled surface is the
  // body after the config's (coupled_body()).
  std::array<double, 3> body_force(int b);
  int coupled_body() const { return coupled_; }
  // Consistent nodal forces (eq. 50) on the coupled surface's nodes at the current iterate.
  Eigen::Matrix3Xd coupled_nodal_forces();
  // Force per area on the structure at every interface point, per cut-cell rule (3 per point).
  std::vector<std::vector<double>> interface_tractions();
  const CutCellRules& cut_rules() const { return rules_; }
  // The Jacobian at the current iterate (assembled now) over free equations.
  const core::SparseMatrix& assemble_jacobian();
  // Nodal velocity (dim per node) and pressure; zero at nodes without fluid.
  std::vector<double> nodal_velocity() const;
  std::vector<double> nodal_pressure() const;
  // Wall time of the last cut (CutMesh::cut + rules + DOF set) and of the last assembly.
  double last_cut_seconds() const { return cut_seconds_; }
  KernelParams& kernel_parameters() { return kp_; }

 private:
  class System;
  XfemConfig cfg_;
  core::DofMap dofs_;
  std::unique_ptr<XfemAssembler> assembler_;
  std::unique_ptr<FluidAssembler> boundary_;  // tractions on the mesh boundary
  std::unique_ptr<cut::CutMesh> cut_;
  std::unique_ptr<HistoryTransfer> history_;
  CutCellRules rules_;
  std::vector<StressPatch> patches_;
  std::vector<int> ghost_faces_;
  StressMultiplier::PointValues g_;
  std::vector<EmbeddedInterface> bodies_;   // the config's, then the coupled surface (closed)
  int coupled_ = -1;                        // index of the coupled surface in bodies_
  core::InterfaceSurface coupled_surface_;  // as the coupling gave it (structure numbering)
  std::unique_ptr<SurfaceClosure> closure_;
  std::unique_ptr<core::NewtonSolver> newton_;
  std::unique_ptr<System> system_;
  std::unique_ptr<core::PointLocator> locator_;
  std::unique_ptr<core::XdmfWriter> writer_;
  std::string output_dir_;
  core::SparseMatrix J_;
  KernelParams kp_;

  struct BcDof {
    int dof, node;
    const core::Expression* value;
  };
  std::vector<BcDof> bc_dofs_;
  std::vector<char> dirichlet_;  // per DOF
  std::vector<char> active_;     // per node: its support holds fluid
  std::vector<char> active_n_;   // active_ at t_n (history vectors are valid there)
  TimeHistory th_;
  std::vector<int> free_dofs_;  // equation -> DOF

  Eigen::VectorXd x_, x_n_, x_nm1_, udot_n_, hist_;
  bool has_hist_ = false;
  double t_n_ = 0, t_new_ = 0, dt_ = 0, dt_prev_ = 0;
  int steps_done_ = 0, last_iterations_ = 0, newly_active_ = 0, solves_in_step_ = 0;
  double cut_seconds_ = 0;
  core::NewtonResult last_newton_;
  std::vector<std::array<double, 3>> forces_;  // per body, last commit
  std::vector<double> point_values_;
  double fluid_volume_ = 0, mass_defect_ = 0;

  void recut(double t);
  void set_coupled_interface(const core::InterfaceData& input);
  void renumber();
  void apply_dirichlet(double t);
  void evaluate(Eigen::VectorXd& r, core::SparseMatrix* J);
  void compute_monitors();
  // Totals per body; `nodal` (if given): consistent nodal forces on the coupled surface.
  void interface_forces(std::vector<std::array<double, 3>>& totals, Eigen::Matrix3Xd* nodal);
  KernelParams kernel_params() const;
};

}  // namespace fsci::fluid::xfem
