#pragma once
// Structured (logically rectangular) meshes: a parameter square [0,1]^2 or cube [0,1]^3 split
// into n_x x n_y (x n_z) cells with optional geometric grading, mapped to physical space by a
// user map. Every node — corner, mid-edge, mid-face, centre — is placed by the map, so
// quadratic cells follow curved geometry exactly at their nodes (isoparametric boundary).
//
// Cell types: 2D quad4/quad8/quad9 and tri3/tri6 (each quad split in two along the diagonal
// from parameter corner (0,0) to (1,1)); 3D hex8/hex20/hex27 and tet4/tet10 (each hex split
// into six tetrahedra around its main diagonal, conforming across cells).
//
// Face sets of the parameter sides: 2D "xmin", "xmax", "ymin", "ymax" (parameter u = 0, u = 1,
// v = 0, v = 1), 3D additionally "zmin", "zmax"; `side_names` renames them (empty = keep).
// Faces carry their parent cells. The single volume block is named `block_name`.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/mesh/Mesh.hpp"

namespace fsci::core {

// n + 1 breakpoints in [0, 1]; `ratio` = (size of the last interval)/(size of the first).
// ratio = 1 gives uniform spacing.
std::vector<double> graded_breakpoints(int n, double ratio = 1.0);

using Map2D = std::function<std::array<double, 2>(double u, double v)>;
using Map3D = std::function<std::array<double, 3>(double u, double v, double w)>;

struct StructuredParams {
  std::array<int, 3> n = {1, 1, 1};
  std::array<double, 3> grading = {1.0, 1.0, 1.0};
  CellType type = CellType::quad4;
  std::string block_name = "domain";
  // Renames for xmin, xmax, ymin, ymax, zmin, zmax (empty string = keep the default).
  std::array<std::string, 6> side_names{};
};

Mesh make_structured_2d(const StructuredParams& p, const Map2D& map);
Mesh make_structured_3d(const StructuredParams& p, const Map3D& map);

// Axis-aligned rectangle [x0,x1] x [y0,y1] and box, graded per direction.
Mesh make_rectangle(double x0, double y0, double x1, double y1, int nx, int ny, CellType type,
                    double grading_x = 1.0, double grading_y = 1.0);
Mesh make_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
              const std::array<int, 3>& n, CellType type,
              const std::array<double, 3>& grading = {1.0, 1.0, 1.0});

// Glue meshes of the same dimension: nodes closer than `tolerance` merge, blocks with the
// same name merge, face sets with the same name are united (faces shared by two inputs, i.e.
// internal after gluing, are dropped from face sets whose name starts with '_').
Mesh merge_meshes(const std::vector<Mesh>& parts, double tolerance);

}  // namespace fsci::core
