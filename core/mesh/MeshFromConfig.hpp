#pragma once
// A mesh as a config names it: a built-in generator or a Gmsh file.
//
//   mesh: {generator: rectangle, lower: [0, 0], upper: [1, 1], cells: [8, 8], element: quad4,
//          grading: [1, 1]}
//   mesh: {generator: box, lower: [0,0,0], upper: [1,1,1], cells: [4,4,4], element: hex27}
//   mesh: {generator: cooks-membrane, cells: 16, element: quad9}
//   mesh: {generator: hollow-square, center: [0,0], side: 1, thickness: 0.1, corner_radius: 0.2,
//          cells_through_thickness: 2, cells_along_side: 8, rotation: 0, element: quad4}
//   mesh: {generator: torus, center: [0,0,0], major_radius: 1, minor_radius: 0.25,
//          cells_around: 24, cells_around_tube: 12, cells_radial: 2,
//          rotation_axis: [0,1,0], rotation_degrees: 65, element: hex8}
//   mesh: {generator: dfg-channel, level: 1, element: quad9}
//   mesh: {generator: quarter-disk, center: [0, 1], radius: 1, cells: 16, grading: 8,
//          element: quad4}                    # also half-disk; 3D sphere-octant, half-cylinder
//                                             # (+ length, cells_length)
//   rectangle and box take `refine: k` (every cell count times k)
//   mesh: {generator: turek-hron-channel, level: 0, element: quad9}   # fluid around the flag
//   mesh: {generator: turek-hron-flag, level: 0, element: quad9}      # the flag (same level)
//   mesh: {file: meshes/part.msh}          # relative to the config file
//   translate: [dx, dy, dz]                  # optional, applied after generation
//
// Errors (unknown generator, wrong element for the dimension, a file that does not read, an
// inverted cell) are InputErrors at the `mesh` key. A generated mesh whose smallest run would
// not fit in the available memory (core/util/MemoryEstimate.hpp) is rejected at its cell count
// before it is generated.
#include <string>

#include "core/config/Config.hpp"
#include "core/mesh/Mesh.hpp"
#include "core/util/MemoryEstimate.hpp"

namespace fsci::core {

Mesh mesh_from_config(const ConfigNode& mesh_node, int dimension, const std::string& config_dir);

// The sizes of a built mesh, for the memory estimate (the first block's cell type).
MeshSize mesh_size(const Mesh& mesh);

// Element words of the config ("quad9", "hex8", ...) checked against the dimension.
CellType parse_cell_type(const ConfigNode& node, const std::string& key, int dimension);
CellType parse_cell_type(const ConfigNode& node, const std::string& key, int dimension,
                         CellType def);

}  // namespace fsci::core
