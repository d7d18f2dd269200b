#include "core/la/PreconditionedGmres.hpp"

#include <cmath>

namespace fsci::core {

GmresResult PreconditionedGmres::solve(const SparseMatrix& A, const Preconditioner& M,
                                       const Eigen::VectorXd& b, Eigen::VectorXd& x, double rtol,
                                       int max_iterations) {
  const Eigen::Index n = b.size();
  const int m = restart_;
  if (V_.rows() != n || V_.cols() != m + 1) {
    V_.resize(n, m + 1);
    Z_.resize(n, m);
    H_.resize(m + 1, m);
    cs_.resize(m);
    sn_.resize(m);
    g_.resize(m + 1);
  }
  GmresResult res;
  x.setZero(n);
  const double bnorm = b.norm();
  if (bnorm == 0.0) {
    res.relative_residual = 0.0;
    res.converged = true;
    return res;
  }
  r_ = b;  // x = 0
  double beta = bnorm;
  while (true) {
    V_.col(0) = r_ / beta;
    g_.setZero();
    g_[0] = beta;
    H_.setZero();
    int j = 0;
    for (; j < m && res.iterations < max_iterations; ++j) {
      v_ = V_.col(j);
      M(v_, z_);  // z_j = M^-1 v_j
      Z_.col(j) = z_;
      w_.noalias() = A.eigen() * z_;
      ++res.iterations;
      for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
        H_(i, j) = V_.col(i).dot(w_);
        w_.noalias() -= H_(i, j) * V_.col(i);
      }
      H_(j + 1, j) = w_.norm();
      if (H_(j + 1, j) > 0) V_.col(j + 1) = w_ / H_(j + 1, j);
      for (int i = 0; i < j; ++i) {  // earlier rotations on the new column
        const double t = cs_[i] * H_(i, j) + sn_[i] * H_(i + 1, j);
        H_(i + 1, j) = -sn_[i] * H_(i, j) + cs_[i] * H_(i + 1, j);
        H_(i, j) = t;
      }
      const double d = std::hypot(H_(j, j), H_(j + 1, j));
      if (d == 0.0) break;  // breakdown: M^-1 v_j adds nothing; use the columns so far
      cs_[j] = d > 0 ? H_(j, j) / d : 1.0;
      sn_[j] = d > 0 ? H_(j + 1, j) / d : 0.0;
      H_(j, j) = d;
      H_(j + 1, j) = 0.0;
      g_[j + 1] = -sn_[j] * g_[j];
      g_[j] = cs_[j] * g_[j];
      if (std::abs(g_[j + 1]) <= rtol * bnorm) {
        ++j;
        break;
      }
    }
    // x += Z y, H y = g (upper triangular j x j).
    Eigen::VectorXd y = g_.head(j);
    H_.topLeftCorner(j, j).triangularView<Eigen::Upper>().solveInPlace(y);
    x.noalias() += Z_.leftCols(j) * y;
    r_ = b;
    r_.noalias() -= A.eigen() * x;  // the true residual, not the recurrence's estimate
    beta = r_.norm();
    res.relative_residual = beta / bnorm;
    if (res.relative_residual <= rtol) {
      res.converged = true;
      return res;
    }
    if (res.iterations >= max_iterations) return res;
  }
}

}  // namespace fsci::core
