// The sweep behind newton_3d_test.cpp: the same 3D finite-deformation step
// (configs/ball-on-block-3d.yaml) for c_n from 1e-6 E to 1e3 E, printing iterations; asserts the
// same count over 1e-6 E to 1e1 E (seven orders).
#include <gtest/gtest.h>

#include <cmath>

#include "ContactRun.hpp"
#include "newton_3d_scene.hpp"

namespace fsci {
namespace {

TEST(SemiSmoothNewtonLong, IterationsOverCn) {
  int ref = -1;
  for (int k = -6; k <= 3; ++k) {
    const double c_n = 200.0 * std::pow(10.0, k);
    coupling::Scene scene = coupling::build_scene(test::newton_3d_config(c_n));
    auto* field = dynamic_cast<structure::StructureField*>(scene.fields.at(0).get());
    field->prepare_step(1.0, 1.0);
    const core::SolveReport rep = field->solve();
    std::printf("c_n = 1e%+d E: %s, %d iterations\n", k, rep.converged ? "converged" : "failed",
                rep.iterations);
    if (k <= 1) {
      ASSERT_TRUE(rep.converged);
      if (ref < 0) ref = rep.iterations;
      EXPECT_EQ(rep.iterations, ref);
    }
  }
}

}  // namespace
}  // namespace fsci
