// The shipped structure scenes run through both phases and give their documented results:
//  - configs/cantilever-dynamics.yaml: with the linear material the suddenly applied tip load
//    overshoots to twice the static deflection (undamped step response, first mode dominant);
//    as shipped (St. Venant-Kirchhoff) it runs two periods with bounded energy;
//  - configs/beam-3d.yaml: as shipped (Neo-Hooke, F-bar hex8, follower pressure) it converges
//    in few Newton iterations per load step; with a small load, the linear material (nu = 0)
//    on hex27 the tip deflection matches Timoshenko beam theory to 1%.
#include <gtest/gtest.h>

#include <cmath>

#include "CooksRun.hpp"

namespace fsci::structure {
namespace {

struct SceneRun {
  std::vector<std::map<std::string, double>> rows;
  std::vector<int> iterations;
};

SceneRun run_scene(const std::string& file, const std::vector<std::string>& overrides) {
  const auto cfg = core::Config::load(std::string(FSCI_SOURCE_DIR) + "/configs/" + file, overrides);
  const auto root = cfg.root();
  const auto ctx = test::scene_context(root, FSCI_SOURCE_DIR "/configs");
  auto f =
      make_structure_field(parse_structure_config(root.child("fields").child("structure"), ctx));
  SceneRun out;
  const int steps = static_cast<int>(std::lround(ctx.t_end / ctx.dt));
  for (int s = 1; s <= steps; ++s) {
    f->prepare_step(s * ctx.dt, ctx.dt);
    const auto rep = f->solve();
    EXPECT_TRUE(rep.converged) << file << " step " << s << ": " << rep.failure;
    if (!rep.converged) break;
    f->commit_step();
    out.iterations.push_back(rep.iterations);
    out.rows.emplace_back();
    f->monitor(out.rows.back());
  }
  return out;
}

TEST(SceneConfigs, CantileverStepLoadAmplification) {
  const auto stat = run_scene("cantilever-dynamics.yaml",
                              {"fields.structure.analysis=static", "time.end=1.0", "time.dt=1.0",
                               "fields.structure.bodies[0].material.model=linear"});
  ASSERT_EQ(stat.rows.size(), 1u);
  const double us = stat.rows[0].at("uy_tip");
  const auto dyn = run_scene("cantilever-dynamics.yaml",
                             {"time.end=6.5", "fields.structure.integrator.rho_inf=1.0",
                              "fields.structure.bodies[0].material.model=linear"});
  double umin = 0, tmin = 0;
  for (size_t k = 0; k < dyn.rows.size(); ++k)
    if (dyn.rows[k].at("uy_tip") < umin) umin = dyn.rows[k].at("uy_tip"), tmin = 0.05 * (k + 1);
  std::printf("cantilever (linear): static tip %.5f, dynamic peak %.5f at t = %.2f, ratio %.4f\n",
              us, umin, tmin, umin / us);
  // Plane strain beam theory: F L^3 / (3 E' I) with E' = E / (1 - nu^2), plus the shear
  // deflection F L / (k G A), k = 5/6: 0.36400 + 0.00312.
  const double E = 1.0e4, nu = 0.3, I = 1.0 / 12;
  const double w = 1000.0 * (1 - nu * nu) / (3 * E * I) + 10.0 / (5.0 / 6 * E / (2 * (1 + nu)));
  EXPECT_NEAR(-us / w, 1.0, 0.01);
  EXPECT_GT(umin / us, 1.9);
  EXPECT_LT(umin / us, 2.05);
  EXPECT_NEAR(tmin, 3.1, 0.3);  // half the first period
}

TEST(SceneConfigs, CantileverAsShipped) {
  const auto stat = run_scene("cantilever-dynamics.yaml",
                              {"fields.structure.analysis=static", "time.end=1.0", "time.dt=0.25"});
  const double us = stat.rows.back().at("uy_tip");
  const auto dyn = run_scene("cantilever-dynamics.yaml", {});
  ASSERT_EQ(dyn.rows.size(), 250u);
  double umin = 0, emax = 0;
  for (const auto& r : dyn.rows) {
    umin = std::min(umin, r.at("uy_tip"));
    emax = std::max(emax, r.at("kinetic_energy") + r.at("strain_energy"));
  }
  int itmax = 0;
  for (int it : dyn.iterations) itmax = std::max(itmax, it);
  std::printf(
      "cantilever (stvk, rho_inf 0.9): static tip %.5f, dynamic min %.5f (ratio %.4f), "
      "max energy %.5f, max Newton its %d, tip at t = 12.5: %.5f\n",
      us, umin, umin / us, emax, itmax, dyn.rows.back().at("uy_tip"));
  EXPECT_GT(umin / us, 1.9);
  EXPECT_LT(umin / us, 2.05);
  EXPECT_LE(itmax, 6);
  // Kinetic + strain energy equals the work of the (constant, total 1) load, F times the
  // load point's deflection, minus what rho_inf < 1 dissipates: bounded by F |u|_max.
  EXPECT_LT(emax, 1.02 * std::abs(umin));
  EXPECT_GT(emax, 0.9 * std::abs(umin));
}

TEST(SceneConfigs, Beam3dAsShipped) {
  const auto run = run_scene("beam-3d.yaml", {});
  ASSERT_EQ(run.rows.size(), 10u);
  std::printf("beam-3d: uz_tip %.5f, ux_tip %.5f, reaction_z %.5f, Newton its:",
              run.rows.back().at("uz_tip"), run.rows.back().at("ux_tip"),
              run.rows.back().at("reaction_z"));
  for (int it : run.iterations) std::printf(" %d", it);
  std::printf("\n");
  for (int it : run.iterations) EXPECT_LE(it, 8);
  // Large deflection: the tip swings down by more than half the length and moves towards the
  // clamp; the vertical reaction carries the pressure on the rotated top face.
  EXPECT_LT(run.rows.back().at("uz_tip"), -5.0);
  EXPECT_LT(run.rows.back().at("ux_tip"), -2.0);
  EXPECT_GT(run.rows.back().at("reaction_z"), 0.0);
}

// Small load, linear material, nu = 0 (no Poisson constraint at the clamp, which 3D
// elasticity has and beam theory has not), hex27 10 x 1 x 1.
TEST(SceneConfigs, Beam3dSmallLoadMatchesBeamTheory) {
  const double q = 1e-3, E = 1.0e3, L = 10, I = 1.0 / 12, G = E / 2;
  const auto run =
      run_scene("beam-3d.yaml", {"fields.structure.bodies[0].material.model=linear",
                                 "fields.structure.bodies[0].material.poisson_ratio=0.0",
                                 "fields.structure.bodies[0].technology=standard",
                                 "fields.structure.bodies[0].mesh.element=hex27",
                                 "fields.structure.bodies[0].mesh.cells=[10, 1, 1]",
                                 "fields.structure.neumann[0].value=\"0.001*t\"", "time.steps=1"});
  ASSERT_EQ(run.rows.size(), 1u);
  // Timoshenko: bending q L^4 / (8 E I) plus shear q L^2 / (2 k G A), k = 5/6.
  const double w = q * std::pow(L, 4) / (8 * E * I) + q * L * L / (2 * 5.0 / 6 * G);
  const double uz = run.rows[0].at("uz_tip");
  std::printf(
      "beam-3d small load (linear, nu 0, hex27 10x1x1): uz_tip %.6e, Timoshenko %.6e "
      "(%+.2f%%)\n",
      uz, -w, 100 * (-uz - w) / w);
  EXPECT_NEAR(-uz / w, 1.0, 0.01);
}

}  // namespace
}  // namespace fsci::structure
