#pragma once
// The one cell loop of every field (as MFEM's forms call their integrators): for each cell of a
// block, gather the coordinates of its nodes, its DOFs and equations and the values of the
// state vectors at them; call the kernel on the quadrature rule the caller provides for that
// cell; scatter the element vector and matrix into the target. It knows no physics.
//
// Calling order (per block, once the cell type is known at compile time, core/fem/CellDispatch):
//   core::CellSource src(block, dofs, mesh.coords.data());  src.states = {&x, &history};
//   core::CellTarget tgt(J, ScatterBy::equation, r.data(), ScatterBy::equation);
//   core::cell_loop<T, D, ND>(src, core::uniform_rule(tab), kernel, tgt);
// with kernel(const core::Cell<NN, D, ND>& cell, const Rule& rule, double* Re, double* Ke)
// adding into the zeroed element vector Re (ND) and, when Ke is not null, the row-major
// element matrix Ke (ND x ND). The kernel may also post-process them before the scatter
// (scale, condense, record): it sees the cell's DOFs and equations.
//
// Quadrature: `rules(cell)` returns what the kernel integrates with, per cell (any type the
// kernel takes: a Tabulation, or the fluid's velocity and pressure tabulations). A standard block
// passes uniform_rule(tabulation), one for all cells; a cut cell (XFEM) returns the tabulation
// of its own integration points and weights (core::tabulate(type, xi, w) builds one) and the
// whole-cell rule otherwise; cells that are not integrated at all are left out through
// CellSource::subset. The test tests/core/fem/cell_loop_test.cpp integrates with both.
//
// Scatter: the vector by equation (a Newton residual) or by global DOF (forces over all DOFs,
// support reactions); the matrix by equation (a tangent) or by DOF (a mass over all DOFs), into
// a core::MatrixBlock: the field's own matrix or its block of a monolithic one; or both through
// a DOF map into a monolithic numbering. The pattern is core/fem/CellPattern's. The loop adds
// through MatrixBlock::add_square<ND>; the checked scatter (Debug, sanitizers) names the line
// that called cell_loop.
//
// Sizes are compile-time (T, D, ND); everything per cell lives on the stack: nothing is
// allocated in the loop and no virtual function is called.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <source_location>
#include <span>
#include <stdexcept>
#include <string>

#include "core/fem/CellPattern.hpp"
#include "core/fem/CellType.hpp"
#include "core/fem/DofMap.hpp"
#include "core/la/MatrixBlock.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::core {

inline constexpr int kMaxCellStates = 3;

// The cells and where their data come from.
struct CellSource {
  CellSource(const CellBlock& c, const DofMap& d, const double* x)
      : cells(&c), dofs(&d), coords(x) {}
  const CellBlock* cells = nullptr;
  const DofMap* dofs = nullptr;
  const double* coords = nullptr;  // 3 per node: Mesh::coords, or current (ALE) coordinates
  // State vectors over all global DOFs whose cell values the kernel gets (null: unused).
  std::array<const Eigen::VectorXd*, kMaxCellStates> states{};
  // -1: the cell's DOFs of all fields in DofMap element order; f >= 0: field f's DOFs only,
  // node-major (a * components + c), e.g. the velocity of a fluid face.
  int field = -1;
  std::span<const int> subset;  // empty: every cell of the block; else these cell indices
};

struct CellTarget {
  CellTarget() = default;  // nothing scattered: a kernel that only records
  CellTarget(const MatrixBlock& K, ScatterBy K_by, double* r = nullptr,
             ScatterBy r_by = ScatterBy::equation)
      : matrix(K), matrix_by(K_by), vector(r), vector_by(r_by) {}
  static CellTarget vector_only(double* r, ScatterBy by) { return {MatrixBlock(), by, r, by}; }
  MatrixBlock matrix;  // empty: no matrix
  ScatterBy matrix_by = ScatterBy::equation;
  double* vector = nullptr;  // null: no vector
  ScatterBy vector_by = ScatterBy::equation;
  // ScatterBy::map: global DOF -> row of the target (-1: skipped), for the matrix and the vector;
  // e.g. a field whose interface DOFs are slaved to another field's unknowns writes its
  // couplings straight into a monolithic matrix (MatrixBlock of the whole matrix).
  const int* map = nullptr;
  // Compute the element matrix even without a matrix target (a kernel that condenses needs it).
  bool element_matrix = false;
};

