// DFG benchmark 2D-2 (configs/dfg-2d-2.yaml): periodic vortex shedding at Re = 100, Taylor-Hood
// Q2/Q1 on the curved dfg-channel mesh, Crank-Nicolson (theta = 0.5) with dt = 0.01, inflow
// ramped over the first second. After the start-up the last two seconds give the maximum drag
// and lift coefficients and the Strouhal number St = f D / U_mean from the lift period.
// Reference: FEATFLOW official Q2 data (level 6, dt 6.25e-4), c_D,max = 3.227393,
// c_L,max = 0.986571, St = 0.301841 (Schäfer & Turek 1996 interval St in [0.2950, 0.3050]).
// Asserted within 2% (the tolerance).
#include <gtest/gtest.h>

#include <cstdio>

#include "../FluidTestUtil.hpp"

namespace fsci::fluid {
namespace {

constexpr double kCdMax = 3.227393, kClMax = 0.986571, kSt = 0.301841;

TEST(Dfg2d2, SheddingMatchesFeatflow) {
  const double dt = 0.01, t_end = 8.0, t_eval = 6.0;
  FluidField f(test::parse_scene("configs/dfg-2d-2.yaml"));  // level 0, theta = 0.5
  core::InterfaceData in, out;
  std::vector<double> t, cd, cl;
  const int steps = static_cast<int>(std::lround(t_end / dt));
  int newton = 0;
  for (int n = 1; n <= steps; ++n) {
    f.prepare_step(n * dt, dt);
    auto rep = f.solve_step(in, out);
    ASSERT_TRUE(rep.converged) << "step " << n << ": " << rep.failure;
    newton += rep.iterations;
    f.commit_step();
    std::map<std::string, double> row;
    f.monitor(row);
    if (n % 100 == 0) {
      std::printf("  t = %.2f: c_d %.5f c_l %+.5f (%d Newton)\n", n * dt, row["c_d"], row["c_l"],
                  rep.iterations);
      std::fflush(stdout);
    }
    if (n * dt >= t_eval - 1e-12) {
      t.push_back(n * dt);
      cd.push_back(row["c_d"]);
      cl.push_back(row["c_l"]);
    }
  }
  const double cd_max = *std::max_element(cd.begin(), cd.end());
  const double cl_max = *std::max_element(cl.begin(), cl.end());
  double mean = 0;
  for (double c : cl) mean += c / cl.size();
  std::vector<double> up;  // upward crossings of the mean, linearly interpolated
  for (size_t k = 1; k < cl.size(); ++k)
    if (cl[k - 1] < mean && cl[k] >= mean)
      up.push_back(t[k - 1] + (mean - cl[k - 1]) / (cl[k] - cl[k - 1]) * dt);
  ASSERT_GE(up.size(), 3u) << "no periodic shedding in [" << t_eval << ", " << t_end << "]";
  const double period = (up.back() - up.front()) / (up.size() - 1);
  const double st = 0.1 / period;  // D = 0.1, U_mean = 1
  std::printf(
      "DFG 2D-2 (%d DOFs, %.2f Newton/step): c_d,max %.5f (err %.2e)  c_l,max %.5f "
      "(err %.2e)  St %.5f (err %.2e)\n",
      f.num_dofs(), double(newton) / steps, cd_max, std::abs(cd_max - kCdMax) / kCdMax, cl_max,
      std::abs(cl_max - kClMax) / kClMax, st, std::abs(st - kSt) / kSt);
  EXPECT_LT(std::abs(cd_max - kCdMax) / kCdMax, 0.02);
  EXPECT_LT(std::abs(cl_max - kClMax) / kClMax, 0.02);
  EXPECT_LT(std::abs(st - kSt) / kSt, 0.02);
}

}  // namespace
}  // namespace fsci::fluid
