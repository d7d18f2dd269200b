#pragma once
// The (velocity, pressure) cell-type pairs the fluid's kernels are compiled for, and the
// dispatcher from a block's run-time cell type to them (on core/fem/CellDispatch.hpp), shared
// by the fluid's assembler and the XFEM fluid's:
//
//   fluid::dispatch_fluid_cell(tech, block.type, [&]<CellType TU, CellType TP>() { ... }, "fluid");
//
// Equal order (stabilized) on every Lagrange type but the serendipity ones; Taylor-Hood on the
// quadratic types with the linear pressure cell. A type outside the list throws
// std::invalid_argument naming the type and `who`.
#include "core/fem/CellDispatch.hpp"
#include "fluid/FluidParams.hpp"

namespace fsci::fluid {

inline constexpr core::CellTypes<core::CellType::tri3, core::CellType::tri6, core::CellType::quad4,
                                 core::CellType::quad9, core::CellType::tet4, core::CellType::tet10,
                                 core::CellType::hex8, core::CellType::hex27>
    equal_order_types{};
inline constexpr core::CellTypes<core::CellType::tri6, core::CellType::quad9, core::CellType::tet10,
                                 core::CellType::hex27>
    taylor_hood_types{};
// Boundary cells of both (traction faces).
inline constexpr core::CellTypes<core::CellType::line2, core::CellType::line3, core::CellType::tri3,
                                 core::CellType::tri6, core::CellType::quad4, core::CellType::quad9>
    fluid_face_types{};

// Calls f.template operator()<TU, TP>() for the (technology, velocity cell type) pair.
template <class F>
void dispatch_fluid_cell(ElementTechnology tech, core::CellType t, F&& f, const char* who) {
  if (tech == ElementTechnology::taylor_hood)
    core::dispatch_cell(
        taylor_hood_types, t,
        [&]<core::CellType TU>() { f.template operator()<TU, core::linear_cell_type(TU)>(); }, who);
  else
    core::dispatch_cell(
        equal_order_types, t, [&]<core::CellType TU>() { f.template operator()<TU, TU>(); }, who);
}

}  // namespace fsci::fluid
