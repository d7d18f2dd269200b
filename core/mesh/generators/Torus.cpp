// The structure of the paper's 3D example (Mayer, Gerstenberger & Wall, section 6.2): an elastic
// torus, here with major radius R about the z-axis (the major circle lies in the x-y plane
// through the centre) before the rotation is applied.
//
// The tube cross-section is an O-grid, so no cell touches a singular axis: a central square
// block [-s, s]^2 (q x q cells, q = cells_around_tube / 4) and four curved blocks (q cells along,
// cells_radial across), each ruled between a side of the square and a quarter of the tube
// circle (uniform in angle, so quadratic nodes lie on the exact circle). In the section plane the
// coordinates are (z, rho), rho the offset from the major circle; every block is swept around the
// major circle, point (z, rho) at angle phi going to ((R + rho) cos phi, (R + rho) sin phi, z).
// The sweep is cut into three sectors so that no single patch closes on itself; merging glues
// them.
//
// Parameter directions are chosen so that every shared block edge is traversed in the same
// direction by both blocks (core: u ~ +z, v ~ +rho; top/left: u along, v outward; right/bottom:
// u outward, v along). The structured generator splits each hex into six tetrahedra around its
// parameter diagonal, so this choice makes the face diagonals of tet4/tet10 agree across blocks.
// Face set "surface" (outward), block "torus"; the rotation (Rodrigues) is about the axis through
// the centre.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/mesh/generators/Shapes.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {

namespace {

using Point2 = std::array<double, 2>;

struct SectionBlock {
  int nu = 1, nv = 1;
  int surface_side = -1;                      // index into xmin, xmax, ymin, ymax; -1 = none
  std::function<Point2(double, double)> map;  // (u, v) -> (z, rho)
};

Point2 lerp(const Point2& a, const Point2& b, double s) {
  return {(1 - s) * a[0] + s * b[0], (1 - s) * a[1] + s * b[1]};
}

std::vector<SectionBlock> section_blocks(double r, double s, int q, int m) {
  const double pi = std::numbers::pi;
  auto circle = [r](double th) { return Point2{r * std::cos(th), r * std::sin(th)}; };
  std::vector<SectionBlock> b(5);
  b[0] = {q, q, -1, [s](double u, double v) { return Point2{-s + 2 * s * u, -s + 2 * s * v}; }};
  // Top: u along +z, v outward.
  b[1] = {q, m, 3, [=](double u, double v) {
            return lerp({-s + 2 * s * u, s}, circle(0.75 * pi - 0.5 * pi * u), v);
          }};
  // Right: u outward, v along +rho.
  b[2] = {m, q, 1, [=](double u, double v) {
            return lerp({s, -s + 2 * s * v}, circle(-0.25 * pi + 0.5 * pi * v), u);
          }};
  // Bottom: u outward, v along +z.
  b[3] = {m, q, 1, [=](double u, double v) {
            return lerp({-s + 2 * s * v, -s}, circle(-0.75 * pi + 0.5 * pi * v), u);
          }};
  // Left: u along +rho, v outward.
  b[4] = {q, m, 3, [=](double u, double v) {
            return lerp({-s, -s + 2 * s * u}, circle(1.25 * pi - 0.5 * pi * u), v);
          }};
  return b;
}

void validate(const TorusParams& p) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("make_torus: " + what); };
  const CellType t = p.type;
  if (t != CellType::hex8 && t != CellType::hex20 && t != CellType::hex27 && t != CellType::tet4 &&
      t != CellType::tet10)
    fail("needs hex8, hex20, hex27, tet4 or tet10, got " + std::string(cell_name(t)));
  if (!(p.minor_radius > 0) || !(p.minor_radius < p.major_radius))
    fail("radii must satisfy 0 < minor_radius < major_radius");
  if (p.cells_around < 3) fail("cells_around must be >= 3");
  if (p.cells_around_tube < 4 || p.cells_around_tube % 4 != 0)
    fail("cells_around_tube must be a positive multiple of 4");
  if (p.cells_radial < 1) fail("cells_radial must be >= 1");
  const auto& k = p.rotation_axis;
  if (p.rotation_angle != 0.0 && !(k[0] * k[0] + k[1] * k[1] + k[2] * k[2] > 0))
    fail("rotation_axis must be non-zero");
}

}  // namespace

Mesh make_torus(const TorusParams& p) {
  validate(p);
  const double R = p.major_radius, r = p.minor_radius;
  const int q = p.cells_around_tube / 4, m = p.cells_radial;
  // Core half-width: make the core cells about as large as the radial cells of the ring.
  const double s = r * std::clamp(static_cast<double>(q) / (q + 2 * m), 0.35, 0.6);
  const auto blocks = section_blocks(r, s, q, m);

  constexpr int kSectors = 3;
  const int na = p.cells_around;
  const double dphi = 2 * std::numbers::pi / na;
  std::vector<Mesh> parts;
  int first_cell = 0;
  for (int sec = 0; sec < kSectors; ++sec) {
    const int cells = na / kSectors + (sec < na % kSectors ? 1 : 0);
    const double phi0 = first_cell * dphi, phi1 = (first_cell + cells) * dphi;
    first_cell += cells;
    for (const SectionBlock& b : blocks) {
      StructuredParams sp;
      sp.n = {b.nu, b.nv, cells};
      sp.type = p.type;
      sp.block_name = "torus";
      for (auto& name : sp.side_names) name = "_internal";
      if (b.surface_side >= 0) sp.side_names[b.surface_side] = "surface";
      const auto& section = b.map;
      parts.push_back(make_structured_3d(sp, [&](double u, double v, double w) {
        const Point2 zr = section(u, v);
        const double phi = phi0 + (phi1 - phi0) * w;
        return std::array<double, 3>{(R + zr[1]) * std::cos(phi), (R + zr[1]) * std::sin(phi),
                                     zr[0]};
      }));
    }
  }
  Mesh mesh = merge_meshes(parts, 1e-9 * (R + r));
  mesh.face_sets.erase("_internal");

  // Rodrigues: x' = x cos a + (k x x) sin a + k (k . x)(1 - cos a), about the centre.
  std::array<double, 3> k = p.rotation_axis;
  const double len = std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
  if (len > 0)
    for (double& c : k) c /= len;
  const double ca = std::cos(p.rotation_angle), sa = std::sin(p.rotation_angle);
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    double* x = mesh.node(i);
    const double kx = k[0] * x[0] + k[1] * x[1] + k[2] * x[2];
    const std::array<double, 3> cr = {k[1] * x[2] - k[2] * x[1], k[2] * x[0] - k[0] * x[2],
                                      k[0] * x[1] - k[1] * x[0]};
    for (int d = 0; d < 3; ++d) x[d] = p.center[d] + x[d] * ca + cr[d] * sa + k[d] * kx * (1 - ca);
  }
  return mesh;
}

}  // namespace fsci::core
