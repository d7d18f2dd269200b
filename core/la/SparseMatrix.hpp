#pragma once
// A sparse matrix with a fixed pattern (compressed column storage), square or rectangular,
// whose values are overwritten each assembly. The pattern is built once per DOF numbering and
// reused: element contributions are added at positions found in the pattern, never through
// triplets.
//
// Calling order:
//   SparsityBuilder b(rows, cols); b.add(...)...; b.build(A);   // once per numbering / cut
//   per assembly: A.set_zero(); A.add_square<N>(eq, Ke)... (or through a MatrixBlock view)
//
// `pattern_id()` names the pattern: it changes only when set_pattern() (or build()) installs a
// pattern that differs from the current one, so a pattern rebuilt with the same entries (an
// unchanged contact active set, an XFEM cut that moved inside its cells) keeps its id and the
// solvers keep their symbolic factorization.
//
// Checked scatter: every add*() looks the entry up in the pattern. In Debug and sanitizer builds
// (kCheckedScatter) an entry that is not in the pattern, or an index out of range, aborts with
// the row, the column, the matrix label and the caller's source location; in Release the lookup
// is trusted (a missing entry would write to a wrong position) and costs nothing extra. The
// *_checked() entry points check in every build (tests, and code that builds its pattern from
// data it does not control).
#include <Eigen/SparseCore>
#include <algorithm>
#include <cstdint>
#include <source_location>
#include <span>
#include <string>
#include <vector>

namespace fsci::core {

using SparseMatrixType = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

#if !defined(NDEBUG) || defined(FSCI_CHECKED_SCATTER)
inline constexpr bool kCheckedScatter = true;
#else
inline constexpr bool kCheckedScatter = false;
#endif

// Prints "scatter: entry (row r, column c) of <label> is not in its pattern ..." with the
// caller's location and aborts. `what` says which check failed.
[[noreturn]] void scatter_failure(const char* what, int row, int col, int rows, int cols,
                                  const std::string& label, const std::source_location& where);

class SparseMatrix {
 public:
  SparseMatrix() = default;
  // Pattern from per-column sorted, unique row lists (cols lists, rows < `rows`).
  void set_pattern(int rows, int cols, const std::vector<std::vector<int>>& columns);
  void set_pattern(int n, const std::vector<std::vector<int>>& columns) {
    set_pattern(n, n, columns);
  }
  void set_pattern(const SparseMatrixType& pattern_source);  // copies the pattern, zero values

  int rows() const { return static_cast<int>(A_.rows()); }
  int cols() const { return static_cast<int>(A_.cols()); }
  bool square() const { return A_.rows() == A_.cols(); }
  int64_t nonzeros() const { return A_.nonZeros(); }
  std::uint64_t pattern_id() const { return pattern_id_; }
  bool symmetric() const { return symmetric_; }
  void set_symmetric(bool s) { symmetric_ = s; }  // a hint for solvers (CHOLMOD, CG)
  // A name for error messages ("structure tangent", "monolithic system").
  void set_label(std::string label) { label_ = std::move(label); }
  const std::string& label() const { return label_; }

  void set_zero();
  // Adds the dense block K (row-major, rows.size() x cols.size()) at rows x cols, each shifted
  // by the offsets; entries whose row or column index is negative (constrained DOFs) are skipped.
  void add(std::span<const int> rows, std::span<const int> cols, const double* K,
           int row_offset = 0, int col_offset = 0,
           std::source_location where = std::source_location::current());
  // Square element block (rows == cols == idx, shifted by the offsets): the element's equations
  // are sorted once, so each column is found by one binary search and its rows by a forward
  // walk. N is the block size at compile time (fixed-size element kernels); the span version
  // handles any size.
  template <int N, bool Checked = kCheckedScatter>
  void add_square(const int* idx, const double* K, int row_offset = 0, int col_offset = 0,
                  std::source_location where = std::source_location::current());
  void add(std::span<const int> idx, const double* K, int row_offset = 0, int col_offset = 0,
           std::source_location where = std::source_location::current());
  void add_entry(int r, int c, double v,
                 std::source_location where = std::source_location::current());
  // Always checked, in every build type.
  template <int N>
  void add_square_checked(const int* idx, const double* K, int row_offset = 0, int col_offset = 0,
                          std::source_location where = std::source_location::current()) {
    add_square<N, true>(idx, K, row_offset, col_offset, where);
  }
  void add_entry_checked(int r, int c, double v,
                         std::source_location where = std::source_location::current());
  // Position of (r, c) in the value array, -1 if not in the pattern.
  int64_t find(int r, int c) const;

