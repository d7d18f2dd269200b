#pragma once
// The structure at the extremes of its input (issue 12), shared by extremes_test.cpp (the fast
// cases, default suite) and extremes_long.cpp (the whole table, bench/results/extremes.md):
//  - Cook's membrane (compressible Neo-Hooke) for Poisson ratios 0 ... 0.4999, standard and
//    F-bar quad4, against quad9 at the same ratio; E over six orders of magnitude with the load
//    scaled alike (the tip deflection must not change); distorted cells;
//  - a slender cantilever (linear material, plane strain) meshed with cells of aspect ratio 1
//    and 100, against Timoshenko's beam;
//  - a suddenly loaded cantilever (generalized-alpha) with dt from 1e-6 to 1e-1 of the P-wave
//    transit time of a cell: over the first steps the tip moves as 1/2 a0 t^2 (a0 the consistent
//    initial acceleration).
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "../support/TestSupport.hpp"
#include "core/mesh/generators/Shapes.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::structure::extremes {

using core::CellType;

struct Outcome {
  bool converged = false;
  double value = std::nan("");  // the monitored quantity (tip deflection, ratio)
  int iterations = 0;           // Newton iterations, summed over the steps
  std::string failure;
};

inline MonitorConfig tip_monitor(double x, double y,
                                 MonitorQuantity q = MonitorQuantity::displacement) {
  MonitorConfig m;
  m.name = "tip";
  m.quantity = q;
  m.component = 1;
  m.point = std::array<double, 3>{x, y, 0};
  return m;
}

inline Outcome run(StructureField& f, int steps, double t1, const MonitorConfig& m) {
  Outcome o;
  const double dt = t1 / steps;
  for (int s = 1; s <= steps; ++s) {
    f.prepare_step(s * dt, dt);
    const auto rep = f.solve();
    o.iterations += rep.iterations;
    if (!rep.converged) {
      o.failure = rep.failure;
      return o;
    }
    f.commit_step();
  }
  o.converged = true;
  o.value = f.monitor_value(m);
  return o;
}

// u_y at (48, 52) of Cook's membrane, n x n cells, the traction 0.0625 * E / 1.0985 in `steps`
// steps (the same deflection for every E); `distortion` moves interior vertices by up to that
// fraction of the cell size (seeded, reproducible).
inline Outcome cook(CellType t, int n, Technology tech, double nu, double E = 1.0985,
                    double distortion = 0, int steps = 10) {
  StructureConfig c = test::base_config(2);
  c.newton.abs_residual = 0;  // relative tests only: the scale of E must not matter
  c.newton.rel_residual = 1e-10;
  core::Mesh mesh = core::make_cooks_membrane(n, t);
  if (distortion > 0) test::distort_interior_vertices(mesh, 44.0 / n, distortion, 7);
  c.bodies.push_back(test::make_body(std::move(mesh), MaterialModel::neo_hooke, E, nu, 0.0, tech));
  c.dirichlet.push_back(test::clamp("left", {0, 1}));
  NeumannConfig load;
  load.boundary = {0, "right", true};
  const double q = 0.0625 * E / 1.0985;
  load.traction = VectorFunction(std::array<ScalarFunction, 3>{
      ScalarFunction(0.0),
      ScalarFunction(
          ScalarFunction::Callable([q](const Eigen::Vector3d&, double t) { return q * t; })),
      ScalarFunction(0.0)});
  c.neumann.push_back(load);
  StructureField f(std::move(c));
  return run(f, steps, 1.0, tip_monitor(48, 52));
}

// Timoshenko's tip deflection of a cantilever of length L, height H (unit depth), plane strain,
// under an end shear force P: P L^3 / (3 E' I) + P L / (k G A), E' = E / (1 - nu^2), k = 5/6.
inline double timoshenko_tip(double L, double H, double E, double nu, double P) {
  const double Ep = E / (1 - nu * nu), G = E / (2 * (1 + nu));
  return P * L * L * L / (3 * Ep * H * H * H / 12) + P * L / (5.0 / 6.0 * G * H);
}

