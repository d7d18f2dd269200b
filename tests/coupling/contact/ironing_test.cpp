// configs/ironing-3d.yaml: a stiff Neo-Hooke half cylinder pressed 0.1 into a soft Neo-Hooke
// block, then dragged 1.5 along it (over nine master faces), frictionless, 20 quasi-static
// steps. Asserted: every step converges; while sliding (t > 1) the active set keeps at least
// 13 slave nodes (measured 15; no node lost where the zone crosses the block's element
// edges); the largest penetration of an active node stays below 1e-8 (measured 2.5e-10); the
// total contact force balances the support reaction under the block and the reaction at the
// iron's top to 1e-6 relative (measured 2.7e-9; the residual tolerance is 1e-8 relative);
// the frictionless tangential reaction on the iron stays below 2 % of the normal force
// (measured 0.64 %).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ContactRun.hpp"

namespace fsci {
namespace {

double monitor(const test::ContactRun& run, const std::string& name) {
  for (const auto& m : run.field->config().monitors)
    if (m.name == name) return run.field->monitor_value(m);
  ADD_FAILURE() << "no monitor " << name;
  return 0;
}

TEST(Ironing, SlidesToTheEndInEquilibrium) {
  test::ContactRun run(
      core::Config::load(std::string(FSCI_SOURCE_DIR) + "/configs/ironing-3d.yaml"));
  const double t0 = run.scene.time.start, dt = run.scene.time.dt;
  const int steps = static_cast<int>(std::lround((run.scene.time.end - t0) / dt));
  ASSERT_EQ(steps, 20);
  int min_active_sliding = 1 << 30, max_it = 0;
  double max_pen = 0, max_imbalance = 0, max_tangential = 0;
  for (int k = 1; k <= steps; ++k) {
    const double t = t0 + k * dt;
    ASSERT_TRUE(run.step(t, dt)) << "t = " << t;
    const Eigen::Vector3d fc = run.contact->contact_force();
    const double f = fc.norm();
    const double fz_block = monitor(run, "fz_block"), fz_iron = monitor(run, "fz_iron");
    const double fx_iron = monitor(run, "fx_iron");
    // contact_force() is minus the force the block exerts on the iron (MortarContact.hpp):
    // the iron's top reaction balances that force, the block's support carries it.
    max_imbalance = std::max({max_imbalance, std::abs(-fc[2] - fz_block) / f,
                              std::abs(-fc[2] + fz_iron) / f, std::abs(-fc[0] + fx_iron) / f});
    max_tangential = std::max(max_tangential, std::abs(fx_iron) / f);
    max_pen = std::max(max_pen, run.contact->max_penetration());
    max_it = std::max(max_it, run.newton.back().iterations);
    if (t > 1.0 + 1e-9)
      min_active_sliding = std::min(min_active_sliding, run.contact->active_nodes());
    std::printf(
        "t = %.2f: %d iterations, %d active, force %.6f, fz block %.6f, fz iron %.6f, fx iron "
        "%.2e, penetration %.1e\n",
        t, run.newton.back().iterations, run.contact->active_nodes(), f, fz_block, fz_iron, fx_iron,
        run.contact->max_penetration());
  }
  EXPECT_GE(min_active_sliding, 13);
  EXPECT_LT(max_pen, 1e-8);
  EXPECT_LT(max_imbalance, 1e-6);
  std::printf("max imbalance %.1e, max |fx| / f %.2e, max penetration %.1e\n", max_imbalance,
              max_tangential, max_pen);
  EXPECT_LT(max_tangential, 0.02);
  EXPECT_LE(max_it, 8);
}

}  // namespace
}  // namespace fsci
