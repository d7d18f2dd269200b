#pragma once
// Where an assembly writes its matrix: a whole SparseMatrix, or the block of a larger one that
// starts at (row_offset, col_offset) — a field's diagonal block of a monolithic system, or a
// coupling block. Element code adds through the view with its own (block-local) equation
// numbers; the view shifts them. It is a small value type, passed by const reference, and every
// add is an inline call into SparseMatrix (no virtual call in the hot loop).
//
//   field's own system:    f.evaluate(r, core::MatrixBlock(f.jacobian()));
//   monolithic system:     f.evaluate(R.block(k), A.block(k, k));  (BlockSystem.hpp)
//
// Adds go through the matrix's checked scatter (SparseMatrix.hpp): in Debug and sanitizer
// builds an entry outside the pattern aborts naming the row, column, the matrix label and the
// caller. An empty view (default-constructed) means "no matrix": residual-only assembly.
#include <cassert>
#include <source_location>
#include <span>
#include <vector>

#include "core/la/SparseMatrix.hpp"

namespace fsci::core {

class MatrixBlock {
 public:
  MatrixBlock() = default;
  explicit MatrixBlock(SparseMatrix& A) : A_(&A), rows_(A.rows()), cols_(A.cols()) {}
  MatrixBlock(SparseMatrix& A, int row_offset, int col_offset, int rows, int cols)
      : A_(&A), row_offset_(row_offset), col_offset_(col_offset), rows_(rows), cols_(cols) {
    assert(row_offset >= 0 && col_offset >= 0 && row_offset + rows <= A.rows() &&
           col_offset + cols <= A.cols());
  }
  // nullptr -> the empty view.
  static MatrixBlock of(SparseMatrix* A) { return A ? MatrixBlock(*A) : MatrixBlock(); }

  explicit operator bool() const { return A_ != nullptr; }
  SparseMatrix* matrix() const { return A_; }
  int row_offset() const { return row_offset_; }
  int col_offset() const { return col_offset_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  // The view covers all of its matrix (so value arrays of equal patterns line up).
  bool whole() const {
    return A_ && row_offset_ == 0 && col_offset_ == 0 && rows_ == A_->rows() && cols_ == A_->cols();
  }

  template <int N>
  void add_square(const int* eq, const double* K,
                  std::source_location where = std::source_location::current()) const {
    A_->add_square<N>(eq, K, row_offset_, col_offset_, where);
  }
  // Square block at idx x idx (any size; sorted once like add_square).
  void add_square(std::span<const int> idx, const double* K,
                  std::source_location where = std::source_location::current()) const {
    A_->add(idx, K, row_offset_, col_offset_, where);
  }
  void add(std::span<const int> rows, std::span<const int> cols, const double* K,
           std::source_location where = std::source_location::current()) const {
    A_->add(rows, cols, K, row_offset_, col_offset_, where);
  }
  void add_entry(int r, int c, double v,
                 std::source_location where = std::source_location::current()) const {
    if (r < 0 || c < 0) return;
    A_->add_entry(r + row_offset_, c + col_offset_, v, where);
  }
  // Position of block-local (r, c) in the matrix's value array, -1 if not in the pattern.
  int64_t find(int r, int c) const { return A_->find(r + row_offset_, c + col_offset_); }

 private:
  SparseMatrix* A_ = nullptr;
  int row_offset_ = 0, col_offset_ = 0, rows_ = 0, cols_ = 0;
};

// Adds scale * (a matrix with `sub`'s pattern) into a view whose pattern contains it, through a
// position map computed once per (sub pattern, target pattern, offsets): how a field adds a
// term it keeps as a matrix of its own (the structure's mass) into whatever target it is given.
//
//   SubmatrixMap map; map.add(M.values(), M, w, target);   // maps on first use, then reuses
class SubmatrixMap {
 public:
  void add(const double* sub_values, const SparseMatrix& sub, double scale,
           const MatrixBlock& target, std::source_location where = std::source_location::current());

 private:
  std::vector<int64_t> pos_;  // empty with identity_: same pattern, same positions
  bool identity_ = false;
  std::uint64_t sub_id_ = 0, target_id_ = 0;
  const SparseMatrix* target_ = nullptr;
  int row_offset_ = -1, col_offset_ = -1;
};

}  // namespace fsci::core
