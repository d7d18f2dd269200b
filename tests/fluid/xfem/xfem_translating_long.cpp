// The translating cylinder (TranslatingCylinder.hpp) at Re = 10: the wake needs a few diameters
// of travel to settle, so the cylinder travels 8 diameters (48 cells, 96 BDF2 steps) in a
// channel of length 20. Asserted for both methods: the moving drag within 2 % of the fixed
// cylinder's (the bound), nodes joining and leaving the fluid, and the drag's change
// over the last cell of travel < 0.5 %. Measured (multiplier): fixed -2.94413, moving -2.96617
// (+0.75 %), one cell earlier -2.97318: at Re = 10 the moving drag ripples with the cut position
// by 0.24 % per cell (a first bound of 1e-3 on this change failed; at Re = 1 it is < 1e-6), and
// samples two cells apart settle to +0.89 % after 3 diameters (channel of length 26). The offset
// (+0.05 % at Re = 1) is the moving run's time discretization, half a cell per step. 144 nodes
// joined and left the fluid, <= 7 Newton iterations (13 min for the multiplier at load 20).
#include <gtest/gtest.h>

#include "TranslatingCylinder.hpp"

namespace fsci::fluid::xfem {
namespace {

void check(const std::string& method) {
  test::TranslatingSetup s;
  s.method = method;
  s.nu = 0.1;
  s.L = 20;
  s.T = 8;
  const auto r = test::translating_cylinder(s);
  EXPECT_LT(std::abs(r.drag_moving / r.drag_fixed - 1), 0.02);
  EXPECT_LT(std::abs(r.drag_moving_prev / r.drag_moving - 1), 5e-3);
  EXPECT_GT(r.joined, 40);
  EXPECT_GT(r.left, 40);
}

TEST(XfemTranslatingCylinderLong, StressMultiplierRe10) {
  check("lagrange-multiplier");
}
TEST(XfemTranslatingCylinderLong, NitscheRe10) {
  check("nitsche");
}

}  // namespace
}  // namespace fsci::fluid::xfem
