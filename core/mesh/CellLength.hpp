#pragma once
// Cell lengths. The shortest distance between two vertices of one volume cell: the smallest
// length a mesh resolves (the thickness of a flat cell), for time scales such as h/c or h/U; 0
// for a mesh without cells.
#include "core/mesh/Mesh.hpp"

namespace fsci::core {

double smallest_cell_length(const Mesh& mesh);

// The largest ratio of a cell's longest to its shortest edge (edges of the cell's vertices), over
// all cells: 1 for squares and cubes, 100 for cells a hundred times longer than thick; 0 for a
// mesh without cells. Linear cells lock in bending when this is large.
double largest_cell_aspect_ratio(const Mesh& mesh);

}  // namespace fsci::core
