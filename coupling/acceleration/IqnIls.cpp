#include "coupling/acceleration/IqnIls.hpp"

#include "coupling/CheckpointData.hpp"
#include "coupling/acceleration/FilteredQr.hpp"

namespace fsci::coupling {

IqnIls::IqnIls(const AccelerationParams& p) : p_(p) {}

void IqnIls::initialize(const Eigen::VectorXd& scale) {
  // A new interface size invalidates the history; an abandoned step's columns are dropped.
  if (!columns_.empty() && columns_.front().v.size() != scale.size()) columns_.clear();
  while (!columns_.empty() && columns_.front().step == step_) columns_.pop_front();
  scale_ = scale;
  has_prev_ = false;
  last_columns_ = 0;
}

Eigen::VectorXd IqnIls::accelerate(const Eigen::VectorXd& x_tilde, const Eigen::VectorXd& r) {
  if (scale_.size() != r.size()) initialize(Eigen::VectorXd::Ones(r.size()));
  if (has_prev_) columns_.push_front({r - r_prev_, x_tilde - xt_prev_, step_});
  r_prev_ = r;
  xt_prev_ = x_tilde;
  has_prev_ = true;
  last_columns_ = 0;
  if (columns_.empty()) return x_tilde - (1.0 - p_.relaxation) * r;

  const auto n = r.size();
  const auto m = static_cast<Eigen::Index>(columns_.size());
  Eigen::MatrixXd V(n, m);
  for (Eigen::Index j = 0; j < m; ++j) V.col(j) = columns_[j].v;
  const FilteredQr qr = filtered_qr(V, scale_, p_.filter, p_.max_columns);
  // Drop the filtered columns for good (and those beyond max_columns).
  std::deque<Column> kept;
  for (int j : qr.kept) kept.push_back(std::move(columns_[j]));
  columns_ = std::move(kept);
  last_columns_ = qr.columns();
  if (qr.columns() == 0) return x_tilde - (1.0 - p_.relaxation) * r;
  const Eigen::VectorXd c = qr.least_squares(scale_.cwiseProduct(r));
  Eigen::VectorXd x = x_tilde;
  for (int j = 0; j < qr.columns(); ++j) x += c[j] * columns_[j].w;
  return x;
}

void IqnIls::converged() {
  ++step_;
  // Keep the columns of the last reuse_steps converged steps (this one included).
  while (!columns_.empty() && columns_.back().step < step_ - p_.reuse_steps) columns_.pop_back();
  has_prev_ = false;
}

void IqnIls::save(core::Checkpoint& cp, const std::string& prefix) const {
  const Eigen::Index n = columns_.empty() ? 0 : columns_.front().v.size();
  const auto m = static_cast<Eigen::Index>(columns_.size());
  Eigen::MatrixXd V(n, m), W(n, m);
  Eigen::VectorXd steps(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    V.col(j) = columns_[j].v;
    W.col(j) = columns_[j].w;
    steps[j] = columns_[j].step;
  }
  save_matrix(cp, prefix + "V", V);
  save_matrix(cp, prefix + "W", W);
  cp.vectors[prefix + "column_steps"] = steps;
  cp.scalars[prefix + "step"] = step_;
}

void IqnIls::load(const core::Checkpoint& cp, const std::string& prefix) {
  const Eigen::MatrixXd V = load_matrix(cp, prefix + "V"), W = load_matrix(cp, prefix + "W");
  const Eigen::VectorXd& steps = load_vector(cp, prefix + "column_steps");
  step_ = static_cast<int>(load_scalar(cp, prefix + "step"));
  columns_.clear();
  for (Eigen::Index j = 0; j < V.cols(); ++j)
    columns_.push_back({V.col(j), W.col(j), static_cast<int>(steps[j])});
  has_prev_ = false;
}

}  // namespace fsci::coupling
