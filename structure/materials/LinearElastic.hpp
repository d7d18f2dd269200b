#pragma once
// Linear (geometrically and materially) isotropic elasticity: the small-strain limit.
//
//   eps = sym(F) - I = sym(grad u),   Psi = lambda/2 (tr eps)^2 + mu eps:eps,
//   sigma = dPsi/deps = lambda tr(eps) I + 2 mu eps,   C = lambda I x I + 2 mu II^sym.
//
// `geometrically_linear` tells the element kernel to use the linearized kinematics: strain
// from the symmetric displacement gradient, stress tested with grad(delta u) (no F in the
// B operator, no geometric stiffness). In 2D (plane strain) eps_33 = 0 and
// sigma_33 = lambda tr(eps) is returned by out_of_plane_stress().
#include "structure/materials/ElasticConstants.hpp"
#include "structure/materials/Voigt.hpp"

namespace fsci::structure {

struct LinearElastic {
  static constexpr bool geometrically_linear = true;
  static constexpr const char* model_name = "linear";
  double lambda = 0.0, mu = 0.0;

  static LinearElastic from(const ElasticConstants& c) {
    return {c.lame_lambda(), c.shear_modulus()};
  }

  template <int D>
  static Tensor2<D> strain(const Tensor2<D>& F) {
    return 0.5 * (F + F.transpose()) - Tensor2<D>::Identity();
  }

  template <int D>
  void stress(const Tensor2<D>& F, Tensor2<D>& S) const {
    const Tensor2<D> e = strain<D>(F);
    S = 2.0 * mu * e;
    S.diagonal().array() += lambda * e.trace();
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
    const Tensor2<D> e = strain<D>(F);
    const double tr = e.trace();
    return 0.5 * lambda * tr * tr + mu * e.squaredNorm();
  }

  template <int D>
  double out_of_plane_stress(const Tensor2<D>& F) const {
    if constexpr (D == 2) {
      return lambda * strain<D>(F).trace();
    } else {
      (void)F;
      return 0.0;
    }
  }
};

}  // namespace fsci::structure