// What the kernel sees of one cell.
template <int NN, int D, int ND>
struct Cell {
  int index = 0;               // cell index in the block
  const int* nodes = nullptr;  // NN node ids
  const int* dofs = nullptr;   // ND global DOFs (-1: the node carries no such DOF)
  const int* eqs = nullptr;    // ND equations (-1: constrained or no DOF)
  const double* X = nullptr;   // NN x D coordinates, X[a * D + i]
  std::array<const double*, kMaxCellStates> values{};  // ND values per state (0 where no DOF)
};

// One rule for every cell of the block.
template <class Rule>
auto uniform_rule(const Rule& rule) {
  return [&rule](int) -> const Rule& { return rule; };
}

// DOFs per cell the loop gathers (the ND a caller instantiates must match it).
inline int cell_loop_dofs(const DofMap& dofs, CellType t, int field) {
  return field < 0 ? dofs.cell_num_dofs(t) : cell_num_nodes(t) * dofs.field(field).components;
}

template <CellType T, int D, int ND, class Rules, class Kernel>
void cell_loop(const CellSource& src, Rules&& rules, Kernel&& kernel, const CellTarget& target,
               std::source_location where = std::source_location::current()) {
  constexpr int NN = cell_num_nodes(T);
  const CellBlock& cells = *src.cells;
  const DofMap& dofs = *src.dofs;
  if (cells.type != T || cell_loop_dofs(dofs, T, src.field) != ND)
    throw std::logic_error("cell_loop: block '" + cells.name + "' (" +
                           std::string(cell_name(cells.type)) + ", " +
                           std::to_string(cell_loop_dofs(dofs, cells.type, src.field)) +
                           " DOFs per cell) instantiated as " + std::string(cell_name(T)) +
                           " with " + std::to_string(ND));
  const bool with_matrix = static_cast<bool>(target.matrix) || target.element_matrix;
  const int nc = src.field >= 0 ? dofs.field(src.field).components : 0;
  if ((target.matrix_by == ScatterBy::map || target.vector_by == ScatterBy::map) && !target.map)
    throw std::logic_error("cell_loop: ScatterBy::map without a map");
  int gd[ND], eq[ND], mapped[ND];
  double X[NN * D];
  double values[kMaxCellStates][ND];
  alignas(64) double Re[ND];
  alignas(64) double Ke[ND * ND];
  Cell<NN, D, ND> cell;
  cell.X = X;
  cell.dofs = gd;
  cell.eqs = eq;
  for (int s = 0; s < kMaxCellStates; ++s) cell.values[s] = src.states[s] ? values[s] : nullptr;
  auto index_of = [&](ScatterBy by) -> const int* {
    return by == ScatterBy::equation ? eq : by == ScatterBy::dof ? gd : mapped;
  };
  const bool need_map = target.map != nullptr;
  const int count = src.subset.empty() ? cells.num_cells() : static_cast<int>(src.subset.size());
  for (int k = 0; k < count; ++k) {
    const int c = src.subset.empty() ? k : src.subset[k];
    const int* nodes = cells.connectivity.data() + static_cast<size_t>(c) * NN;
    if (src.field < 0) {
      dofs.cell_dofs(std::span<const int>(nodes, NN), T, gd);
    } else {
      for (int a = 0; a < NN; ++a)
        for (int i = 0; i < nc; ++i) gd[a * nc + i] = dofs.dof(src.field, nodes[a], i);
    }
    for (int i = 0; i < ND; ++i) eq[i] = gd[i] < 0 ? -1 : dofs.equation(gd[i]);
    if (need_map)
      for (int i = 0; i < ND; ++i) mapped[i] = gd[i] < 0 ? -1 : target.map[gd[i]];
    cell.index = c;
    cell.nodes = nodes;
    for (int a = 0; a < NN; ++a)
      for (int i = 0; i < D; ++i) X[a * D + i] = src.coords[3 * static_cast<size_t>(nodes[a]) + i];
    for (int s = 0; s < kMaxCellStates; ++s) {
      if (!src.states[s]) continue;
      const double* v = src.states[s]->data();
      for (int i = 0; i < ND; ++i) values[s][i] = gd[i] >= 0 ? v[gd[i]] : 0.0;
    }
    std::fill(Re, Re + ND, 0.0);
    if (with_matrix) std::fill(Ke, Ke + ND * ND, 0.0);
    kernel(cell, rules(c), Re, with_matrix ? Ke : nullptr);
    if (target.vector) {
      const int* vi = index_of(target.vector_by);
      for (int i = 0; i < ND; ++i)
        if (vi[i] >= 0) target.vector[vi[i]] += Re[i];
    }
    if (target.matrix) target.matrix.add_square<ND>(index_of(target.matrix_by), Ke, where);
  }
}

}  // namespace fsci::core
