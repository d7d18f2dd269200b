#pragma once
// Compressible Neo-Hooke with the isochoric/volumetric split used by the Cook's membrane
// reference (deal.II code gallery, Pelteret & McBride 2016):
//
//   Psi = mu/2 (Ibar_1 - 3) + kappa/4 (J^2 - 1 - 2 ln J),
//   C = F^T F, J = det F, I_1 = tr C, Ibar_1 = J^(-2/3) I_1,
//   mu = E / (2 (1 + nu)),  kappa = E / (3 (1 - 2 nu)).
//
// Second Piola-Kirchhoff stress and material tangent (C^-1 = Ci, II_Ci the symmetric product
// II_Ci_IJKL = (Ci_IK Ci_JL + Ci_IL Ci_JK)/2):
//   S = mu J^(-2/3) (I - I_1/3 Ci) + kappa/2 (J^2 - 1) Ci
//   C = 2 dS/dC = (2 mu/3) J^(-2/3) [ -I x Ci - Ci x I + I_1/3 Ci x Ci + I_1 II_Ci ]
//       + kappa J^2 Ci x Ci - kappa (J^2 - 1) II_Ci
//
// Plane strain (D = 2) is the 3D law with F_33 = 1: I_1 = tr C + 1 and J = det F of the
// in-plane block (the deviatoric split uses the 3D J^(-2/3)); S_33 (out_of_plane_stress) is
// mu J^(-2/3) (1 - I_1/3) + kappa/2 (J^2 - 1). A non-positive J gives NaN (ln J), which the
// element kernel reports as an inverted element before it gets here.
#include <cmath>

#include "structure/materials/ElasticConstants.hpp"
#include "structure/materials/Voigt.hpp"

namespace fsci::structure {

struct NeoHooke {
  static constexpr bool geometrically_linear = false;
  static constexpr const char* model_name = "neo-hooke";
  double mu = 0.0, kappa = 0.0;

  static NeoHooke from(const ElasticConstants& c) { return {c.shear_modulus(), c.bulk_modulus()}; }

  template <int D>
  struct Invariants {
    Tensor2<D> Ci;
    double J, I1, Jm23;
  };

  template <int D>
  static Invariants<D> invariants(const Tensor2<D>& F) {
    Invariants<D> v;
    const Tensor2<D> C = F.transpose() * F;
    v.J = F.determinant();
    v.Ci = C.inverse();
    v.I1 = C.trace() + (3 - D);
    const double c = std::cbrt(v.J);  // cbrt is several times cheaper than pow
    v.Jm23 = 1.0 / (c * c);
    return v;
  }

  template <int D>
  void stress(const Tensor2<D>& F, Tensor2<D>& S) const {
    const auto v = invariants<D>(F);
    S = (0.5 * kappa * (v.J * v.J - 1.0) - mu * v.Jm23 * v.I1 / 3.0) * v.Ci;
    S.diagonal().array() += mu * v.Jm23;
  }

  template <int D>
  void stress_and_tangent(const Tensor2<D>& F, Tensor2<D>& S, VoigtMatrix<D>& C) const {
    const auto v = invariants<D>(F);
    const Tensor2<D>& Ci = v.Ci;
    const double J2 = v.J * v.J;
    S = (0.5 * kappa * (J2 - 1.0) - mu * v.Jm23 * v.I1 / 3.0) * Ci;
    S.diagonal().array() += mu * v.Jm23;
    const double c1 = (2.0 * mu / 3.0) * v.Jm23;
    const double c2 = c1 * v.I1 / 3.0 + kappa * J2;
    const double c3 = c1 * v.I1 - kappa * (J2 - 1.0);
    constexpr auto p = voigt_pairs<D>();
    for (int a = 0; a < voigt_size<D>; ++a) {
      const int I = p[a][0], J = p[a][1];
      for (int b = a; b < voigt_size<D>; ++b) {
        const int K = p[b][0], L = p[b][1];
        double c =
            c2 * Ci(I, J) * Ci(K, L) + 0.5 * c3 * (Ci(I, K) * Ci(J, L) + Ci(I, L) * Ci(J, K));
        if (I == J) c -= c1 * Ci(K, L);
        if (K == L) c -= c1 * Ci(I, J);
        C(a, b) = c;
        C(b, a) = c;
      }
    }
  }

  template <int D>
  double strain_energy(const Tensor2<D>& F) const {
    const double J = F.determinant();
    const double I1 = (F.transpose() * F).trace() + (3 - D);
    const double c = std::cbrt(J);
    return 0.5 * mu * (I1 / (c * c) - 3.0) + 0.25 * kappa * (J * J - 1.0 - 2.0 * std::log(J));
  }

  template <int D>
  double out_of_plane_stress(const Tensor2<D>& F) const {
    if constexpr (D == 2) {
      const auto v = invariants<D>(F);
      return mu * v.Jm23 * (1.0 - v.I1 / 3.0) + 0.5 * kappa * (v.J * v.J - 1.0);
    } else {
      (void)F;
      return 0.0;
    }
  }
};

}  // namespace fsci::structure
