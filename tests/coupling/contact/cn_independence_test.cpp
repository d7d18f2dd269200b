// The semi-smooth Newton method's result does not depend on the complementarity parameter c_n
// (eq. 72 holds for any c_n > 0): the 2D Hertz step of hertz_test.cpp (cells 16), linear and
// Neo-Hooke, with c_n from 1e-3 E to 1e3 E (stress per length, R = 1) converges in the same
// number of iterations to the same contact force and pressures (to the Newton tolerance).
#include <gtest/gtest.h>

#include <cmath>

#include "ContactRun.hpp"

namespace fsci {
namespace {

constexpr const char* kScene = R"(
scene: hertz
dimension: 2
time: {end: 1.0, steps: 1}
fields:
  structure:
    bodies:
      - name: body
        mesh: {generator: quarter-disk, center: [0, 1], radius: 1, cells: 16, grading: 20}
        material: {model: linear, youngs_modulus: 200, poisson_ratio: 0.3}
    dirichlet:
      - {boundary: symmetry, components: [x], value: 0}
      - {boundary: top, components: [y], value: "-0.006*t"}
  contact:
    pairs:
      - {slave: body/surface, master: {rigid_plane: {point: [0, 0], normal: [0, 1]}}}
)";

TEST(ComplementarityParameter, ResultIndependentOfCn) {
  for (const std::string model : {"linear", "neo-hooke"}) {
    std::vector<double> z_ref;
    double f_ref = 0;
    int it_ref = -1;
    for (int k : {-3, -1, 1, 3}) {
      const double c_n = 200.0 * std::pow(10.0, k);
      test::ContactRun run(kScene, {"fields.structure.bodies[0].material.model=" + model,
                                    "fields.contact.pairs[0].c_n=" + std::to_string(c_n)});
      ASSERT_TRUE(run.run());
      const double f = run.contact->contact_force().norm();
      const int it = run.newton.back().iterations;
      std::printf("%s, c_n = %.0e: %d iterations, contact force %.12f\n", model.c_str(), c_n, it,
                  f);
      if (it_ref < 0) {
        z_ref = run.pair().z;
        f_ref = f;
        it_ref = it;
        continue;
      }
      EXPECT_EQ(it, it_ref);
      EXPECT_NEAR(f, f_ref, 1e-9 * f_ref);
      double zmax = 0;
      for (double z : z_ref) zmax = std::max(zmax, z);
      for (size_t j = 0; j < z_ref.size(); ++j)
        EXPECT_NEAR(run.pair().z[j], z_ref[j], 1e-8 * zmax) << "slave node " << j;
    }
  }
}

}  // namespace
}  // namespace fsci
