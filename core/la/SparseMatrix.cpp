#include "core/la/SparseMatrix.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace fsci::core {

namespace {
std::uint64_t next_pattern_id() {
  static std::atomic<std::uint64_t> id{0};
  return ++id;
}
}  // namespace

void scatter_failure(const char* what, int row, int col, int rows, int cols,
                     const std::string& label, const std::source_location& where) {
  std::fprintf(stderr,
               "scatter: %s: entry (row %d, column %d) of %s (%d x %d); called from %s:%u (%s)\n",
               what, row, col, label.empty() ? "an unnamed matrix" : label.c_str(), rows, cols,
               where.file_name(), static_cast<unsigned>(where.line()), where.function_name());
  std::fflush(stderr);
  std::abort();
}

void SparseMatrix::miss(int r, int c, const std::source_location& where) const {
  scatter_failure("not in the pattern", r, c, rows(), cols(), label_, where);
}

void SparseMatrix::out_of_range(int r, int c, const std::source_location& where) const {
  scatter_failure("index out of range", r, c, rows(), cols(), label_, where);
}

void SparseMatrix::finish_pattern(const std::vector<int>& old_outer,
                                  const std::vector<int>& old_inner, int old_rows, int old_cols) {
  const bool same = pattern_id_ != 0 && old_rows == rows() && old_cols == cols() &&
                    static_cast<int64_t>(old_inner.size()) == A_.nonZeros() &&
                    std::equal(old_outer.begin(), old_outer.end(), A_.outerIndexPtr()) &&
                    std::equal(old_inner.begin(), old_inner.end(), A_.innerIndexPtr());
  if (!same) pattern_id_ = next_pattern_id();
}

void SparseMatrix::set_pattern(int nrows, int ncols, const std::vector<std::vector<int>>& columns) {
  const int old_rows = rows(), old_cols = cols();
  std::vector<int> old_outer, old_inner;
  if (pattern_id_ != 0 && A_.isCompressed()) {
    old_outer.assign(A_.outerIndexPtr(), A_.outerIndexPtr() + A_.outerSize() + 1);
    old_inner.assign(A_.innerIndexPtr(), A_.innerIndexPtr() + A_.nonZeros());
  }
  int64_t nnz = 0;
  for (const auto& c : columns) nnz += static_cast<int64_t>(c.size());
  A_.resize(nrows, ncols);
  A_.resizeNonZeros(nnz);
  A_.data().squeeze();
  auto* outer = A_.outerIndexPtr();
  auto* inner = A_.innerIndexPtr();
  int64_t k = 0;
  outer[0] = 0;
  for (int j = 0; j < ncols; ++j) {
    for (int r : columns[j]) inner[k++] = r;
    outer[j + 1] = static_cast<int>(k);
  }
  // Eigen: a compressed matrix has no inner-nonzero array.
  A_.makeCompressed();
  std::fill(A_.valuePtr(), A_.valuePtr() + nnz, 0.0);
  finish_pattern(old_outer, old_inner, old_rows, old_cols);
}

void SparseMatrix::set_pattern(const SparseMatrixType& src) {
  const int old_rows = rows(), old_cols = cols();
  std::vector<int> old_outer, old_inner;
  if (pattern_id_ != 0 && A_.isCompressed()) {
    old_outer.assign(A_.outerIndexPtr(), A_.outerIndexPtr() + A_.outerSize() + 1);
    old_inner.assign(A_.innerIndexPtr(), A_.innerIndexPtr() + A_.nonZeros());
  }
  A_ = src;
  A_.makeCompressed();
  std::fill(A_.valuePtr(), A_.valuePtr() + A_.nonZeros(), 0.0);
  finish_pattern(old_outer, old_inner, old_rows, old_cols);
}

void SparseMatrix::set_zero() {
  std::fill(A_.valuePtr(), A_.valuePtr() + A_.nonZeros(), 0.0);
}

int64_t SparseMatrix::find(int r, int c) const {
  if (r < 0 || c < 0 || r >= rows() || c >= cols()) return -1;
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  const int* b = inner + outer[c];
  const int* e = inner + outer[c + 1];
  const int* p = std::lower_bound(b, e, r);
  return (p != e && *p == r) ? (p - inner) : -1;
}

template <bool Checked>
void SparseMatrix::add_entry_impl(int r, int c, double v, const std::source_location& where) {
  if (r < 0 || c < 0) return;
  const int64_t p = find(r, c);
  if (p >= 0) {
    A_.valuePtr()[p] += v;
    return;
  }
  if constexpr (Checked) {
    if (r >= rows() || c >= cols()) out_of_range(r, c, where);
    miss(r, c, where);
  }
  // Unchecked: an entry outside the pattern is dropped (add_entry never writes elsewhere).
}

void SparseMatrix::add_entry(int r, int c, double v, std::source_location where) {
  add_entry_impl<kCheckedScatter>(r, c, v, where);
}

void SparseMatrix::add_entry_checked(int r, int c, double v, std::source_location where) {
  add_entry_impl<true>(r, c, v, where);
}

