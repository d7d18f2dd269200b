#include "core/la/MatrixBlock.hpp"

namespace fsci::core {

void SubmatrixMap::add(const double* sub_values, const SparseMatrix& sub, double scale,
                       const MatrixBlock& target, std::source_location where) {
  SparseMatrix& T = *target.matrix();
  if (sub_id_ != sub.pattern_id() || target_id_ != T.pattern_id() || target_ != &T ||
      row_offset_ != target.row_offset() || col_offset_ != target.col_offset()) {
    // (Re)map: the position of every entry of sub inside the target. A missing entry is a
    // pattern error in every build (mapping is setup work, not the hot loop).
    const auto& S = sub.eigen();
    const int* outer = S.outerIndexPtr();
    const int* inner = S.innerIndexPtr();
    pos_.resize(static_cast<size_t>(S.nonZeros()));
    identity_ = target.whole() && S.nonZeros() == T.nonzeros();
    for (int c = 0; c < S.outerSize(); ++c)
      for (int64_t k = outer[c]; k < outer[c + 1]; ++k) {
        const int64_t p = target.find(inner[k], c);
        if (p < 0)
          scatter_failure("not in the pattern (SubmatrixMap)", inner[k] + target.row_offset(),
                          c + target.col_offset(), T.rows(), T.cols(), T.label(), where);
        pos_[static_cast<size_t>(k)] = p;
        identity_ = identity_ && p == k;
      }
    if (identity_) pos_.clear();
    sub_id_ = sub.pattern_id();
    target_id_ = T.pattern_id();
    target_ = &T;
    row_offset_ = target.row_offset();
    col_offset_ = target.col_offset();
  }
  double* v = T.values();
  if (identity_) {
    const int64_t n = sub.nonzeros();
    for (int64_t k = 0; k < n; ++k) v[k] += scale * sub_values[k];
    return;
  }
  for (size_t k = 0; k < pos_.size(); ++k) v[pos_[k]] += scale * sub_values[k];
}

}  // namespace fsci::core
