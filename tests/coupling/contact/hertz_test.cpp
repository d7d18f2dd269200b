// Hertz contact on a rigid plane (configs/hertz-2d.yaml, configs/hertz-3d.yaml; HertzRuns.hpp).
//
// 2D, the plane-strain cylinder (quarter disk, top pushed down 0.006 R: a / R = 0.057) on the
// meshes cells 16, 32, 64 (grading 20). The half-width (least-squares fit) approaches the Hertz
// value for the computed load (measured -4.5, -3.4, -1.9 %: the error shrinks, within 5 % on
// the finest mesh). The maximum pressure converges too (the change between meshes shrinks:
// +1.15, +1.46, +1.55 %) but to 1.5 % above Hertz, which is the half-space theory's own error
// at this a / R: the same mesh gives 2.0 % at a / R = 0.076 and 3.1 % at 0.114, for the linear,
// St. Venant-Kirchhoff and Neo-Hooke materials alike (measured when this test was written).
// 4, 5, 6 Newton iterations (the active set found in the same loop).
//
// 3D, the sphere (octant, top pushed down 0.012 R: a / R = 0.11) on the coarse meshes cells 4
// and 6: both errors shrink (p0 -12.8 -> +2.4 %, a -18.3 -> -16.2 %). On finer meshes the
// pressure stays within 5 % but the radius does not converge monotonically (hertz_long.cpp).
#include <gtest/gtest.h>

#include "HertzRuns.hpp"

namespace fsci {
namespace {

TEST(Hertz, Cylinder2DConverges) {
  std::vector<test::HertzResult> res;
  for (int cells : {16, 32, 64}) {
    res.push_back(test::run_hertz(2, cells, 20.0, 0.006));
    const test::HertzResult& r = res.back();
    test::print_hertz("2D", cells, r);
    ASSERT_GT(r.load, 0);
    EXPECT_GT(r.a_hertz, 0.04);  // a / R: small enough for the half-space theory
    EXPECT_LT(r.a_hertz, 0.08);
    EXPECT_LT(r.error_p0(), 0.05);
    EXPECT_LE(r.newton_iterations, 7);
  }
  EXPECT_LT(res[1].error_a(), res[0].error_a());
  EXPECT_LT(res[2].error_a(), res[1].error_a());
  EXPECT_LT(res[2].error_a(), 0.05);
  EXPECT_LT(std::abs(res[2].p0 - res[1].p0), std::abs(res[1].p0 - res[0].p0));
}

TEST(Hertz, Sphere3DErrorShrinks) {
  double prev_p = 1e300, prev_a = 1e300;
  for (int cells : {4, 6}) {
    const test::HertzResult r = test::run_hertz(3, cells, 6.0, 0.012);
    test::print_hertz("3D", cells, r);
    ASSERT_GT(r.load, 0);
    EXPECT_LT(r.error_p0(), prev_p);
    EXPECT_LT(r.error_a(), prev_a);
    prev_p = r.error_p0();
    prev_a = r.error_a();
  }
  EXPECT_LT(prev_p, 0.05);
}

}  // namespace
}  // namespace fsci
