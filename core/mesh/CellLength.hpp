#pragma once
// The shortest distance between two vertices of one volume cell: the smallest length a mesh
// resolves (the thickness of a flat cell), for time scales such as h/c or h/U; 0 for a mesh
// without cells.
#include "core/mesh/Mesh.hpp"

namespace fsci::core {

double smallest_cell_length(const Mesh& mesh);

}  // namespace fsci::core
