// Turek-Hron FSI geometry (TurekHron.hpp). Layout, with w = 0.1 the half-width of the square
// about the cylinder centre C = (0.2, 0.2), flag y in [0.19, 0.21], tip x = 0.6:
//
//   columns x: [0, 0.1] | [0.1, 0.3] (square) | [0.3, 0.6] (flag) | [0.6, 2.5] (wake)
//   rows    y: [0, 0.1] | [0.1, 0.19] | [0.19, 0.21] (flag) | [0.21, 0.3] | [0.3, 0.41]
//
// Inside the square an O-grid of patches between the circle and the square's sides with
// straight radial lines graded towards the circle (as the DFG channel): the top, left and
// bottom quarters (angles 45-135, 135-225, 225-315 degrees), and on the right two patches
// between the flag and the square's corners (angles theta_f-45 and -45..-theta_f, with
// sin(theta_f) = 0.01 / 0.05): their radial line at theta_f is the flag's top (bottom) edge
// itself, y = 0.21 (0.19), so the flag leaves the ring along a patch boundary. Outside the
// square, Cartesian patches; the wake column coarsens geometrically towards the outflow and has
// a thin row behind the tip as tall as the flag. Cell sizes: about h0 = 0.025 everywhere at level
// 0 except the ring (radially graded) and the wake.
//
// The flag mesh is two patches, [arc, 0.3] and [0.3, 0.6], with the fluid's distributions
// along its edges (the ring's radial grading on the first, uniform on the second) and as many
// cells through the thickness as the fluid's row behind the tip: the interface nodes coincide.
#include "core/mesh/generators/TurekHron.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {

namespace {

using Point = std::array<double, 2>;

constexpr double kL = 2.5, kH = 0.41, kCx = 0.2, kCy = 0.2, kR = 0.05;
constexpr double kFlagBottom = 0.19, kFlagTop = 0.21, kTip = 0.6;
constexpr double kW = 0.1;     // half-width of the square about the cylinder
constexpr double kH0 = 0.025;  // level-0 cell size

struct Layout {
  int q;       // cells along each full quarter of the ring (and the square's side)
  int mr;      // radial cells of the ring
  int qf;      // cells of the ring's right patches along the angle (square side beside the flag)
  int nt;      // cells through the flag thickness (the row behind the tip)
  int n_up;    // x-cells of the upstream column
  int n_lo;    // y-cells of the bottom row
  int n_hi;    // y-cells of the top row
  int n_flag;  // x-cells of the flag column beyond the square
  int n_wake;  // x-cells of the wake column
  double g_wake;
  double radial_grading;
  double theta_f;  // angle of the flag's corners on the circle
  double x_root;   // x of the flag's corners on the circle
};

Layout layout(const TurekHronParams& p) {
  if (cell_dim(p.type) != 2 || cell_shape(p.type) != Shape::quadrilateral ||
      p.type == CellType::quad8)
    throw std::invalid_argument("Turek-Hron meshes: element must be quad4 or quad9 (got " +
                                std::string(cell_name(p.type)) + ")");
  if (p.level < 0 || p.level > 6) throw std::invalid_argument("Turek-Hron meshes: level in [0, 6]");
  if (!(p.radial_grading > 0) || !(p.outflow_coarsening >= 1))
    throw std::invalid_argument(
        "Turek-Hron meshes: radial_grading must be > 0 and outflow_coarsening >= 1");
  const int f = 1 << p.level;
  auto count = [&](double len) {
    return f * std::max(1, static_cast<int>(std::floor(len / kH0 + 0.5)));
  };
  Layout l;
  l.q = 8 * f;
  l.mr = 4 * f;
  l.qf = count(kW - (kFlagTop - kCy));
  l.nt = 2 * f;
  l.n_up = count(kCx - kW);
  l.n_lo = count(kCy - kW);
  l.n_hi = count(kH - (kCy + kW));
  l.n_flag = count(kTip - (kCx + kW));
  const double d = kL - kTip;
  l.g_wake = std::max(1.0, std::min(p.outflow_coarsening, d / kH0));
  const double n_exact = l.g_wake > 1.0 ? d * std::log(l.g_wake) / (kH0 * (l.g_wake - 1)) : d / kH0;
  l.n_wake = f * std::max(1, static_cast<int>(std::lround(n_exact)));
  l.radial_grading = p.radial_grading;
  l.theta_f = std::asin((kFlagTop - kCy) / kR);
  l.x_root = kCx + std::sqrt(kR * kR - (kFlagTop - kCy) * (kFlagTop - kCy));
  return l;
}

// The flag's y at thickness parameter v in [0, 1]: uniform in the angle of its root arc, so
// the root's quadratic faces follow the circle like the ring's (sin(theta_f) = 0.01 / 0.05).
double thickness_y(const Layout& l, double v) {
  return kCy + kR * std::sin(-l.theta_f + 2 * l.theta_f * v);
}

StructuredParams patch(int nx, int ny, double gx, double gy, CellType t, const std::string& block,
                       std::array<std::string, 4> names) {
  StructuredParams sp;
  sp.n = {nx, ny, 1};
  sp.grading = {gx, gy, 1.0};
  sp.type = t;
  sp.block_name = block;
  for (int i = 0; i < 4; ++i) sp.side_names[i] = names[i].empty() ? "_internal" : names[i];
  sp.side_names[4] = sp.side_names[5] = "_internal";
  return sp;
}

// A named face set that unites others (the same face type).
void unite(Mesh& m, const std::string& name, std::initializer_list<const char*> parts) {
  CellBlock u;
  u.name = name;
  for (const char* p : parts) {
    const CellBlock& fs = m.face_sets.at(p);
    u.type = fs.type;
    u.connectivity.insert(u.connectivity.end(), fs.connectivity.begin(), fs.connectivity.end());
    if (fs.has_parents()) {
      u.parent_block.insert(u.parent_block.end(), fs.parent_block.begin(), fs.parent_block.end());
      u.parent_cell.insert(u.parent_cell.end(), fs.parent_cell.begin(), fs.parent_cell.end());
      u.parent_face.insert(u.parent_face.end(), fs.parent_face.begin(), fs.parent_face.end());
    }
  }
  m.face_sets[name] = std::move(u);
}

}  // namespace

