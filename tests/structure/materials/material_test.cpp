// Materials: S = dPsi/dE and C = dS/dE checked against central finite differences, the first
// elasticity tensor against differences of P = F S, and closed-form values (F = I gives the
// Lame tangent; pure dilatation gives the Neo-Hooke pressure kappa/2 (J - 1/J)).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "structure/materials/Material.hpp"

namespace fsci::structure {
namespace {

template <int D>
Tensor2<D> random_deformation(unsigned seed, double amplitude) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  Tensor2<D> F = Tensor2<D>::Identity();
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) F(i, j) += u(gen);
  return F;
}

// F with F^T F = I + 2 E (symmetric square root); Psi, S depend on F only through C.
template <int D>
Tensor2<D> stretch_from_strain(const Tensor2<D>& E) {
  const Tensor2<D> C = Tensor2<D>::Identity() + 2.0 * E;
  Eigen::SelfAdjointEigenSolver<Tensor2<D>> es(C);
  return es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() *
         es.eigenvectors().transpose();
}

template <class M, int D>
Tensor2<D> strain_of(const Tensor2<D>& F) {
  if constexpr (M::geometrically_linear) {
    return LinearElastic::strain<D>(F);
  } else {
    return StVenantKirchhoff::green_lagrange<D>(F);
  }
}

template <class M, int D>
Tensor2<D> deformation_of_strain(const Tensor2<D>& E) {
  if constexpr (M::geometrically_linear) {
    return Tensor2<D>::Identity() + E;
  } else {
    return stretch_from_strain<D>(E);
  }
}

template <class M>
M make(double E, double nu) {
  return M::from(ElasticConstants{E, nu});
}

template <class M, int D>
void check_stress_is_energy_derivative(const M& m, const Tensor2<D>& F0) {
  const Tensor2<D> E0 = strain_of<M, D>(F0);
  Tensor2<D> S;
  m.template stress<D>(deformation_of_strain<M, D>(E0), S);
  const double h = 1e-6;
  for (int i = 0; i < D; ++i)
    for (int j = i; j < D; ++j) {
      // Symmetric perturbation of E_ij (and E_ji): dPsi = S_ij dE_ij + S_ji dE_ji.
      Tensor2<D> dE = Tensor2<D>::Zero();
      dE(i, j) += h;
      if (i != j) dE(j, i) += h;
      const double fp = m.template strain_energy<D>(deformation_of_strain<M, D>(E0 + dE));
      const double fm = m.template strain_energy<D>(deformation_of_strain<M, D>(E0 - dE));
      const double fd = (fp - fm) / (2 * h) / (i == j ? 1.0 : 2.0);
      EXPECT_NEAR(S(i, j), fd, 1e-7 * (1 + std::abs(fd))) << "S(" << i << "," << j << ")";
    }
}

template <class M, int D>
void check_tangent_is_stress_derivative(const M& m, const Tensor2<D>& F0) {
  const Tensor2<D> E0 = strain_of<M, D>(F0);
  Tensor2<D> S;
  VoigtMatrix<D> C;
  m.template stress_and_tangent<D>(deformation_of_strain<M, D>(E0), S, C);
  EXPECT_LT((C - C.transpose()).norm(), 1e-12 * C.norm()) << "major symmetry";
  const double h = 1e-6;
  constexpr auto p = voigt_pairs<D>();
  for (int b = 0; b < voigt_size<D>; ++b) {
    const int K = p[b][0], L = p[b][1];
    // A unit engineering-strain increment in slot b: dE_KL = dE_LK = h/2 for K != L.
    Tensor2<D> dE = Tensor2<D>::Zero();
    if (K == L) {
      dE(K, K) = h;
    } else {
      dE(K, L) = dE(L, K) = 0.5 * h;
    }
    Tensor2<D> Sp, Sm;
    m.template stress<D>(deformation_of_strain<M, D>(E0 + dE), Sp);
    m.template stress<D>(deformation_of_strain<M, D>(E0 - dE), Sm);
    const VoigtVector<D> fd = to_voigt_stress<D>((Sp - Sm) / (2 * h));
    for (int a = 0; a < voigt_size<D>; ++a)
      EXPECT_NEAR(C(a, b), fd[a], 1e-6 * (1 + C.norm())) << "C(" << a << "," << b << ")";
  }
}

