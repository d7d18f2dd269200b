#pragma once
// Monolithic coupling: Newton on the coupled system of the structure, the ALE fluid and its
// mesh motion, one core::BlockMatrix with the blocks "structure", "fluid" and "mesh": each field
// evaluates straight into its diagonal block (evaluate(r, A.block(k, k))), the coupling adds the
// interface and shape-derivative terms and the mesh motion's matrix; one linear solve per
// iteration, by one factorization (UMFPACK, the default) or block-preconditioned GMRES
// (coupling.monolithic.linear_solver: block-gauss-seidel | block-jacobi,
// core/la/BlockKrylovSolver.hpp). No physics is written here: the structure's tangent, the
// fluid's Jacobian, its element matrices at the interface and its shape derivatives, and the
// mesh motion's matrix come from the kernels the partitioned coupling runs through the fields'
// solve_step().
//
// Unknowns: the structure's free equations s, the fluid's free equations f (its interface
// velocity DOFs are not unknowns) and the interior mesh motion m. The interface is condensed
// into the structure's unknowns (no Lagrange multiplier): with the consistent mapping M (fluid
// interface nodes from structure interface nodes, coupling/mapping/), the fluid's interface
// displacement is d_G = M d_s, its interface velocity the grid velocity alpha d_G - h there
// (alpha = alpha0 of the fluid's time scheme, 0 when stationary), and the fluid's residual rows
// of the interface velocity DOFs (minus the interface forces) enter the structure's rows through
// w M^T (w = the structure integrator's weight of the new forces, 1 - alpha_f; 1 in statics):
//
//   [ K_s + w M^T (alpha J_GG + D_GG) M    w M^T J_Gf     w M^T D_Gm ] [ds]     [ r_s ]
//   [     (alpha J_fG + D_fG) M              J_ff           D_fm     ] [df] = - [ r_f ]
//   [          K_mG M                         0             K_mm     ] [dm]     [ r_m ]
//
// J the fluid's Jacobian (rows and columns: free equations f and interface DOFs G), D the shape
// derivatives (the fluid residual's derivative with respect to the node displacements, grid
// velocity included; columns: interior mesh nodes m and interface nodes G), K_m the mesh
// motion's pseudo-elastic matrix. coupling.monolithic.shape_derivatives: false drops D: the
// Newton is then inexact, converges linearly (about like the plain Dirichlet-Neumann
// iteration on the mesh motion) to the same solution; with D it converges quadratically.
//
// Convergence: core::NewtonSolver with the blocks displacement, velocity, pressure and mesh, the
// tolerances of the fields' own Newton (solver.*.newton) per block, max_iterations and the
// relative residual tolerance of coupling.monolithic. A cell that inverts, a failed linear
// solve or a non-finite residual fail the step (the fields go back to the step's start).
//
// Monitor: linear_iterations, the block GMRES iterations of the step (0 with the direct solve).
//
// Calling order (CouplingAlgorithm): construct (checks the fields, builds the pattern once);
// per step solve_step(t, dt) -> commit_step() | reject_step().
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/la/BlockSystem.hpp"
#include "core/la/MatrixBlock.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/nonlinear/NewtonSolver.hpp"
#include "coupling/CouplingAlgorithm.hpp"
#include "coupling/CouplingParams.hpp"
#include "coupling/mapping/InterfaceMapping.hpp"
#include "fluid/CellBlocks.hpp"

namespace fsci::core {
class BlockKrylovSolver;
}
namespace fsci::structure {
class StructureField;
}
namespace fsci::fluid {
class FluidField;
}

namespace fsci::coupling {

class Monolithic final : public CouplingAlgorithm {
 public:
  // map: consistent, from the structure's interface (source) to the fluid's (target). Throws
  // std::invalid_argument when a field cannot be coupled monolithically (the reason named).
  Monolithic(structure::StructureField& structure, fluid::FluidField& fluid,
             const CouplingParams& params, InterfaceMapping map);
  ~Monolithic() override;
  std::string name() const override;
  void initialize(double /*t_start*/) override {}
  CouplingReport solve_step(double t_new, double dt) override;
  void commit_step() override;
  void reject_step() override;
  // The fields hold the whole state: the coupling keeps nothing between steps.
  void save(core::Checkpoint&) const override {}
  void load(const core::Checkpoint&) override {}
  std::vector<std::string> monitor_columns() const override;
  void monitor(std::map<std::string, double>& row) const override;
  // The last step's Newton (residual norms per iteration and block).
  const core::NewtonResult& last_newton() const { return newton_result_; }

 private:
  class System;
  // Where a fluid row or column (extended index: free equation, or nf + interface DOF) or a
  // fluid node displacement goes in the coupled system, with its weight.
  struct Target {
    int index;
    double weight;
  };

  structure::StructureField& s_;
  fluid::FluidField& f_;
  CouplingParams p_;
  InterfaceMapping map_;
  int dim_ = 2, ns_ = 0, nf_ = 0, nm_ = 0, n_ = 0;
  std::vector<int> ext_;                    // fluid global DOF -> extended index, or -1
  std::vector<std::vector<Target>> iface_;  // interface DOF k * dim + i -> structure equations
  std::vector<int> motion_eq_;              // fluid node * dim + i -> mesh equation, or -1
  std::vector<int> motion_iface_;           // fluid node * dim + i -> interface DOF, or -1
  // Interface DOF k * dim + i takes the grid velocity (0: a fluid dirichlet entry owns it, its
  // velocity does not follow the structure).
  std::vector<char> iface_coupled_;
  std::unique_ptr<core::BlockMatrix> A_;  // blocks structure (s), fluid (f), mesh (m)
  core::SubmatrixMap mesh_map_;           // K_mm into the mesh block
  const core::BlockKrylovSolver* block_solver_ = nullptr;  // owned by newton_; null: direct
  long linear_iterations_ = 0;                             // of the last step
  std::unique_ptr<core::NewtonSolver> newton_;
  std::unique_ptr<System> system_;
  core::NewtonResult newton_result_;
  fluid::CellBlocks iface_blocks_, shape_blocks_;
  Eigen::VectorXd d_mesh_;  // node displacements of the fluid mesh (dim per node)
  std::string motion_failure_;

  void build_pattern();
  // Everything but the fields' own diagonal blocks: the interface and shape-derivative terms
  // and the mesh motion (the fields have evaluated into A's blocks before).
  void assemble_coupling(core::BlockMatrix& A);
  // The fluid mesh for the structure's current interface displacement: interface nodes from
  // M d_s, interior from d_mesh_ (or solved by the mesh motion when solve_interior).
  bool move_fluid_mesh(bool solve_interior);
  template <class F>
  void for_row(int ext_row, F&& f) const;  // f(global row, weight) without w
  template <class F>
  void for_motion(int node_dof, F&& f) const;  // f(global column, weight)
};

}  // namespace fsci::coupling
