#pragma once
// Degrees of freedom on the nodes of a mesh, for one or more fields (e.g. velocity with
// `dim` components on every node and pressure with 1 component on vertex nodes only).
//
// Calling order: add_field()... -> distribute() -> constrain()... -> number_equations().
// Global DOFs are interleaved per node (all fields of node 0, then node 1, ...). Constrained
// (Dirichlet) DOFs keep their global index but get no equation: `equation(dof) == -1`. Systems
// are assembled over equations only, so symmetric problems stay symmetric and the prescribed
// values live in the solution vector, not in the matrix.
//
// Element-local ordering (what kernels see): for each field in order, for each cell node that
// carries the field (in cell node order), for each component.
//
// Index sets: the field-wise sets the block solvers and the monolithic coupling ask for (the
// DOFs of one field, e.g. velocity and pressure; the constrained ones; those on given nodes) are
// computed from the numbering; a field may also name sets of its own ("interface", "interior",
// "dirichlet") with define_index_set(). Named sets hold global DOFs, so they stay valid across
// number_equations(); distribute() clears them (a new numbering).
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/mesh/Mesh.hpp"

namespace fsci::core {

enum class NodeSubset { all, vertices };

struct FieldSpec {
  std::string name;
  int components = 1;
  NodeSubset nodes = NodeSubset::all;
};

class DofMap {
 public:
  DofMap() = default;
  int add_field(const FieldSpec& spec);  // returns the field index
  void distribute(const Mesh& mesh);     // numbers the global DOFs

  int num_fields() const { return static_cast<int>(fields_.size()); }
  const FieldSpec& field(int f) const { return fields_[f]; }
  int num_nodes() const { return num_nodes_; }
  int num_dofs() const { return num_dofs_; }
  // Global DOF of (field, node, component); -1 when the node does not carry the field.
  int dof(int field, int node, int comp) const {
    int base = first_[static_cast<size_t>(node) * fields_.size() + field];
    return base < 0 ? -1 : base + comp;
  }
  bool node_has_field(int field, int node) const {
    return first_[static_cast<size_t>(node) * fields_.size() + field] >= 0;
  }

  // Constraints. Re-numbering equations invalidates sparsity patterns built before.
  void constrain(int dof) { constrained_[dof] = 1; }
  void unconstrain_all();
  bool is_constrained(int dof) const { return constrained_[dof] != 0; }
  void number_equations();
  int num_equations() const { return num_equations_; }
  int equation(int dof) const { return equation_[dof]; }
  const std::vector<int>& equations() const { return equation_; }
  // Number of times number_equations() ran; patterns remember the value they were built for.
  int numbering_version() const { return numbering_version_; }

  // ---- index sets (sorted global DOFs unless said otherwise) ----
  std::vector<int> field_dofs(int field) const;
  std::vector<int> constrained_dofs() const;
  std::vector<int> free_dofs() const;  // equation e -> its DOF is free_dofs()[e]
  // DOFs on the given nodes, of one field or (field = -1) of all.
  std::vector<int> node_dofs(std::span<const int> nodes, int field = -1) const;
  // Equations of the given DOFs, constrained ones dropped, in the given order.
  std::vector<int> equations_of(std::span<const int> dofs) const;
  // The equations of one field (e.g. the velocity or pressure rows of a fluid system).
  std::vector<int> field_equations(int field) const { return equations_of(field_dofs(field)); }
  void define_index_set(const std::string& name, std::vector<int> dofs);  // sorts, dedupes
  bool has_index_set(const std::string& name) const;
  const std::vector<int>& index_set(const std::string& name) const;  // throws if absent
  std::vector<int> index_set_equations(const std::string& name) const {
    return equations_of(index_set(name));
  }

  // Global DOFs of one cell in element-local order; returns the count written.
  int cell_dofs(std::span<const int> cell_nodes, CellType type, int* out) const;
  int cell_num_dofs(CellType type) const;
  // Offsets of each field's block in the element-local vector, and its node count.
  int cell_field_offset(CellType type, int field) const;
  int cell_field_nodes(CellType type, int field) const;

 private:
  std::vector<FieldSpec> fields_;
  int num_nodes_ = 0, num_dofs_ = 0, num_equations_ = 0, numbering_version_ = 0;
  std::vector<int> first_;  // [node*num_fields + field] -> first dof or -1
  std::vector<char> constrained_;
  std::vector<int> equation_;
  std::map<std::string, std::vector<int>> index_sets_;
};

}  // namespace fsci::core
