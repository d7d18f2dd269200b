#pragma once
// Total Lagrangian displacement element: internal force and consistent tangent of one cell,
// stateless, templated on the cell type (hence dimension and node count), the material law
// and the element technology. All sizes are compile-time; nothing is allocated.
//
//   f_int,a = int_Omega0 P(F) . Grad N_a dV,   P = F S(F),   F = I + Grad u
//   K_ab(i,k) = int Grad N_a,J A_iJkL Grad N_b,L dV,   A = dP/dF (Voigt.hpp)
//
// Geometrically linear materials (LinearElastic) use F = I in the operators: P = sigma(eps),
// A = C, no geometric stiffness.
//
// Technology::fbar (quad4/hex8; de Souza Neto, Peric, Dutko & Owen 1996, "Design of simple
// low order finite elements for large strain analysis of nearly incompressible solids",
// IJSS 33) replaces F by F_bar = s F, s = (J_0/J)^(1/D), where J_0 = det F at the cell
// centroid: the volume change is sampled once per cell (no volumetric locking) while the
// isochoric part stays pointwise. The virtual work is the paper's one on the current
// configuration of F, int sigma(F_bar) : grad_x eta dv, i.e. in reference terms
//   f_int,a = int P_e . Grad N_a dV,   P_e = J sigma(F_bar) F^-T = s^(1-D) P(F_bar).
// Its consistent linearization (not symmetric):
//   dP_e = s^(2-D) A(F_bar) : dF + Q (F_0^-T : dF_0 - F^-T : dF),
//   Q = s^(1-D) [A(F_bar) : F_bar + (1 - D) P(F_bar)] / D,
// so K_ab(i,k) = int Grad N_a,J [ s^(2-D) A_iJkL Grad N_b,L + Q_iJ (h0_b,k - h_b,k) ] dV with
// h_b = F^-T Grad N_b and h0_b = F_0^-T Grad_0 N_b (gradients at the centroid). For
// geometrically linear materials the same construction gives eps_bar = eps + (tr eps_0 -
// tr eps) I / D with A = C and Q = C : I / D.
//
// Calling order: tabulate once per block (volume rule; for fbar also the centroid, one
// point), then per cell and Newton iteration internal_force(...). The callers own X, u, r, K.
#include <Eigen/Dense>
#include <cmath>

#include "core/fem/CellType.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "structure/materials/Voigt.hpp"

namespace fsci::structure {

enum class Technology { standard, fbar };

// Whether a technology is implemented for a cell type.
constexpr bool technology_supported(core::CellType t, Technology tech) {
  return tech == Technology::standard || t == core::CellType::quad4 || t == core::CellType::hex8;
}

// Summary of one evaluation, for error messages: min det F over the points seen.
struct KernelStatus {
  bool ok = true;  // false: det F <= 0 (inverted) at some point
  double min_detF = 1.0;
};

template <core::CellType T>
struct CellDims {
  static constexpr int D = core::cell_dim(T);
  static constexpr int NN = core::cell_num_nodes(T);
  static constexpr int ND = NN * D;
  using NodeMat = Eigen::Matrix<double, NN, D, Eigen::RowMajor>;  // per node, per direction
  using ElementVector = Eigen::Matrix<double, ND, 1>;
  using ElementMatrix = Eigen::Matrix<double, ND, ND, Eigen::RowMajor>;
};

// Reference-configuration gradients of the shape functions at point q and the Jacobian
// determinant of the isoparametric map. The small products in this file are coefficient-based
// (lazyProduct): above 20 summed dimensions Eigen would send them through its blocked GEMM.
template <core::CellType T>
inline double reference_gradients(const core::Tabulation& tab, int q,
                                  const typename CellDims<T>::NodeMat& X,
                                  typename CellDims<T>::NodeMat& G) {
  using NodeMat = typename CellDims<T>::NodeMat;
  constexpr int D = CellDims<T>::D;
  const Eigen::Map<const NodeMat> dN(tab.gradients(q));
  const Tensor2<D> Jac = X.transpose().lazyProduct(dN);  // dX_i/dxi_j
  const Tensor2<D> Jinv = Jac.inverse();
  G.noalias() = dN.lazyProduct(Jinv);
  return Jac.determinant();
}

// C in Voigt form -> the (D*D) x (D*D) matrix C(iJ, kL) (for geometrically linear laws).
template <int D>
inline Eigen::Matrix<double, D * D, D * D> expand_voigt(const VoigtMatrix<D>& C) {
  Eigen::Matrix<double, D * D, D * D> A;
  for (int i = 0; i < D; ++i)
    for (int J = 0; J < D; ++J)
      for (int k = 0; k < D; ++k)
        for (int L = 0; L < D; ++L)
          A(i * D + J, k * D + L) = C(voigt_index<D>(i, J), voigt_index<D>(k, L));
  return A;
}

template <core::CellType T, class Mat, Technology Tech = Technology::standard>
struct SolidKernel {
  using Dims = CellDims<T>;
  static constexpr core::CellType cell_type = T;
  static constexpr int D = Dims::D, NN = Dims::NN, ND = Dims::ND, D2 = D * D;
  using NodeMat = typename Dims::NodeMat;
  using Tensor = Tensor2<D>;
  using Elasticity = Eigen::Matrix<double, D2, D2>;
  static constexpr bool linear = Mat::geometrically_linear;
  static_assert(technology_supported(T, Tech), "F-bar is implemented for quad4 and hex8 only");

