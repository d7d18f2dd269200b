#pragma once
// A square sparse matrix with a fixed pattern (compressed column storage) whose values are
// overwritten each assembly. The pattern is built once per DOF numbering and reused: element
// contributions are added at positions found in the pattern, never through triplets.
//
// `pattern_id()` changes only when the pattern is rebuilt; solvers keep their symbolic
// factorization while it stays the same.
#include <Eigen/SparseCore>
#include <cstdint>
#include <span>
#include <vector>

namespace fsci::core {

using SparseMatrixType = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SparseMatrix {
 public:
  SparseMatrix() = default;
  // Pattern from per-column sorted, unique row lists (size n each).
  void set_pattern(int n, const std::vector<std::vector<int>>& columns);
  void set_pattern(const SparseMatrixType& pattern_source);  // copies the pattern, zero values

  int rows() const { return static_cast<int>(A_.rows()); }
  int64_t nonzeros() const { return A_.nonZeros(); }
  std::uint64_t pattern_id() const { return pattern_id_; }
  bool symmetric() const { return symmetric_; }
  void set_symmetric(bool s) { symmetric_ = s; }  // a hint for solvers (CHOLMOD, CG)

  void set_zero();
  // Adds the dense block K (row-major, rows.size() x cols.size()) at rows x cols; entries whose
  // row or column index is negative (constrained DOFs) are skipped.
  void add(std::span<const int> rows, std::span<const int> cols, const double* K);
  void add(std::span<const int> idx, const double* K) { add(idx, idx, K); }
  void add_entry(int r, int c, double v);
  // Position of (r, c) in the value array, -1 if not in the pattern.
  int64_t find(int r, int c) const;

  const SparseMatrixType& eigen() const { return A_; }
  SparseMatrixType& eigen() { return A_; }
  double* values() { return A_.valuePtr(); }

 private:
  SparseMatrixType A_;
  std::uint64_t pattern_id_ = 0;
  bool symmetric_ = false;
};

// Builds the union pattern of element DOF lists. Usage: add each element's equation list
// (negative entries ignored), then build(). Memory is proportional to the sum over elements
// of (DOFs per element)^2 / duplicates, so for large meshes prefer node-graph building.
class SparsityBuilder {
 public:
  explicit SparsityBuilder(int n) : cols_(n) {}
  void add(std::span<const int> rows, std::span<const int> cols);
  void add(std::span<const int> idx) { add(idx, idx); }
  void add_entry(int r, int c);
  void build(SparseMatrix& out);  // sorts, dedupes, consumes the builder

 private:
  std::vector<std::vector<int>> cols_;
  size_t pending_ = 0;
  void compact();
};

}  // namespace fsci::core
