// The DFG 2D flow-around-a-cylinder channel (Schäfer & Turek 1996): [0, L] x [0, H] with a
// cylinder of radius r at (cx, cy); defaults L = 2.2, H = 0.41, r = 0.05, (cx, cy) = (0.2, 0.2).
//
// Body-fitted, all-quadrilateral multi-block mesh (triangles by splitting each quadrilateral):
//  - an O-grid of four patches around the cylinder, between the exact circle (uniform in angle,
//    so quadratic nodes lie on the circle) and the square of half-width w = 2 r about the centre,
//    with straight radial lines graded geometrically towards the cylinder;
//  - eight Cartesian patches filling the 3 x 3 layout of columns [0, cx - w], [cx - w, cx + w],
//    [cx + w, L] and rows [0, cy - w], [cy - w, cy + w], [cy + w, H] (the middle one is the
//    O-grid). Cells upstream, above and below the square match its cell size h = 2 w / q; the
//    downstream column coarsens geometrically from h to 5 h at the outflow.
// Level 0: q = 10 cells per quarter of the cylinder (40 around), 6 radial cells, 1253 cells in
// all; every level doubles every count (grading ratios stay fixed, so every cell size halves).
// cells_per_quarter = q and radial_cells give meshes between and below the levels: every
// Cartesian count is its level-0 value times s = q / 10, rounded (s = 2^level: the levels).
// All straight edges are affine in the parameter, so only the cylinder is curved.
//
// Resulting quality: first radial layer 0.57 of the tangential size at mid-side, 1.05 on the
// diagonals (where the ring is 1.83 times wider); last layer 0.67 h. The square's perimeter is
// 8 w / (2 pi r) = 2.55 times the circle's, so sizes grow 2.55-fold in both directions across
// the ring; neighbouring cells differ in area by at most ~1.6 (at the ring's outer side).
// Aspect ratios stay below 5.5 (the coarsest downstream cells, 5 h x 0.92 h).
// The layout was chosen by the DFG 2D-1 Taylor-Hood Q2/Q1 test of tests/fluid/verification:
// c_d relative errors 1.5e-5, 4.6e-6, 3.8e-7 at levels 0, 1, 2 (11k, 44k, 175k DOFs), converging
// monotonically; the drag depends on the wall-normal resolution (thinner first layers help the
// drag but, on anisotropic cells, hurt the pressure difference dp) and not on the downstream
// coarsening (3.6, 5 and 6 give the same c_d to 1e-7; 6 slowed Newton at level 2).
// Face sets: "inflow" (x = 0), "outflow" (x = L), "walls" (y = 0 and y = H), "cylinder";
// normals point out of the fluid. Block "fluid".
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/mesh/generators/Shapes.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {

namespace {

using Point = std::array<double, 2>;

// Level-0 layout constants (see the header comment).
constexpr int kCellsPerQuarter = 10;
constexpr int kRadialCells = 6;

void validate(const DfgChannelParams& p) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("make_dfg_channel: " + what);
  };
  if (cell_dim(p.type) != 2) fail("needs a 2D cell type, got " + std::string(cell_name(p.type)));
  if (p.level < 0 || p.level > 12) fail("level must be in [0, 12]");
  if (p.cells_per_quarter < 0 || p.cells_per_quarter > 40960)
    fail("cells_per_quarter must be in [1, 40960] (0: from the level)");
  if (p.radial_cells < 0 || p.radial_cells > 24576)
    fail("radial_cells must be in [1, 24576] (0: from the level)");
  if (!(p.radial_grading > 0) || !(p.outflow_coarsening >= 1))
    fail("radial_grading must be > 0 and outflow_coarsening >= 1");
  if (!(p.length > 0) || !(p.height > 0) || !(p.cylinder_radius > 0))
    fail("length, height and cylinder_radius must be > 0");
  const double cx = p.cylinder_center[0], cy = p.cylinder_center[1], r = p.cylinder_radius;
  if (!(cx - r > 0) || !(cy - r > 0) || !(cy + r < p.height) || !(cx + r < p.length))
    fail("the cylinder must lie strictly inside the channel");
}

}  // namespace

