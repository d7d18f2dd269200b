#include "coupling/CheckpointData.hpp"

#include <stdexcept>

namespace fsci::coupling {

namespace {
[[noreturn]] void missing(const std::string& name) {
  throw std::runtime_error("the checkpoint holds no '" + name +
                           "' (written by another scene, or by an uncoupled run?)");
}
}  // namespace

void save_matrix(core::Checkpoint& cp, const std::string& name, const Eigen::MatrixXd& m) {
  cp.vectors[name] = Eigen::Map<const Eigen::VectorXd>(m.data(), m.size());
  cp.scalars[name + ".rows"] = static_cast<double>(m.rows());
}

Eigen::MatrixXd load_matrix(const core::Checkpoint& cp, const std::string& name) {
  const Eigen::VectorXd& v = load_vector(cp, name);
  const auto rows = static_cast<Eigen::Index>(load_scalar(cp, name + ".rows"));
  if (rows == 0) return Eigen::MatrixXd();
  if (rows < 0 || v.size() % rows != 0)
    throw std::runtime_error("checkpoint matrix '" + name + "' has an inconsistent size");
  return Eigen::Map<const Eigen::MatrixXd>(v.data(), rows, v.size() / rows);
}

double load_scalar(const core::Checkpoint& cp, const std::string& name) {
  auto it = cp.scalars.find(name);
  if (it == cp.scalars.end()) missing(name);
  return it->second;
}

const Eigen::VectorXd& load_vector(const core::Checkpoint& cp, const std::string& name) {
  auto it = cp.vectors.find(name);
  if (it == cp.vectors.end()) missing(name);
  return it->second;
}

}  // namespace fsci::coupling