  // Deformation gradient at a point with reference gradients G; for linear laws the same
  // I + Grad u (the law takes its symmetric part).
  static Tensor deformation_gradient(const NodeMat& U, const NodeMat& G) {
    return Tensor::Identity() + U.transpose().lazyProduct(G);
  }

  // Centroid data of F-bar: det F_0 and h0_b = F_0^-T Grad_0 N_b (rows).
  struct Centroid {
    double J0 = 1.0;
    double trH0 = 0.0;  // linear laws: tr Grad u at the centroid
    NodeMat h0;
  };
  static Centroid centroid(const core::Tabulation* c, const NodeMat& X, const NodeMat& U) {
    Centroid out;
    if constexpr (Tech == Technology::fbar) {
      NodeMat G0;
      reference_gradients<T>(*c, 0, X, G0);
      const Tensor F0 = deformation_gradient(U, G0);
      out.J0 = F0.determinant();
      out.trH0 = F0.trace() - D;
      if constexpr (linear) {
        out.h0 = G0;
      } else {
        out.h0.noalias() = G0 * F0.inverse();  // rows: (F0^-T G0_b)^T
      }
    } else {
      (void)c, (void)X, (void)U;
    }
    return out;
  }

  // The deformation the law sees: F itself, or F_bar (s returned through `s`).
  static Tensor modified_deformation(const Tensor& F, const Centroid& c, double& s) {
    s = 1.0;
    if constexpr (Tech == Technology::fbar) {
      if constexpr (linear) {
        Tensor Fb = F;
        Fb.diagonal().array() += (c.trH0 - (F.trace() - D)) / D;
        return Fb;
      } else {
        const double ratio = c.J0 / F.determinant();
        s = D == 3 ? std::cbrt(ratio) : std::sqrt(ratio);
        return s * F;
      }
    } else {
      (void)c;
      return F;
    }
  }

