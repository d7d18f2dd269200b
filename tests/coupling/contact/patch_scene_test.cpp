// configs/contact-patch-2d.yaml through the scene builder: two stacked blocks (E = 1e6, nu = 0,
// non-matching 5 / 7 interface faces) pressed by Delta = 0.01 over the 1 m tall stack carry
// the exact uniform pressure sigma_y = E Delta / 1 = 1.0e4 (the solids4foam contact patch test's
// exact solution): every slave multiplier and the total force (1e4 per unit depth) to 1e-10
// relative. The 2D and 3D element variants are in tests/contact/patch_test.cpp.
#include <gtest/gtest.h>

#include <string>

#include "ContactRun.hpp"

namespace fsci {
namespace {

TEST(ContactPatchScene, UniformPressureThroughTheApp) {
  test::ContactRun run(
      core::Config::load(std::string(FSCI_SOURCE_DIR) + "/configs/contact-patch-2d.yaml"));
  ASSERT_TRUE(run.run());
  constexpr double p = 1.0e4;
  const contact::ContactPair& cp = run.pair();
  ASSERT_EQ(cp.slave.num_nodes(), 6);
  for (int j = 0; j < cp.slave.num_nodes(); ++j) {
    EXPECT_TRUE(cp.active[j]) << "slave node " << j;
    EXPECT_NEAR(cp.z[j], p, 1e-10 * p) << "slave node " << j;
  }
  EXPECT_NEAR(run.contact->contact_force().norm(), p * 1.0, 1e-10 * p);
  EXPECT_LE(run.newton.back().iterations, 3);
}

}  // namespace
}  // namespace fsci
