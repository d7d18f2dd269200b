#pragma once
// The weighted economy QR factorization the quasi-Newton schemes solve their secant
// least-squares problems with: S V = Q R for the secant matrix V (columns newest first) and the
// diagonal weights S, by modified Gram-Schmidt with one re-orthogonalization pass. A column
// whose part orthogonal to the columns kept before it is shorter than `filter` times its own
// length adds nothing but round-off and is dropped (QR2 filter, Haelterman, Bogaers, Scheufele,
// Uekermann & Mehl, "Improving the performance of the partitioned QN-ILS procedure for
// fluid-structure interaction problems: filtering", Comput. Struct. 171, 2016). Newer columns
// come first, so the old ones are the ones that go.
#include <Eigen/Dense>
#include <vector>

namespace fsci::coupling {

struct FilteredQr {
  Eigen::MatrixXd Q;      // n x m, orthonormal columns
  Eigen::MatrixXd R;      // m x m, upper triangular with a positive diagonal
  std::vector<int> kept;  // the input columns Q spans, in order (m of them)
  int columns() const { return static_cast<int>(kept.size()); }
  // c minimizing |S (V_kept c) + b_w| for b_w already weighted: c = -R^-1 Q^T b_w.
  Eigen::VectorXd least_squares(const Eigen::VectorXd& weighted_rhs) const;
};

// At most max_columns columns are kept (the newest ones).
FilteredQr filtered_qr(const Eigen::MatrixXd& V, const Eigen::VectorXd& scale, double filter,
                       int max_columns);

}  // namespace fsci::coupling