void SparseMatrix::add(std::span<const int> rows_idx, std::span<const int> cols_idx,
                       const double* K, int row_offset, int col_offset,
                       [[maybe_unused]] std::source_location where) {
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  double* val = A_.valuePtr();
  const size_t nr = rows_idx.size(), nc = cols_idx.size();
  for (size_t j = 0; j < nc; ++j) {
    if (cols_idx[j] < 0) continue;
    const int c = cols_idx[j] + col_offset;
    if constexpr (kCheckedScatter)
      if (c >= cols()) out_of_range(-1, c, where);
    const int* b = inner + outer[c];
    const int* e = inner + outer[c + 1];
    for (size_t i = 0; i < nr; ++i) {
      if (rows_idx[i] < 0) continue;
      const int r = rows_idx[i] + row_offset;
      const int* p = std::lower_bound(b, e, r);
      if constexpr (kCheckedScatter)
        if (p == e || *p != r) (r >= rows() ? out_of_range(r, c, where) : miss(r, c, where));
      val[p - inner] += K[i * nc + j];
    }
  }
}

void SparseMatrix::add(std::span<const int> idx, const double* K, int row_offset, int col_offset,
                       [[maybe_unused]] std::source_location where) {
  const int n = static_cast<int>(idx.size());
  std::vector<int>& order = order_;  // reused workspace: no allocation after the first call
  order.clear();
  for (int i = 0; i < n; ++i)
    if (idx[i] >= 0) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return idx[a] < idx[b]; });
  const int m = static_cast<int>(order.size());
  if (m == 0) return;
  if constexpr (kCheckedScatter) {
    const int hi = idx[order[m - 1]];
    if (hi + row_offset >= rows() || hi + col_offset >= cols())
      out_of_range(hi + row_offset, hi + col_offset, where);
  }
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  double* val = A_.valuePtr();
  const int first_row = idx[order[0]] + row_offset;
  for (int jj = 0; jj < m; ++jj) {
    const int j = order[jj];
    const int col = idx[j] + col_offset;
    const int* b = inner + outer[col];
    const int* e = inner + outer[col + 1];
    const int* p = std::lower_bound(b, e, first_row);
    for (int ii = 0; ii < m; ++ii) {
      const int i = order[ii];
      const int row = idx[i] + row_offset;
      if constexpr (kCheckedScatter) {
        while (p != e && *p < row) ++p;
        if (p == e || *p != row) miss(row, col, where);
      } else {
        while (*p < row) ++p;
      }
      val[p - inner] += K[static_cast<size_t>(i) * n + j];
    }
  }
}

SparsityBuilder::SparsityBuilder(const SparseMatrix& start)
    : rows_(start.rows()), cols_(start.cols()) {
  add_pattern(start);
}

void SparsityBuilder::check(int r, int c) const {
  if (r >= rows_ || c >= cols())
    throw std::out_of_range("SparsityBuilder: entry (" + std::to_string(r) + ", " +
                            std::to_string(c) + ") outside " + std::to_string(rows_) + " x " +
                            std::to_string(cols()));
}

void SparsityBuilder::add(std::span<const int> rows, std::span<const int> cols, int row_offset,
                          int col_offset) {
  int rmax = -1, cmax = -1;
  for (int r : rows) rmax = std::max(rmax, r);
  for (int c : cols) cmax = std::max(cmax, c);
  if (rmax >= 0 && cmax >= 0) check(rmax + row_offset, cmax + col_offset);
  for (int c : cols) {
    if (c < 0) continue;
    auto& col = cols_[c + col_offset];
    for (int r : rows)
      if (r >= 0) col.push_back(r + row_offset);
  }
  pending_ += rows.size() * cols.size();
  if (pending_ > (size_t{1} << 26)) compact();
}

void SparsityBuilder::add_entry(int r, int c) {
  if (r < 0 || c < 0) return;
  check(r, c);
  cols_[c].push_back(r);
}

void SparsityBuilder::add_pattern(const SparseMatrix& sub, int row_offset, int col_offset) {
  const auto& A = sub.eigen();
  if (sub.rows() > 0 && sub.cols() > 0)
    check(sub.rows() - 1 + row_offset, sub.cols() - 1 + col_offset);
  for (int c = 0; c < A.outerSize(); ++c) {
    auto& col = cols_[c + col_offset];
    for (SparseMatrixType::InnerIterator it(A, c); it; ++it)
      col.push_back(static_cast<int>(it.row()) + row_offset);
  }
  pending_ += static_cast<size_t>(A.nonZeros());
  if (pending_ > (size_t{1} << 26)) compact();
}

void SparsityBuilder::compact() {
  for (auto& c : cols_) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  pending_ = 0;
}

bool SparsityBuilder::build(SparseMatrix& out) {
  compact();
  const auto old_id = out.pattern_id();
  out.set_pattern(rows_, static_cast<int>(cols_.size()), cols_);
  cols_.clear();
  cols_.shrink_to_fit();
  return out.pattern_id() != old_id;
}

}  // namespace fsci::core
