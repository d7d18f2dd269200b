// Radial basis function interpolation with Wendland's compactly supported C2 function
//   phi(r) = (1 - r/rho)^4 (4 r/rho + 1) for r < rho, 0 beyond
// (Wendland, Adv. Comput. Math. 4, 1995; positive definite in up to three dimensions) plus a
// linear polynomial, so constants and linear fields are reproduced exactly at any target point
// (de Boer, van Zuijlen & Bijl, Comput. Methods Appl. Mech. Engrg. 196, 2007, use it the same
// way for FSI interfaces). The interpolant s(x) = sum_j a_j phi(|x - x_j|) + b . p(x) with
// [Phi P; P^T 0] [a; b] = [f; 0]; evaluated at the targets, M = [Phi_t P_t] [Phi P; P^T 0]^-1
// restricted to the f columns.
//
// The polynomial uses only the directions in which the source nodes spread (principal axes
// with a non-negligible extent): on a straight interface line in 2D, or a flat patch in 3D, a
// full linear polynomial is not unisolvent and the system would be singular. Linear fields are
// still reproduced on such an interface, since they are linear along it.
#include <Eigen/SparseLU>
#include <cmath>
#include <vector>

#include "coupling/mapping/BoxGrid.hpp"
#include "coupling/mapping/InterfaceMapping.hpp"
#include "coupling/mapping/MappingUtil.hpp"

namespace fsci::coupling {

namespace {

double wendland_c2(double r) {
  if (r >= 1.0) return 0.0;
  const double a = 1.0 - r;
  return a * a * a * a * (4.0 * r + 1.0);
}

}  // namespace

MappingMatrix rbf_matrix(const core::InterfaceSurface& source, const core::InterfaceSurface& target,
                         double support_radius) {
  const int ns = source.num_nodes(), nt = target.num_nodes();
  double rho = support_radius;
  if (!(rho > 0)) {
    const double h = source.num_faces() > 0 ? longest_face_edge(source) : 0.0;
    if (!(h > 0)) throw MappingError("rbf: the source interface has no faces to size the support");
    rho = 5.0 * h;
  }
  // Principal axes of the source nodes.
  const Eigen::Vector3d c = source.reference.rowwise().mean();
  const Eigen::Matrix3Xd X = source.reference.colwise() - c;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(X * X.transpose());
  const double lmax = pca.eigenvalues().maxCoeff();
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i)
    if (pca.eigenvalues()[i] > 1e-16 * lmax && lmax > 0)
      axes.push_back(pca.eigenvectors().col(i) / std::sqrt(pca.eigenvalues()[i] / ns));
  const int np = 1 + static_cast<int>(axes.size());
  auto poly = [&](const Eigen::Vector3d& x, int i) {
    return i == 0 ? 1.0 : axes[i - 1].dot(x - c);
  };

  Eigen::Vector3d lo, hi;
  detail::bounding_box(source.reference, lo, hi);
  BoxGrid grid(lo, hi, rho);
  for (int j = 0; j < ns; ++j) grid.insert(j, source.reference.col(j), source.reference.col(j));

  const int n = ns + np;
  std::vector<Eigen::Triplet<double>> ta;
  for (int i = 0; i < ns; ++i) {
    const Eigen::Vector3d xi = source.reference.col(i);
    grid.visit(xi, rho, [&](int j) {
      const double v = wendland_c2((source.reference.col(j) - xi).norm() / rho);
      if (v > 0) ta.emplace_back(i, j, v);
    });
    for (int k = 0; k < np; ++k) {
      ta.emplace_back(i, ns + k, poly(xi, k));
      ta.emplace_back(ns + k, i, poly(xi, k));
    }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(ta.begin(), ta.end());
  A.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success)
    throw MappingError("rbf: the interpolation system is singular (" + lu.lastErrorMessage() +
                       "); are two source nodes at the same position?");

  // Targets in blocks of columns: Z = A^-1 E^T (A is symmetric), M = Z(0:ns, :)^T.
  std::vector<Eigen::Triplet<double>> tm;
  constexpr int kBlock = 256;
  for (int k0 = 0; k0 < nt; k0 += kBlock) {
    const int nb = std::min(kBlock, nt - k0);
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, nb);
    for (int b = 0; b < nb; ++b) {
      const Eigen::Vector3d p = target.reference.col(k0 + b);
      bool any = false;
      grid.visit(p, rho, [&](int j) {
        const double v = wendland_c2((source.reference.col(j) - p).norm() / rho);
        if (v > 0) E(j, b) = v, any = true;
      });
      if (!any)
        throw MappingError("rbf: " + detail::describe_node(target, k0 + b) +
                           " has no node of the other interface within the support radius " +
                           std::to_string(rho) + " (increase support_radius)");
      for (int k = 0; k < np; ++k) E(ns + k, b) = poly(p, k);
    }
    const Eigen::MatrixXd Z = lu.solve(E);
    for (int b = 0; b < nb; ++b)
      for (int j = 0; j < ns; ++j)
        if (Z(j, b) != 0.0) tm.emplace_back(k0 + b, j, Z(j, b));
  }
  MappingMatrix M(nt, ns);
  M.setFromTriplets(tm.begin(), tm.end());
  return M;
}

}  // namespace fsci::coupling
