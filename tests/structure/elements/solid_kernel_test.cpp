// Element kernels on single distorted cells of every type: the tangent equals central finite
// differences of the internal force (standard and F-bar), the internal force is the derivative
// of the strain energy (standard), rigid rotations are stress free, and the consistent mass
// integrates to rho * volume.
#include <gtest/gtest.h>

#include <random>

#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "structure/elements/QuadratureDegrees.hpp"
#include "structure/elements/LoadKernels.hpp"
#include "structure/elements/SolidKernel.hpp"
#include "structure/materials/Material.hpp"

namespace fsci::structure {
namespace {

using core::CellType;

// Reference nodes mapped by a fixed non-degenerate affine map and perturbed a little, so the
// cell is distorted (non-affine) but not inverted.
template <CellType T>
std::vector<double> distorted_cell(unsigned seed, double perturbation = 0.04) {
  constexpr int D = core::cell_dim(T), NN = core::cell_num_nodes(T);
  auto ref = core::cell_reference_nodes(T);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-perturbation, perturbation);
  Eigen::Matrix3d A;
  A << 1.1, 0.2, -0.1, -0.15, 0.9, 0.05, 0.1, -0.05, 1.2;
  std::vector<double> X(NN * D);
  for (int a = 0; a < NN; ++a)
    for (int i = 0; i < D; ++i) {
      double v = 0.3 * i;
      for (int j = 0; j < D; ++j) v += A(i, j) * ref[3 * a + j];
      X[a * D + i] = v + u(gen);
    }
  return X;
}

std::vector<double> random_vector(int n, unsigned seed, double amplitude) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  std::vector<double> v(n);
  for (auto& x : v) x = u(gen);
  return v;
}

core::Tabulation centroid_tabulation(CellType t) {
  const int d = core::cell_dim(t);
  return core::tabulate(t, std::vector<double>(d, 0.0), {core::cell_reference_volume(t)});
}

template <CellType T, class M, Technology Tech>
void check_tangent(const M& m, unsigned seed, double amplitude) {
  using K = SolidKernel<T, M, Tech>;
  constexpr int ND = K::ND;
  const auto tab = core::tabulate(T, core::quadrature(T, default_quadrature_degree(T)));
  const auto ctab = centroid_tabulation(T);
  const auto X = distorted_cell<T>(seed);
  auto u = random_vector(ND, seed + 100, amplitude);
  std::vector<double> r(ND, 0.0), Kt(ND * ND, 0.0);
  ASSERT_TRUE((K::internal_force(m, tab, &ctab, X.data(), u.data(), 1.0, r.data(), Kt.data()).ok));
  // The residual-only path gives the same force.
  std::vector<double> r2(ND, 0.0);
  K::internal_force(m, tab, &ctab, X.data(), u.data(), 1.0, r2.data(), nullptr);
  double rmax = 0, kmax = 0;
  for (int i = 0; i < ND; ++i) {
    EXPECT_NEAR(r[i], r2[i], 1e-13 * (1 + std::abs(r[i])));
    rmax = std::max(rmax, std::abs(r[i]));
  }
  for (double v : Kt) kmax = std::max(kmax, std::abs(v));
  const double h = 1e-6;
  double err = 0;
  for (int b = 0; b < ND; ++b) {
    std::vector<double> rp(ND, 0.0), rm(ND, 0.0);
    const double ub = u[b];
    u[b] = ub + h;
    K::internal_force(m, tab, &ctab, X.data(), u.data(), 1.0, rp.data(), nullptr);
    u[b] = ub - h;
    K::internal_force(m, tab, &ctab, X.data(), u.data(), 1.0, rm.data(), nullptr);
    u[b] = ub;
    for (int a = 0; a < ND; ++a)
      err = std::max(err, std::abs((rp[a] - rm[a]) / (2 * h) - Kt[a * ND + b]));
  }
  EXPECT_LT(err, 1e-6 * kmax) << core::cell_name(T) << " " << M::model_name
                              << (Tech == Technology::fbar ? " fbar" : "");
  if constexpr (Tech == Technology::standard) {
    // Hyperelastic: the tangent is symmetric and f_int = dW/du.
    double asym = 0;
    for (int a = 0; a < ND; ++a)
      for (int b = 0; b < ND; ++b) asym = std::max(asym, std::abs(Kt[a * ND + b] - Kt[b * ND + a]));
    EXPECT_LT(asym, 1e-13 * kmax);
    double ferr = 0;
    for (int b = 0; b < ND; ++b) {
      const double ub = u[b];
      u[b] = ub + h;
      const double ep = K::strain_energy(m, tab, &ctab, X.data(), u.data());
      u[b] = ub - h;
      const double em = K::strain_energy(m, tab, &ctab, X.data(), u.data());
      u[b] = ub;
      ferr = std::max(ferr, std::abs((ep - em) / (2 * h) - r[b]));
    }
    EXPECT_LT(ferr, 1e-7 * (1 + rmax));
  }
}

template <CellType T>
struct CellTag {
  static constexpr CellType type = T;
};