template <class M, int D>
void check_first_elasticity(const M& m, const Tensor2<D>& F0) {
  if constexpr (M::geometrically_linear) return;
  Tensor2<D> S;
  VoigtMatrix<D> C;
  m.template stress_and_tangent<D>(F0, S, C);
  const auto A = first_elasticity<D>(F0, S, C);
  const double h = 1e-6;
  for (int k = 0; k < D; ++k)
    for (int L = 0; L < D; ++L) {
      Tensor2<D> Fp = F0, Fm = F0, Sp, Sm;
      Fp(k, L) += h;
      Fm(k, L) -= h;
      m.template stress<D>(Fp, Sp);
      m.template stress<D>(Fm, Sm);
      const Tensor2<D> dP = (Fp * Sp - Fm * Sm) / (2 * h);
      for (int i = 0; i < D; ++i)
        for (int J = 0; J < D; ++J)
          EXPECT_NEAR(A(i * D + J, k * D + L), dP(i, J), 1e-6 * (1 + A.norm()));
    }
  // P = dPsi/dF as well.
  const Tensor2<D> P = F0 * S;
  for (int k = 0; k < D; ++k)
    for (int L = 0; L < D; ++L) {
      Tensor2<D> Fp = F0, Fm = F0;
      Fp(k, L) += h;
      Fm(k, L) -= h;
      const double fd =
          (m.template strain_energy<D>(Fp) - m.template strain_energy<D>(Fm)) / (2 * h);
      EXPECT_NEAR(P(k, L), fd, 1e-7 * (1 + P.norm()));
    }
}

template <class M>
class MaterialTest : public ::testing::Test {};
using Models = ::testing::Types<LinearElastic, StVenantKirchhoff, NeoHooke>;
TYPED_TEST_SUITE(MaterialTest, Models);

TYPED_TEST(MaterialTest, StressIsEnergyDerivative) {
  const auto m = make<TypeParam>(2.5, 0.3);
  for (unsigned s = 1; s <= 5; ++s) {
    check_stress_is_energy_derivative<TypeParam, 2>(m, random_deformation<2>(s, 0.3));
    check_stress_is_energy_derivative<TypeParam, 3>(m, random_deformation<3>(s, 0.3));
  }
}

TYPED_TEST(MaterialTest, TangentIsStressDerivative) {
  for (double nu : {0.0, 0.3, 0.49}) {
    const auto m = make<TypeParam>(2.5, nu);
    for (unsigned s = 1; s <= 5; ++s) {
      check_tangent_is_stress_derivative<TypeParam, 2>(m, random_deformation<2>(10 + s, 0.3));
      check_tangent_is_stress_derivative<TypeParam, 3>(m, random_deformation<3>(10 + s, 0.3));
    }
  }
}

TYPED_TEST(MaterialTest, FirstElasticityIsDerivativeOfP) {
  const auto m = make<TypeParam>(1.0, 0.35);
  for (unsigned s = 1; s <= 5; ++s) {
    check_first_elasticity<TypeParam, 2>(m, random_deformation<2>(20 + s, 0.4));
    check_first_elasticity<TypeParam, 3>(m, random_deformation<3>(20 + s, 0.4));
  }
}

// At F = I every law reduces to Hooke's law: C = lambda I x I + 2 mu II, S = 0.
TYPED_TEST(MaterialTest, ReferenceTangentIsLame) {
  const ElasticConstants ec{3.0, 0.25};
  const auto m = TypeParam::from(ec);
  const double lambda = ec.lame_lambda(), mu = ec.shear_modulus();
  Tensor2<3> S;
  VoigtMatrix<3> C;
  m.template stress_and_tangent<3>(Tensor2<3>::Identity(), S, C);
  EXPECT_LT(S.norm(), 1e-14);
  VoigtMatrix<3> ref = VoigtMatrix<3>::Zero();
  ref.topLeftCorner<3, 3>().setConstant(lambda);
  for (int a = 0; a < 3; ++a) ref(a, a) += 2 * mu;
  for (int a = 3; a < 6; ++a) ref(a, a) = mu;
  EXPECT_LT((C - ref).norm(), 1e-13 * ref.norm());
  Tensor2<2> S2;
  VoigtMatrix<2> C2;
  m.template stress_and_tangent<2>(Tensor2<2>::Identity(), S2, C2);
  EXPECT_LT((C2 - ref({0, 1, 3}, {0, 1, 3})).norm(), 1e-13 * ref.norm());
}

