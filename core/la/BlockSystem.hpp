#pragma once
// Block systems: named blocks of unknowns with offset maps (BlockLayout), one sparse matrix
// over all of them that every field assembles into directly (BlockMatrix), and the vector that
// goes with it (BlockVector). Blocks are contiguous ranges of the global numbering, in the
// order they were added.
//
// Calling order of a monolithic system (e.g. Turek-Hron FSI: structure, fluid, mesh motion):
//   BlockLayout L; L.add("structure", s.num_equations()); L.add("fluid", f.num_equations()); ...
//   BlockMatrix A(L);                                  // square; BlockMatrix(rows, cols) too
//   A.add_pattern("structure", "structure", s.tangent());   // each field's own pattern
//   A.add_pattern("fluid", "fluid", f.jacobian());
//   A.add_pattern("fluid", "structure", rows, cols);   // coupling entries (block-local indices)
//   A.build_pattern();                                 // once per numbering; again when a
//                                                      // field's pattern changes (same id if
//                                                      // the union did not change)
//   per Newton iteration:
//     A.set_zero();
//     s.evaluate(R.block("structure"), A.block("structure", "structure"));   // fields add
//     f.evaluate(R.block("fluid"), A.block("fluid", "fluid"));               // their blocks
//     coupling terms through A.block("fluid", "structure").add(...)
//     solver->factorize(A.matrix()); solver->solve(R.vector(), dx)   // one factorization, or
//                                    // BlockKrylovSolver(L, params): block-preconditioned GMRES
//   dx.segment(L.offset(k), L.size(k)) is field k's increment.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "core/la/MatrixBlock.hpp"
#include "core/la/SparseMatrix.hpp"

namespace fsci::core {

class BlockLayout {
 public:
  BlockLayout() = default;
  int add(std::string name, int size);  // returns the block index; names are unique
  int num_blocks() const { return static_cast<int>(names_.size()); }
  int size(int b) const { return offsets_[b + 1] - offsets_[b]; }
  int offset(int b) const { return offsets_[b]; }
  int total() const { return offsets_.back(); }
  const std::string& name(int b) const { return names_[b]; }
  int index(const std::string& name) const;  // throws std::invalid_argument if absent
  // Block of a global index.
  int block_of(int global) const;
  // Global indices of every block, in block order (what block solvers take).
  std::vector<std::vector<int>> index_sets() const;
  bool operator==(const BlockLayout& o) const {
    return names_ == o.names_ && offsets_ == o.offsets_;
  }

 private:
  std::vector<std::string> names_;
  std::vector<int> offsets_{0};
};

class BlockMatrix {
 public:
  explicit BlockMatrix(BlockLayout layout, std::string label = "block system");
  BlockMatrix(BlockLayout rows, BlockLayout cols, std::string label = "block system");

  const BlockLayout& row_layout() const { return rows_; }
  const BlockLayout& col_layout() const { return cols_; }

  // Pattern: the union of the blocks' patterns. add_pattern(sub) takes a field's own matrix
  // (block-local); the span version adds the dense coupling rows x cols (block-local indices,
  // negative ones skipped). build_pattern() returns whether the global pattern changed.
  void add_pattern(int bi, int bj, const SparseMatrix& sub);
  void add_pattern(const std::string& bi, const std::string& bj, const SparseMatrix& sub) {
    add_pattern(rows_.index(bi), cols_.index(bj), sub);
  }
  void add_pattern(int bi, int bj, std::span<const int> rows, std::span<const int> cols);
  void add_entry_pattern(int bi, int bj, int r, int c);
  bool build_pattern();

  // The view a field assembles into (block-local equation numbers).
  MatrixBlock block(int bi, int bj) {
    return MatrixBlock(A_, rows_.offset(bi), cols_.offset(bj), rows_.size(bi), cols_.size(bj));
  }
  MatrixBlock block(const std::string& bi, const std::string& bj) {
    return block(rows_.index(bi), cols_.index(bj));
  }
  void set_zero() { A_.set_zero(); }
  SparseMatrix& matrix() { return A_; }
  const SparseMatrix& matrix() const { return A_; }
  // Copy of one block (tests, diagnostics; not for the hot path).
  SparseMatrixType extract(int bi, int bj) const;

 private:
  BlockLayout rows_, cols_;
  SparseMatrix A_;
  std::optional<SparsityBuilder> builder_;
  SparsityBuilder& builder();
};

class BlockVector {
 public:
  explicit BlockVector(BlockLayout layout)
      : layout_(std::move(layout)), v_(Eigen::VectorXd::Zero(layout_.total())) {}
  const BlockLayout& layout() const { return layout_; }
  Eigen::VectorXd& vector() { return v_; }
  const Eigen::VectorXd& vector() const { return v_; }
  auto block(int b) { return v_.segment(layout_.offset(b), layout_.size(b)); }
  auto block(int b) const { return v_.segment(layout_.offset(b), layout_.size(b)); }
  auto block(const std::string& name) { return block(layout_.index(name)); }
  auto block(const std::string& name) const { return block(layout_.index(name)); }
  void set_zero() { v_.setZero(); }

 private:
  BlockLayout layout_;
  Eigen::VectorXd v_;
};

}  // namespace fsci::core