template <class Tag>
class SolidKernelTest : public ::testing::Test {};
using CellTypes =
    ::testing::Types<CellTag<CellType::tri3>, CellTag<CellType::tri6>, CellTag<CellType::quad4>,
                     CellTag<CellType::quad8>, CellTag<CellType::quad9>, CellTag<CellType::tet4>,
                     CellTag<CellType::tet10>, CellTag<CellType::hex8>, CellTag<CellType::hex20>,
                     CellTag<CellType::hex27>>;
TYPED_TEST_SUITE(SolidKernelTest, CellTypes);

TYPED_TEST(SolidKernelTest, TangentMatchesFiniteDifferences) {
  constexpr CellType T = TypeParam::type;
  const ElasticConstants ec{2.0, 0.3};
  check_tangent<T, LinearElastic, Technology::standard>(LinearElastic::from(ec), 1, 0.1);
  check_tangent<T, StVenantKirchhoff, Technology::standard>(StVenantKirchhoff::from(ec), 2, 0.1);
  check_tangent<T, NeoHooke, Technology::standard>(NeoHooke::from(ec), 3, 0.1);
  if constexpr (technology_supported(T, Technology::fbar)) {
    const ElasticConstants inc{2.0, 0.45};
    check_tangent<T, LinearElastic, Technology::fbar>(LinearElastic::from(inc), 4, 0.1);
    check_tangent<T, StVenantKirchhoff, Technology::fbar>(StVenantKirchhoff::from(inc), 5, 0.1);
    check_tangent<T, NeoHooke, Technology::fbar>(NeoHooke::from(inc), 6, 0.1);
  }
}

// u = (R - I) X + c: no strain, no internal force (nonlinear laws, any technology).
TYPED_TEST(SolidKernelTest, RigidMotionIsStressFree) {
  constexpr CellType T = TypeParam::type;
  constexpr int D = core::cell_dim(T), NN = core::cell_num_nodes(T);
  const auto tab = core::tabulate(T, core::quadrature(T, default_quadrature_degree(T)));
  const auto ctab = centroid_tabulation(T);
  const auto X = distorted_cell<T>(7);
  Eigen::Matrix<double, D, D> R;
  if constexpr (D == 2) {
    const double a = 0.9;
    R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  } else {
    R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  }
  std::vector<double> u(NN * D);
  for (int a = 0; a < NN; ++a) {
    const Eigen::Map<const Eigen::Matrix<double, D, 1>> Xa(X.data() + a * D);
    Eigen::Matrix<double, D, 1> ua = R * Xa - Xa;
    ua[0] += 0.7;
    for (int i = 0; i < D; ++i) u[a * D + i] = ua[i];
  }
  const NeoHooke nh = NeoHooke::from({3.0, 0.4});
  std::vector<double> r(NN * D, 0.0);
  SolidKernel<T, NeoHooke>::internal_force(nh, tab, &ctab, X.data(), u.data(), 1.0, r.data(),
                                           nullptr);
  for (double v : r) EXPECT_NEAR(v, 0.0, 1e-13);
  EXPECT_NEAR((SolidKernel<T, NeoHooke>::strain_energy(nh, tab, &ctab, X.data(), u.data())), 0.0,
              1e-14);
  if constexpr (technology_supported(T, Technology::fbar)) {
    std::fill(r.begin(), r.end(), 0.0);
    SolidKernel<T, NeoHooke, Technology::fbar>::internal_force(nh, tab, &ctab, X.data(), u.data(),
                                                               1.0, r.data(), nullptr);
    for (double v : r) EXPECT_NEAR(v, 0.0, 1e-13);
  }
}

TYPED_TEST(SolidKernelTest, MassIntegratesToTotalMass) {
  constexpr CellType T = TypeParam::type;
  constexpr int D = core::cell_dim(T), ND = core::cell_num_nodes(T) * D;
  using VK = VolumeLoadKernel<T>;
  const auto tab = core::tabulate(T, core::quadrature(T, mass_quadrature_degree(T)));
  const auto X = distorted_cell<T>(9);
  std::vector<double> M(ND * ND, 0.0);
  const double rho = 2.5;
  VK::mass(tab, X.data(), rho, 1.0, M.data());
  const double V = VK::volume(tab, X.data());
  // Sum of the x-x entries = rho V (a rigid translation carries the whole mass).
  double sx = 0, sxy = 0;
  for (int a = 0; a < ND; a += D)
    for (int b = 0; b < ND; b += D) {
      sx += M[a * ND + b];
      sxy += M[a * ND + b + 1];
    }
  EXPECT_NEAR(sx, rho * V, 1e-13 * rho * V);
  EXPECT_EQ(sxy, 0.0);
  // Body force of a constant b: total force = b V.
  std::vector<double> f(ND, 0.0);
  VK::body_force(
      tab, X.data(),
      [](const double*, double* b) {
        for (int i = 0; i < D; ++i) b[i] = 1.0 + i;
      },
      1.0, f.data());
  for (int i = 0; i < D; ++i) {
    double s = 0;
    for (int a = i; a < ND; a += D) s += f[a];
    EXPECT_NEAR(s, (1.0 + i) * V, 1e-13 * V);
  }
}

}  // namespace
}  // namespace fsci::structure
