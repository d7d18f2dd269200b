#pragma once
// The Hertz runs shared by the default and the long tests: configs/hertz-2d.yaml (a quarter disk,
// plane strain) or configs/hertz-3d.yaml (a sphere octant) pushed onto a rigid plane by a
// prescribed displacement of its top, linear elastic E = 200, nu = 0.3, R = 1, with the mesh,
// grading, approach and material given here; the computed load, maximum pressure and contact
// half-width (radius) next to the Hertz values for that load (K.L. Johnson, Contact Mechanics,
// 1985, as listed in the project's Hertz reference):
//   2D:  a = sqrt(4 P R / (pi E*)),       p0 = sqrt(P E* / (pi R))
//   3D:  a = (3 F R / (4 E*))^(1/3),      p0 = 3 F / (2 pi a^2)
// with E* = E / (1 - nu^2) for an elastic body on a rigid plane. Two measures of the half-width:
// `a` fits p^2 = p0^2 (1 - r^2 / a^2) to the nodal pressures above 0.2 p0 (least squares);
// `a_area` is the half-width of the active slave nodes' tributary length (2D, a = sum D_j) or
// the radius of their tributary area (3D, quarter circle: a = sqrt(4 sum D_j / pi)).
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "ContactRun.hpp"

namespace fsci::test {

struct HertzResult {
  double load = 0;       // P per unit length (2D) or F (3D), of the whole body
  double p0 = 0, a = 0;  // computed
  double a_area = 0;
  double p0_hertz = 0, a_hertz = 0;
  int active = 0;
  int newton_iterations = 0;
  double error_p0() const { return std::abs(p0 - p0_hertz) / p0_hertz; }
  double error_a() const { return std::abs(a - a_hertz) / a_hertz; }
  double error_a_area() const { return std::abs(a_area - a_hertz) / a_hertz; }
};

inline HertzResult run_hertz(int dim, int cells, double grading, double approach,
                             const std::string& model = "linear") {
  constexpr double E = 200, nu = 0.3, R = 1.0;
  const std::string body = "fields.structure.bodies[0].";
  const std::string top =
      dim == 2 ? "fields.structure.dirichlet[1]" : "fields.structure.dirichlet[2]";
  const std::vector<std::string> overrides = {
      body + "mesh.cells=" + std::to_string(cells),
      body + "mesh.grading=" + std::to_string(grading),
      body + "material.model=" + model,
      top + ".value=" + std::to_string(-approach) + "*t",
  };
  ContactRun run(core::Config::load(
      std::string(FSCI_SOURCE_DIR) + "/configs/hertz-" + std::to_string(dim) + "d.yaml",
      overrides));
  HertzResult r;
  if (!run.run()) return r;
  r.newton_iterations = run.newton.back().iterations;
  const contact::ContactPair& cp = run.pair();
  r.load = (dim == 2 ? 2.0 : 4.0) * run.contact->contact_force().norm();
  for (double z : cp.z) r.p0 = std::max(r.p0, z);
  double s1 = 0, sx = 0, sxx = 0, sy = 0, sxy = 0, area = 0;
  for (int j = 0; j < cp.slave.num_nodes(); ++j) {
    if (cp.active[j]) {
      area += cp.full_D[j];
      ++r.active;
    }
    if (cp.z[j] <= 0.2 * r.p0) continue;
    double r2 = 0;
    for (int i = 0; i < dim - 1; ++i) r2 += cp.slave.x(i, j) * cp.slave.x(i, j);
    const double y = cp.z[j] * cp.z[j];
    s1 += 1, sx += r2, sxx += r2 * r2, sy += y, sxy += r2 * y;
  }
  const double B = -(s1 * sxy - sx * sy) / (s1 * sxx - sx * sx);
  const double A = (sy + B * sx) / s1;
  r.a = std::sqrt(A / B);
  const double Es = E / (1 - nu * nu), pi = std::numbers::pi;
  r.a_area = dim == 2 ? area : std::sqrt(4 * area / pi);
  if (dim == 2) {
    r.a_hertz = std::sqrt(4 * r.load * R / (pi * Es));
    r.p0_hertz = std::sqrt(r.load * Es / (pi * R));
  } else {
    r.a_hertz = std::cbrt(3 * r.load * R / (4 * Es));
    r.p0_hertz = 3 * r.load / (2 * pi * r.a_hertz * r.a_hertz);
  }
  return r;
}

inline void print_hertz(const char* what, int cells, const HertzResult& r) {
  std::printf(
      "%s cells %2d: load %.5f, p0 = %.4f (Hertz %.4f, %+.2f %%), a = %.5f (Hertz %.5f, "
      "%+.2f %%), a_area = %.5f (%+.2f %%), %d active, %d Newton iterations\n",
      what, cells, r.load, r.p0, r.p0_hertz, 100 * (r.p0 / r.p0_hertz - 1), r.a, r.a_hertz,
      100 * (r.a / r.a_hertz - 1), r.a_area, 100 * (r.a_area / r.a_hertz - 1), r.active,
      r.newton_iterations);
}

}  // namespace fsci::test
