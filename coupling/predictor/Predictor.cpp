#include "coupling/predictor/Predictor.hpp"

#include <stdexcept>

#include "core/util/WordTable.hpp"
#include "coupling/CheckpointData.hpp"

namespace fsci::coupling {

Eigen::VectorXd Predictor::predict(double t_new) const {
  if (history_.empty()) throw std::logic_error("Predictor::predict: no converged value yet");
  const int m = std::min(order() + 1, static_cast<int>(history_.size()));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(history_.front().second.size());
  for (int i = 0; i < m; ++i) {
    double L = 1.0;
    for (int j = 0; j < m; ++j)
      if (j != i) L *= (t_new - history_[j].first) / (history_[i].first - history_[j].first);
    x += L * history_[i].second;
  }
  return x;
}

void Predictor::converged(double t, const Eigen::VectorXd& x) {
  // A repeated time (a restart re-seeding the same value) replaces the entry.
  if (!history_.empty() && history_.front().first == t) history_.pop_front();
  if (!history_.empty() && history_.front().second.size() != x.size()) history_.clear();
  history_.emplace_front(t, x);
  while (static_cast<int>(history_.size()) > order() + 1) history_.pop_back();
}

void Predictor::save(core::Checkpoint& cp, const std::string& prefix) const {
  cp.scalars[prefix + "count"] = static_cast<double>(history_.size());
  for (size_t i = 0; i < history_.size(); ++i) {
    cp.scalars[prefix + "t" + std::to_string(i)] = history_[i].first;
    cp.vectors[prefix + "x" + std::to_string(i)] = history_[i].second;
  }
}

void Predictor::load(const core::Checkpoint& cp, const std::string& prefix) {
  history_.clear();
  const int n = static_cast<int>(load_scalar(cp, prefix + "count"));
  for (int i = 0; i < n; ++i)
    history_.emplace_back(load_scalar(cp, prefix + "t" + std::to_string(i)),
                          load_vector(cp, prefix + "x" + std::to_string(i)));
}

namespace {
constexpr std::pair<PredictorKind, const char*> kWords[] = {
    {PredictorKind::constant, "constant"},
    {PredictorKind::linear, "linear"},
    {PredictorKind::quadratic, "quadratic"}};
}

const char* predictor_word(PredictorKind kind) {
  return core::word_of(kWords, kind);
}

bool predictor_from_word(const std::string& word, PredictorKind& out) {
  return core::kind_of(kWords, word, out);
}

}  // namespace fsci::coupling
