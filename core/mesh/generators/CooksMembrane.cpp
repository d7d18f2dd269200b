// Cook's membrane: the tapered panel with corners (0,0), (48,44), (48,60), (0,44) (mm), the
// classic bending-dominated test for locking (Cook 1974; e.g. Simo & Rifai 1990).
//
// Layout: one structured patch, the unit square mapped bilinearly onto the trapezoid. The
// bilinear map is affine along each parameter line, so every cell edge is straight and every
// mid-edge node sits at its edge's midpoint: the discrete area is exact for all cell types.
// Parameter sides: u = 0 -> "left" (x = 0, clamped), u = 1 -> "right" (x = 48, loaded),
// v = 0 -> "bottom", v = 1 -> "top". The evaluation point (48, 52), midpoint of the right edge,
// is the node u = 1, v = 1/2 whenever n is even.
#include <stdexcept>
#include <string>

#include "core/mesh/generators/Shapes.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {

Mesh make_cooks_membrane(int n, CellType type) {
  if (n < 1) throw std::invalid_argument("make_cooks_membrane: n must be >= 1");
  if (cell_dim(type) != 2)
    throw std::invalid_argument("make_cooks_membrane: needs a 2D cell type, got " +
                                std::string(cell_name(type)));
  StructuredParams sp;
  sp.n = {n, n, 1};
  sp.type = type;
  sp.block_name = "membrane";
  sp.side_names = {"left", "right", "bottom", "top", "", ""};
  // Bilinear interpolation of the four corners P00 = (0,0), P10 = (48,44), P11 = (48,60),
  // P01 = (0,44); its Jacobian determinant 48 (44 - 28 u) never vanishes on the square.
  auto map = [](double u, double v) -> std::array<double, 2> {
    return {48.0 * u, 44.0 * u + 44.0 * v - 28.0 * u * v};
  };
  return make_structured_2d(sp, map);
}

}  // namespace fsci::core
