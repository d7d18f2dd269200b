// Round bodies for the contact scenes (see ContactBodies.hpp). Patches (2D, about the centre,
// core half side s = core * R, region x >= 0, y <= 0):
//   core    (u, t) -> (s u, -s (1 - t))
//   bottom  (u, v) -> (1 - v) S(q) + v q,  q = (s u, -s)           (v = 0 on the arc)
//   side    (w, t) -> (1 - w) q + w S(q),  q = (s, -s (1 - t))     (w = 1 on the arc)
// with S(q) = R q / |q|. The gradings mirror across shared sides (bottom v and side w), so the
// glued nodes coincide. The 3D octant adds the third direction the same way (bottom patch below
// z = -s, side patches beyond x = s and y = s). The generator mirrors any cell the map turns
// inside out, so all cells are positively oriented and face sets outward.
#include "core/mesh/generators/ContactBodies.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {

namespace {

void validate(const RoundBodyParams& p, int dim, const char* who) {
  auto fail = [&](const std::string& w) {
    throw std::invalid_argument(std::string(who) + ": " + w);
  };
  if (cell_dim(p.type) != dim) fail("needs a " + std::to_string(dim) + "D cell type");
  // The patches' parameter directions differ, so the tetrahedral (Kuhn) splits of two glued
  // patches would not conform: 3D bodies are hexahedral.
  if (dim == 3 && cell_shape(p.type) != Shape::hexahedron) fail("needs hexahedral cells");
  if (!(p.radius > 0)) fail("radius must be > 0");
  if (p.cells < 1) fail("cells must be >= 1");
  if (!(p.grading >= 1.0)) fail("grading must be >= 1");
  if (!(p.core > 0 && p.core < 1)) fail("core must lie in (0, 1)");
  if (!(p.pole_zone >= 0 && p.pole_zone < 1)) fail("pole_zone must lie in [0, 1)");
  if (p.pole_zone > 0 && !(p.growth > 1)) fail("growth must be > 1");
}

// Breakpoints in [0, 1] of the three direction classes that glued patch sides share: `along`
// the surface (fine at 0, the lowest point), `depth` from the surface inwards (fine at 0, the
// surface), and `up` (the core's and side patches' direction towards the top).
struct Spacing {
  std::vector<double> along, depth, up;
};

// Cells h0 r, h0 r^2, ..., h0 r^k filling `length`: k the fewest cells for which r <= growth
// can fill it, r then solved (bisection) so that they end exactly at `length`.
std::vector<double> growing_cells(double h0, double length, double growth) {
  auto total = [&](double r, int k) {
    double sum = 0, h = h0;
    for (int i = 0; i < k; ++i) sum += (h *= r);
    return sum;
  };
  int k = 1;
  while (total(growth, k) < length) ++k;
  double lo = 0.0, hi = growth;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (total(mid, k) < length ? lo : hi) = mid;
  }
  std::vector<double> cells(k);
  double h = h0;
  for (double& c : cells) c = (h *= 0.5 * (lo + hi));
  return cells;
}

std::vector<double> breakpoints_of(const std::vector<double>& cells) {
  std::vector<double> b(cells.size() + 1, 0.0);
  for (size_t i = 0; i < cells.size(); ++i) b[i + 1] = b[i] + cells[i];
  for (double& v : b) v /= b.back();
  b.back() = 1.0;
  return b;
}

std::vector<double> reversed(const std::vector<double>& b) {
  std::vector<double> r(b.size());
  for (size_t i = 0; i < b.size(); ++i) r[i] = 1.0 - b[b.size() - 1 - i];
  return r;
}

Spacing spacing_of(const RoundBodyParams& p) {
  const int n = p.cells;
  if (p.pole_zone <= 0)
    return {graded_breakpoints(n, p.grading), graded_breakpoints(n, p.grading),
            graded_breakpoints(n, 1.0)};
  // Along the surface the parameter is about arc length / R near the pole; through the depth
  // (the bottom patch, R - s thick at the pole) it is distance / (R - s); up is distance / s.
  const double z = p.pole_zone, h = z / n, g = p.growth;
  std::vector<double> along(n, h);
  for (double c : growing_cells(h, 1.0 - z, g)) along.push_back(c);
  const double depth0 = h / (1.0 - p.core);
  const std::vector<double> depth = growing_cells(depth0 / g, 1.0, g);
  const double deepest = depth.back() * (1.0 - p.core) / p.core;  // in units of `up`
  const int n_up = std::max(2, static_cast<int>(std::ceil(1.0 / deepest - 1e-9)));
  return {breakpoints_of(along), breakpoints_of(depth), graded_breakpoints(n_up, 1.0)};
}

