#pragma once
// Quadrature degrees of the structure's cells used unless the config says otherwise (the cell
// types themselves are dispatched by core/fem/CellDispatch.hpp).
#include "core/fem/CellType.hpp"

namespace fsci::structure {

// Stiffness: Gauss with p + 1 points per direction on quads/hexes (degree 2p), degree 2(p - 1)
// on simplices (exact for affine cells: one point for tri3/tet4). Mass: 2p, exact for N_a N_b
// on affine cells.
constexpr int default_quadrature_degree(core::CellType t) {
  const int p = core::cell_order(t);
  return core::is_simplex(t) ? (p > 1 ? 2 * (p - 1) : 1) : 2 * p;
}
constexpr int mass_quadrature_degree(core::CellType t) {
  return 2 * core::cell_order(t);
}

}  // namespace fsci::structure
