// The structure at the extremes of its input, the fast cases (the table: extremes_long.cpp).
// Each case converges to the value it must have; none gives a NaN, a hang or a crash.
#include <gtest/gtest.h>

#include <cstdio>

#include "Extremes.hpp"

namespace fsci::structure {
namespace {

using namespace extremes;

// Six orders of magnitude of E, the load scaled alike: the same deflection and the same Newton
// iterations (the convergence test is relative; no tolerance carries units).
TEST(StructureExtremes, YoungsModulusOverSixOrdersOfMagnitude) {
  const Outcome ref = cook(CellType::quad9, 4, Technology::standard, 0.3);
  ASSERT_TRUE(ref.converged) << ref.failure;
  for (double scale : {1e-3, 1e3}) {
    const Outcome o = cook(CellType::quad9, 4, Technology::standard, 0.3, 1.0985 * scale);
    std::printf("E x %g: uy_tip %.10g (E x 1: %.10g), %d iterations (%d)\n", scale, o.value,
                ref.value, o.iterations, ref.iterations);
    ASSERT_TRUE(o.converged) << o.failure;
    EXPECT_NEAR(o.value, ref.value, 1e-8 * std::abs(ref.value));
    EXPECT_NEAR(o.iterations, ref.iterations, 1);
  }
}

// nu = 0: F-bar quad4 against quad9 (measured -0.69 %). nu = 0.4999: the F-bar deflection runs
// continuously into the incompressible limit (within 1 % of nu = 0.499, where it matches quad9
// within 2 %: locking_test.cpp). quad9 itself needs smaller load steps at 0.4999: the full load in
// 10 or 20 equal steps inverts a cell in Newton's first iterations, and the run says so and what
// to do (time.adapt: true, which converges; tests/app/remedy_test.cpp compares the two there).
TEST(StructureExtremes, PoissonRatioFromZeroTo04999WithFbar) {
  const Outcome q9 = cook(CellType::quad9, 16, Technology::standard, 0.0);
  const Outcome f0 = cook(CellType::quad4, 16, Technology::fbar, 0.0);
  ASSERT_TRUE(q9.converged) << q9.failure;
  ASSERT_TRUE(f0.converged) << f0.failure;
  EXPECT_LT(std::abs(f0.value - q9.value) / q9.value, 0.02);
  const Outcome f499 = cook(CellType::quad4, 16, Technology::fbar, 0.499, 1.0985, 0, 20);
  const Outcome f4999 = cook(CellType::quad4, 16, Technology::fbar, 0.4999, 1.0985, 0, 20);
  std::printf("quad4 F-bar: nu = 0 %.5f (quad9 %.5f), 0.499 %.5f, 0.4999 %.5f\n", f0.value,
              q9.value, f499.value, f4999.value);
  ASSERT_TRUE(f499.converged) << f499.failure;
  ASSERT_TRUE(f4999.converged) << f4999.failure;
  EXPECT_LT(std::abs(f4999.value - f499.value) / f499.value, 0.01);
}

// Cells 100 times longer than thick (8 x 40 quad9 on a 20 x 1 cantilever) against cells of
// aspect ratio 1 (80 x 4) and Timoshenko's beam: measured 2.8892, 2.9125 and 2.9182 (-1.0 %,
// -0.2 %); 2D elasticity with a fully clamped end is within about 1 % of the beam at L/H = 20.
TEST(StructureExtremes, CellsOfAspectRatio100) {
  const double beam = timoshenko_tip(20, 1, 1e5, 0.3, 1e-4 * 1e5);
  const Outcome square = slender_cantilever(20, 80, 4);
  const Outcome flat = slender_cantilever(20, 8, 40);
  std::printf("aspect 1: %.6g, aspect 100: %.6g, Timoshenko %.6g\n", -square.value, -flat.value,
              beam);
  ASSERT_TRUE(square.converged) << square.failure;
  ASSERT_TRUE(flat.converged) << flat.failure;
  EXPECT_NEAR(-flat.value, -square.value, 0.01 * beam);
  EXPECT_NEAR(-square.value, beam, 0.01 * beam);
}

// 3D, hex27: cells of aspect ratio 100 (8 x 40 x 1 on a 20 x 1 x 1 cantilever, 2.5 x 0.025 x 1)
// and cubes (40 x 2 x 2) against Timoshenko's beam (nu = 0, square section): measured 3.20038
// (-0.14 %) and 3.20472 (-0.00 %) against 3.20480.
TEST(StructureExtremes, Hex27CellsOfAspectRatio100In3D) {
  const double beam = timoshenko_tip_3d(20, 1, 1e5, 1e-4 * 1e5);
  const Outcome cubes = slender_cantilever_3d(20, {40, 2, 2}, CellType::hex27);
  const Outcome flat = slender_cantilever_3d(20, {8, 40, 1}, CellType::hex27);
  std::printf("hex27 cubes: %.6g, aspect 100: %.6g, Timoshenko %.6g\n", -cubes.value, -flat.value,
              beam);
  ASSERT_TRUE(cubes.converged) << cubes.failure;
  ASSERT_TRUE(flat.converged) << flat.failure;
  EXPECT_NEAR(-cubes.value, beam, 0.005 * beam);
  EXPECT_NEAR(-flat.value, beam, 0.005 * beam);
}

// 3D, hex8: cubes converge to Timoshenko's beam (80 x 4 x 4: -3.0 %; 160 x 8 x 8, in
// extremes_long.cpp: -0.8 %), but cells of aspect ratio 100 lock in bending (shear locking:
// 8 x 40 x 1 gives -76 %). The run converges to that wrong value without a NaN; the set-up warns
// of it with the remedy (tests/app/remedy_test.cpp: LongThinLinearCellsWarnOfShearLocking).
TEST(StructureExtremes, Hex8CubesConvergeAndCellsOfAspectRatio100Lock) {
  const double beam = timoshenko_tip_3d(20, 1, 1e5, 1e-4 * 1e5);
  const Outcome cubes = slender_cantilever_3d(20, {80, 4, 4}, CellType::hex8);
  const Outcome flat = slender_cantilever_3d(20, {8, 40, 1}, CellType::hex8);
  std::printf("hex8 cubes: %.6g, aspect 100: %.6g, Timoshenko %.6g\n", -cubes.value, -flat.value,
              beam);
  ASSERT_TRUE(cubes.converged) << cubes.failure;
  ASSERT_TRUE(flat.converged) << flat.failure;
  EXPECT_NEAR(-cubes.value, beam, 0.04 * beam);
  EXPECT_LT(-flat.value, 0.3 * beam);  // locked: the warning's case
  EXPECT_GT(-flat.value, 0.0);
}

// 3D distorted cells: interior vertices moved by up to 30 % of the smallest cell size. hex27
// (20 x 2 x 2, 40 x 4 x 4) stays within 1e-4 of Timoshenko (measured -0.01 %, -0.00 %); hex8
// (80 x 4 x 4) -4.1 % against -3.0 % undistorted, approaching the beam under refinement (160 x 8
// x 8 distorted: -1.2 %, extremes_long.cpp).
TEST(StructureExtremes, DistortedCellsIn3D) {
  const double beam = timoshenko_tip_3d(20, 1, 1e5, 1e-4 * 1e5);
  for (const std::array<int, 3> n : {std::array<int, 3>{20, 2, 2}, std::array<int, 3>{40, 4, 4}}) {
    const Outcome o = slender_cantilever_3d(20, n, CellType::hex27, 0.3);
    std::printf("hex27 distorted %dx%dx%d: %.6g (Timoshenko %.6g)\n", n[0], n[1], n[2], -o.value,
                beam);
    ASSERT_TRUE(o.converged) << o.failure;
    EXPECT_NEAR(-o.value, beam, 1e-3 * beam);
  }
  const Outcome regular = slender_cantilever_3d(20, {80, 4, 4}, CellType::hex8);
  const Outcome distorted = slender_cantilever_3d(20, {80, 4, 4}, CellType::hex8, 0.3);
  std::printf("hex8 80x4x4: regular %.6g, distorted %.6g\n", -regular.value, -distorted.value);
  ASSERT_TRUE(distorted.converged) << distorted.failure;
  EXPECT_NEAR(-distorted.value, -regular.value, 0.02 * beam);
  EXPECT_NEAR(-distorted.value, beam, 0.05 * beam);
}

// Interior vertices moved by up to 30 % of the cell size: the deflection approaches the regular
// mesh's under refinement (measured: 8 x 8 +2.9 %, 16 x 16 +2.3 % against the regular 16 x 16).
TEST(StructureExtremes, DistortedCells) {
  const Outcome regular = cook(CellType::quad9, 16, Technology::standard, 0.3);
  const Outcome coarse = cook(CellType::quad9, 8, Technology::standard, 0.3, 1.0985, 0.3);
  const Outcome fine = cook(CellType::quad9, 16, Technology::standard, 0.3, 1.0985, 0.3);
  std::printf("regular 16: %.6f, distorted 8: %.6f, 16: %.6f\n", regular.value, coarse.value,
              fine.value);
  ASSERT_TRUE(coarse.converged) << coarse.failure;
  ASSERT_TRUE(fine.converged) << fine.failure;
  EXPECT_LT(std::abs(fine.value - regular.value), std::abs(coarse.value - regular.value));
  EXPECT_NEAR(fine.value, regular.value, 0.03 * regular.value);
}

// dt from 1e-6 to 1e-1 of a cell's P-wave transit time: the tip starts as 1/2 a0 t^2.
TEST(StructureExtremes, TimeStepsFrom1em6To1em1OfTheWaveTransitTime) {
  for (double f : {1e-6, 1e-1}) {
    const Outcome o = sudden_load(f);
    std::printf("dt = %g h/c: u / (a0 t^2 / 2) = %.10f, %d iterations\n", f, o.value, o.iterations);
    ASSERT_TRUE(o.converged) << o.failure;
    EXPECT_NEAR(o.value, 1.0, f < 1e-3 ? 1e-6 : 0.1) << "dt = " << f << " h/c";
  }
}

}  // namespace
}  // namespace fsci::structure
