#pragma once
// A square sparse matrix with a fixed pattern (compressed column storage) whose values are
// overwritten each assembly. The pattern is built once per DOF numbering and reused: element
// contributions are added at positions found in the pattern, never through triplets.
//
// `pattern_id()` changes only when the pattern is rebuilt; solvers keep their symbolic
// factorization while it stays the same.
#include <Eigen/SparseCore>
#include <algorithm>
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
  // Square element block (rows == cols == idx): the element's equations are sorted once, so
  // each column is found by one binary search and its rows by a forward walk. N is the block
  // size at compile time (fixed-size element kernels); the span version handles any size.
  template <int N>
  void add_square(const int* idx, const double* K);
  void add(std::span<const int> idx, const double* K);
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
  std::vector<int> order_;  // workspace of add(span): not thread-safe, one assembler at a time
};

template <int N>
void SparseMatrix::add_square(const int* eq, const double* K) {
  int order[N];
  int m = 0;
  for (int i = 0; i < N; ++i)
    if (eq[i] >= 0) order[m++] = i;
  // Insertion sort: the lists are short and nearly sorted already (nodes of a cell are close
  // in the numbering); std::sort on tiny arrays also trips GCC 12's -Warray-bounds.
  for (int k = 1; k < m; ++k) {
    const int v = order[k];
    int l = k;
    for (; l > 0 && eq[order[l - 1]] > eq[v]; --l) order[l] = order[l - 1];
    order[l] = v;
  }
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  double* val = A_.valuePtr();
  for (int jj = 0; jj < m; ++jj) {
    const int j = order[jj];
    const int* p = inner + outer[eq[j]];
    const int* e = inner + outer[eq[j] + 1];
    p = std::lower_bound(p, e, eq[order[0]]);
    for (int ii = 0; ii < m; ++ii) {
      const int i = order[ii];
      while (*p < eq[i]) ++p;
      val[p - inner] += K[i * N + j];
    }
  }
}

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
