#pragma once
// Built-in meshes of the shipped scenes (no mesh file needed):
//  - Cook's membrane: the tapered panel (0,0), (48,44), (48,60), (0,44), face sets "left"
//    (clamped), "right" (loaded), "top", "bottom";
//  - the paper's 2D structure: a hollow square with rounded corners (outer side, wall thickness,
//    corner radius), face sets "outer", "inner";
//  - the paper's 3D structure: a torus (major radius R, tube radius r) with a rotation, face set
//    "surface";
//  - the DFG 2D benchmark channel [0,2.2] x [0,0.41] with the cylinder of radius 0.05 at
//    (0.2, 0.2), body-fitted, quadratic cells curved on the circle; face sets "inflow", "outflow",
//    "walls", "cylinder".
// Each takes a resolution level or counts and a cell type; see the .cpp for how the blocks are
// laid out.
#include <array>

#include "core/mesh/Mesh.hpp"

namespace fsci::core {

Mesh make_cooks_membrane(int n, CellType type);  // n x n cells (or 2 n x n triangles)

struct HollowSquareParams {
  std::array<double, 2> center = {0.0, 0.0};
  double side = 1.0;           // outer side length
  double thickness = 0.1;      // wall thickness
  double corner_radius = 0.2;  // outer corner radius (inner = max(0, radius - thickness))
  int cells_through_thickness = 2;
  int cells_along_side = 8;  // per straight side; corners get proportionally many
  double rotation = 0.0;     // radians, about the center
  CellType type = CellType::quad4;
};
Mesh make_hollow_square(const HollowSquareParams& p);

struct TorusParams {
  std::array<double, 3> center = {0.0, 0.0, 0.0};
  double major_radius = 1.0, minor_radius = 0.25;
  int cells_around = 24;       // along the major circle
  int cells_around_tube = 12;  // along the tube circle (multiple of 4)
  int cells_radial = 2;        // from tube centre-core to surface
  std::array<double, 3> rotation_axis = {1.0, 0.0, 0.0};
  double rotation_angle = 0.0;  // radians, about the axis through the center
  CellType type = CellType::hex8;
};
Mesh make_torus(const TorusParams& p);

struct DfgChannelParams {
  int level = 0;  // refinement level: cells double per direction with each level
  // Meshes between or below the levels: cells per quarter of the cylinder and radial cells of
  // the O-grid (0 = 10 * 2^level and 6 * 2^level). All Cartesian cell counts scale with
  // cells_per_quarter / 10 like they do with 2^level.
  int cells_per_quarter = 0;
  int radial_cells = 0;
  double radial_grading = 3.0;      // last / first radial cell of the O-grid
  double outflow_coarsening = 5.0;  // last / first cell of the downstream column (at most)
  CellType type = CellType::quad9;
  double length = 2.2, height = 0.41;
  std::array<double, 2> cylinder_center = {0.2, 0.2};
  double cylinder_radius = 0.05;
};
Mesh make_dfg_channel(const DfgChannelParams& p);

}  // namespace fsci::core
