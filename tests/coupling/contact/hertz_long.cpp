// Hertz: the sphere (configs/hertz-3d.yaml: octant graded towards the pole, R = 1, E = 200,
// nu = 0.3, top pushed down 0.006 R: a / R = 0.078) on a rigid plane, the refinement series
// cells 2, 4, 8 (0.7, 2.8, 5.5 cells across the contact radius; 4, 11, 33 active slave nodes)
// measured on the reference surface (HertzRuns.hpp explains why): both errors shrink with every
// refinement and are within 5 % on the finest mesh (asserted). Measured when written:
//   cells 2: p0 -7.13 %, a_moment +12.2 %  (a fit -0.88 %)
//   cells 4: p0 +0.41 %, a_moment +0.59 %  (a fit -0.62 %)
//   cells 8: p0 +0.27 %, a_moment +0.09 %  (a fit -1.25 %)
// The least-squares radius `a` (the nodes above 0.2 p0) is within 1.3 % on all three but does
// not shrink monotonically: below 2 % its error depends on where the nodes next to the contact
// edge happen to lie; the force moment takes every nodal force and converges.
#include <gtest/gtest.h>

#include "HertzRuns.hpp"

namespace fsci {
namespace {

TEST(HertzLong, Sphere3DWithinFivePercentAndShrinking) {
  std::vector<test::HertzResult> res;
  for (int cells : {2, 4, 8}) {
    res.push_back(test::run_hertz(3, cells, 1.0, 0.006));
    test::print_hertz("3D", cells, res.back());
    ASSERT_GT(res.back().load, 0);
  }
  for (size_t k = 1; k < res.size(); ++k) {
    EXPECT_LT(res[k].error_p0_ref(), res[k - 1].error_p0_ref()) << "level " << k;
    EXPECT_LT(res[k].error_a_moment(), res[k - 1].error_a_moment()) << "level " << k;
  }
  EXPECT_LT(res.back().error_p0_ref(), 0.05);
  EXPECT_LT(res.back().error_a_moment(), 0.05);
  EXPECT_LT(res.back().error_a_ref(), 0.05);
}

}  // namespace
}  // namespace fsci
