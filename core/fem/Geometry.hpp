#pragma once
// Isoparametric geometry at one point: Jacobian, its determinant and inverse, physical
// gradients, and for boundary cells the surface measure and unit normal.
// Templated on the spatial dimension; the caller gathers the cell's nodal coordinates
// (X[a*D + i]) once per cell.
#include <Eigen/Dense>

namespace fsci::core {

template <int D>
struct PointGeometry {
  Eigen::Matrix<double, D, D> J;     // J_ij = dx_i/dxi_j
  Eigen::Matrix<double, D, D> Jinv;  // dxi/dx
  double detJ = 0;
};

// J from nodal coordinates X[a*D+i] and reference gradients dN[a*D+j] of n nodes.
template <int D>
inline void compute_jacobian(int n, const double* X, const double* dN, PointGeometry<D>& g) {
  g.J.setZero();
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) g.J(i, j) += X[a * D + i] * dN[a * D + j];
  g.detJ = g.J.determinant();
  g.Jinv = g.J.inverse();
}

// Physical gradients: dNdx[a*D+i] = sum_j dN[a*D+j] * Jinv(j,i).
template <int D>
inline void physical_gradients(int n, const double* dN, const PointGeometry<D>& g, double* dNdx) {
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < D; ++i) {
      double s = 0;
      for (int j = 0; j < D; ++j) s += dN[a * D + j] * g.Jinv(j, i);
      dNdx[a * D + i] = s;
    }
}

// Boundary cell of reference dimension D-1 embedded in D: tangents t_j = dx/dxi_j,
// measure = |t_0| (2D) or |t_0 x t_1| (3D), normal = right-hand normal (outward when the face
// is oriented as in cell_face_nodes). X[a*D+i], dN[a*(D-1)+j].
template <int D>
inline double surface_measure_and_normal(int n, const double* X, const double* dN,
                                         Eigen::Matrix<double, D, 1>& normal) {
  Eigen::Matrix<double, D, D - 1> T = Eigen::Matrix<double, D, D - 1>::Zero();
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D - 1; ++j) T(i, j) += X[a * D + i] * dN[a * (D - 1) + j];
  if constexpr (D == 2) {
    normal << T(1, 0), -T(0, 0);
  } else {
    normal = T.col(0).cross(T.col(1));
  }
  double m = normal.norm();
  normal /= m;
  return m;
}

}  // namespace fsci::core
