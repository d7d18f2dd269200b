#pragma once
// Element kernels besides the internal force: consistent mass, body force, and the surface
// loads on boundary cells (faces in 3D, edges in 2D; unit thickness in plane strain).
//
//   mass:               M_ab = rho_0 int N_a N_b dV  (times the identity in components)
//   body force:         f_a  = int N_a b(X) dV              (b per unit reference volume)
//   dead traction:      f_a  = int N_a t_0(X) dA            (t_0 per unit reference area)
//   follower pressure:  f_a  = -int N_a p(X) n da           (current normal and area)
// with the follower load's derivative, from n da = (x,xi x x,eta) dxi deta in 3D and
// n da = (x2,xi, -x1,xi) dxi in 2D (the right-hand normal, outward for faces oriented as
// cell_face_nodes lists them):
//   3D: df_a/dx_b = -int p N_a (N_b,eta [x,xi]x - N_b,xi [x,eta]x) dxi deta,
//   2D: df_a/dx_b = -int p N_a N_b,xi [[0, 1], [-1, 0]] dxi,
// where [v]x w = v x w. It is not symmetric in general.
//
// Load functors are template parameters (inlined): f(const double* X, double* value) with X
// the D reference coordinates of the point; values are D components (vectors) or one
// (pressure). Outputs accumulate: out += factor * (...).
#include <Eigen/Dense>

#include "core/fem/CellType.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "structure/elements/SolidKernel.hpp"

namespace fsci::structure {

template <core::CellType T>
struct VolumeLoadKernel {
  using Dims = CellDims<T>;
  static constexpr int D = Dims::D, NN = Dims::NN, ND = Dims::ND;
  using NodeMat = typename Dims::NodeMat;

  static double measure(const core::Tabulation& tab, int q, const NodeMat& X) {
    const Eigen::Map<const NodeMat> dN(tab.gradients(q));
    const Tensor2<D> Jac = X.transpose() * dN;
    return Jac.determinant();
  }

  // M += factor * consistent mass (ND x ND row-major).
  static void mass(const core::Tabulation& tab, const double* Xp, double rho, double factor,
                   double* Mp) {
    const Eigen::Map<const NodeMat> X(Xp);
    Eigen::Map<typename Dims::ElementMatrix> M(Mp);
    for (int q = 0; q < tab.num_points; ++q) {
      const double w = factor * rho * tab.weights[q] * measure(tab, q, X);
      const Eigen::Map<const Eigen::Matrix<double, NN, 1>> N(tab.values(q));
      for (int a = 0; a < NN; ++a)
        for (int b = 0; b < NN; ++b) {
          const double m = w * N[a] * N[b];
          for (int i = 0; i < D; ++i) M(a * D + i, b * D + i) += m;
        }
    }
  }

  // f += factor * int N_a b(X) dV.
  template <class Load>
  static void body_force(const core::Tabulation& tab, const double* Xp, Load&& load, double factor,
                         double* fp) {
    const Eigen::Map<const NodeMat> X(Xp);
    Eigen::Map<NodeMat> f(fp);
    for (int q = 0; q < tab.num_points; ++q) {
      const double w = factor * tab.weights[q] * measure(tab, q, X);
      const Eigen::Map<const Eigen::Matrix<double, NN, 1>> N(tab.values(q));
      const Eigen::Matrix<double, D, 1> Xq = X.transpose() * N;
      Eigen::Matrix<double, D, 1> b;
      load(Xq.data(), b.data());
      f.noalias() += w * N * b.transpose();
    }
  }

