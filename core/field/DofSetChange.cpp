#include "core/field/DofSetChange.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fsci::core {

DofTransfer::DofTransfer(const DofMap& from, const DofMap& to) : from_size_(from.num_dofs()) {
  if (from.num_fields() != to.num_fields() || from.num_nodes() != to.num_nodes())
    throw std::invalid_argument(
        "DofTransfer: the DOF maps have " + std::to_string(from.num_fields()) + " and " +
        std::to_string(to.num_fields()) + " fields on " + std::to_string(from.num_nodes()) +
        " and " + std::to_string(to.num_nodes()) + " nodes");
  for (int f = 0; f < from.num_fields(); ++f)
    if (from.field(f).name != to.field(f).name ||
        from.field(f).components != to.field(f).components)
      throw std::invalid_argument("DofTransfer: field " + std::to_string(f) + " is '" +
                                  from.field(f).name + "' before and '" + to.field(f).name +
                                  "' after, or has other components");
  source_.assign(to.num_dofs(), -1);
  for (int n = 0; n < to.num_nodes(); ++n)
    for (int f = 0; f < to.num_fields(); ++f) {
      if (!to.node_has_field(f, n) || !from.node_has_field(f, n)) continue;
      for (int c = 0; c < to.field(f).components; ++c) {
        source_[to.dof(f, n, c)] = from.dof(f, n, c);
        ++kept_;
      }
    }
}

Eigen::VectorXd DofTransfer::apply(const Eigen::VectorXd& old, double fill) const {
  if (old.size() != from_size_)
    throw std::invalid_argument("DofTransfer: a vector of " + std::to_string(old.size()) +
                                " values for " + std::to_string(from_size_) + " DOFs");
  Eigen::VectorXd out(static_cast<Eigen::Index>(source_.size()));
  for (size_t d = 0; d < source_.size(); ++d) out[d] = source_[d] < 0 ? fill : old[source_[d]];
  return out;
}

bool DofTransfer::identity() const {
  if (static_cast<int>(source_.size()) != from_size_) return false;
  for (size_t d = 0; d < source_.size(); ++d)
    if (source_[d] != static_cast<int>(d)) return false;
  return true;
}

Eigen::VectorXd ids_to_vector(const std::vector<int>& ids) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(ids.size()));
  for (size_t i = 0; i < ids.size(); ++i) v[i] = ids[i];
  return v;
}

std::vector<int> vector_to_ids(const Eigen::VectorXd& v) {
  std::vector<int> ids(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!(std::abs(v[i]) <= std::numeric_limits<int>::max()) || v[i] != std::floor(v[i]))
      throw std::invalid_argument("vector_to_ids: entry " + std::to_string(i) + " (" +
                                  std::to_string(v[i]) + ") is not an id");
    ids[i] = static_cast<int>(v[i]);
  }
  return ids;
}

}  // namespace fsci::core
