#include "coupling/acceleration/FilteredQr.hpp"

namespace fsci::coupling {

FilteredQr filtered_qr(const Eigen::MatrixXd& V, const Eigen::VectorXd& scale, double filter,
                       int max_columns) {
  const Eigen::Index n = V.rows();
  const int m = static_cast<int>(std::min<Eigen::Index>(V.cols(), std::max(0, max_columns)));
  FilteredQr out;
  out.Q.resize(n, m);
  out.R = Eigen::MatrixXd::Zero(m, m);
  int k = 0;  // columns kept so far
  for (int j = 0; j < V.cols() && k < m; ++j) {
    Eigen::VectorXd v = scale.cwiseProduct(V.col(j));
    const double len = v.norm();
    if (!(len > 0)) continue;
    Eigen::VectorXd r = Eigen::VectorXd::Zero(k);
    // Two passes of modified Gram-Schmidt ("twice is enough", Giraud et al. 2005).
    for (int pass = 0; pass < 2; ++pass)
      for (int i = 0; i < k; ++i) {
        const double h = out.Q.col(i).dot(v);
        r[i] += h;
        v -= h * out.Q.col(i);
      }
    const double rest = v.norm();
    if (!(rest > filter * len)) continue;
    out.Q.col(k) = v / rest;
    out.R.block(0, k, k, 1) = r;
    out.R(k, k) = rest;
    out.kept.push_back(j);
    ++k;
  }
  out.Q.conservativeResize(n, k);
  out.R.conservativeResize(k, k);
  return out;
}

Eigen::VectorXd FilteredQr::least_squares(const Eigen::VectorXd& weighted_rhs) const {
  if (kept.empty()) return Eigen::VectorXd();
  const Eigen::VectorXd qb = Q.transpose() * weighted_rhs;
  return -R.triangularView<Eigen::Upper>().solve(qb);
}

}  // namespace fsci::coupling
