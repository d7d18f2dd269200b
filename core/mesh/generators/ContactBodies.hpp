#pragma once
// Built-in bodies of the contact scenes (Hertz, ironing, bouncing): round bodies meshed as
// mapped structured patches around a core square (2D) or cube (3D), glued; every patch point is
// the blend between a point of the core's outer side and its central projection onto the circle
// or sphere, so the curved surface is exact at the nodes. Refinable by one number, `cells` per
// patch direction; `grading` (last / first cell, >= 1) makes the cells smaller towards the
// lowest point of the body (where it touches a plane below it) and towards the surface.
//
// With `pole_zone` z > 0 the bodies are graded for a contact zone instead: along the surface
// directions the parameter range [0, z] at the lowest point (about the arc z R from it) gets
// `cells` uniform cells of size h = z / cells, and beyond it the cells grow by at most `growth`
// per cell; through the depth the cells start at about h at the surface and grow by the same
// ratio; the remaining (upper) direction is uniform with cells of about the deepest size.
// `cells` stays the one refinement number (the cells across the zone), `grading` is unused,
// and the other directions get only the cells their sizes need (the Hertz sphere of
// configs/hertz-3d.yaml: 1485 hexahedra at cells 4, z = 0.11, growth 1.5).
//
//  - make_disk_segment: the lower quarter disk {x >= cx, y <= cy, |x - c| <= R} (face sets
//    "surface" (the arc), "top" (y = cy), "symmetry" (x = cx)), or with `half` the lower half
//    disk (face sets "surface", "top"): the plane-strain Hertz cylinder.
//  - make_sphere_octant: the lower octant {x >= cx, y >= cy, z <= cz} of the ball (face sets
//    "surface", "top" (z = cz), "symmetry_x" (x = cx), "symmetry_y" (y = cy)): the 3D Hertz
//    sphere with two symmetry planes.
// The 3D bodies take hexahedral cells only (the patches' tetrahedral splits would not conform).
//  - make_half_cylinder: the lower half disk in the x-z plane extruded along y over `length`
//    with `cells_length` cells (face sets "surface", "top" (z = cz), "ymin", "ymax"): an ironing
//    indenter.
#include <array>

#include "core/mesh/Mesh.hpp"

namespace fsci::core {

struct RoundBodyParams {
  std::array<double, 3> center = {0.0, 0.0, 0.0};  // centre of the circle / sphere
  double radius = 1.0;
  int cells = 4;         // per patch direction
  double grading = 1.0;  // last / first cell along the surface and radially (>= 1)
  double core = 0.5;     // half side of the core square / cube over the radius, in (0, 1)
  double pole_zone = 0;  // > 0: parameter extent in (0, 1) of the uniform zone at the pole
  double growth = 1.3;   // with pole_zone: largest size ratio of neighbouring cells (> 1)
  CellType type = CellType::quad4;
  bool half = false;  // make_disk_segment: both sides of x = cx
};

Mesh make_disk_segment(const RoundBodyParams& p);
Mesh make_sphere_octant(const RoundBodyParams& p);
Mesh make_half_cylinder(const RoundBodyParams& p, double length, int cells_length);

// The number of cells of the quarter disk (make_disk_segment without `half`; the half disk has
// twice, make_half_cylinder twice per cell along its length) or of the octant, for memory
// checks before generating.
long round_body_cells(const RoundBodyParams& p, bool octant);

}  // namespace fsci::core
