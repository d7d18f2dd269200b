#pragma once
// St. Venant-Kirchhoff: the linear isotropic law written in the Green-Lagrange strain, valid
// for large rotations and moderate strains (it loses stability in strong compression).
//
//   E = (F^T F - I)/2,   Psi = lambda/2 (tr E)^2 + mu E:E,
//   S = dPsi/dE = lambda tr(E) I + 2 mu E,   C = d2Psi/dE2 = lambda I x I + 2 mu II^sym.
//
// Plane strain: E_33 = 0, S_33 = lambda tr(E) (out_of_plane_stress()).
#include "structure/materials/ElasticConstants.hpp"
#include "structure/materials/Voigt.hpp"

namespace fsci::structure {

struct StVenantKirchhoff {
  static constexpr bool geometrically_linear = false;
  static constexpr const char* model_name = "stvk";
  double lambda = 0.0, mu = 0.0;

  static StVenantKirchhoff from(const ElasticConstants& c) {
    return {c.lame_lambda(), c.shear_modulus()};
  }

  template <int D>
  static Tensor2<D> green_lagrange(const Tensor2<D>& F) {
    return 0.5 * (F.transpose() * F - Tensor2<D>::Identity());
  }

  template <int D>
  void stress(const Tensor2<D>& F, Tensor2<D>& S) const {
    const Tensor2<D> E = green_lagrange<D>(F);
    S = 2.0 * mu * E;
    S.diagonal().array() += lambda * E.trace();
  }

  template <int D>
  void stress_and_tangent(const Tensor2<D>& F, Tensor2<D>& S, VoigtMatrix<D>& C) const {
    stress<D>(F, S);
    C.setZero();
    C.template topLeftCorner<D, D>().setConstant(lambda);
    for (int a = 0; a < D; ++a) C(a, a) += 2.0 * mu;
    for (int a = D; a < voigt_size<D>; ++a) C(a, a) = mu;
  }

  template <int D>
  double strain_energy(const Tensor2<D>& F) const {
    const Tensor2<D> E = green_lagrange<D>(F);
    const double tr = E.trace();
    return 0.5 * lambda * tr * tr + mu * E.squaredNorm();
  }

  template <int D>
  double out_of_plane_stress(const Tensor2<D>& F) const {
    if constexpr (D == 2) {
      return lambda * green_lagrange<D>(F).trace();
    } else {
      (void)F;
      return 0.0;
    }
  }
};

}  // namespace fsci::structure
