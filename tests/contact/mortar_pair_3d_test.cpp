// 3D segmentation (auxiliary plane, exact-predicate clipping, triangulation) and mortar
// integrals of one element pair: closed-form values for an offset square (tensor-product dual
// basis), the overlap area of squares rotated by 45 degrees (a regular octagon, 2 (sqrt 2 - 1)),
// matching elements, and the exact derivatives against central differences on warped quad4 and
// tilted tri3 pairs.
#include <gtest/gtest.h>

#include <cmath>

#include "PairTestUtil.hpp"

namespace fsci::contact {
namespace {

using core::CellType;
using test::PairData;

// Slave unit square at z = 0 facing down; master square at z = -g facing up, its corners given
// counter-clockwise seen from above (outward normal +z).
PairData<CellType::quad4, CellType::quad4> squares(const std::array<Vec<double, 2>, 4>& ccw,
                                                   double g) {
  PairData<CellType::quad4, CellType::quad4> p;
  // Outward normal -z: counter-clockwise seen from below, i.e. clockwise from above.
  p.xs = {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}};
  for (auto& n : p.nrm) n = {0, 0, -1};
  for (int k = 0; k < 4; ++k) p.xm[k] = {ccw[k][0], ccw[k][1], -g};
  return p;
}

double phi0(double x) {
  return 2 - 3 * x;
}  // 1D dual functions on [0, 1]
double phi1(double x) {
  return 3 * x - 1;
}
double int_phi(int which, double a, double b) {  // int_a^b phi_which
  auto F0 = [](double x) { return 2 * x - 1.5 * x * x; };
  auto F1 = [](double x) { return 1.5 * x * x - x; };
  return which == 0 ? F0(b) - F0(a) : F1(b) - F1(a);
}

TEST(MortarPair3D, OffsetSquareClosedForm) {
  const double g = 0.02;
  auto p = squares({{{0.25, 0.4}, {1.25, 0.4}, {1.25, 1.4}, {0.25, 1.4}}}, g);
  PairIntegrals<4, 4, double> r;
  ASSERT_TRUE((test::evaluate_pair<CellType::quad4, CellType::quad4, double>(p, r)));
  // Slave nodes (0,0), (0,1), (1,1), (1,0): Phi = phi_a(x) phi_b(y).
  const int ax[4] = {0, 0, 1, 1}, ay[4] = {0, 1, 1, 0};
  double sum = 0;
  for (int j = 0; j < 4; ++j) {
    const double expect = int_phi(ax[j], 0.25, 1.0) * int_phi(ay[j], 0.4, 1.0);
    EXPECT_NEAR(r.D[j], expect, 1e-14) << j;
    EXPECT_NEAR(r.G[j], g * r.D[j], 1e-14);
    EXPECT_NEAR(r.M[j][0] + r.M[j][1] + r.M[j][2] + r.M[j][3], r.D[j], 1e-14);
    sum += r.D[j];
  }
  EXPECT_NEAR(sum, 0.75 * 0.6, 1e-14);
  (void)phi0;
  (void)phi1;
}

TEST(MortarPair3D, RotatedSquareOctagonArea) {
  const double c = 0.5, h = std::sqrt(0.5);
  auto p = squares({{{c, c - h}, {c + h, c}, {c, c + h}, {c - h, c}}}, 0.0);
  PairIntegrals<4, 4, double> r;
  ASSERT_TRUE((test::evaluate_pair<CellType::quad4, CellType::quad4, double>(p, r)));
  double sum = 0;
  for (int j = 0; j < 4; ++j) sum += r.D[j];
  EXPECT_NEAR(sum, 2 * (std::sqrt(2.0) - 1), 1e-13);
}

TEST(MortarPair3D, MatchingElementsFullCoverage) {
  // Identical squares: every vertex on the other's vertices and edges (degenerate predicates).
  auto p = squares({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, 0.01);
  PairIntegrals<4, 4, double> r;
  ASSERT_TRUE((test::evaluate_pair<CellType::quad4, CellType::quad4, double>(p, r)));
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(r.D[j], 0.25, 1e-14);
    double m = 0;
    for (int l = 0; l < 4; ++l) m += r.M[j][l];
    EXPECT_NEAR(m, 0.25, 1e-14);
  }
  // Matching elements: M is diagonal in the matching node pairs (biorthogonality), master node l
  // sits under slave node j: (0,0)<->(0,0) etc.
  EXPECT_NEAR(r.M[0][0], 0.25, 1e-14);
  EXPECT_NEAR(r.M[0][1], 0.0, 1e-14);
}

TEST(MortarPair3D, EdgeNeighboursDoNotOverlap) {
  auto p = squares({{{1, 0}, {2, 0}, {2, 1}, {1, 1}}}, 0.0);
  PairIntegrals<4, 4, double> r;
  EXPECT_FALSE((test::evaluate_pair<CellType::quad4, CellType::quad4, double>(p, r)));
}

TEST(MortarPair3D, DerivativesWarpedQuad4) {
  auto p = squares({{{0.3, -0.2}, {1.2, 0.1}, {1.0, 1.1}, {0.2, 0.8}}}, 0.03);
  p.xs[1][2] += 0.04;
  p.xs[2][0] += 0.05;
  p.xm[0][2] += 0.02;
  p.xm[2][2] -= 0.03;
  p.nrm = {{{0.05, 0.02, -1}, {-0.03, 0.06, -1}, {0.01, -0.04, -1}, {0.07, 0.0, -1}}};
  test::check_pair_derivatives(p, 1e-6, 2e-6);
  test::check_pair_linearization(p);
}

TEST(MortarPair3D, DerivativesTri3Quad4) {
  PairData<CellType::tri3, CellType::quad4> p;
  p.xs = {{{0, 0, 0}, {0.2, 1, 0.05}, {1, 0.1, -0.03}}};
  p.nrm = {{{0.02, 0.01, -1}, {0.0, 0.05, -1}, {-0.04, 0.0, -1}}};
  p.xm = {{{0.1, 0.05, -0.03}, {0.9, -0.1, -0.02}, {0.8, 0.7, -0.04}, {-0.1, 0.6, -0.02}}};
  test::check_pair_derivatives(p, 1e-6, 2e-6);
  test::check_pair_linearization(p);
}

TEST(MortarPair3D, DerivativesQuad4Tri3) {
  PairData<CellType::quad4, CellType::tri3> p;
  p.xs = {{{0, 0, 0}, {0, 1, 0.02}, {1, 1, 0}, {1, 0, -0.01}}};
  for (auto& n : p.nrm) n = {0.01, -0.02, -1};
  p.xm = {{{0.1, 0.1, -0.02}, {0.95, 0.2, -0.03}, {0.3, 0.9, -0.01}}};
  test::check_pair_derivatives(p, 1e-6, 2e-6);
  test::check_pair_linearization(p);
}

}  // namespace
}  // namespace fsci::contact