// Piecewise-linear interpolation of the breakpoints b at the parameter u in [0, 1]: a patch
// meshed uniformly in u then has its nodes at b (mid-edge nodes halfway in the parameter).
double interpolate(const std::vector<double>& b, double u) {
  const int n = static_cast<int>(b.size()) - 1;
  const double s = std::clamp(u, 0.0, 1.0) * n;
  const int i = std::min(static_cast<int>(s), n - 1);
  return b[i] + (s - i) * (b[i + 1] - b[i]);
}

int cells_of(const std::vector<double>& b) {
  return static_cast<int>(b.size()) - 1;
}

// A structured patch whose directions follow the breakpoints b[0], b[1] (, b[2]).
Mesh patch_2d(StructuredParams sp, const std::vector<double>& b0, const std::vector<double>& b1,
              const Map2D& map) {
  sp.n = {cells_of(b0), cells_of(b1), 1};
  sp.grading = {1.0, 1.0, 1.0};
  return make_structured_2d(
      sp, [&](double u, double v) { return map(interpolate(b0, u), interpolate(b1, v)); });
}

Mesh patch_3d(StructuredParams sp, const std::vector<double>& b0, const std::vector<double>& b1,
              const std::vector<double>& b2, const Map3D& map) {
  sp.n = {cells_of(b0), cells_of(b1), cells_of(b2)};
  sp.grading = {1.0, 1.0, 1.0};
  return make_structured_3d(sp, [&](double u, double v, double w) {
    return map(interpolate(b0, u), interpolate(b1, v), interpolate(b2, w));
  });
}

std::array<double, 3> on_sphere(std::array<double, 3> q, double R) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  return {R * q[0] / n, R * q[1] / n, R * q[2] / n};
}

std::array<double, 3> blend(const std::array<double, 3>& a, const std::array<double, 3>& b,
                            double t) {
  return {(1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1], (1 - t) * a[2] + t * b[2]};
}

// The three patches of the lower quarter disk in the local plane (a, b) = (x, y) about the
// centre; `place` maps local 2D points to output coordinates.
struct QuarterDisk {
  double R, s;
  std::array<double, 3> core(double u, double t) const { return {s * u, -s * (1 - t), 0}; }
  std::array<double, 3> bottom(double u, double v) const {
    const std::array<double, 3> q = {s * u, -s, 0};
    return blend(on_sphere(q, R), q, v);
  }
  std::array<double, 3> side(double w, double t) const {
    const std::array<double, 3> q = {s, -s * (1 - t), 0};
    return blend(q, on_sphere(q, R), w);
  }
};

void erase_internal(Mesh& m) {
  for (auto it = m.face_sets.begin(); it != m.face_sets.end();)
    it = it->first.rfind("_", 0) == 0 ? m.face_sets.erase(it) : std::next(it);
}

Mesh quarter_disk(const RoundBodyParams& p, double mirror) {
  const QuarterDisk d{p.radius, p.core * p.radius};
  const double cx = p.center[0], cy = p.center[1];
  auto place = [&](const std::array<double, 3>& a) {
    return std::array<double, 2>{cx + mirror * a[0], cy + a[1]};
  };
  const Spacing sg = spacing_of(p);
  const std::vector<double> depth_out = reversed(sg.depth);  // fine at 1
  const std::string sym = mirror > 0 ? "symmetry" : "_symmetry_mirror";
  std::vector<Mesh> parts;
  StructuredParams sp;
  sp.type = p.type;
  sp.block_name = "body";
  // core: u (x, along), t (y, up)
  sp.side_names = {sym, "_c1", "_c2", "top", "", ""};
  parts.push_back(
      patch_2d(sp, sg.along, sg.up, [&](double u, double t) { return place(d.core(u, t)); }));
  // bottom: u (x, along), v (depth, v = 0 on the arc)
  sp.side_names = {sym, "_b1", "surface", "_c2", "", ""};
  parts.push_back(
      patch_2d(sp, sg.along, sg.depth, [&](double u, double v) { return place(d.bottom(u, v)); }));
  // side: w (depth, w = 1 on the arc), t (up)
  sp.side_names = {"_c1", "surface", "_b1", "top", "", ""};
  parts.push_back(
      patch_2d(sp, depth_out, sg.up, [&](double w, double t) { return place(d.side(w, t)); }));
  return merge_meshes(parts, 1e-9 * p.radius);
}

}  // namespace

Mesh make_disk_segment(const RoundBodyParams& p) {
  validate(p, 2, "make_disk_segment");
  Mesh m = quarter_disk(p, 1.0);
  if (p.half) m = merge_meshes({m, quarter_disk(p, -1.0)}, 1e-9 * p.radius);
  erase_internal(m);
  if (p.half) m.face_sets.erase("symmetry");
  return m;
}

