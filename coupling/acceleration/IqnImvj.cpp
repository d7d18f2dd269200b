#include "coupling/acceleration/IqnImvj.hpp"

#include <string>

#include "coupling/CheckpointData.hpp"
#include "coupling/acceleration/FilteredQr.hpp"

namespace fsci::coupling {

IqnImvj::IqnImvj(const AccelerationParams& p) : p_(p) {}

int IqnImvj::history_rank() const {
  int r = 0;
  for (const auto& c : chunks_) r += static_cast<int>(c.A.cols());
  return r;
}

void IqnImvj::initialize(const Eigen::VectorXd& scale) {
  if (!chunks_.empty() && chunks_.front().A.rows() != scale.size()) chunks_.clear();
  scale_ = scale;
  V_.resize(scale.size(), 0);
  W_.resize(scale.size(), 0);
  current_ = Chunk{};
  has_prev_ = false;
  last_columns_ = 0;
}

Eigen::VectorXd IqnImvj::apply_previous(const Eigen::VectorXd& y) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(y.size());
  for (const auto& c : chunks_) out.noalias() += c.A * (c.B.transpose() * y);
  return out;
}

Eigen::VectorXd IqnImvj::accelerate(const Eigen::VectorXd& x_tilde, const Eigen::VectorXd& r) {
  const auto n = r.size();
  if (scale_.size() != n) initialize(Eigen::VectorXd::Ones(n));
  if (has_prev_) {
    Eigen::MatrixXd V(n, V_.cols() + 1), W(n, W_.cols() + 1);
    V.col(0) = r - r_prev_;
    W.col(0) = x_tilde - xt_prev_;
    V.rightCols(V_.cols()) = V_;
    W.rightCols(W_.cols()) = W_;
    V_ = std::move(V);
    W_ = std::move(W);
  }
  r_prev_ = r;
  xt_prev_ = x_tilde;
  has_prev_ = true;
  last_columns_ = 0;
  current_ = Chunk{};
  if (V_.cols() > 0) {
    const FilteredQr qr = filtered_qr(V_, scale_, p_.filter, p_.max_columns);
    if (qr.columns() < V_.cols()) {
      Eigen::MatrixXd V(n, qr.columns()), W(n, qr.columns());
      for (int j = 0; j < qr.columns(); ++j) {
        V.col(j) = V_.col(qr.kept[j]);
        W.col(j) = W_.col(qr.kept[j]);
      }
      V_ = std::move(V);
      W_ = std::move(W);
    }
    last_columns_ = qr.columns();
    if (qr.columns() > 0) {
      // (V^T S^2 V)^-1 V^T S^2 y = R^-1 Q^T S y, so B = S Q R^-T.
      current_.B = scale_.asDiagonal() *
                   qr.R.triangularView<Eigen::Upper>().solve(qr.Q.transpose()).transpose();
      current_.A = W_;
      for (Eigen::Index j = 0; j < V_.cols(); ++j) current_.A.col(j) -= apply_previous(V_.col(j));
    }
  }
  if (current_.A.cols() == 0 && chunks_.empty()) return x_tilde - (1.0 - p_.relaxation) * r;
  Eigen::VectorXd Jr = apply_previous(r);
  if (current_.A.cols() > 0) Jr.noalias() += current_.A * (current_.B.transpose() * r);
  return x_tilde - Jr;
}

void IqnImvj::converged() {
  if (current_.A.cols() > 0) chunks_.push_back(std::move(current_));
  current_ = Chunk{};
  V_.resize(V_.rows(), 0);
  W_.resize(W_.rows(), 0);
  has_prev_ = false;
  ++steps_since_restart_;
  if (p_.restart_steps > 0 && steps_since_restart_ >= p_.restart_steps) restart();
}

void IqnImvj::restart() {
  steps_since_restart_ = 0;
  if (p_.restart == ImvjRestart::zero || chunks_.empty()) {
    chunks_.clear();
    return;
  }
  // J_prev = A B^T with A, B the chunks side by side; A = Qa Ra, B = Qb Rb, Ra Rb^T = U S Z^T:
  // J_prev = (Qa U) S (Qb Z)^T, truncated.
  const Eigen::Index n = chunks_.front().A.rows();
  const int k = history_rank();
  Eigen::MatrixXd A(n, k), B(n, k);
  int c0 = 0;
  for (const auto& c : chunks_) {
    A.middleCols(c0, c.A.cols()) = c.A;
    B.middleCols(c0, c.B.cols()) = c.B;
    c0 += static_cast<int>(c.A.cols());
  }
  Eigen::HouseholderQR<Eigen::MatrixXd> qa(A), qb(B);
  const Eigen::Index m = std::min<Eigen::Index>(n, k);
  const Eigen::MatrixXd Qa = qa.householderQ() * Eigen::MatrixXd::Identity(n, m);
  const Eigen::MatrixXd Qb = qb.householderQ() * Eigen::MatrixXd::Identity(n, m);
  const Eigen::MatrixXd Ra = qa.matrixQR().topRows(m).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Rb = qb.matrixQR().topRows(m).triangularView<Eigen::Upper>();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Ra * Rb.transpose(),
                                        Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  Eigen::Index keep = 0;
  while (keep < s.size() && s[keep] > p_.restart_truncation * s[0]) ++keep;
  Chunk c;
  c.A = Qa * svd.matrixU().leftCols(keep) * s.head(keep).asDiagonal();
  c.B = Qb * svd.matrixV().leftCols(keep);
  chunks_.clear();
  if (keep > 0) chunks_.push_back(std::move(c));
}

void IqnImvj::save(core::Checkpoint& cp, const std::string& prefix) const {
  cp.scalars[prefix + "chunks"] = static_cast<double>(chunks_.size());
  cp.scalars[prefix + "steps_since_restart"] = steps_since_restart_;
  for (size_t i = 0; i < chunks_.size(); ++i) {
    save_matrix(cp, prefix + "A" + std::to_string(i), chunks_[i].A);
    save_matrix(cp, prefix + "B" + std::to_string(i), chunks_[i].B);
  }
}

void IqnImvj::load(const core::Checkpoint& cp, const std::string& prefix) {
  const int n = static_cast<int>(load_scalar(cp, prefix + "chunks"));
  steps_since_restart_ = static_cast<int>(load_scalar(cp, prefix + "steps_since_restart"));
  chunks_.clear();
  for (int i = 0; i < n; ++i)
    chunks_.push_back({load_matrix(cp, prefix + "A" + std::to_string(i)),
                       load_matrix(cp, prefix + "B" + std::to_string(i))});
  has_prev_ = false;
}

}  // namespace fsci::coupling
