// The translating cylinder (TranslatingCylinder.hpp) at Re = 10: the wake needs a few diameters
// of travel to settle, so the cylinder travels 8 diameters (48 cells, 96 BDF2 steps) in a
// channel of length 20. Asserted for both methods: the moving drag within 2 % of the fixed
// cylinder's (the bound), settled (one cell of travel changes it by < 1e-3), nodes
// joining and leaving the fluid. Measured (multiplier, at the same D/h = 6, in a channel of
// length 26 after 1, 2, 3, 4 diameters): +2.2 %, +0.94 %, +0.89 %, +0.89 % against the fixed
// drag -2.9441; the remaining 0.9 % (0.05 % at Re = 1) is the moving run's time discretization,
// half a cell per step.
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
  EXPECT_LT(std::abs(r.drag_moving_prev / r.drag_moving - 1), 1e-3);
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