Mesh make_half_cylinder(const RoundBodyParams& p, double length, int cells_length) {
  validate(p, 3, "make_half_cylinder");
  if (!(length > 0) || cells_length < 1)
    throw std::invalid_argument("make_half_cylinder: length and cells_length must be > 0");
  const QuarterDisk d{p.radius, p.core * p.radius};
  const Spacing sg = spacing_of(p);
  const std::vector<double> depth_out = reversed(sg.depth);
  const std::vector<double> along_y = graded_breakpoints(cells_length, 1.0);
  std::vector<Mesh> parts;
  for (double mirror : {1.0, -1.0}) {
    // Parameters (a, w, b): (a, b) the disk's (u|w, v|t), w along y; the map sends the disk's
    // (x, y) to (x, z).
    auto place = [&](const std::array<double, 3>& a, double w) {
      return std::array<double, 3>{p.center[0] + mirror * a[0], p.center[1] + length * (w - 0.5),
                                   p.center[2] + a[1]};
    };
    StructuredParams sp;
    sp.type = p.type;
    sp.block_name = "body";
    sp.side_names = {"_sym", "_c1", "ymin", "ymax", "_c2", "top"};
    parts.push_back(patch_3d(sp, sg.along, along_y, sg.up,
                             [&](double u, double w, double t) { return place(d.core(u, t), w); }));
    sp.side_names = {"_sym", "_b1", "ymin", "ymax", "surface", "_c2"};
    parts.push_back(patch_3d(sp, sg.along, along_y, sg.depth, [&](double u, double w, double v) {
      return place(d.bottom(u, v), w);
    }));
    sp.side_names = {"_c1", "surface", "ymin", "ymax", "_b1", "top"};
    parts.push_back(patch_3d(sp, depth_out, along_y, sg.up,
                             [&](double a, double w, double t) { return place(d.side(a, t), w); }));
  }
  Mesh m = merge_meshes(parts, 1e-9 * std::max(p.radius, length));
  erase_internal(m);
  return m;
}

Mesh make_sphere_octant(const RoundBodyParams& p) {
  validate(p, 3, "make_sphere_octant");
  const double R = p.radius, s = p.core * p.radius;
  const auto& c = p.center;
  auto place = [&](const std::array<double, 3>& a) {
    return std::array<double, 3>{c[0] + a[0], c[1] + a[1], c[2] + a[2]};
  };
  const Spacing sg = spacing_of(p);
  const std::vector<double> depth_out = reversed(sg.depth);
  std::vector<Mesh> parts;
  StructuredParams sp;
  sp.type = p.type;
  sp.block_name = "body";
  // core: (u, v, t) -> (s u, s v, -s (1 - t)): along, along, up
  sp.side_names = {"symmetry_x", "_cx", "symmetry_y", "_cy", "_cz", "top"};
  parts.push_back(patch_3d(sp, sg.along, sg.along, sg.up, [&](double u, double v, double t) {
    return place({s * u, s * v, -s * (1 - t)});
  }));
  // bottom: (u, v, w): q = (s u, s v, -s), w = 0 on the sphere: along, along, depth
  sp.side_names = {"symmetry_x", "_bx", "symmetry_y", "_by", "surface", "_cz"};
  parts.push_back(patch_3d(sp, sg.along, sg.along, sg.depth, [&](double u, double v, double w) {
    const std::array<double, 3> q = {s * u, s * v, -s};
    return place(blend(on_sphere(q, R), q, w));
  }));
  // side x: (w, v, t): q = (s, s v, -s (1 - t)), w = 1 on the sphere
  sp.side_names = {"_cx", "surface", "symmetry_y", "_xy", "_bx", "top"};
  parts.push_back(patch_3d(sp, depth_out, sg.along, sg.up, [&](double w, double v, double t) {
    const std::array<double, 3> q = {s, s * v, -s * (1 - t)};
    return place(blend(q, on_sphere(q, R), w));
  }));
  // side y: (u, w, t): q = (s u, s, -s (1 - t))
  sp.side_names = {"symmetry_x", "_xy", "_cy", "surface", "_by", "top"};
  parts.push_back(patch_3d(sp, sg.along, depth_out, sg.up, [&](double u, double w, double t) {
    const std::array<double, 3> q = {s * u, s, -s * (1 - t)};
    return place(blend(q, on_sphere(q, R), w));
  }));
  Mesh m = merge_meshes(parts, 1e-9 * R);
  erase_internal(m);
  return m;
}

long round_body_cells(const RoundBodyParams& p, bool octant) {
  const Spacing sg = spacing_of(p);
  const long a = cells_of(sg.along), d = cells_of(sg.depth), u = cells_of(sg.up);
  return octant ? a * a * u + a * a * d + 2 * d * a * u : a * u + a * d + d * u;
}

}  // namespace fsci::core
