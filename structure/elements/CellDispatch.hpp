#pragma once
// Run-time cell type -> compile-time kernel instantiation, once per block (outside the element
// loop): `dispatch_volume_cell(type, [&]<core::CellType T>() { ... })`. Only the volume types
// of the structure (2D: tri3/6, quad4/8/9; 3D: tet4/10, hex8/20/27) and their boundary types
// (line2/3, tri3/6, quad4/8/9) are instantiated.
#include <stdexcept>
#include <string>

#include "core/fem/CellType.hpp"

namespace fsci::structure {

template <class F>
decltype(auto) dispatch_volume_cell(core::CellType t, F&& f) {
  using core::CellType;
  switch (t) {
    case CellType::tri3:
      return f.template operator()<CellType::tri3>();
    case CellType::tri6:
      return f.template operator()<CellType::tri6>();
    case CellType::quad4:
      return f.template operator()<CellType::quad4>();
    case CellType::quad8:
      return f.template operator()<CellType::quad8>();
    case CellType::quad9:
      return f.template operator()<CellType::quad9>();
    case CellType::tet4:
      return f.template operator()<CellType::tet4>();
    case CellType::tet10:
      return f.template operator()<CellType::tet10>();
    case CellType::hex8:
      return f.template operator()<CellType::hex8>();
    case CellType::hex20:
      return f.template operator()<CellType::hex20>();
    case CellType::hex27:
      return f.template operator()<CellType::hex27>();
    default:
      break;
  }
  throw std::invalid_argument("structure: cell type " + std::string(core::cell_name(t)) +
                              " is not a 2D or 3D volume cell");
}

template <class F>
decltype(auto) dispatch_face_cell(core::CellType t, F&& f) {
  using core::CellType;
  switch (t) {
    case CellType::line2:
      return f.template operator()<CellType::line2>();
    case CellType::line3:
      return f.template operator()<CellType::line3>();
    case CellType::tri3:
      return f.template operator()<CellType::tri3>();
    case CellType::tri6:
      return f.template operator()<CellType::tri6>();
    case CellType::quad4:
      return f.template operator()<CellType::quad4>();
    case CellType::quad8:
      return f.template operator()<CellType::quad8>();
    case CellType::quad9:
      return f.template operator()<CellType::quad9>();
    default:
      break;
  }
  throw std::invalid_argument("structure: cell type " + std::string(core::cell_name(t)) +
                              " is not a boundary cell");
}

// Quadrature degrees used unless the config says otherwise. Stiffness: Gauss with p + 1 points
// per direction on quads/hexes (degree 2p), degree 2(p - 1) on simplices (exact for affine
// cells: one point for tri3/tet4). Mass: 2p, exact for N_a N_b on affine cells.
constexpr int default_quadrature_degree(core::CellType t) {
  const int p = core::cell_order(t);
  return core::is_simplex(t) ? (p > 1 ? 2 * (p - 1) : 1) : 2 * p;
}
constexpr int mass_quadrature_degree(core::CellType t) {
  return 2 * core::cell_order(t);
}

}  // namespace fsci::structure
