#pragma once
// The sparsity a cell loop scatters into (core/fem/CellLoop.hpp): every DOF of a cell couples
// with every other DOF of that cell. Rows and columns are numbered by equation (a Newton
// tangent over the free equations) or by global DOF (a matrix over all DOFs, e.g. a mass the
// inertial force needs at prescribed DOFs too).
//
//   core::SparsityBuilder b(dofs.num_equations());
//   for (const CellBlock* cells : my_blocks) core::add_cell_couplings(b, *cells, dofs);
//   contributions.extend_pattern(b, ctx);   // further entries, e.g. contact
//   const bool changed = b.build(K);        // pattern id kept when unchanged
//
// build_pattern() is the shorthand for all volume blocks of a mesh by equation.
#include <span>

#include "core/fem/DofMap.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::core {

// Where an element row goes: its equation (dofs.equation(dof)), its global DOF, or map[dof].
enum class ScatterBy { equation, dof, map };

// Adds the couplings of the cells of `cells` (DofMap element order of all fields) to `builder`,
// by equation or by global DOF (ScatterBy::map is not a pattern numbering). subset: empty for
// every cell of the block, else these cell indices (as CellSource::subset: e.g. the cells of a
// cut mesh that hold fluid).
void add_cell_couplings(SparsityBuilder& builder, const CellBlock& cells, const DofMap& dofs,
                        ScatterBy by = ScatterBy::equation, std::span<const int> subset = {});

// The pattern of all cell couplings of the DofMap's fields over the mesh's blocks, by equation.
void build_pattern(const Mesh& mesh, const DofMap& dofs, SparseMatrix& out);

}  // namespace fsci::core