// Plane strain is the 3D law with F_33 = 1: in-plane S and out-of-plane S_33 agree.
TYPED_TEST(MaterialTest, PlaneStrainIsEmbedded3D) {
  const auto m = make<TypeParam>(2.0, 0.3);
  for (unsigned s = 1; s <= 5; ++s) {
    const Tensor2<2> F2 = random_deformation<2>(30 + s, 0.3);
    Tensor2<3> F3 = Tensor2<3>::Identity();
    F3.topLeftCorner<2, 2>() = F2;
    Tensor2<2> S2;
    Tensor2<3> S3;
    VoigtMatrix<2> C2;
    VoigtMatrix<3> C3;
    m.template stress_and_tangent<2>(F2, S2, C2);
    m.template stress_and_tangent<3>(F3, S3, C3);
    EXPECT_LT((S2 - S3.topLeftCorner<2, 2>()).norm(), 1e-13 * (1 + S3.norm()));
    EXPECT_NEAR(m.template out_of_plane_stress<2>(F2), S3(2, 2), 1e-13 * (1 + S3.norm()));
    EXPECT_LT((C2 - C3({0, 1, 3}, {0, 1, 3})).norm(), 1e-12 * C3.norm());
    EXPECT_NEAR(m.template strain_energy<2>(F2), m.template strain_energy<3>(F3), 1e-14);
  }
}

TEST(NeoHooke, PureDilatationPressure) {
  const ElasticConstants ec{1.0985, 0.3};
  const NeoHooke m = NeoHooke::from(ec);
  EXPECT_NEAR(m.mu, 0.4225, 1e-12);
  EXPECT_NEAR(m.kappa, 2 * 0.4225 * 1.3 / (3 * 0.4), 1e-12);
  for (double a : {0.8, 1.1, 1.5}) {
    const Tensor2<3> F = a * Tensor2<3>::Identity();
    Tensor2<3> S;
    m.stress<3>(F, S);
    const double J = a * a * a;
    const Tensor2<3> sigma = F * S * F.transpose() / J;
    const double p = 0.5 * m.kappa * (J - 1 / J);
    EXPECT_LT((sigma - p * Tensor2<3>::Identity()).norm(), 1e-13);
    EXPECT_NEAR(m.strain_energy<3>(F), 0.25 * m.kappa * (J * J - 1 - 2 * std::log(J)), 1e-14);
  }
}

// Simple shear: the isochoric Neo-Hooke shear stress is exactly mu * gamma (Cauchy), J = 1.
TEST(NeoHooke, SimpleShearCauchyStress) {
  const NeoHooke m{0.7, 5.0};
  for (double g : {0.1, 0.5, 1.0}) {
    Tensor2<3> F = Tensor2<3>::Identity();
    F(0, 1) = g;
    Tensor2<3> S;
    m.stress<3>(F, S);
    const Tensor2<3> sigma = F * S * F.transpose();
    EXPECT_NEAR(sigma(0, 1), m.mu * g, 1e-13);
    // Normal stresses: sigma = mu dev(b), b = F F^T.
    const Tensor2<3> b = F * F.transpose();
    const Tensor2<3> dev = b - b.trace() / 3 * Tensor2<3>::Identity();
    EXPECT_LT((sigma - m.mu * dev).norm(), 1e-13);
  }
}

TEST(MaterialVariant, FactoryPicksTheModel) {
  MaterialParams p;
  p.elastic = {2.0, 0.3};
  p.model = MaterialModel::linear;
  EXPECT_TRUE(std::holds_alternative<LinearElastic>(make_material(p)));
  p.model = MaterialModel::stvk;
  EXPECT_TRUE(std::holds_alternative<StVenantKirchhoff>(make_material(p)));
  p.model = MaterialModel::neo_hooke;
  EXPECT_TRUE(std::holds_alternative<NeoHooke>(make_material(p)));
  EXPECT_STREQ(material_model_name(MaterialModel::neo_hooke), "neo-hooke");
}

}  // namespace
}  // namespace fsci::structure
