#pragma once
// Tensor-product (rectangle, box) meshes whose cell sizes follow a prescribed size function per
// axis: the usual background of an embedded-boundary computation, fine around an embedded body
// and graded smoothly to coarse cells away from it.
//
// Per axis the size h(x) is piecewise linear through knots (x_k, h_k) (sorted by x, constant
// beyond the first and last knot); the axis gets N = round(int dx / h) cells (at least 1) with
// breakpoints x_i = s^-1(i S / N), s(x) = int_lo^x dxi / h(xi), S = s(hi): cells about h(x) long
// that end exactly on lo and hi. Face sets as make_rectangle / make_box (xmin, xmax, ...).
#include <array>
#include <vector>

#include "core/mesh/Mesh.hpp"

namespace fsci::core {

using SizeKnots = std::vector<std::array<double, 2>>;  // (position, cell size)

std::vector<double> sized_breakpoints(double lo, double hi, const SizeKnots& knots);
// The number of cells N that sized_breakpoints gives the axis, without building it (for the
// memory guard before a mesh is allocated).
double sized_cell_count(double lo, double hi, const SizeKnots& knots);

Mesh make_sized_rectangle(const std::array<double, 2>& lo, const std::array<double, 2>& hi,
                          const std::array<SizeKnots, 2>& sizes, CellType type);
Mesh make_sized_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                    const std::array<SizeKnots, 3>& sizes, CellType type);

}  // namespace fsci::core
