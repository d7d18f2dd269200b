#pragma once
// The Hertz runs shared by the default and the long tests: configs/hertz-2d.yaml (a quarter disk,
// plane strain) or configs/hertz-3d.yaml (a sphere octant) pushed onto a rigid plane by a
// prescribed displacement of its top, linear elastic E = 200, nu = 0.3, R = 1, with the mesh,
// grading, approach and material given here; the computed load, maximum pressure and contact
// half-width (radius) next to the Hertz values for that load (K.L. Johnson, Contact Mechanics,
// 1985, as listed in the project's Hertz reference):
//   2D:  a = sqrt(4 P R / (pi E*)),       p0 = sqrt(P E* / (pi R))
//   3D:  a = (3 F R / (4 E*))^(1/3),      p0 = 3 F / (2 pi a^2)
// with E* = E / (1 - nu^2) for an elastic body on a rigid plane. Measures of the half-width:
// `a` fits p^2 = p0^2 (1 - r^2 / a^2) to the nodal pressures above 0.2 p0 (least squares);
// `a_area` is the half-width of the active slave nodes' tributary length (2D, a = sum D_j) or
// the radius of their tributary area (3D, quarter circle: a = sqrt(4 sum D_j / pi));
// `a_moment` is sqrt(4 <x^2>) (2D) or sqrt(5/2 <r^2>) (3D), <.> the mean over the nodal contact
// forces z_j D_j at the reference positions: what a Hertz distribution of that force has.
//
// Configurations. The mortar integrals, and so the multipliers z_j, live on the current
// surface; the Hertz solution is small-strain theory, which does not tell the configurations
// apart. At these loads they differ by more than the mesh error: under the contact the surface
// shrinks in area by about (1 - 2 nu)(1 + nu) p / E (p0 / E = 5 %: 2.9 % at the pole), so z_j
// (force per current area) is that much above the force per reference area, and the current
// radius is smaller than the reference one. `p0`, `a` are measured on the current surface
// (z_j, current radii); `p0_ref`, `a_ref`, `a_moment` on the reference one (z_j times the
// nodal area ratio current / reference, reference radii): the quantities the theory predicts.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "ContactRun.hpp"

