// The semi-smooth Newton method of the paper's Algorithm 1 on a 3D finite-deformation load
// step (configs/ball-on-block-3d.yaml): a Neo-Hooke sphere octant (R = 1, E = 200, nu = 0.3)
// pushed 0.15 R in one step into a softer Neo-Hooke block (E = 100, non-matching hex8 meshes,
// the master). The active set and the geometric and material nonlinearity are resolved in one
// loop. Asserted for c_n = 1e-5 E and 1e1 E (six orders of magnitude; c_n in stress per
// length, R = 1): the set settles within 3 iterations (the issue asks for 8), the step takes at
// most 6 iterations and the same number for both c_n, and the residual converges
// quadratically on the last iterations.
//
// Measured when this test was written (newton_3d_long.cpp prints the sweep): 5 iterations for
// c_n from 1e-6 E to 1e1 E, the set settled after iteration 2 (1 at 1e1 E), 24 active nodes,
// |r| 1.5e1 3.9 5.4e-1 2.4e-2 8.5e-5 7.3e-9.
#include <gtest/gtest.h>

#include <cmath>

#include "ContactRun.hpp"
#include "newton_3d_scene.hpp"

namespace fsci {
namespace {

struct NewtonHistory {
  int iterations = 0;
  int settled = -1;  // last iteration at which the active set changed
  std::vector<double> r;
  int active = 0;
};

NewtonHistory run(double c_n) {
  test::ContactRun run(test::newton_3d_config(c_n));
  NewtonHistory h;
  if (!run.run()) return h;
  const core::NewtonResult& nr = run.newton.back();
  h.iterations = nr.iterations;
  h.r = nr.residual_norms;
  for (size_t k = 0; k < nr.state_changed.size(); ++k)
    if (nr.state_changed[k]) h.settled = static_cast<int>(k);
  h.active = run.contact->active_nodes();
  return h;
}

TEST(SemiSmoothNewton, SettlesThenQuadraticIndependentOfCn) {
  const double E = 200;
  std::vector<int> its;
  for (int k : {-5, 1}) {
    const double c_n = E * std::pow(10.0, k);
    const NewtonHistory nh = run(c_n);
    std::printf("c_n = %.1e: %d iterations, active set settled at %d, %d active nodes; |r|:", c_n,
                nh.iterations, nh.settled, nh.active);
    for (double r : nh.r) std::printf(" %.1e", r);
    std::printf("\n");
    ASSERT_GT(nh.iterations, 0);
    EXPECT_LE(nh.settled, 3);
    EXPECT_LE(nh.iterations, 6);
    EXPECT_GT(nh.active, 3);
    // Quadratic once the set is fixed: log(r_k+1/r_k)/log(r_k/r_k-1) on the last ratios near 2.
    const auto& r = nh.r;
    const size_t n = r.size();
    ASSERT_GE(n, 4u);
    const double order = std::log(r[n - 2] / r[n - 3]) / std::log(r[n - 3] / r[n - 4]);
    EXPECT_GT(order, 1.7) << "c_n " << c_n;
    its.push_back(nh.iterations);
  }
  for (int it : its) EXPECT_EQ(it, its.front());
}

}  // namespace
}  // namespace fsci
