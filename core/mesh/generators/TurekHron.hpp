#pragma once
// The Turek & Hron (2006) FSI benchmark geometry: the channel [0, 2.5] x [0, 0.41] with the
// rigid cylinder (centre (0.2, 0.2), radius 0.05) and the elastic flag [x_r, 0.6] x [0.19, 0.21]
// attached to it (x_r = 0.2 + sqrt(0.05^2 - 0.01^2) on the circle). Two meshes, generated from
// one layout so that the flag's surface has the same nodes in both (matching interfaces):
//  - make_turek_hron_channel: the fluid around cylinder and flag; face sets "inflow" (x = 0),
//    "outflow" (x = 2.5), "walls" (y = 0, y = 0.41), "cylinder" (the part of the circle the
//    flag does not cover), "flag" (the flag's top, tip and bottom), "obstacle" (cylinder and
//    flag: the benchmark's drag and lift act on it). Block "fluid".
//  - make_turek_hron_flag: the flag; face sets "root" (the arc where it is clamped to the
//    cylinder), "wet" (top, tip and bottom: the FSI interface), "tip". Block "flag".
// Quadratic cells follow the circle exactly at their nodes (also the flag's curved root).
// `level` refines: every cell count doubles per level. Level 0 has about 1000 fluid cells and
// 32 flag cells (16 along, 2 through the thickness); see TurekHron.cpp for the layout.
#include "core/mesh/Mesh.hpp"

namespace fsci::core {

struct TurekHronParams {
  int level = 0;
  CellType type = CellType::quad9;
  double radial_grading = 3.0;      // last / first radial cell of the ring around the cylinder
  double outflow_coarsening = 5.0;  // last / first cell of the wake column (at most)
};

Mesh make_turek_hron_channel(const TurekHronParams& p);
Mesh make_turek_hron_flag(const TurekHronParams& p);

}  // namespace fsci::core
