// 3D: a sphere in Stokes flow embedded in a hex8 mesh (configs/sphere-stokes-3d.yaml): the box
// around the sphere carries Stokes' unbounded solution on its boundary (velocity on the inflow
// and far side faces, traction on the outflow face), so the analytic drag 6 pi mu a U (Stokes
// 1851) holds for the box problem without a wall correction; the quarter y, z >= 0 is meshed
// with symmetry planes through the sphere. Re = 1e-3. Asserted: 4 x the quarter's drag within
// 5 % of 6 pi mu a U (the bound), <= 3 Newton iterations, the mass balance
// int div u_h = int_G (u_h - g).n^f to round-off. Measured (cells 0.1 near the sphere, D/h = 10,
// 16,900 DOFs, icosphere of 1280 triangles): multiplier 9.44270e-3 against 9.42478e-3
// (+0.19 %), 2 Newton iterations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "XfemTestUtil.hpp"

namespace fsci::fluid::xfem {
namespace {

// a = 0.5, U = 1e-3, mu = 1 (the config's constants).
const double kStokesDrag = 6 * std::numbers::pi * 1.0 * 0.5 * 1e-3;

TEST(XfemSphereStokes, StressMultiplierDragOnTheSceneMesh) {
  XfemFluidField f(test::parse_scene("configs/sphere-stokes-3d.yaml"));
  const auto rep = test::solve_once(f);
  ASSERT_TRUE(rep.converged) << rep.failure;
  EXPECT_LE(rep.iterations, 3);
  std::map<std::string, double> row;
  f.monitor(row);
  const double drag = 4 * row["drag"];
  std::printf("sphere in Stokes flow: %d DOFs, %d Newton: drag %.6e (%+.2e)\n", f.dofs().num_dofs(),
              rep.iterations, drag, drag / kStokesDrag - 1);
  EXPECT_LT(std::abs(drag / kStokesDrag - 1), 0.05);
  const double g[3] = {0, 0, 0};
  EXPECT_NEAR(row["mass_defect"], test::interface_slip_flux(f, g), 1e-14);
}

}  // namespace
}  // namespace fsci::fluid::xfem
