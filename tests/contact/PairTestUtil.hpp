#pragma once
// Helpers of the mortar pair tests: seeding Dual variables in the pair layout, evaluating a pair
// in double and in Dual arithmetic, and central differences of the double version.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "contact/MortarPair2D.hpp"
#include "contact/MortarPair3D.hpp"
#include "contact/MortarPair3DLinearization.hpp"

namespace fsci::contact::test {

template <core::CellType TS, core::CellType TM>
struct PairData {
  static constexpr int ns = FaceInfo<TS>::nodes, nm = FaceInfo<TM>::nodes, D = FaceInfo<TS>::dim;
  using L = PairLayout<ns, nm, D>;
  std::array<Vec<double, D>, ns> xs, nrm;
  std::array<Vec<double, D>, nm> xm;
  // The flat variable vector [xs, nrm, xm].
  std::vector<double> flat() const {
    std::vector<double> v;
    for (auto& a : xs)
      for (double c : a) v.push_back(c);
    for (auto& a : nrm)
      for (double c : a) v.push_back(c);
    for (auto& a : xm)
      for (double c : a) v.push_back(c);
    return v;
  }
  void set_flat(const std::vector<double>& v) {
    int k = 0;
    for (auto& a : xs)
      for (double& c : a) c = v[k++];
    for (auto& a : nrm)
      for (double& c : a) c = v[k++];
    for (auto& a : xm)
      for (double& c : a) c = v[k++];
  }
};

template <core::CellType TS, core::CellType TM, class S>
bool evaluate_pair(const PairData<TS, TM>& p,
                   PairIntegrals<FaceInfo<TS>::nodes, FaceInfo<TM>::nodes, S>& out,
                   const MortarOptions& opt = {}) {
  using PD = PairData<TS, TM>;
  constexpr int ns = PD::ns, nm = PD::nm, D = PD::D;
  const std::vector<double> v = p.flat();
  auto seed = [&](int k) {
    if constexpr (std::is_same_v<S, double>)
      return v[k];
    else
      return S::variable(v[k], k);
  };
  std::array<Vec<S, D>, ns> xs, nrm;
  std::array<Vec<S, D>, nm> xm;
  int k = 0;
  for (int a = 0; a < ns; ++a)
    for (int i = 0; i < D; ++i) xs[a][i] = seed(k++);
  for (int a = 0; a < ns; ++a)
    for (int i = 0; i < D; ++i) nrm[a][i] = seed(k++);
  for (int l = 0; l < nm; ++l)
    for (int i = 0; i < D; ++i) xm[l][i] = seed(k++);
  out.zero();
  if constexpr (D == 2) {
    Slave2D<TS, S> s;
    prepare_slave_2d<TS>(xs, nrm, s);
    return integrate_pair_2d<TS, TM>(s, xm, opt, out);
  } else {
    Slave3D<TS, S> s;
    prepare_slave_3d<TS>(xs, nrm, s);
    return integrate_pair_3d<TS, TM>(s, xm, opt, out);
  }
}

// Compares the Dual gradients of D, G, M with central differences of the double evaluation.
template <core::CellType TS, core::CellType TM>
void check_pair_derivatives(const PairData<TS, TM>& p, double h = 1e-6, double tol = 1e-6) {
  using PD = PairData<TS, TM>;
  constexpr int ns = PD::ns, nm = PD::nm, N = PD::L::size;
  PairIntegrals<ns, nm, Dual<N>> ad;
  ASSERT_TRUE((evaluate_pair<TS, TM, Dual<N>>(p, ad)));
  const std::vector<double> v0 = p.flat();
  double scale = 0;
  for (int j = 0; j < ns; ++j) scale = std::max(scale, std::abs(ad.D[j].v));
  for (int k = 0; k < N; ++k) {
    PairIntegrals<ns, nm, double> plus, minus;
    PD q = p;
    std::vector<double> v = v0;
    v[k] += h;
    q.set_flat(v);
    ASSERT_TRUE((evaluate_pair<TS, TM, double>(q, plus)));
    v[k] -= 2 * h;
    q.set_flat(v);
    ASSERT_TRUE((evaluate_pair<TS, TM, double>(q, minus)));
    for (int j = 0; j < ns; ++j) {
      EXPECT_NEAR(ad.D[j].d[k], (plus.D[j] - minus.D[j]) / (2 * h), tol * scale)
          << "D " << j << " var " << k;
      EXPECT_NEAR(ad.G[j].d[k], (plus.G[j] - minus.G[j]) / (2 * h), tol * scale)
          << "G " << j << " var " << k;
      for (int l = 0; l < nm; ++l)
        EXPECT_NEAR(ad.M[j][l].d[k], (plus.M[j][l] - minus.M[j][l]) / (2 * h), tol * scale)
            << "M " << j << "," << l << " var " << k;
    }
  }
}

// The 3D pair linearization without Dual points (linearize_pair_3d) against the Dual pass
// through every point (the same derivative: to round-off, `tol` relative to the largest
// gradient entry) and against central differences of the double evaluation (`fd_tol` relative
// to max D_j, step h).
template <core::CellType TS, core::CellType TM>
void check_pair_linearization(const PairData<TS, TM>& p, double tol = 1e-12, double h = 1e-6,
                              double fd_tol = 2e-6) {
  using PD = PairData<TS, TM>;
  constexpr int ns = PD::ns, nm = PD::nm, N = PD::L::size;
  using PG = PairGradients<ns, nm>;
  PairIntegrals<ns, nm, Dual<N>> ad;
  ASSERT_TRUE((evaluate_pair<TS, TM, Dual<N>>(p, ad)));
  const std::vector<double> v = p.flat();
  using GD = Dual<3 * (ns + nm)>;  // positions only: [slave, master]
  std::array<Vec<GD, 3>, ns> xs, nrm;
  std::array<Vec<GD, 3>, nm> xm;
  int k = 0, slot = 0;
  for (auto& a : xs)
    for (auto& c : a) c = GD::variable(v[k++], slot++);
  for (auto& a : nrm)
    for (auto& c : a) c = GD(v[k++]);
  for (auto& a : xm)
    for (auto& c : a) c = GD::variable(v[k++], slot++);
  Slave3D<TS, GD> s;
  prepare_slave_3d<TS>(xs, nrm, s);
  PG lin;
  ASSERT_TRUE((linearize_pair_3d<TS, TM>(s, xm, MortarOptions{}, lin)));
  double gscale = 0, scale = 0;
  for (int j = 0; j < ns; ++j) {
    gscale = std::max({gscale, ad.D[j].d.template lpNorm<Eigen::Infinity>(),
                       ad.G[j].d.template lpNorm<Eigen::Infinity>()});
    scale = std::max(scale, std::abs(ad.D[j].v));
    for (int l = 0; l < nm; ++l)
      gscale = std::max(gscale, ad.M[j][l].d.template lpNorm<Eigen::Infinity>());
  }
  ASSERT_GT(gscale, 0.0);
  for (int q = 0; q < N; ++q) {
    PairIntegrals<ns, nm, double> plus, minus;
    PD pq = p;
    std::vector<double> w = v;
    w[q] += h;
    pq.set_flat(w);
    ASSERT_TRUE((evaluate_pair<TS, TM, double>(pq, plus)));
    w[q] -= 2 * h;
    pq.set_flat(w);
    ASSERT_TRUE((evaluate_pair<TS, TM, double>(pq, minus)));
    for (int j = 0; j < ns; ++j) {
      EXPECT_NEAR(lin.g[PG::D(j)][q], ad.D[j].d[q], tol * gscale) << "D " << j << " var " << q;
      EXPECT_NEAR(lin.g[PG::G(j)][q], ad.G[j].d[q], tol * gscale) << "G " << j << " var " << q;
      EXPECT_NEAR(lin.g[PG::D(j)][q], (plus.D[j] - minus.D[j]) / (2 * h), fd_tol * scale)
          << "D " << j << " var " << q;
      EXPECT_NEAR(lin.g[PG::G(j)][q], (plus.G[j] - minus.G[j]) / (2 * h), fd_tol * scale)
          << "G " << j << " var " << q;
      for (int l = 0; l < nm; ++l) {
        EXPECT_NEAR(lin.g[PG::M(j, l)][q], ad.M[j][l].d[q], tol * gscale)
            << "M " << j << "," << l << " var " << q;
        EXPECT_NEAR(lin.g[PG::M(j, l)][q], (plus.M[j][l] - minus.M[j][l]) / (2 * h), fd_tol * scale)
            << "M " << j << "," << l << " var " << q;
      }
    }
  }
}

}  // namespace fsci::contact::test
