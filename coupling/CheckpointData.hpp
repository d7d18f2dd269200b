#pragma once
// Matrices and scalars of the coupling state in a core::Checkpoint (which stores named vectors
// and scalars): a matrix is its column-major values plus its row count. Reading a name the
// checkpoint does not hold throws std::runtime_error naming it (a checkpoint of another scene,
// or of an uncoupled run).
#include <Eigen/Dense>
#include <string>

#include "core/io/Checkpoint.hpp"

namespace fsci::coupling {

void save_matrix(core::Checkpoint& cp, const std::string& name, const Eigen::MatrixXd& m);
Eigen::MatrixXd load_matrix(const core::Checkpoint& cp, const std::string& name);
double load_scalar(const core::Checkpoint& cp, const std::string& name);
const Eigen::VectorXd& load_vector(const core::Checkpoint& cp, const std::string& name);

}  // namespace fsci::coupling
