#pragma once
// Run-time cell type -> compile-time instantiation, once per block (outside the cell loop):
//
//   core::dispatch_cell(core::volume_cell_types, type, [&]<core::CellType T>() { ... }, "fluid");
//
// A type list names the cell types a caller instantiates (so each field compiles only the
// kernels it supports); a type outside the list throws std::invalid_argument naming the type and
// `who`. The callable returns void.
#include <stdexcept>
#include <string>

#include "core/fem/CellType.hpp"

namespace fsci::core {

template <CellType... Ts>
struct CellTypes {};

// 2D and 3D volume cells (every Lagrange and serendipity type of CellType.hpp).
inline constexpr CellTypes<CellType::tri3, CellType::tri6, CellType::quad4, CellType::quad8,
                           CellType::quad9, CellType::tet4, CellType::tet10, CellType::hex8,
                           CellType::hex20, CellType::hex27>
    volume_cell_types{};
// Their boundary cells (lines in 2D, triangles and quadrilaterals in 3D).
inline constexpr CellTypes<CellType::line2, CellType::line3, CellType::tri3, CellType::tri6,
                           CellType::quad4, CellType::quad8, CellType::quad9>
    face_cell_types{};
// Every type (shape functions, tabulation).
inline constexpr CellTypes<CellType::point1, CellType::line2, CellType::line3, CellType::tri3,
                           CellType::tri6, CellType::quad4, CellType::quad8, CellType::quad9,
                           CellType::tet4, CellType::tet10, CellType::hex8, CellType::hex20,
                           CellType::hex27>
    all_cell_type_list{};

template <CellType... Ts, class F>
void dispatch_cell(CellTypes<Ts...>, CellType t, F&& f, const char* who = "dispatch_cell") {
  const bool done = ((t == Ts ? (f.template operator()<Ts>(), true) : false) || ...);
  if (!done)
    throw std::invalid_argument(std::string(who) + ": cell type " + std::string(cell_name(t)) +
                                " is not supported here");
}

}  // namespace fsci::core
