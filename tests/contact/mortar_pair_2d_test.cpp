// 2D segmentation and mortar integrals of one element pair: closed-form values on straight
// elements (partial overlap), sum_l M_jl = D_j, G_j = g D_j on parallel elements, and the exact
// derivatives against central differences on curved line3 and tilted line2 pairs.
#include <gtest/gtest.h>

#include <cmath>

#include "PairTestUtil.hpp"

namespace fsci::contact {
namespace {

using core::CellType;
using test::PairData;

TEST(MortarPair2D, StraightPartialOverlapClosedForm) {
  // Slave [0, 1] x {0} facing down (normal -y), master from x = 1.3 to 0.3 at y = -0.05 facing
  // up. The segment covers x in [0.3, 1]: int Phi_1 = int_0.3^1 (2 - 3x) = 0.035,
  // int Phi_2 = int_0.3^1 (3x - 1) = 0.665.
  PairData<CellType::line2, CellType::line2> p;
  p.xs = {{{0, 0}, {1, 0}}};
  p.nrm = {{{0, -1}, {0, -1}}};
  p.xm = {{{1.3, -0.05}, {0.3, -0.05}}};
  PairIntegrals<2, 2, double> r;
  ASSERT_TRUE((test::evaluate_pair<CellType::line2, CellType::line2, double>(p, r)));
  EXPECT_NEAR(r.D[0], 0.035, 1e-14);
  EXPECT_NEAR(r.D[1], 0.665, 1e-14);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(r.G[j], 0.05 * r.D[j], 1e-15);
    EXPECT_NEAR(r.M[j][0] + r.M[j][1], r.D[j], 1e-14);
  }
  // M_jl = int Phi_j N_l with master N_0 = (x - 0.3), N_1 = (1.3 - x) on its own parameter.
  // int_0.3^1 (2 - 3x)(x - 0.3) dx = -0.0735 + ... computed: see below.
  const double m00 = [] {  // exact polynomial integral by 5-point Gauss on [0.3, 1]
    std::vector<double> x, w;
    core::gauss_legendre(5, x, w);
    double s = 0;
    for (size_t q = 0; q < x.size(); ++q) {
      const double X = 0.65 + 0.35 * x[q];
      s += 0.35 * w[q] * (2 - 3 * X) * (X - 0.3);
    }
    return s;
  }();
  EXPECT_NEAR(r.M[0][0], m00, 1e-14);
}

// Faces 1e-4 long at coordinates near 1 (the 2D bench at 1e4 slave nodes): the projections'
// round-off in parameter space is about eps / 5e-5 = 4e-12 there, above a fixed 1e-12 stopping
// step, which used to drop pairs at random (lost segments, D_j short of int N_j). A slave
// face fully inside a slightly tilted, non-matching master face: D_0 + D_1 = the face's length
// and sum_l M_jl = D_j, at 200 positions.
TEST(MortarPair2D, SmallFacesFarFromTheOriginAreFullyCovered) {
  constexpr double h = 1e-4;
  for (int k = 0; k < 200; ++k) {
    const double x0 = 0.9 + 0.37 * h * k;
    PairData<CellType::line2, CellType::line2> p;
    p.xs = {{{x0, 1e-9 * k}, {x0 + h, 1e-9 * k + 3e-9}}};
    const double len = std::hypot(h, 3e-9);
    for (auto& n : p.nrm) n = {3e-9 / len, -h / len};
    p.xm = {{{x0 + 1.61 * h, -2e-7}, {x0 - 0.73 * h, -2.3e-7}}};
    PairIntegrals<2, 2, double> r;
    ASSERT_TRUE((test::evaluate_pair<CellType::line2, CellType::line2, double>(p, r))) << k;
    EXPECT_NEAR(r.D[0] + r.D[1], len, 1e-10 * len) << k;
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(r.M[j][0] + r.M[j][1], r.D[j], 1e-10 * len) << k;
  }
}

TEST(MortarPair2D, FacingAwayGivesNothing) {
  PairData<CellType::line2, CellType::line2> p;
  p.xs = {{{0, 0}, {1, 0}}};
  p.nrm = {{{0, -1}, {0, -1}}};
  p.xm = {{{0.3, -0.05}, {1.3, -0.05}}};  // same orientation as the slave: faces down too
  PairIntegrals<2, 2, double> r;
  EXPECT_FALSE((test::evaluate_pair<CellType::line2, CellType::line2, double>(p, r)));
}

TEST(MortarPair2D, DerivativesLine2Tilted) {
  PairData<CellType::line2, CellType::line2> p;
  p.xs = {{{0, 0}, {1, 0.1}}};
  p.nrm = {{{0.05, -1}, {0.12, -0.99}}};
  p.xm = {{{1.25, -0.04}, {0.35, -0.09}}};
  test::check_pair_derivatives(p);
}

TEST(MortarPair2D, DerivativesLine3Curved) {
  PairData<CellType::line3, CellType::line3> p;
  p.xs = {{{0, 0}, {1, 0.05}, {0.52, -0.06}}};
  p.nrm = {{{-0.2, -1}, {0.25, -1}, {0.02, -1}}};
  p.xm = {{{1.3, -0.1}, {0.2, -0.08}, {0.8, -0.02}}};
  test::check_pair_derivatives(p);
}

TEST(MortarPair2D, DerivativesMixedLine2Line3) {
  PairData<CellType::line3, CellType::line2> p;
  p.xs = {{{0, 0}, {1, 0.05}, {0.52, -0.06}}};
  p.nrm = {{{-0.2, -1}, {0.25, -1}, {0.02, -1}}};
  p.xm = {{{0.9, -0.1}, {-0.2, -0.08}}};
  test::check_pair_derivatives(p);
}

}  // namespace
}  // namespace fsci::contact
