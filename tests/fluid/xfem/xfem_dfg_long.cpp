// DFG 2D-1 embedded (configs/dfg-2d-1-xfem.yaml): a mesh sequence converging toward the
// reference (John & Matthies 2001: c_D = 5.57953523384, c_L = 0.010618948146) for both embedded
// methods, drag and lift. Cell size h around the cylinder, 3h at the walls and the inflow,
// max(12h, 0.03) at the outflow.
#include <gtest/gtest.h>

#include <cstdio>

#include "XfemTestUtil.hpp"

namespace fsci::fluid::xfem {
namespace {

constexpr double kCd = 5.57953523384, kCl = 0.010618948146;

struct Result {
  double cd, cl;
  int dofs;
};

Result run(const std::string& method, double h) {
  const std::string hs = std::to_string(h), h2 = std::to_string(3 * h),
                    h3 = std::to_string(std::max(12 * h, 0.03));
  XfemFluidField f(
      test::parse_scene("configs/dfg-2d-1-xfem.yaml",
                        {"fields.fluid.embedded.method=" + method,
                         "fields.fluid.mesh.x=[[0.0, " + h2 + "], [0.13, " + hs + "], [0.27, " +
                             hs + "], [0.5, " + h2 + "], [2.2, " + h3 + "]]",
                         "fields.fluid.mesh.y=[[0.0, " + h2 + "], [0.13, " + hs + "], [0.27, " +
                             hs + "], [0.41, " + h2 + "]]"}));
  auto rep = test::solve_once(f);
  EXPECT_TRUE(rep.converged) << rep.failure;
  std::map<std::string, double> row;
  f.monitor(row);
  std::printf("%s h = %g (%d DOFs): c_d %.6f (%.2e) c_l %.6f (%.2e)\n", method.c_str(), h,
              f.dofs().num_dofs(), row["c_d"], row["c_d"] / kCd - 1, row["c_l"],
              row["c_l"] / kCl - 1);
  return {row["c_d"], row["c_l"], f.dofs().num_dofs()};
}

// Measured (h = 8e-3, 5e-3, 3.5e-3, 2.5e-3; 8.4k to 84k DOFs): c_D errors multiplier 8.5e-3,
// 2.7e-3, 1.3e-3, 5.9e-4; Nitsche 1.0e-2, 3.3e-3, 1.5e-3, 7.0e-4. c_L errors Nitsche +26 %,
// +3.8 %, +2.5 %, +1.7 %; multiplier -5.0 %, -0.05 %, +6.6 %, +0.4 %.
TEST(XfemDfg2d1Long, DragConvergesForBothMethods) {
  for (const std::string m : {"lagrange-multiplier", "nitsche"}) {
    double prev = 1;
    for (double h : {0.008, 0.005, 0.0035, 0.0025}) {
      const Result r = run(m, h);
      const double e = std::abs(r.cd - kCd) / kCd;
      EXPECT_LT(e, prev) << m << " h = " << h;
      prev = e;
    }
    EXPECT_LT(prev, 1e-3) << m;
  }
}

TEST(XfemDfg2d1Long, NitscheLiftConverges) {
  double prev = 1;
  for (double h : {0.008, 0.005, 0.0035, 0.0025}) {
    const Result r = run("nitsche", h);
    const double e = std::abs(r.cl - kCl) / kCl;
    EXPECT_LT(e, prev) << "h = " << h;
    prev = e;
  }
  EXPECT_LT(prev, 0.03);
}

// The lift is 0.2 % of the drag, a difference of large tractions of both signs, and its error
// depends on how the interface cuts the cells for both methods, by a few per cent: measured at
// h = 8e-3, 5e-3, 4.5e-3, 4e-3, 3.5e-3, 3e-3, 2.5e-3 multiplier -5.0, -0.05, +4.9, +2.2, +6.6,
// +1.6, +0.4 %; Nitsche (at 5e-3 ... 3e-3) +3.8, +6.7, +5.2, +2.5, +2.9 %. So the sequence is not
// monotone; asserted: the 10 % on every mesh from h = 5e-3 on, and 2 % on the finest.
// (Before the stress-based multiplier had the continuity equation's interface term,
// fluid/xfem/StressMultiplier.hpp, its lift errors here were -34 %, +18 %, +45 %, +12 %.)
TEST(XfemDfg2d1Long, MultiplierLiftConverges) {
  double e = 1;
  for (double h : {0.005, 0.0035, 0.0025}) {
    const Result r = run("lagrange-multiplier", h);
    e = std::abs(r.cl - kCl) / kCl;
    EXPECT_LT(e, 0.1) << "h = " << h;
  }
  EXPECT_LT(e, 0.02);
}

}  // namespace
}  // namespace fsci::fluid::xfem