  const SparseMatrixType& eigen() const { return A_; }
  SparseMatrixType& eigen() { return A_; }
  double* values() { return A_.valuePtr(); }
  const double* values() const { return A_.valuePtr(); }

 private:
  SparseMatrixType A_;
  std::uint64_t pattern_id_ = 0;
  bool symmetric_ = false;
  std::string label_;
  std::vector<int> order_;  // workspace of add(span): not thread-safe, one assembler at a time

  // Keeps the id when the new pattern (already in A_) equals the old one (outer, inner saved).
  void finish_pattern(const std::vector<int>& old_outer, const std::vector<int>& old_inner,
                      int old_rows, int old_cols);
  template <bool Checked>
  void add_entry_impl(int r, int c, double v, const std::source_location& where);
  [[noreturn]] void miss(int r, int c, const std::source_location& where) const;
  [[noreturn]] void out_of_range(int r, int c, const std::source_location& where) const;
};

template <int N, bool Checked>
void SparseMatrix::add_square(const int* eq, const double* K, int row_offset, int col_offset,
                              [[maybe_unused]] std::source_location where) {
  int order[N];
  int m = 0;
  for (int i = 0; i < N; ++i)
    if (eq[i] >= 0) order[m++] = i;
  if (m == 0) return;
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
  if constexpr (Checked) {
    const int lo = eq[order[0]], hi = eq[order[m - 1]];
    if (lo + row_offset >= rows() || hi + row_offset >= rows() || lo + col_offset >= cols() ||
        hi + col_offset >= cols())
      out_of_range(hi + row_offset, hi + col_offset, where);
  }
  const int first_row = eq[order[0]] + row_offset;
  for (int jj = 0; jj < m; ++jj) {
    const int j = order[jj];
    const int col = eq[j] + col_offset;
    const int* p = inner + outer[col];
    const int* e = inner + outer[col + 1];
    p = std::lower_bound(p, e, first_row);
    for (int ii = 0; ii < m; ++ii) {
      const int i = order[ii];
      const int row = eq[i] + row_offset;
      if constexpr (Checked) {
        while (p != e && *p < row) ++p;
        if (p == e || *p != row) miss(row, col, where);
      } else {
        while (*p < row) ++p;
      }
      val[p - inner] += K[i * N + j];
    }
  }
}

// Builds the union pattern of element DOF lists and other patterns. Usage: add each element's
// equation list (negative entries ignored), coupling entries, whole sub-patterns at offsets
// (a field's pattern inside a monolithic one), then build(). Memory is proportional to the sum
// over elements of (DOFs per element)^2 / duplicates.
//
// A pattern that changes (contact's active set, an XFEM cut) is rebuilt with a new builder
// filled the same way and build() into the same matrix; to extend a pattern by a few entries,
// start the builder from it: `SparsityBuilder b(A); b.add_entry(r, c); b.build(A);`. build()
// returns whether the pattern changed; when it did not, A keeps its pattern_id and the linear
// solvers skip the symbolic analysis.
class SparsityBuilder {
 public:
  explicit SparsityBuilder(int n) : rows_(n), cols_(n) {}
  SparsityBuilder(int rows, int cols) : rows_(rows), cols_(cols) {}
  explicit SparsityBuilder(const SparseMatrix& start);  // starts from A's pattern
  int rows() const { return rows_; }
  int cols() const { return static_cast<int>(cols_.size()); }
  // Dense coupling rows x cols (negative indices skipped), shifted by the offsets.
  void add(std::span<const int> rows, std::span<const int> cols, int row_offset = 0,
           int col_offset = 0);
  void add(std::span<const int> idx) { add(idx, idx); }
  void add_entry(int r, int c);
  // Every entry of `sub`'s pattern at (row_offset, col_offset).
  void add_pattern(const SparseMatrix& sub, int row_offset = 0, int col_offset = 0);
  bool build(SparseMatrix& out);  // sorts, dedupes, consumes the builder; true if changed

 private:
  int rows_;
  std::vector<std::vector<int>> cols_;
  size_t pending_ = 0;
  void compact();
  void check(int r, int c) const;  // throws std::out_of_range
};

}  // namespace fsci::core