  // Volume and first moments (for centroids and mass checks).
  static double volume(const core::Tabulation& tab, const double* Xp) {
    const Eigen::Map<const NodeMat> X(Xp);
    double v = 0;
    for (int q = 0; q < tab.num_points; ++q) v += tab.weights[q] * measure(tab, q, X);
    return v;
  }
};

// Boundary cells of type FT embedded in D = dim(FT) + 1.
template <core::CellType FT>
struct SurfaceLoadKernel {
  static constexpr int D = core::cell_dim(FT) + 1;
  static constexpr int NN = core::cell_num_nodes(FT);
  static constexpr int ND = NN * D;
  static constexpr int DR = D - 1;  // reference dimension of the face
  using NodeMat = Eigen::Matrix<double, NN, D, Eigen::RowMajor>;
  using RefGrad = Eigen::Matrix<double, NN, DR, DR == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
  using Vec = Eigen::Matrix<double, D, 1>;
  using ElementMatrix = Eigen::Matrix<double, ND, ND, Eigen::RowMajor>;

  // Area vector n da / dxi (not normalized) of the map x(xi), tangents T.
  static Vec area_vector(const Eigen::Matrix<double, D, DR>& T) {
    Vec n;
    if constexpr (D == 2) {
      n << T(1, 0), -T(0, 0);
    } else {
      n = T.col(0).cross(T.col(1));
    }
    return n;
  }

  // f += factor * int N_a t_0(X) dA (reference area).
  template <class Load>
  static void dead_traction(const core::Tabulation& tab, const double* Xp, Load&& load,
                            double factor, double* fp) {
    const Eigen::Map<const NodeMat> X(Xp);
    Eigen::Map<NodeMat> f(fp);
    for (int q = 0; q < tab.num_points; ++q) {
      const Eigen::Map<const RefGrad> dN(tab.gradients(q));
      const Eigen::Map<const Eigen::Matrix<double, NN, 1>> N(tab.values(q));
      const Eigen::Matrix<double, D, DR> T = X.transpose() * dN;
      const double w = factor * tab.weights[q] * area_vector(T).norm();
      const Vec Xq = X.transpose() * N;
      Vec t;
      load(Xq.data(), t.data());
      f.noalias() += w * N * t.transpose();
    }
  }

  // f += factor * (-int N_a p n da), K += factor * d(that)/du when K != nullptr.
  template <class Load>
  static void follower_pressure(const core::Tabulation& tab, const double* Xp, const double* up,
                                Load&& load, double factor, double* fp, double* Kp) {
    const Eigen::Map<const NodeMat> X(Xp), U(up);
    Eigen::Map<NodeMat> f(fp);
    const NodeMat x = X + U;
    for (int q = 0; q < tab.num_points; ++q) {
      const Eigen::Map<const RefGrad> dN(tab.gradients(q));
      const Eigen::Map<const Eigen::Matrix<double, NN, 1>> N(tab.values(q));
      const Eigen::Matrix<double, D, DR> T = x.transpose() * dN;
      const Vec Xq = X.transpose() * N;
      double p = 0;
      load(Xq.data(), &p);
      const double w = -factor * p * tab.weights[q];
      f.noalias() += w * N * area_vector(T).transpose();
      if (!Kp) continue;
      Eigen::Map<ElementMatrix> K(Kp);
      for (int b = 0; b < NN; ++b) {
        Eigen::Matrix<double, D, D> dn;  // d(area vector)/dx_b
        if constexpr (D == 2) {
          dn << 0, dN(b, 0), -dN(b, 0), 0;
        } else {
          dn = dN(b, 1) * skew(T.col(0)) - dN(b, 0) * skew(T.col(1));
        }
        for (int a = 0; a < NN; ++a) K.template block<D, D>(a * D, b * D) += (w * N[a]) * dn;
      }
    }
  }

  static Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d s;
    s << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
    return s;
  }

  // Reference area (length in 2D) of the face.
  static double area(const core::Tabulation& tab, const double* Xp) {
    const Eigen::Map<const NodeMat> X(Xp);
    double a = 0;
    for (int q = 0; q < tab.num_points; ++q) {
      const Eigen::Map<const RefGrad> dN(tab.gradients(q));
      a += tab.weights[q] * area_vector(X.transpose() * dN).norm();
    }
    return a;
  }
};

}  // namespace fsci::structure
