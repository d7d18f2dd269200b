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
};

}  // namespace fsci::core
