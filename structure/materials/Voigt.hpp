#pragma once
// Voigt notation for symmetric second-order and minor-symmetric fourth-order tensors in
// D = 2 (plane strain: only the in-plane components) and D = 3, plus the conversions the
// element kernels need.
//
// Ordering: 2D (00, 11, 01); 3D (00, 11, 22, 01, 12, 02). Stresses are stored with their
// tensor components; strains with engineering shear (2 E_01), so that
//   dS_voigt = C_voigt * dE_voigt   and   dPsi = S_voigt . dE_voigt.
// C_voigt(a, b) = C_IJKL with a = (I, J), b = (K, L).
#include <Eigen/Dense>
#include <array>

namespace fsci::structure {

template <int D>
using Tensor2 = Eigen::Matrix<double, D, D>;

template <int D>
inline constexpr int voigt_size = D == 2 ? 3 : 6;

template <int D>
using VoigtVector = Eigen::Matrix<double, voigt_size<D>, 1>;
template <int D>
using VoigtMatrix = Eigen::Matrix<double, voigt_size<D>, voigt_size<D>>;

// (I, J) of each Voigt slot.
template <int D>
constexpr std::array<std::array<int, 2>, voigt_size<D>> voigt_pairs() {
  if constexpr (D == 2) {
    return {{{0, 0}, {1, 1}, {0, 1}}};
  } else {
    return {{{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}}};
  }
}

// Voigt slot of the (symmetric) index pair (i, j).
template <int D>
constexpr int voigt_index(int i, int j) {
  if (i == j) return i;
  if constexpr (D == 2) {
    return 2;
  } else {
    const int s = i + j;  // 1 -> (0,1), 3 -> (1,2), 2 -> (0,2)
    return s == 1 ? 3 : (s == 3 ? 4 : 5);
  }
}

// Symmetric tensor -> Voigt vector (tensor components, no factor 2).
template <int D>
inline VoigtVector<D> to_voigt_stress(const Tensor2<D>& S) {
  VoigtVector<D> v;
  constexpr auto p = voigt_pairs<D>();
  for (int a = 0; a < voigt_size<D>; ++a) v[a] = S(p[a][0], p[a][1]);
  return v;
}

// Symmetric tensor -> Voigt vector with engineering shear (factor 2 on off-diagonals).
template <int D>
inline VoigtVector<D> to_voigt_strain(const Tensor2<D>& E) {
  VoigtVector<D> v;
  constexpr auto p = voigt_pairs<D>();
  for (int a = 0; a < voigt_size<D>; ++a)
    v[a] = (p[a][0] == p[a][1] ? 1.0 : 2.0) * E(p[a][0], p[a][1]);
  return v;
}

template <int D>
inline Tensor2<D> from_voigt_stress(const VoigtVector<D>& v) {
  Tensor2<D> S;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) S(i, j) = v[voigt_index<D>(i, j)];
  return S;
}

// The first elasticity tensor A_iJkL = dP_iJ / dF_kL of P = F S, from S and the material
// tangent C_IJKL = 2 dS_IJ / dC_KL:
//   A_iJkL = F_iI C_IJKL F_kK + delta_ik S_JL.
// Stored as a (D*D) x (D*D) matrix with row i*D + J and column k*D + L. It is symmetric
// (major symmetry) because C is.
template <int D>
inline Eigen::Matrix<double, D * D, D * D> first_elasticity(const Tensor2<D>& F,
                                                            const Tensor2<D>& S,
                                                            const VoigtMatrix<D>& C) {
  Eigen::Matrix<double, D * D, D * D> A;
  for (int J = 0; J < D; ++J)
    for (int L = 0; L < D; ++L) {
      // M_IK = C_IJKL for fixed (J, L); then (F M F^T)_ik.
      Tensor2<D> M;
      for (int I = 0; I < D; ++I)
        for (int K = 0; K < D; ++K) M(I, K) = C(voigt_index<D>(I, J), voigt_index<D>(K, L));
      const Tensor2<D> FMFt = F * M * F.transpose();
      for (int i = 0; i < D; ++i)
        for (int k = 0; k < D; ++k) A(i * D + J, k * D + L) = FMFt(i, k) + (i == k ? S(J, L) : 0.0);
    }
  return A;
}

}  // namespace fsci::structure
