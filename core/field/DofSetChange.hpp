#pragma once
// Fields whose DOF set changes between steps: the XFEM fluid enriches and drops nodes as the
// interface moves, contact adds multipliers as its active set grows. The lifecycle:
//
//   prepare_step(t_new, dt), when the field finds that the new step has another DOF set:
//     1. rebuild    a new DofMap over the new cells (add_field, distribute, constrain,
//                   number_equations), keeping the old one until the transfer is done;
//     2. transfer   every history vector by (field, node, component):
//                   DofTransfer tr(old_dofs, new_dofs); u_n = tr.apply(u_n, fill): DOFs of both
//                   sets keep their values bitwise, new ones take `fill` (or what the field
//                   writes there after, e.g. an extrapolation);
//     3. re-pattern build_pattern() for the new numbering; the matrix's pattern_id() changes,
//                   so the linear solver redoes its symbolic analysis (only then).
//   reject_step(): back to the step's start, i.e. to the old DOF set and its history (a field
//                   keeps both until commit_step()).
//   write_output(): XdmfWriter::set_mesh() with the new output topology before write_step():
//                   a new grid in the series (core/io/XdmfWriter.hpp).
//   save() / load(): the checkpoint holds the DOF set's description (e.g. the active cells, as
//                   ids_to_vector()) beside the vectors; load() rebuilds steps 1 and 3 from it
//                   before it restores the vectors, which have the changed set's sizes.
//
// tests/core/field/changing_dof_set_test.cpp is a field that goes through all of it.
#include <Eigen/Dense>
#include <vector>

#include "core/fem/DofMap.hpp"

namespace fsci::core {

// Moves vectors from one DOF numbering to another of the same fields on the same node ids.
class DofTransfer {
 public:
  // Throws std::invalid_argument if the maps' fields (name, components) or node counts differ.
  DofTransfer(const DofMap& from, const DofMap& to);
  // A vector of `to`'s size: from's value where (field, node, component) exists in both, else
  // `fill`. Throws std::invalid_argument if `old` does not have from's size.
  Eigen::VectorXd apply(const Eigen::VectorXd& old, double fill = 0.0) const;
  // Per DOF of `to`: the DOF of `from` at the same place, or -1 (a new DOF).
  const std::vector<int>& source() const { return source_; }
  int num_kept() const { return kept_; }
  int num_added() const { return static_cast<int>(source_.size()) - kept_; }
  int num_dropped() const { return from_size_ - kept_; }
  bool identity() const;  // the same DOFs in the same order

 private:
  std::vector<int> source_;
  int kept_ = 0, from_size_ = 0;
};

// Integer lists (active cells, enriched nodes) in a checkpoint's vectors: exact for ids below
// 2^53; vector_to_ids() throws std::invalid_argument on a value that is not a whole number.
Eigen::VectorXd ids_to_vector(const std::vector<int>& ids);
std::vector<int> vector_to_ids(const Eigen::VectorXd& v);

}  // namespace fsci::core
