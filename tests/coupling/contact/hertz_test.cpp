// Hertz contact on a rigid plane (configs/hertz-2d.yaml, configs/hertz-3d.yaml; HertzRuns.hpp).
//
// 2D, the plane-strain cylinder (quarter disk, top pushed down 0.006 R: a / R = 0.057) on the
// meshes cells 16, 32, 64 (grading 20). The half-width (least-squares fit) approaches the Hertz
// value for the computed load (measured -4.5, -3.4, -1.9 %: the error shrinks, within 5 % on
// the finest mesh). The maximum pressure converges too (the change between meshes shrinks:
// +1.15, +1.46, +1.55 %) to 1.5 % above Hertz on the current surface: the surface's area
// change under the contact (HertzRuns.hpp). On the reference surface the same runs give p0
// -0.33, -0.02, +0.07 % and a -3.2, -1.8, -0.4 % (a_moment +1.9, +0.5, -0.1 %).
// 4, 5, 6 Newton iterations (the active set found in the same loop).
//
// 3D, the sphere (octant graded towards the pole: pole_zone 0.11 with `cells` uniform cells
// across it, growth 1.5; top pushed down 0.006 R: a / R = 0.078) on the meshes cells 2 and 4
// (about 0.7 and 2.8 cells across the contact radius; 4 and 11 active slave nodes), measured
// on the reference surface (HertzRuns.hpp): p0 -7.13 -> +0.41 %, a_moment +12.2 -> +0.59 %,
// both errors shrink and are within 5 % on cells 4 (asserted). hertz_long.cpp adds cells 8.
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

TEST(Hertz, Sphere3DWithinFivePercentAndShrinking) {
  std::vector<test::HertzResult> res;
  for (int cells : {2, 4}) {
    res.push_back(test::run_hertz(3, cells, 1.0, 0.006));
    const test::HertzResult& r = res.back();
    test::print_hertz("3D", cells, r);
    ASSERT_GT(r.load, 0);
    EXPECT_GT(r.a_hertz, 0.05);  // a / R
    EXPECT_LT(r.a_hertz, 0.1);
    EXPECT_LE(r.newton_iterations, 6);
  }
  EXPECT_LT(res[1].error_p0_ref(), res[0].error_p0_ref());
  EXPECT_LT(res[1].error_a_moment(), res[0].error_a_moment());
  EXPECT_LT(res[1].error_p0_ref(), 0.05);
  EXPECT_LT(res[1].error_a_moment(), 0.05);
}

}  // namespace
}  // namespace fsci
