// Turek-Hron CSM1 and CSM3 in SI units with the shipped Newton defaults (no solver section).
//
// The flag of the Turek-Hron benchmark, 0.35 x 0.02 m, St. Venant-Kirchhoff, E = 1.4e6 Pa,
// nu = 0.4, rho = 1000 kg/m^3, gravity 2 m/s^2 down; here a rectangle clamped at its left end
// (the benchmark clamps it to the cylinder's curved side, x in [0.2490, 0.25]: a free length
// of 0.351 m instead of 0.35 m).
// Reference (Turek & Hron, "Proposal for numerical benchmarking of fluid-structure interaction
// between an elastic object and laminar incompressible flow", LNCSE 53, Springer 2006), point
// A = tip centre: CSM1 u_x = -7.187e-3 m, u_y = -66.10e-3 m. Feel++ reports -7.048e-3 and
// -65.37e-3 on its meshes (1-2 % below), so we require 2 % (u_y) and 4 % (u_x).
//
// The residual of this problem stalls at the round-off of the internal-force sums (about
// 1e-9 N) while the update falls to 1e-15 m: with the former absolute tolerance of 1e-10 N the
// solve failed; the default test (relative residual or relative increment) converges, also for
// small load increments and for dynamic steps (CSM3), where |r0| itself is small.
#include <gtest/gtest.h>

#include <cmath>

#include "CooksRun.hpp"

namespace fsci::structure {
namespace {

const char* kFlag = R"(
scene: csm
dimension: 2
time: {end: 1.0, steps: 1}
fields:
  structure:
    bodies:
      - name: flag
        mesh: {generator: rectangle, lower: [0.25, 0.19], upper: [0.6, 0.21], cells: [70, 4],
               element: quad9}
        material: {model: stvk, youngs_modulus: 1.4e6, poisson_ratio: 0.4, density: 1000}
    dirichlet:
      - {boundary: xmin, components: [x, y], value: 0}
    gravity: [0, -2]
    monitor:
      - {name: ux_A, quantity: displacement, component: x, point: [0.6, 0.2]}
      - {name: uy_A, quantity: displacement, component: y, point: [0.6, 0.2]}
)";

struct CsmRun {
  std::vector<core::NewtonResult> newton;
  std::map<std::string, double> row;
  bool converged = true;
  std::string failure;
};

CsmRun run(const std::vector<std::string>& overrides) {
  const auto cfg = core::Config::from_string(kFlag, "csm.yaml", overrides);
  const auto root = cfg.root();
  const auto ctx = test::scene_context(root, "");
  auto f =
      make_structure_field(parse_structure_config(root.child("fields").child("structure"), ctx));
  (void)root.get_string("scene");
  cfg.check_unknown_keys();  // every key of the scene (and of the overrides) was understood
  CsmRun r;
  const int steps = static_cast<int>(std::lround(ctx.t_end / ctx.dt));
  for (int s = 1; s <= steps; ++s) {
    f->prepare_step(s * ctx.dt, ctx.dt);
    const auto rep = f->solve();
    r.newton.push_back(f->last_newton());
    if (!rep.converged) {
      r.converged = false;
      r.failure = "step " + std::to_string(s) + ": " + rep.failure;
      return r;
    }
    f->commit_step();
  }
  f->monitor(r.row);
  return r;
}

void print(const char* what, const CsmRun& r) {
  std::printf("%s: u_A = (%.5e, %.5e) m, Newton iterations:", what, r.row.at("ux_A"),
              r.row.at("uy_A"));
  for (const auto& n : r.newton) std::printf(" %d", n.iterations);
  const auto& last = r.newton.back();
  std::printf("; last step |r| = %.2e (|r0| = %.2e), |dx| = %.2e\n", last.residual_norms.back(),
              last.residual_norms.front(),
              last.increment_norms.empty() ? 0.0 : last.increment_norms.back());
}

TEST(TurekHronCsm, Csm1OneStepWithShippedDefaults) {
  const CsmRun r = run({});
  ASSERT_TRUE(r.converged) << r.failure;
  print("CSM1, one step", r);
  EXPECT_NEAR(r.row.at("uy_A"), -66.10e-3, 0.02 * 66.10e-3);
  EXPECT_NEAR(r.row.at("ux_A"), -7.187e-3, 0.04 * 7.187e-3);
  EXPECT_LE(r.newton[0].iterations, 10);
}

// Gravity ramped over ten load steps (an expression of t): the same end state through ten
// smaller solves (each starting from the load predictor). As a body force rho g t per
// reference volume instead: the same steps.
TEST(TurekHronCsm, Csm1RampedLoadStepsWithShippedDefaults) {
  const CsmRun one = run({});
  const CsmRun r = run({"time.steps=10", "fields.structure.gravity=[0, \"-2*t\"]"});
  const CsmRun b = run({"time.steps=10", "fields.structure.gravity=[0, 0]",
                        "fields.structure.body_force=[0, \"-2000*t\"]"});
  ASSERT_TRUE(b.converged) << b.failure;
  EXPECT_NEAR(b.row.at("uy_A"), r.row.at("uy_A"), 1e-12);
  ASSERT_TRUE(r.converged) << r.failure;
  print("CSM1, ten load steps", r);
  for (const auto& n : r.newton) EXPECT_LE(n.iterations, 6);
  EXPECT_NEAR(r.row.at("uy_A"), one.row.at("uy_A"), 1e-9);
  EXPECT_NEAR(r.row.at("ux_A"), one.row.at("ux_A"), 1e-9);
}

// CSM3: the same flag released from rest under gravity (dynamic, generalized-alpha, dt =
// 0.005 s): each step's first residual is the small imbalance left by the predictor.
TEST(TurekHronCsm, Csm3DynamicStepsWithShippedDefaults) {
  const CsmRun r = run({"fields.structure.analysis=dynamic", "time.end=0.1", "time.steps=20"});
  ASSERT_TRUE(r.converged) << r.failure;
  print("CSM3, 20 steps of 0.005 s", r);
  for (const auto& n : r.newton) EXPECT_LE(n.iterations, 6);
  // Falling from rest inside the benchmark's swing: CSM3 u_y(A) = -63.607 +- 65.160 mm
  // (Turek & Hron 2006), i.e. between 0 and -128.77 mm.
  EXPECT_LT(r.row.at("uy_A"), 0.0);
  EXPECT_GT(r.row.at("uy_A"), -128.77e-3);
}

// The former default (|r| <= 1e-10 N absolute or 1e-10 relative, the residual alone) can not
// be met: this is the failure the defaults were changed for (the residual stalls near 7e-10 N,
// the update at 1e-15 m).
TEST(TurekHronCsm, FormerAbsoluteToleranceStalls) {
  const CsmRun r =
      run({"solver.newton.convergence=residual", "solver.newton.residual_tolerance=1e-10",
           "solver.newton.relative_tolerance=1e-10"});
  ASSERT_FALSE(r.converged);
  std::printf("%s\n", r.failure.c_str());
  const auto& n = r.newton.back();
  EXPECT_GT(n.residual_norms.back(), 1e-10);
  EXPECT_LT(n.increment_norms.back(), 1e-12);
}

}  // namespace
}  // namespace fsci::structure