namespace fsci::test {

struct HertzResult {
  double load = 0;               // P per unit length (2D) or F (3D), of the whole body
  double p0 = 0, a = 0;          // computed, current configuration
  double p0_ref = 0, a_ref = 0;  // computed, reference configuration
  double a_area = 0;
  double a_moment = 0;  // from the second moment of the nodal forces, reference configuration
  double p0_hertz = 0, a_hertz = 0;
  int active = 0;
  int newton_iterations = 0;
  double error_p0() const { return std::abs(p0 - p0_hertz) / p0_hertz; }
  double error_a() const { return std::abs(a - a_hertz) / a_hertz; }
  double error_a_area() const { return std::abs(a_area - a_hertz) / a_hertz; }
  double error_p0_ref() const { return std::abs(p0_ref - p0_hertz) / p0_hertz; }
  double error_a_ref() const { return std::abs(a_ref - a_hertz) / a_hertz; }
  double error_a_moment() const { return std::abs(a_moment - a_hertz) / a_hertz; }
};

// int N_j dA of every surface node over its faces (line2: half the length; quad4: 2 x 2 Gauss
// points; tri3: a third of the area) at the coordinates `x` (current or reference).
inline std::vector<double> nodal_areas(const contact::ContactSurface& s,
                                       const Eigen::Matrix3Xd& x) {
  std::vector<double> A(s.num_nodes(), 0.0);
  for (int f = 0; f < s.num_faces(); ++f) {
    const auto n = s.face(f);
    if (s.type == core::CellType::line2) {
      const double l = (x.col(n[1]) - x.col(n[0])).norm();
      A[n[0]] += 0.5 * l, A[n[1]] += 0.5 * l;
    } else if (s.type == core::CellType::tri3) {
      const double t = 0.5 * (x.col(n[1]) - x.col(n[0])).cross(x.col(n[2]) - x.col(n[0])).norm();
      for (int a : n) A[a] += t / 3;
    } else if (s.type == core::CellType::quad4) {
      const double g = 1 / std::sqrt(3.0);
      for (double xi : {-g, g})
        for (double eta : {-g, g}) {
          const double N[4] = {(1 - xi) * (1 - eta) / 4, (1 + xi) * (1 - eta) / 4,
                               (1 + xi) * (1 + eta) / 4, (1 - xi) * (1 + eta) / 4};
          const double dxi[4] = {-(1 - eta) / 4, (1 - eta) / 4, (1 + eta) / 4, -(1 + eta) / 4};
          const double deta[4] = {-(1 - xi) / 4, -(1 + xi) / 4, (1 + xi) / 4, (1 - xi) / 4};
          Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
          for (int k = 0; k < 4; ++k) a += dxi[k] * x.col(n[k]), b += deta[k] * x.col(n[k]);
          const double J = a.cross(b).norm();
          for (int k = 0; k < 4; ++k) A[n[k]] += N[k] * J;
        }
    } else {
      ADD_FAILURE() << "nodal_areas: unsupported face type";
    }
  }
  return A;
}

inline HertzResult run_hertz(int dim, int cells, double grading, double approach,
                             const std::string& model = "linear",
                             const std::vector<std::string>& mesh_keys = {}) {
  constexpr double E = 200, nu = 0.3, R = 1.0;
  const std::string body = "fields.structure.bodies[0].";
  const std::string top =
      dim == 2 ? "fields.structure.dirichlet[1]" : "fields.structure.dirichlet[2]";
  std::vector<std::string> overrides = {
      body + "mesh.cells=" + std::to_string(cells),
      body + "mesh.grading=" + std::to_string(grading),
      body + "material.model=" + model,
      top + ".value=" + std::to_string(-approach) + "*t",
  };
  for (const std::string& k : mesh_keys) overrides.push_back(body + "mesh." + k);
  ContactRun run(core::Config::load(
      std::string(FSCI_SOURCE_DIR) + "/configs/hertz-" + std::to_string(dim) + "d.yaml",
      overrides));
  HertzResult r;
  if (!run.run()) return r;
  r.newton_iterations = run.newton.back().iterations;
  const contact::ContactPair& cp = run.pair();
  r.load = (dim == 2 ? 2.0 : 4.0) * run.contact->contact_force().norm();
  const contact::ContactSurface& sl = cp.slave;
  // Nodal pressures and radii in the current configuration (the multipliers z_j as they are,
  // force per current area) or in the reference one (force per reference area at the reference
  // position), the configuration of the small-strain theory.
  const std::vector<double> area_x = nodal_areas(sl, sl.x), area_X = nodal_areas(sl, sl.X);
  auto measure = [&](bool reference, double& p0, double& a) {
    std::vector<double> p(sl.num_nodes());
    p0 = 0;
    for (int j = 0; j < sl.num_nodes(); ++j) {
      p[j] = reference && area_X[j] > 0 ? cp.z[j] * area_x[j] / area_X[j] : cp.z[j];
      p0 = std::max(p0, p[j]);
    }
    double s1 = 0, sx = 0, sxx = 0, sy = 0, sxy = 0;
    for (int j = 0; j < sl.num_nodes(); ++j) {
      if (p[j] <= 0.2 * p0) continue;
      double r2 = 0;
      for (int i = 0; i < dim - 1; ++i) {
        const double xi = reference ? sl.X(i, j) : sl.x(i, j);
        r2 += xi * xi;
      }
      const double y = p[j] * p[j];
      s1 += 1, sx += r2, sxx += r2 * r2, sy += y, sxy += r2 * y;
    }
    const double B = -(s1 * sxy - sx * sy) / (s1 * sxx - sx * sx);
    const double A = (sy + B * sx) / s1;
    a = std::sqrt(A / B);
  };
  measure(false, r.p0, r.a);
  measure(true, r.p0_ref, r.a_ref);
  // The second moment of the nodal contact forces f_j = z_j D_j about the axis, at the
  // reference positions: for p = p0 sqrt(1 - r^2/a^2) it is a^2 / 4 (2D, int x^2 p dx / int p dx)
  // or 2 a^2 / 5 (3D, int r^2 p dA / int p dA).
  double f = 0, fr2 = 0;
  for (int j = 0; j < sl.num_nodes(); ++j) {
    double r2 = 0;
    for (int i = 0; i < dim - 1; ++i) r2 += sl.X(i, j) * sl.X(i, j);
    f += cp.z[j] * cp.data.D[j];
    fr2 += cp.z[j] * cp.data.D[j] * r2;
  }
  r.a_moment = std::sqrt((dim == 2 ? 4.0 : 2.5) * fr2 / f);
  double area = 0;
  for (int j = 0; j < sl.num_nodes(); ++j)
    if (cp.active[j]) {
      area += cp.full_D[j];
      ++r.active;
    }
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
      "%+.2f %%), a_area = %.5f (%+.2f %%), %d active, %d Newton iterations\n"
      "    reference configuration: p0 = %.4f (%+.2f %%), a = %.5f (%+.2f %%), a_moment = %.5f "
      "(%+.2f %%)\n",
      what, cells, r.load, r.p0, r.p0_hertz, 100 * (r.p0 / r.p0_hertz - 1), r.a, r.a_hertz,
      100 * (r.a / r.a_hertz - 1), r.a_area, 100 * (r.a_area / r.a_hertz - 1), r.active,
      r.newton_iterations, r.p0_ref, 100 * (r.p0_ref / r.p0_hertz - 1), r.a_ref,
      100 * (r.a_ref / r.a_hertz - 1), r.a_moment, 100 * (r.a_moment / r.a_hertz - 1));
}

}  // namespace fsci::test