  // Adds scale * f_int to r (ND) and, when K != nullptr, scale * K_T to K (ND x ND row-major).
  static KernelStatus internal_force(const Mat& m, const core::Tabulation& tab,
                                     const core::Tabulation* centroid_tab, const double* Xp,
                                     const double* up, double scale, double* rp, double* Kp) {
    const Eigen::Map<const NodeMat> X(Xp), U(up);
    Eigen::Map<NodeMat> R(rp);
    KernelStatus st;
    const Centroid c = centroid(centroid_tab, X, U);
    if constexpr (Tech == Technology::fbar && !linear) {
      st.min_detF = c.J0;
      if (!(c.J0 > 0)) {
        st.ok = false;
        return st;
      }
    }
    NodeMat G;
    // The tangent is accumulated component-blocked, Kb(i*NN + a, k*NN + b), so that each
    // (i, k) block is one small dense product G A_ik G^T; it is permuted into the node-major
    // element matrix once per cell.
    BlockMatrix Kb;
    if (Kp) Kb.setZero();
    for (int q = 0; q < tab.num_points; ++q) {
      const double w = scale * tab.weights[q] * reference_gradients<T>(tab, q, X, G);
      const Tensor F = deformation_gradient(U, G);
      if constexpr (!linear) {
        const double detF = F.determinant();
        st.min_detF = std::min(st.min_detF, detF);
        if (!(detF > 0)) {
          st.ok = false;
          return st;
        }
      }
      double s = 1.0;
      const Tensor Fm = modified_deformation(F, c, s);
      Tensor S, P;
      VoigtMatrix<D> C;
      if (!Kp) {
        m.template stress<D>(Fm, S);
        P = linear ? S : Tensor(Fm * S);
        if constexpr (Tech == Technology::fbar && !linear) P *= std::pow(s, 1 - D);
        R.noalias() += w * G.lazyProduct(P.transpose());
        continue;
      }
      m.template stress_and_tangent<D>(Fm, S, C);
      Elasticity A;
      if constexpr (linear) {
        P = S;
        A = expand_voigt<D>(C);
      } else {
        P = Fm * S;
        A = first_elasticity<D>(Fm, S, C);
      }
      if constexpr (Tech == Technology::standard) {
        R.noalias() += w * G.lazyProduct(P.transpose());
        add_stiffness<true>(A, G, w, Kb);
      } else {
        // Q and h as in the header; P_e = s^(1-D) P(F_bar).
        const double sp = std::pow(s, 1 - D);
        Tensor Q;
        NodeMat h;
        if constexpr (linear) {
          for (int i = 0; i < D; ++i)
            for (int J = 0; J < D; ++J) {
              double v = 0;
              for (int k = 0; k < D; ++k) v += A(i * D + J, k * D + k);
              Q(i, J) = v / D;
            }
          h = G;
        } else {
          Eigen::Matrix<double, D2, 1> fr;  // F_bar in A's column order k*D + L
          for (int k = 0; k < D; ++k)
            for (int L = 0; L < D; ++L) fr[k * D + L] = Fm(k, L);
          const Eigen::Matrix<double, D2, 1> AF = A * fr;
          for (int i = 0; i < D; ++i)
            for (int J = 0; J < D; ++J) Q(i, J) = sp * (AF[i * D + J] + (1 - D) * P(i, J)) / D;
          h.noalias() = G * F.inverse();
        }
        R.noalias() += (w * sp) * G * P.transpose();
        add_stiffness<false>(A, G, w * std::pow(s, 2 - D), Kb);
        // Rank-D correction: K_ab(i,k) += w (G_a Q^T)_i (h0_b - h_b)_k.
        const Eigen::Matrix<double, NN, D> GQ = w * (G * Q.transpose());
        const Eigen::Matrix<double, NN, D> dh = c.h0 - h;
        for (int i = 0; i < D; ++i)
          for (int k = 0; k < D; ++k)
            Kb.template block<NN, NN>(i * NN, k * NN).noalias() +=
                GQ.col(i) * dh.col(k).transpose();
      }
    }
    if (Kp) {
      constexpr bool symmetric = Tech == Technology::standard;
      Eigen::Map<typename Dims::ElementMatrix> K(Kp);
      for (int a = 0; a < NN; ++a)
        for (int i = 0; i < D; ++i)
          for (int b = 0; b < NN; ++b)
            for (int k = 0; k < D; ++k)
              K(a * D + i, b * D + k) +=
                  (symmetric && k < i) ? Kb(k * NN + b, i * NN + a) : Kb(i * NN + a, k * NN + b);
    }
    return st;
  }

