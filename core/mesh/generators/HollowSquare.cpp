// The structure of the paper's 2D example (Mayer, Gerstenberger & Wall, section 6.1): a hollow
// square with rounded corners, built as a ring of mapped structured patches, glued.
//
// The side patches and the rounded corner patches have the parameter u across the wall (u = 0 on
// the inner boundary, u = 1 on the outer one) and v along the perimeter, counter-clockwise, so
// they are positively oriented and their u-sides become the face sets "inner" and "outer"
// (normals out of the solid); "all" is their union.
//
// With half side H, wall thickness t, outer corner radius R and inner radius ri = R - t, every
// corner is one of three kinds (shown for the top-right corner; the others are quarter turns):
//  - rounded (ri > 0): side patches [H - t, H] x [-a, a] (a = H - R) and quarter annuli
//    ri <= rho <= R about (a, a); both arcs are exact circles (polar map), sides affine.
//  - sharp inner corner, rounded outer one (0 < R <= t): the side patches stop at |y| = b =
//    H - t - e, leaving inner legs of length e. The corner patch is ruled between its inner side
//    (leg, sharp corner K = (H - t, H - t), leg; the kink at v = 1/2) and its outer side (straight
//    leg of length l = a - b, exact quarter circle, straight leg). The outer junctions sit on node
//    lines v = v1, 1 - v1 and the inner side is split in proportion to the outer arc length there,
//    which spreads the excess length of the outer side over the whole corner. The Jacobian is
//    linear across the wall and positive at both sides, hence positive everywhere.
//  - square (R = 0): the side patches run to |y| = H - t and the corner is the square
//    [H - t, H]^2 with m x m cells (m = cells across the wall); its two outer sides are "outer".
// Side patches get `cells_along_side` cells, curved corners a count proportional to their
// length (mid-wall for rounded corners, the outer side for sharp inner ones; at least 2, and even
// and at least 4 for a sharp inner corner).
// The ring is built about the origin, rotated by `rotation`, then moved to `center`.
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

Point rotate(const Point& p, double c, double s) {
  return {c * p[0] - s * p[1], s * p[0] + c * p[1]};
}

// Rotations by k * 90 degrees with exact cosines and sines, so that rotated copies of a patch
// meet their neighbours bit for bit wherever possible.
Point quarter_turn(const Point& p, int k) {
  switch (((k % 4) + 4) % 4) {
    case 1:
      return {-p[1], p[0]};
    case 2:
      return {-p[0], -p[1]};
    case 3:
      return {p[1], -p[0]};
    default:
      return p;
  }
}

void validate(const HollowSquareParams& p) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("make_hollow_square: " + what);
  };
  if (cell_dim(p.type) != 2) fail("needs a 2D cell type, got " + std::string(cell_name(p.type)));
  if (!(p.side > 0)) fail("side must be > 0");
  if (!(p.thickness > 0) || !(2 * p.thickness < p.side)) fail("thickness must be in (0, side / 2)");
  if (!(p.corner_radius >= 0) || !(2 * p.corner_radius <= p.side))
    fail("corner_radius must be in [0, side / 2]");
  if (p.cells_through_thickness < 1 || p.cells_along_side < 1) fail("cell counts must be >= 1");
}

}  // namespace

