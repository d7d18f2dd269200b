#pragma once
// A run-time-sized element matrix and vector, for the rare loop whose element size is only
// known at run time (the generic, compile-time-sized loop is core/fem/CellLoop.hpp; the
// sparsity it scatters into, core/fem/CellPattern.hpp).
#include <Eigen/Dense>

#include "core/fem/CellPattern.hpp"

namespace fsci::core {

struct ElementSystem {
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMatrix K;        // n x n; row = test function, column = trial DOF
  Eigen::VectorXd r;  // n
  bool has_matrix = true;
  void resize(int n, bool with_matrix) {
    has_matrix = with_matrix;
    if (r.size() != n) r.resize(n);
    r.setZero();
    if (with_matrix) {
      if (K.rows() != n) K.resize(n, n);
      K.setZero();
    }
  }
};

}  // namespace fsci::core