Mesh make_turek_hron_channel(const TurekHronParams& p) {
  const Layout l = layout(p);
  const double pi = std::numbers::pi;
  const double x0 = 0, x1 = kCx - kW, x2 = kCx + kW, x3 = kTip, x4 = kL;
  const double y0 = 0, y1 = kCy - kW, y2 = kFlagBottom, y3 = kFlagTop, y4 = kCy + kW, y5 = kH;
  std::vector<Mesh> parts;
  auto rect = [&](double xa, double xb, double ya, double yb, int nx, int ny, double gx,
                  std::array<std::string, 4> names) {
    parts.push_back(
        make_structured_2d(patch(nx, ny, gx, 1.0, p.type, "fluid", names), [=](double u, double v) {
          return Point{xa + (xb - xa) * u, ya + (yb - ya) * v};
        }));
  };
  const std::string in = "inflow", out = "outflow", wall = "walls", flag = "flag";
  // Upstream column: below the square, beside it, above it.
  rect(x0, x1, y0, y1, l.n_up, l.n_lo, 1.0, {in, "", wall, ""});
  rect(x0, x1, y1, y4, l.n_up, l.q, 1.0, {in, "", "", ""});
  rect(x0, x1, y4, y5, l.n_up, l.n_hi, 1.0, {in, "", "", wall});
  // Square column: below and above the ring.
  rect(x1, x2, y0, y1, l.q, l.n_lo, 1.0, {"", "", wall, ""});
  rect(x1, x2, y4, y5, l.q, l.n_hi, 1.0, {"", "", "", wall});
  // Flag column: four rows (the flag itself is the structure).
  rect(x2, x3, y0, y1, l.n_flag, l.n_lo, 1.0, {"", "", wall, ""});
  rect(x2, x3, y1, y2, l.n_flag, l.qf, 1.0, {"", "", "", flag});
  rect(x2, x3, y3, y4, l.n_flag, l.qf, 1.0, {"", "", flag, ""});
  rect(x2, x3, y4, y5, l.n_flag, l.n_hi, 1.0, {"", "", "", wall});
  // Wake column: five rows, the middle one behind the tip.
  rect(x3, x4, y0, y1, l.n_wake, l.n_lo, l.g_wake, {"", out, wall, ""});
  rect(x3, x4, y1, y2, l.n_wake, l.qf, l.g_wake, {"", out, "", ""});
  // Behind the tip: the flag's distribution through its thickness (uniform in the angle of
  // the root arc, see make_turek_hron_flag), so the tip's nodes match.
  parts.push_back(
      make_structured_2d(patch(l.n_wake, l.nt, l.g_wake, 1.0, p.type, "fluid", {flag, out, "", ""}),
                         [=](double u, double v) {
                           return Point{x3 + (x4 - x3) * u, thickness_y(l, v)};
                         }));
  rect(x3, x4, y3, y4, l.n_wake, l.qf, l.g_wake, {"", out, "", ""});
  rect(x3, x4, y4, y5, l.n_wake, l.n_hi, l.g_wake, {"", out, "", wall});

  // The ring: u radial (0 on the circle), v counter-clockwise; circle point at angle th(v),
  // square point s(v); straight lines between them.
  auto ring = [&](int nv, double th0, double th1, Point s0, Point s1,
                  std::array<std::string, 4> names) {
    parts.push_back(make_structured_2d(
        patch(l.mr, nv, l.radial_grading, 1.0, p.type, "fluid", names), [=](double u, double v) {
          const double th = th0 + (th1 - th0) * v;
          const Point c = {kCx + kR * std::cos(th), kCy + kR * std::sin(th)};
          const Point s = {s0[0] + (s1[0] - s0[0]) * v, s0[1] + (s1[1] - s0[1]) * v};
          return Point{(1 - u) * c[0] + u * s[0], (1 - u) * c[1] + u * s[1]};
        }));
  };
  const double q4 = 0.25 * pi;
  ring(l.q, q4, 3 * q4, {x2, y4}, {x1, y4}, {"cylinder", "", "", ""});
  ring(l.q, 3 * q4, 5 * q4, {x1, y4}, {x1, y1}, {"cylinder", "", "", ""});
  ring(l.q, 5 * q4, 7 * q4, {x1, y1}, {x2, y1}, {"cylinder", "", "", ""});
  // Right patches: between the flag's bottom corner and the lower-right corner, and between
  // the top corner and the upper-right corner (the radial line at theta_f is the flag edge).
  ring(l.qf, -q4, -l.theta_f, {x2, y1}, {x2, y2}, {"cylinder", "", "", flag});
  ring(l.qf, l.theta_f, q4, {x2, y3}, {x2, y4}, {"cylinder", "", flag, ""});

  Mesh mesh = merge_meshes(parts, 1e-9 * kH);
  mesh.face_sets.erase("_internal");
  unite(mesh, "obstacle", {"cylinder", "flag"});
  return mesh;
}

Mesh make_turek_hron_flag(const TurekHronParams& p) {
  const Layout l = layout(p);
  std::vector<Mesh> parts;
  // [arc, 0.3]: x from the arc to the square's side with the ring's radial grading; through the
  // thickness uniform in the root arc's angle.
  parts.push_back(make_structured_2d(
      patch(l.mr, l.nt, l.radial_grading, 1.0, p.type, "flag", {"root", "", "wet", "wet"}),
      [=](double u, double v) {
        const double th = -l.theta_f + 2 * l.theta_f * v, xr = kCx + kR * std::cos(th);
        return Point{xr + (kCx + kW - xr) * u, kCy + kR * std::sin(th)};
      }));
  parts.push_back(
      make_structured_2d(patch(l.n_flag, l.nt, 1.0, 1.0, p.type, "flag", {"", "tip", "wet", "wet"}),
                         [=](double u, double v) {
                           return Point{kCx + kW + (kTip - kCx - kW) * u, thickness_y(l, v)};
                         }));
  Mesh mesh = merge_meshes(parts, 1e-9 * kH);
  mesh.face_sets.erase("_internal");
  unite(mesh, "wet", {"wet", "tip"});
  return mesh;
}

}  // namespace fsci::core
