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

// The same scene pushed 0.2 (a whole slave face deep) in one step: the predictor moves the
// upper block 0.2 into the lower one before contact acts. The search boxes sweep each face from
// its committed to its current position, so the faces find each other; without the sweep the
// boxes (inflated by half a face) missed each other and the bodies passed through one another
// with zero contact force and no message. Exact: sigma_y = E 0.2 / 1 = 2.0e5, to 1e-10.
TEST(ContactPatchScene, DeepPredictorPenetrationIsFound) {
  test::ContactRun run(
      core::Config::load(std::string(FSCI_SOURCE_DIR) + "/configs/contact-patch-2d.yaml",
                         {"fields.structure.dirichlet[1].value=[0, \"-0.2*t\"]"}));
  ASSERT_TRUE(run.run());
  constexpr double p = 2.0e5;
  const contact::ContactPair& cp = run.pair();
  for (int j = 0; j < cp.slave.num_nodes(); ++j) EXPECT_NEAR(cp.z[j], p, 1e-10 * p) << j;
  EXPECT_NEAR(run.contact->contact_force().norm(), p, 1e-10 * p);
  EXPECT_LT(run.contact->max_penetration(), 1e-12);
}

// Finer non-matching meshes (60 / 57 and 99 / 95 interface faces, the predictor's 0.01 about
// one face deep). They used to cycle for 25 iterations: the projections' Newton loops demanded a
// last step below 1e-14 in parameter space, which round-off does not always reach where the
// coordinates are near 1 and the faces small (x ulp / (h / 2) ~ 1e-14), so some slave faces
// lost master segments (2D) or quadrature points (3D) at random, D_j fell short of the full
// int N_j on fully covered nodes and the residual jumped between iterations. Now: the uniform
// pressure E * 0.01 / 1.0 = 1.0e4 (the patch-test solution) at every slave node to 1e-10, in the
// one iteration the linear problem needs after the active set is found.
TEST(ContactPatchScene, FineNonMatchingMeshesConverge) {
  for (const auto& [ns, nm] : {std::pair{60, 57}, std::pair{99, 95}}) {
    test::ContactRun run(core::Config::load(
        std::string(FSCI_SOURCE_DIR) + "/configs/contact-patch-2d.yaml",
        {"fields.structure.bodies[0].mesh.cells=[" + std::to_string(ns) + ", 3]",
         "fields.structure.bodies[1].mesh.cells=[" + std::to_string(nm) + ", 3]"}));
    ASSERT_TRUE(run.run()) << ns << " / " << nm;
    constexpr double p = 1.0e4;
    const contact::ContactPair& cp = run.pair();
    for (int j = 0; j < cp.slave.num_nodes(); ++j)
      EXPECT_NEAR(cp.z[j], p, 1e-10 * p) << ns << " / " << nm << " node " << j;
    EXPECT_NEAR(run.contact->contact_force().norm(), p, 1e-10 * p);
    EXPECT_EQ(run.contact->active_nodes(), cp.slave.num_nodes());
    EXPECT_LE(run.newton.back().iterations, 2) << ns << " / " << nm;
  }
}

}  // namespace
}  // namespace fsci
