// Surface loads: the follower-pressure tangent equals finite differences of the load; a dead
// traction integrates to t * area; a pressure p on the closed boundary of a (deformed) cell has
// zero resultant and virtual work sum_a f_a . x_a = -p D V (divergence theorem), which also
// checks that cell_face_nodes orients faces outward.
#include <gtest/gtest.h>

#include <random>

#include "core/fem/CellDispatch.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "structure/elements/LoadKernels.hpp"
#include "structure/elements/QuadratureDegrees.hpp"

namespace fsci::structure {
namespace {

using core::CellType;

template <CellType FT>
void check_follower_tangent(unsigned seed) {
  using SK = SurfaceLoadKernel<FT>;
  constexpr int D = SK::D, NN = SK::NN, ND = SK::ND;
  const auto tab = core::tabulate(FT, core::quadrature(FT, 2 * core::cell_order(FT) + 1));
  auto ref = core::cell_reference_nodes(FT);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> rnd(-0.1, 0.1);
  std::vector<double> X(ND), u(ND);
  for (int a = 0; a < NN; ++a)
    for (int i = 0; i < D; ++i) {
      X[a * D + i] = (i < D - 1 ? ref[3 * a + i] : 0.2 * ref[3 * a]) + rnd(gen);
      u[a * D + i] = rnd(gen);
    }
  auto p = [](const double* x, double* v) { v[0] = 1.5 + 0.3 * x[0]; };
  std::vector<double> f(ND, 0.0), K(ND * ND, 0.0);
  SK::follower_pressure(tab, X.data(), u.data(), p, 1.0, f.data(), K.data());
  const double h = 1e-6;
  double err = 0, kmax = 0;
  for (double v : K) kmax = std::max(kmax, std::abs(v));
  for (int b = 0; b < ND; ++b) {
    std::vector<double> fp(ND, 0.0), fm(ND, 0.0);
    const double ub = u[b];
    u[b] = ub + h;
    SK::follower_pressure(tab, X.data(), u.data(), p, 1.0, fp.data(), nullptr);
    u[b] = ub - h;
    SK::follower_pressure(tab, X.data(), u.data(), p, 1.0, fm.data(), nullptr);
    u[b] = ub;
    for (int a = 0; a < ND; ++a)
      err = std::max(err, std::abs((fp[a] - fm[a]) / (2 * h) - K[a * ND + b]));
  }
  EXPECT_GT(kmax, 0.1);
  EXPECT_LT(err, 1e-8 * kmax) << core::cell_name(FT);
  // Dead traction: the resultant is t times the reference area.
  std::vector<double> fd(ND, 0.0);
  SK::dead_traction(
      tab, X.data(),
      [](const double*, double* t) {
        for (int i = 0; i < D; ++i) t[i] = 1.0 - 0.5 * i;
      },
      1.0, fd.data());
  const double A = SK::area(tab, X.data());
  for (int i = 0; i < D; ++i) {
    double s = 0;
    for (int a = 0; a < NN; ++a) s += fd[a * D + i];
    EXPECT_NEAR(s, (1.0 - 0.5 * i) * A, 1e-13 * A);
  }
}

TEST(SurfaceLoads, FollowerTangentAndDeadTraction) {
  check_follower_tangent<CellType::line2>(1);
  check_follower_tangent<CellType::line3>(2);
  check_follower_tangent<CellType::tri3>(3);
  check_follower_tangent<CellType::tri6>(4);
  check_follower_tangent<CellType::quad4>(5);
  check_follower_tangent<CellType::quad8>(6);
  check_follower_tangent<CellType::quad9>(7);
}

template <CellType T>
void check_closed_surface() {
  constexpr int D = core::cell_dim(T), NN = core::cell_num_nodes(T);
  auto ref = core::cell_reference_nodes(T);
  // A deformed configuration x = X + u with a smooth non-affine u.
  std::vector<double> x(NN * D);
  for (int a = 0; a < NN; ++a) {
    const double* Xa = &ref[3 * a];
    for (int i = 0; i < D; ++i)
      x[a * D + i] = Xa[i] * (1.0 + 0.1 * i) + 0.05 * Xa[(i + 1) % D] * Xa[(i + 1) % D];
  }
  const double p = 2.0;
  Eigen::Matrix<double, D, 1> resultant = Eigen::Matrix<double, D, 1>::Zero();
  double work = 0;
  for (int f = 0; f < core::cell_num_faces(T); ++f) {
    const CellType FT = core::cell_face_type(T, f);
    auto fn = core::cell_face_nodes(T, f);
    core::dispatch_cell(core::face_cell_types, FT, [&]<CellType F>() {
      using SK = SurfaceLoadKernel<F>;
      const auto tab = core::tabulate(F, core::quadrature(F, 2 * core::cell_order(F) + 2));
      std::vector<double> Xf(SK::ND), zero(SK::ND, 0.0), ff(SK::ND, 0.0);
      for (int a = 0; a < SK::NN; ++a)
        for (int i = 0; i < D; ++i) Xf[a * D + i] = x[fn[a] * D + i];
      SK::follower_pressure(
          tab, Xf.data(), zero.data(), [&](const double*, double* v) { v[0] = p; }, 1.0, ff.data(),
          nullptr);
      for (int a = 0; a < SK::NN; ++a)
        for (int i = 0; i < D; ++i) {
          resultant[i] += ff[a * D + i];
          work += ff[a * D + i] * Xf[a * D + i];
        }
    });
  }
  // Volume of the deformed cell by quadrature.
  const auto vt = core::tabulate(T, core::quadrature(T, 2 * core::cell_order(T) + 2));
  const double V = VolumeLoadKernel<T>::volume(vt, x.data());
  EXPECT_LT(resultant.norm(), 1e-13) << core::cell_name(T);
  EXPECT_NEAR(work, -p * D * V, 1e-12 * V) << core::cell_name(T);
}

TEST(SurfaceLoads, PressureOnClosedCellBoundary) {
  check_closed_surface<CellType::tri3>();
  check_closed_surface<CellType::tri6>();
  check_closed_surface<CellType::quad4>();
  check_closed_surface<CellType::quad8>();
  check_closed_surface<CellType::quad9>();
  check_closed_surface<CellType::tet4>();
  check_closed_surface<CellType::tet10>();
  check_closed_surface<CellType::hex8>();
  check_closed_surface<CellType::hex20>();
  check_closed_surface<CellType::hex27>();
}

}  // namespace
}  // namespace fsci::structure
