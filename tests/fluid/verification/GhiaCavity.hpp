#pragma once
// The lid-driven cavity at Re = 1000 against Ghia, Ghia & Shin 1982 (J. Comput. Phys. 48,
// 387-411, tables I and II, Re = 1000 column; 129 x 129 grid, five decimals), shared by
// test_extremes.cpp and the extremes table (tests/app/extremes_long.cpp).
//
// configs/cavity-re100.yaml with nu = 1e-3. A stationary Newton solve from the Stokes solution
// at Re = 1000 is far outside Newton's region of convergence; the continuation a user runs is
// in the lid speed: `steps` stationary solves with the lid at u = t (t = 1/steps ... 1, so
// Re = 1000 t), each starting from the last.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../FluidTestUtil.hpp"
#include "core/mesh/PointLocator.hpp"

namespace fsci::fluid::extremes {

// Ghia et al. 1982, Re = 1000: u(0.5, y) (table I) and v(x, 0.5) (table II).
inline constexpr double kGhia1000Y[] = {1.0000, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516,
                                        0.7344, 0.6172, 0.5000, 0.4531, 0.2813, 0.1719,
                                        0.1016, 0.0703, 0.0625, 0.0547, 0.0000};
inline constexpr double kGhia1000U[] = {1.00000,  0.65928,  0.57492,  0.51117,  0.46604,  0.33304,
                                        0.18719,  0.05702,  -0.06080, -0.10648, -0.27805, -0.38289,
                                        -0.29730, -0.22220, -0.20196, -0.18109, 0.00000};
inline constexpr double kGhia1000X[] = {1.0000, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063,
                                        0.8594, 0.8047, 0.5000, 0.2344, 0.2266, 0.1563,
                                        0.0938, 0.0781, 0.0703, 0.0625, 0.0000};
inline constexpr double kGhia1000V[] = {0.00000,  -0.21388, -0.27669, -0.33714, -0.39188, -0.51550,
                                        -0.42665, -0.31966, 0.02526,  0.32235,  0.33075,  0.37095,
                                        0.32627,  0.30353,  0.29012,  0.27485,  0.00000};

struct CavityResult {
  bool converged = false;
  int iterations = 0;           // Newton iterations, summed over the continuation steps
  double max_deviation = 1e9;   // max |u - u_Ghia| over the 34 tabulated centreline values
  std::vector<double> samples;  // u(0.5, y_k) and v(x_k, 0.5) at Ghia's points
  std::string failure;
};

// Q2/Q1 on cells x cells, `steps` continuation steps in the lid speed (1: Re = 1000 at once).
inline CavityResult cavity_re1000(int cells, int steps) {
  const std::string c = std::to_string(cells);
  FluidField f(test::parse_scene(
      "configs/cavity-re100.yaml",
      {"fields.fluid.viscosity=1e-3", "fields.fluid.mesh.cells=[" + c + ", " + c + "]",
       "fields.fluid.dirichlet[0].velocity=[t, 0]"}));
  CavityResult r;
  core::InterfaceData in, out;
  const double dt = 1.0 / steps;
  for (int n = 1; n <= steps; ++n) {
    f.prepare_step(n * dt, dt);
    const auto rep = f.solve_step(in, out);
    r.iterations += rep.iterations;
    if (!rep.converged) {
      r.failure = rep.failure;
      return r;
    }
    f.commit_step();
  }
  r.converged = true;
  core::PointLocator loc(f.mesh(), 1e-8);
  const auto u = f.nodal_velocity();
  r.max_deviation = 0;
  for (int k = 0; k < 17; ++k) {
    const auto a = loc.evaluate_at({0.5, kGhia1000Y[k], 0}, u, 2);
    const auto b = loc.evaluate_at({kGhia1000X[k], 0.5, 0}, u, 2);
    if (!a || !b) {
      r.max_deviation = 1e9;
      return r;
    }
    r.samples.push_back((*a)[0]);
    r.samples.push_back((*b)[1]);
    r.max_deviation = std::max(
        {r.max_deviation, std::abs((*a)[0] - kGhia1000U[k]), std::abs((*b)[1] - kGhia1000V[k])});
  }
  return r;
}

}  // namespace fsci::fluid::extremes