Mesh make_hollow_square(const HollowSquareParams& p) {
  validate(p);
  const double H = 0.5 * p.side, t = p.thickness, R = p.corner_radius;
  const double ri = R - t;
  const double eps = 1e-12 * p.side;
  enum class Corner { rounded, sharp_inner, square };
  const Corner kind = ri > eps ? Corner::rounded : (R > eps ? Corner::sharp_inner : Corner::square);
  const int m = p.cells_through_thickness, n = p.cells_along_side;
  const double pi = std::numbers::pi;

  // Corner geometry in the frame of the top-right corner; side patches span |y| <= b.
  const double a = H - R;  // arc centre (a, a)
  const double e = kind == Corner::sharp_inner ? std::min(t, 0.5 * (H - t)) : 0.0;  // inner leg
  const double b = kind == Corner::rounded ? a : H - t - e;
  const double leg = kind == Corner::sharp_inner ? a - b : 0.0;  // outer leg
  const double quarter_arc = 0.25 * pi * R;                      // half of the outer arc
  const bool has_straight = b > eps;

  // Cells along a curved corner: proportional to its mid-wall length (rounded) or to its outer
  // side (sharp inner corner, whose inner side is much shorter).
  int nc = 0;
  if (kind != Corner::square) {
    const double corner_len =
        kind == Corner::rounded ? 0.25 * pi * (R + ri) : 2 * (leg + quarter_arc);
    const double ratio = has_straight ? corner_len / (2 * b / n) : n;  // full circle: n/quarter
    nc = kind == Corner::rounded ? static_cast<int>(std::lround(ratio))
                                 : 2 * static_cast<int>(std::lround(0.5 * ratio));
    nc = std::max(nc, kind == Corner::rounded ? 2 : 4);
  }
  // Sharp inner corner: node line v1 = k / nc where the outer leg meets the arc, and the
  // matching point of the inner leg, at the same fraction of the outer half length.
  int k1 = 1;
  double lambda = 0.0;
  if (kind == Corner::sharp_inner) {
    k1 = std::clamp(static_cast<int>(std::lround(0.5 * nc * leg / (leg + quarter_arc))), 1,
                    nc / 2 - 1);
    lambda = leg / (leg + quarter_arc);
  }
  const double v1 = static_cast<double>(k1) / nc;

  std::vector<Mesh> parts;
  auto add_patch = [&](int nu, int nv, const std::array<std::string, 4>& sides, const Map2D& map) {
    StructuredParams sp;
    sp.n = {nu, nv, 1};
    sp.type = p.type;
    sp.block_name = "hollow_square";
    sp.side_names = {sides[0], sides[1], sides[2], sides[3], "", ""};
    parts.push_back(make_structured_2d(sp, map));
  };
  const std::array<std::string, 4> ring_sides = {"inner", "outer", "_internal", "_internal"};

  for (int k = 0; k < 4; ++k) {
    // Side patch k (k = 0: the right side x in [H - t, H]).
    if (has_straight)
      add_patch(m, n, ring_sides, [=](double u, double v) {
        return quarter_turn({H - t + t * u, -b + 2 * b * v}, k);
      });
    // Corner patch between side k and side k + 1.
    switch (kind) {
      case Corner::rounded:
        add_patch(m, nc, ring_sides, [=](double u, double v) {
          const double rho = ri + t * u, th = 0.5 * pi * v;
          return quarter_turn({a + rho * std::cos(th), a + rho * std::sin(th)}, k);
        });
        break;
      case Corner::sharp_inner:
        add_patch(m, nc, ring_sides, [=](double u, double v) {
          // Both sides are symmetric about v = 1/2: build the lower half and mirror.
          const bool upper = v > 0.5;
          const double w = upper ? 1 - v : v;
          const double c = H - t;
          const double in_y = w <= v1 ? b + lambda * e * w / v1
                                      : b + e * (lambda + (1 - lambda) * (w - v1) / (0.5 - v1));
          Point in = {c, in_y}, out;
          if (w <= v1) {
            out = {H, b + leg * w / v1};
          } else {
            const double th = 0.25 * pi * (w - v1) / (0.5 - v1);
            out = {a + R * std::cos(th), a + R * std::sin(th)};
          }
          if (upper) std::swap(in[0], in[1]), std::swap(out[0], out[1]);
          return quarter_turn({(1 - u) * in[0] + u * out[0], (1 - u) * in[1] + u * out[1]}, k);
        });
        break;
      case Corner::square:
        add_patch(m, m, {"_internal", "outer", "_internal", "outer"}, [=](double u, double v) {
          return quarter_turn({H - t + t * u, H - t + t * v}, k);
        });
        break;
    }
  }

  Mesh mesh = merge_meshes(parts, 1e-9 * p.side);
  mesh.face_sets.erase("_internal");

  const double c = std::cos(p.rotation), s = std::sin(p.rotation);
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    double* x = mesh.node(i);
    const Point q = rotate({x[0], x[1]}, c, s);
    x[0] = p.center[0] + q[0];
    x[1] = p.center[1] + q[1];
  }

  // "all" = outer + inner, for scenes that couple or contact the whole surface.
  CellBlock all;
  all.name = "all";
  for (const char* name : {"outer", "inner"}) {
    const CellBlock* f = mesh.find_face_set(name);
    if (!f) continue;
    all.type = f->type;
    all.connectivity.insert(all.connectivity.end(), f->connectivity.begin(), f->connectivity.end());
    all.parent_block.insert(all.parent_block.end(), f->parent_block.begin(), f->parent_block.end());
    all.parent_cell.insert(all.parent_cell.end(), f->parent_cell.begin(), f->parent_cell.end());
    all.parent_face.insert(all.parent_face.end(), f->parent_face.begin(), f->parent_face.end());
  }
  mesh.face_sets["all"] = std::move(all);
  return mesh;
}

}  // namespace fsci::core
