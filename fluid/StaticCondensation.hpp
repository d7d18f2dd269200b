#pragma once
// Static condensation of the cell-interior velocity DOFs (the centre node of quad9 and hex27)
// out of the global fluid system. Pressure DOFs always stay global (the enclosed-flow
// correction of FluidField acts on the pressure equations after assembly). The centre node couples
// only to its own cell, so eliminating it per cell is exact block Gaussian elimination: Newton's
// iterates are those of the full system, while the global system loses a quarter (quad9) of
// its velocity unknowns and the factorization correspondingly more of its work.
//
// Per condensed cell with interior local DOFs I and the others B (element K, R):
//   K_s = K_BB - K_BI K_II^-1 K_IB,   R_s = R_B - K_BI K_II^-1 R_I      (assembled globally)
// and, after the global solve gives the Newton direction d_B, the interior direction
//   d_I = -(K_II^-1 R_I + K_II^-1 K_IB d_B),
// from X = K_II^-1 K_I* and y = K_II^-1 R_I kept from the last evaluation with the Jacobian.
//
// Calling order: StaticCondensation sc(mesh, dofs, dirichlet) (before dofs.number_equations(): it
// constrains the interior DOFs so they get no equation); per evaluation the assembler calls
// condense(block, cell, ...) for every cell; after the linear solve recover(dx, theta, x).
// Cells whose centre node carries a Dirichlet value are left uncondensed.
#include <Eigen/Dense>
#include <vector>

#include "core/fem/DofMap.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::fluid {

class StaticCondensation {
 public:
  // dirichlet[d] != 0 marks prescribed DOFs (they stay, and keep their cell uncondensed).
  StaticCondensation(const core::Mesh& mesh, core::DofMap& dofs,
                     const std::vector<char>& dirichlet);

  bool empty() const { return num_cells_ == 0; }
  int num_condensed_dofs() const { return num_dofs_; }

  // Condenses the element system of (block, cell) in place if the cell is condensed: K (n x n,
  // row-major) and R become K_s and R_s on the rows and columns of B; the rows and columns of
  // I are left as they are (their global DOFs have no equation). store: keep X and y for
  // recover() (evaluations with the Jacobian).
  void condense(int block, int cell, int n, double* K, double* R, bool store);

  // x += theta d on the interior DOFs, d_I from the Newton direction dx over the equations
  // (the direction applied to the free DOFs with the same theta).
  void recover(const Eigen::VectorXd& dx, double theta, Eigen::VectorXd& x) const;

 private:
  const core::DofMap& dofs_;
  std::vector<std::vector<int>> slot_;            // per block, per cell: slot or -1
  std::vector<std::vector<int>> local_interior_;  // per block: interior local DOF indices
  std::vector<int> ndof_;                         // per block: element DOFs
  std::vector<int> slot_block_;                   // per slot
  std::vector<std::vector<int>> slot_dofs_;       // per slot: the element's global DOFs
  std::vector<double> X_, y_;                     // per slot: ni x n and ni, packed
  std::vector<size_t> X_off_, y_off_;
  int num_cells_ = 0, num_dofs_ = 0;
};

}  // namespace fsci::fluid
