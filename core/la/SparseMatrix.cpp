#include "core/la/SparseMatrix.hpp"

#include <algorithm>
#include <atomic>

namespace fsci::core {

namespace {
std::uint64_t next_pattern_id() {
  static std::atomic<std::uint64_t> id{0};
  return ++id;
}
}  // namespace

void SparseMatrix::set_pattern(int n, const std::vector<std::vector<int>>& columns) {
  int64_t nnz = 0;
  for (const auto& c : columns) nnz += static_cast<int64_t>(c.size());
  A_.resize(n, n);
  A_.resizeNonZeros(nnz);
  A_.data().squeeze();
  auto* outer = A_.outerIndexPtr();
  auto* inner = A_.innerIndexPtr();
  int64_t k = 0;
  outer[0] = 0;
  for (int j = 0; j < n; ++j) {
    for (int r : columns[j]) inner[k++] = r;
    outer[j + 1] = static_cast<int>(k);
  }
  // Eigen: a compressed matrix has no inner-nonzero array.
  A_.makeCompressed();
  std::fill(A_.valuePtr(), A_.valuePtr() + nnz, 0.0);
  pattern_id_ = next_pattern_id();
}

void SparseMatrix::set_pattern(const SparseMatrixType& src) {
  A_ = src;
  A_.makeCompressed();
  std::fill(A_.valuePtr(), A_.valuePtr() + A_.nonZeros(), 0.0);
  pattern_id_ = next_pattern_id();
}

void SparseMatrix::set_zero() {
  std::fill(A_.valuePtr(), A_.valuePtr() + A_.nonZeros(), 0.0);
}

int64_t SparseMatrix::find(int r, int c) const {
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  const int* b = inner + outer[c];
  const int* e = inner + outer[c + 1];
  const int* p = std::lower_bound(b, e, r);
  return (p != e && *p == r) ? (p - inner) : -1;
}

void SparseMatrix::add_entry(int r, int c, double v) {
  if (r < 0 || c < 0) return;
  const int64_t p = find(r, c);
  if (p >= 0) A_.valuePtr()[p] += v;
}

void SparseMatrix::add(std::span<const int> rows, std::span<const int> cols, const double* K) {
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  double* val = A_.valuePtr();
  const size_t nr = rows.size(), nc = cols.size();
  for (size_t j = 0; j < nc; ++j) {
    const int c = cols[j];
    if (c < 0) continue;
    const int* b = inner + outer[c];
    const int* e = inner + outer[c + 1];
    for (size_t i = 0; i < nr; ++i) {
      const int r = rows[i];
      if (r < 0) continue;
      const int* p = std::lower_bound(b, e, r);
      val[p - inner] += K[i * nc + j];
    }
  }
}

void SparseMatrix::add(std::span<const int> idx, const double* K) {
  const int n = static_cast<int>(idx.size());
  std::vector<int>& order = order_;  // reused workspace: no allocation after the first call
  order.clear();
  for (int i = 0; i < n; ++i)
    if (idx[i] >= 0) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return idx[a] < idx[b]; });
  const int m = static_cast<int>(order.size());
  if (m == 0) return;
  const int* outer = A_.outerIndexPtr();
  const int* inner = A_.innerIndexPtr();
  double* val = A_.valuePtr();
  for (int jj = 0; jj < m; ++jj) {
    const int j = order[jj];
    const int* b = inner + outer[idx[j]];
    const int* e = inner + outer[idx[j] + 1];
    const int* p = std::lower_bound(b, e, idx[order[0]]);
    for (int ii = 0; ii < m; ++ii) {
      const int i = order[ii];
      while (*p < idx[i]) ++p;
      val[p - inner] += K[static_cast<size_t>(i) * n + j];
    }
  }
}

void SparsityBuilder::add(std::span<const int> rows, std::span<const int> cols) {
  for (int c : cols) {
    if (c < 0) continue;
    auto& col = cols_[c];
    for (int r : rows)
      if (r >= 0) col.push_back(r);
  }
  pending_ += rows.size() * cols.size();
  if (pending_ > (size_t{1} << 26)) compact();
}

void SparsityBuilder::add_entry(int r, int c) {
  if (r >= 0 && c >= 0) cols_[c].push_back(r);
}

void SparsityBuilder::compact() {
  for (auto& c : cols_) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  pending_ = 0;
}

void SparsityBuilder::build(SparseMatrix& out) {
  compact();
  out.set_pattern(static_cast<int>(cols_.size()), cols_);
  cols_.clear();
  cols_.shrink_to_fit();
}

}  // namespace fsci::core
