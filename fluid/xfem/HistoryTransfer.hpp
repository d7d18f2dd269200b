#pragma once
// History values for nodes whose DOFs are new in a step (HistoryMethod::extension,
// fluid/xfem/XfemParams.hpp): when the interface moves, a node that was in the structure at t_n
// (pinned, no meaningful value) can hold fluid at t_n+1, and the time derivative needs its u_n
// (and u_n-1, du_n/dt). Each such node gets, for every history vector, the mean of the values
// at the nodes sharing a cell with it that were active at t_n; nodes with no such neighbour take
// the mean of neighbours filled before them (breadth-first, in node order). Cheaper than a
// semi-Lagrangean transfer (Henke et al., IJNME 98, 2014) and first order in the interface
// motion per step; it is what the moving-body tests exercise.
//
// Calling order: HistoryTransfer h(mesh); per step h.extend(old_active, new_active, dofs, vectors).
#include <Eigen/Dense>
#include <vector>

#include "core/fem/DofMap.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::fluid::xfem {

class HistoryTransfer {
 public:
  explicit HistoryTransfer(const core::Mesh& mesh);
  // Fills the DOFs of nodes with new_active && !old_active in every vector; returns their count.
  int extend(const std::vector<char>& old_active, const std::vector<char>& new_active,
             const core::DofMap& dofs, const std::vector<Eigen::VectorXd*>& vectors) const;

 private:
  std::vector<int> start_, neighbours_;  // CSR: node -> nodes sharing a cell
};

}  // namespace fsci::fluid::xfem