// A linear cantilever [0, L] x [0, 1], clamped at x = 0, shear traction on x = L with resultant
// P = 1e-4 E (small strain), quad9 nx x ny cells: the deflection at (L, 0.5).
inline Outcome slender_cantilever(double L, int nx, int ny, double E = 1e5, double nu = 0.3) {
  StructureConfig c = test::base_config(2);
  c.newton.abs_residual = 0;
  c.newton.rel_residual = 1e-10;
  c.bodies.push_back(test::make_body(core::make_rectangle(0, 0, L, 1, nx, ny, CellType::quad9),
                                     MaterialModel::linear, E, nu));
  c.dirichlet.push_back(test::clamp("xmin", {0, 1}));
  NeumannConfig load;
  load.boundary = {0, "xmax", true};
  load.traction = VectorFunction::constant({0, -1e-4 * E, 0});
  c.neumann.push_back(load);
  StructureField f(std::move(c));
  return run(f, 1, 1.0, tip_monitor(L, 0.5));
}

// Timoshenko's tip deflection of a 3D cantilever of length L with a square section H x H under an
// end shear force P (nu = 0: no Poisson coupling between the section's directions, so the
// beam's E is the solid's): P L^3 / (3 E I) + P L / (k G A), I = H^4 / 12, A = H^2, k = 5/6.
inline double timoshenko_tip_3d(double L, double H, double E, double P) {
  const double G = E / 2;
  return P * L * L * L / (3 * E * H * H * H * H / 12) + P * L / (5.0 / 6.0 * G * H * H);
}

// A linear 3D cantilever [0, L] x [0, 1] x [0, 1] (nu = 0), clamped at x = 0, a shear traction
// on x = L with resultant P = 1e-4 E, nx x ny x nz cells of `type`; `distortion` moves the
// interior vertices by up to that fraction of the smallest cell size (seeded): the deflection at
// the centre of the loaded end.
inline Outcome slender_cantilever_3d(double L, std::array<int, 3> n, CellType type,
                                     double distortion = 0, double E = 1e5) {
  StructureConfig c = test::base_config(3);
  c.newton.abs_residual = 0;
  c.newton.rel_residual = 1e-10;
  core::Mesh mesh = core::make_box({0, 0, 0}, {L, 1, 1}, n, type);
  if (distortion > 0) {
    const double h = std::min({L / n[0], 1.0 / n[1], 1.0 / n[2]});
    test::distort_interior_vertices(mesh, h, distortion, 11);
  }
  c.bodies.push_back(test::make_body(std::move(mesh), MaterialModel::linear, E, 0.0));
  c.dirichlet.push_back(test::clamp("xmin", {0, 1, 2}));
  NeumannConfig load;
  load.boundary = {0, "xmax", true};
  load.traction = VectorFunction::constant({0, -1e-4 * E, 0});
  c.neumann.push_back(load);
  StructureField f(std::move(c));
  MonitorConfig m = tip_monitor(L, 0.5);
  m.point = std::array<double, 3>{L, 0.5, 0.5};
  return run(f, 1, 1.0, m);
}

// The P-wave transit time of one cell of the dynamic cantilever below: h / c, h = 0.5,
// c = sqrt((lambda + 2 mu) / rho).
inline double cell_transit_time(double E = 1e4, double nu = 0.3, double rho = 1.0) {
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  return 0.5 / std::sqrt((lambda + 2 * mu) / rho);
}

// The cantilever of configs/cantilever-dynamics.yaml (10 x 1, quad9 20 x 2, St. Venant-Kirchhoff,
// E = 1e4, rho = 1, end traction -1 from t = 0), 3 steps of dt = fraction * h/c: the tip
// deflection divided by 1/2 a0 t^2 (1 while the load has not yet spread beyond the loaded cells).
inline Outcome sudden_load(double fraction) {
  StructureConfig c = test::base_config(2);
  c.dynamic = true;
  c.integrator.rho_inf = 0.9;
  c.newton.abs_residual = 0;
  c.newton.rel_residual = 1e-10;
  c.bodies.push_back(test::make_body(core::make_rectangle(0, 0, 10, 1, 20, 2, CellType::quad9),
                                     MaterialModel::stvk, 1e4, 0.3, 1.0));
  c.dirichlet.push_back(test::clamp("xmin", {0, 1}));
  NeumannConfig load;
  load.boundary = {0, "xmax", true};
  load.traction = VectorFunction::constant({0, -1.0, 0});
  c.neumann.push_back(load);
  StructureField f(std::move(c));
  const double a0 = f.monitor_value(tip_monitor(10, 0.5, MonitorQuantity::acceleration));
  const double dt = fraction * cell_transit_time();
  Outcome o = run(f, 3, 3 * dt, tip_monitor(10, 0.5));
  if (o.converged) o.value /= 0.5 * a0 * (3 * dt) * (3 * dt);
  return o;
}

}  // namespace fsci::structure::extremes