  using BlockMatrix = Eigen::Matrix<double, ND, ND, Eigen::ColMajor>;

  // Kb_ik += w G A_ik G^T with A_ik(J, L) = A(iD+J, kD+L). With `symmetric` (A has major
  // symmetry, A_ki = A_ik^T) only the blocks k >= i are formed.
  template <bool symmetric>
  static void add_stiffness(const Elasticity& A, const NodeMat& G, double w, BlockMatrix& Kb) {
    const Eigen::Matrix<double, NN, D> Gw = w * G;
    const Eigen::Matrix<double, D, NN> Gt = G.transpose();
    for (int i = 0; i < D; ++i)
      for (int k = symmetric ? i : 0; k < D; ++k) {
        const Eigen::Matrix<double, NN, D> GA = Gw * A.template block<D, D>(i * D, k * D);
        // Coefficient-based product: with NN + NN + D >= 20 (quad9, hex20, hex27) Eigen would
        // route this tiny rank-D update through its blocked GEMM (packing, dynamic loops),
        // which took half of the quad9 assembly time.
        Kb.template block<NN, NN>(i * NN, k * NN).noalias() += GA.lazyProduct(Gt);
      }
  }

  // Strain energy int Psi(F or F_bar) dV of the cell.
  static double strain_energy(const Mat& m, const core::Tabulation& tab,
                              const core::Tabulation* centroid_tab, const double* Xp,
                              const double* up) {
    const Eigen::Map<const NodeMat> X(Xp), U(up);
    const Centroid c = centroid(centroid_tab, X, U);
    NodeMat G;
    double e = 0;
    for (int q = 0; q < tab.num_points; ++q) {
      const double w = tab.weights[q] * reference_gradients<T>(tab, q, X, G);
      double s;
      e += w * m.template strain_energy<D>(modified_deformation(deformation_gradient(U, G), c, s));
    }
    return e;
  }

  // Cauchy stress (3 x 3, plane strain sigma_33 included) integrated over the cell, and the
  // cell's reference volume; the caller divides for the cell average.
  static double integrated_cauchy_stress(const Mat& m, const core::Tabulation& tab,
                                         const core::Tabulation* centroid_tab, const double* Xp,
                                         const double* up, Eigen::Matrix3d& sigma_int,
                                         double& von_mises_int) {
    const Eigen::Map<const NodeMat> X(Xp), U(up);
    const Centroid c = centroid(centroid_tab, X, U);
    NodeMat G;
    double vol = 0;
    sigma_int.setZero();
    von_mises_int = 0;
    for (int q = 0; q < tab.num_points; ++q) {
      const double w = tab.weights[q] * reference_gradients<T>(tab, q, X, G);
      double s;
      const Tensor Fm = modified_deformation(deformation_gradient(U, G), c, s);
      Tensor S;
      m.template stress<D>(Fm, S);
      Eigen::Matrix3d sig = Eigen::Matrix3d::Zero();
      if constexpr (linear) {
        sig.template topLeftCorner<D, D>() = S;
        if constexpr (D == 2) sig(2, 2) = m.template out_of_plane_stress<D>(Fm);
      } else {
        const double J = Fm.determinant();
        sig.template topLeftCorner<D, D>() = Fm * S * Fm.transpose() / J;
        if constexpr (D == 2) sig(2, 2) = m.template out_of_plane_stress<D>(Fm) / J;
      }
      sigma_int += w * sig;
      von_mises_int += w * von_mises(sig);
      vol += w;
    }
    return vol;
  }

  static double von_mises(const Eigen::Matrix3d& s) {
    const Eigen::Matrix3d dev = s - s.trace() / 3.0 * Eigen::Matrix3d::Identity();
    return std::sqrt(1.5 * dev.squaredNorm());
  }
};

}  // namespace fsci::structure
