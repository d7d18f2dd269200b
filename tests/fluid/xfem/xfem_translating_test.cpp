// A cylinder translating at constant velocity through fluid at rest has, in its frame, the drag
// of the fixed cylinder in uniform flow (issue 11; the setup: TranslatingCylinder.hpp). Re = 1,
// D/h = 6, the cylinder travels 2 diameters (12 cells, 24 BDF2 steps of half a cell); at Re = 1
// the flow settles within about one diameter of travel. Asserted for both embedded methods: the
// moving drag within 2 % of the fixed one (the bound), nodes joining and leaving the
// fluid on the way (36 each), the moving drag the same within 1e-3 one cell before the end
// (whatever the cut), Newton within 6 iterations per step. Measured: multiplier -22.5310
// against -22.5193 (+5.2e-4), Nitsche -22.9176 against -22.9053 (+5.4e-4), 5 Newton; the moving
// drag one cell earlier equal to 1e-6. Re = 10 with a longer travel: xfem_translating_long.cpp.
#include <gtest/gtest.h>

#include "TranslatingCylinder.hpp"

namespace fsci::fluid::xfem {
namespace {

void check(const std::string& method) {
  test::TranslatingSetup s;
  s.method = method;
  const auto r = test::translating_cylinder(s);
  EXPECT_LT(std::abs(r.drag_moving / r.drag_fixed - 1), 0.02);
  EXPECT_LT(std::abs(r.drag_moving_prev / r.drag_moving - 1), 1e-3);
  EXPECT_LT(r.drag_fixed, 0.0);  // the flow -U pushes the cylinder towards -x
  EXPECT_GT(r.joined, 10);
  EXPECT_GT(r.left, 10);
  EXPECT_LE(r.max_newton, 6);
}

TEST(XfemTranslatingCylinder, StressMultiplierDragMatchesFixedCylinder) {
  check("lagrange-multiplier");
}
TEST(XfemTranslatingCylinder, NitscheDragMatchesFixedCylinder) {
  check("nitsche");
}

}  // namespace
}  // namespace fsci::fluid::xfem