Mesh make_dfg_channel(const DfgChannelParams& p) {
  validate(p);
  const double L = p.length, H = p.height, r = p.cylinder_radius;
  const double cx = p.cylinder_center[0], cy = p.cylinder_center[1];
  const double pi = std::numbers::pi;

  // O-grid half-width: 2 r, but leave the outer patches at least ~0.6 of the clearance.
  const double clearance = std::min({cx, cy, H - cy, L - cx}) - r;
  const double w = std::min(2 * r, r + 0.4 * clearance);

  const int f = 1 << p.level;
  const int q = p.cells_per_quarter > 0 ? p.cells_per_quarter : kCellsPerQuarter * f;
  const int mr = p.radial_cells > 0 ? p.radial_cells : kRadialCells * f;
  const double s = static_cast<double>(q) / kCellsPerQuarter;  // 2^level for the levels
  auto scaled = [s](int n0) { return std::max(1, static_cast<int>(std::lround(n0 * s))); };
  const double h0 = 2 * w / kCellsPerQuarter;  // level-0 cell size at the square
  // Cells of size about h0 (rounded up from a quarter on, away from ties such as 0.11 / 0.02).
  auto count = [&](double len) {
    return scaled(std::max(1, static_cast<int>(std::floor(len / h0 + 0.75))));
  };

  const double x0 = 0, x1 = cx - w, x2 = cx + w, x3 = L;
  const double y0 = 0, y1 = cy - w, y2 = cy + w, y3 = H;
  const int n_up = count(x1 - x0), n_lo = count(y1 - y0), n_hi = count(y3 - y2);
  // Downstream: cell size growing geometrically from h0 to g h0 over the length d takes
  // about d ln(g) / (h0 (g - 1)) cells.
  const double d = x3 - x2;
  const double g = std::max(1.0, std::min(p.outflow_coarsening, d / h0));
  const double n_down_exact = g > 1.0 ? d * std::log(g) / (h0 * (g - 1)) : d / h0;
  const int n_down = scaled(std::max(1, static_cast<int>(std::lround(n_down_exact))));

  std::vector<Mesh> parts;
  // Cartesian patch [xa, xb] x [ya, yb]; side names for xmin, xmax, ymin, ymax.
  auto rect = [&](double xa, double xb, double ya, double yb, int nx, int ny, double gx, double gy,
                  std::array<std::string, 4> names) {
    StructuredParams sp;
    sp.n = {nx, ny, 1};
    sp.grading = {gx, gy, 1.0};
    sp.type = p.type;
    sp.block_name = "fluid";
    for (int i = 0; i < 4; ++i) sp.side_names[i] = names[i].empty() ? "_internal" : names[i];
    sp.side_names[4] = sp.side_names[5] = "_internal";
    parts.push_back(make_structured_2d(sp, [=](double u, double v) {
      return Point{xa + (xb - xa) * u, ya + (yb - ya) * v};
    }));
  };
  const std::string in = "inflow", out = "outflow", wall = "walls";
  // Columns upstream, beside and downstream of the square. Cells beside the square are uniform:
  // grading them towards it would smooth the ring-to-patch transition but stretch the
  // downstream cells of the outer rows further.
  rect(x0, x1, y0, y1, n_up, n_lo, 1.0, 1.0, {in, "", wall, ""});
  rect(x0, x1, y1, y2, n_up, q, 1.0, 1.0, {in, "", "", ""});
  rect(x0, x1, y2, y3, n_up, n_hi, 1.0, 1.0, {in, "", "", wall});
  rect(x1, x2, y0, y1, q, n_lo, 1.0, 1.0, {"", "", wall, ""});
  rect(x1, x2, y2, y3, q, n_hi, 1.0, 1.0, {"", "", "", wall});
  rect(x2, x3, y0, y1, n_down, n_lo, g, 1.0, {"", out, wall, ""});
  rect(x2, x3, y1, y2, n_down, q, g, 1.0, {"", out, "", ""});
  rect(x2, x3, y2, y3, n_down, n_hi, g, 1.0, {"", out, "", wall});

  // O-grid: quarter k covers angles [-45 + 90 k, 45 + 90 k] degrees; u radial (0 on the
  // cylinder), v counter-clockwise. The square side is the k-th quarter turn of x = w.
  for (int k = 0; k < 4; ++k) {
    StructuredParams sp;
    sp.n = {mr, q, 1};
    sp.grading = {p.radial_grading, 1.0, 1.0};
    sp.type = p.type;
    sp.block_name = "fluid";
    sp.side_names = {"cylinder", "_internal", "_internal", "_internal", "_internal", "_internal"};
    parts.push_back(make_structured_2d(sp, [=](double u, double v) {
      const double th = -0.25 * pi + 0.5 * pi * (k + v);
      const Point c = {r * std::cos(th), r * std::sin(th)};
      const double t = -w + 2 * w * v;  // along the square side
      Point s;
      switch (k) {
        case 0:
          s = {w, t};
          break;
        case 1:
          s = {-t, w};
          break;
        case 2:
          s = {-w, -t};
          break;
        default:
          s = {t, -w};
          break;
      }
      return Point{cx + (1 - u) * c[0] + u * s[0], cy + (1 - u) * c[1] + u * s[1]};
    }));
  }

  Mesh mesh = merge_meshes(parts, 1e-9 * std::min(H, L));
  mesh.face_sets.erase("_internal");
  return mesh;
}

}  // namespace fsci::core
