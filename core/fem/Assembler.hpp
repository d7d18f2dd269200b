#pragma once
// Generic element loop: gather a cell's DOFs, let a kernel fill the element matrix and vector,
// scatter them into the global system by equation number. It knows no physics: the kernel is
// any callable `kernel(int cell, std::span<const int> dofs, ElementSystem& out)`.
//
//   SparseMatrix K; build_pattern(mesh, dofs, K);        // once per DOF numbering
//   K.set_zero(); r.setZero();
//   assemble(mesh.blocks[0], dofs, kernel, &K, &r);      // every Newton iteration
#include <Eigen/Dense>
#include <span>
#include <vector>

#include "core/fem/DofMap.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::core {

struct ElementSystem {
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMatrix K;        // n x n; row = test function, column = trial DOF
  Eigen::VectorXd r;  // n
  bool has_matrix = true;
  void resize(int n, bool with_matrix) {
    has_matrix = with_matrix;
    if (r.size() != n) r.resize(n);
    r.setZero();
    if (with_matrix) {
      if (K.rows() != n) K.resize(n, n);
      K.setZero();
    }
  }
};

// Pattern of all cell couplings of the DofMap's fields over the mesh's volume blocks.
void build_pattern(const Mesh& mesh, const DofMap& dofs, SparseMatrix& out);

template <class Kernel>
void assemble(const CellBlock& block, const DofMap& dofs, Kernel&& kernel, SparseMatrix* K,
              Eigen::VectorXd* r) {
  const int n = dofs.cell_num_dofs(block.type);
  std::vector<int> gdofs(n), eqs(n);
  ElementSystem es;
  for (int c = 0; c < block.num_cells(); ++c) {
    dofs.cell_dofs(block.cell(c), block.type, gdofs.data());
    es.resize(n, K != nullptr);
    kernel(c, std::span<const int>(gdofs), es);
    for (int i = 0; i < n; ++i) eqs[i] = gdofs[i] < 0 ? -1 : dofs.equation(gdofs[i]);
    if (K) K->add(eqs, es.K.data());
    if (r)
      for (int i = 0; i < n; ++i)
        if (eqs[i] >= 0) (*r)[eqs[i]] += es.r[i];
  }
}

}  // namespace fsci::core
