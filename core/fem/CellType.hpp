#pragma once
// Cell (element) types and their topology. Node ordering follows Gmsh's conventions
// (https://gmsh.info/doc/texinfo/gmsh.html#Node-ordering) so that .msh files map directly;
// XDMF output permutes where its ordering differs.
//
// Reference domains: line [-1,1]; quad [-1,1]^2; hex [-1,1]^3;
// tri {xi,eta >= 0, xi+eta <= 1}; tet {xi,eta,zeta >= 0, xi+eta+zeta <= 1}.
// Faces are listed with an orientation whose right-hand normal points out of the cell.
#include <array>
#include <span>
#include <string>
#include <string_view>

namespace fsci::core {
// Not clang-formatted: the enums, tables and switches below are laid out by hand, one line per
// cell family, so the families read side by side.
// clang-format off

enum class CellType : int {
  point1,
  line2, line3,
  tri3, tri6,
  quad4, quad8, quad9,
  tet4, tet10,
  hex8, hex20, hex27,
};

inline constexpr std::array<CellType, 13> all_cell_types = {
    CellType::point1, CellType::line2, CellType::line3, CellType::tri3,  CellType::tri6,
    CellType::quad4,  CellType::quad8, CellType::quad9, CellType::tet4,  CellType::tet10,
    CellType::hex8,   CellType::hex20, CellType::hex27};

enum class Shape { point, line, triangle, quadrilateral, tetrahedron, hexahedron };

// Compile-time facts, usable as template parameters in hot loops.
constexpr int cell_dim(CellType t) {
  switch (t) {
    case CellType::point1: return 0;
    case CellType::line2: case CellType::line3: return 1;
    case CellType::tri3: case CellType::tri6: case CellType::quad4: case CellType::quad8:
    case CellType::quad9: return 2;
    default: return 3;
  }
}
constexpr int cell_num_nodes(CellType t) {
  switch (t) {
    case CellType::point1: return 1;
    case CellType::line2: return 2;
    case CellType::line3: return 3;
    case CellType::tri3: return 3;
    case CellType::tri6: return 6;
    case CellType::quad4: return 4;
    case CellType::quad8: return 8;
    case CellType::quad9: return 9;
    case CellType::tet4: return 4;
    case CellType::tet10: return 10;
    case CellType::hex8: return 8;
    case CellType::hex20: return 20;
    case CellType::hex27: return 27;
  }
  return 0;
}
// Polynomial order of the interpolation (1 linear, 2 quadratic; quad8/hex20 are serendipity).
constexpr int cell_order(CellType t) {
  switch (t) {
    case CellType::point1: return 0;
    case CellType::line2: case CellType::tri3: case CellType::quad4: case CellType::tet4:
    case CellType::hex8: return 1;
    default: return 2;
  }
}
constexpr Shape cell_shape(CellType t) {
  switch (t) {
    case CellType::point1: return Shape::point;
    case CellType::line2: case CellType::line3: return Shape::line;
    case CellType::tri3: case CellType::tri6: return Shape::triangle;
    case CellType::quad4: case CellType::quad8: case CellType::quad9: return Shape::quadrilateral;
    case CellType::tet4: case CellType::tet10: return Shape::tetrahedron;
    default: return Shape::hexahedron;
  }
}
constexpr bool is_simplex(CellType t) {
  Shape s = cell_shape(t);
  return s == Shape::triangle || s == Shape::tetrahedron;
}
// Number of corner (vertex) nodes; they come first in every cell's node list.
constexpr int cell_num_vertices(CellType t) {
  switch (cell_shape(t)) {
    case Shape::point: return 1;
    case Shape::line: return 2;
    case Shape::triangle: return 3;
    case Shape::quadrilateral: return 4;
    case Shape::tetrahedron: return 4;
    case Shape::hexahedron: return 8;
  }
  return 0;
}
// The linear cell with the same shape (tri6 -> tri3, hex27 -> hex8).
constexpr CellType linear_cell_type(CellType t) {
  switch (cell_shape(t)) {
    case Shape::point: return CellType::point1;
    case Shape::line: return CellType::line2;
    case Shape::triangle: return CellType::tri3;
    case Shape::quadrilateral: return CellType::quad4;
    case Shape::tetrahedron: return CellType::tet4;
    case Shape::hexahedron: return CellType::hex8;
  }
  return t;
}

// Run-time topology tables (CellType.cpp).
std::string_view cell_name(CellType t);                  // "hex8", "tri6", ...
bool cell_type_from_name(std::string_view name, CellType& out);
int cell_num_faces(CellType t);                          // facets: edges in 2D, faces in 3D
CellType cell_face_type(CellType t, int face);           // e.g. hex27 -> quad9, tet10 -> tri6
std::span<const int> cell_face_nodes(CellType t, int face);  // local node ids, outward orientation
std::span<const double> cell_reference_nodes(CellType t);   // 3 coordinates per node (unused = 0)
double cell_reference_volume(CellType t);                // 2 (line), 1/2 (tri), 4 (quad), ...

// Gmsh element type numbers (1 = line2, 2 = tri3, 3 = quad4, 4 = tet4, 5 = hex8, 8 = line3,
// 9 = tri6, 10 = quad9, 11 = tet10, 12 = hex27, 15 = point, 16 = quad8, 17 = hex20).
int gmsh_element_type(CellType t);
bool cell_type_from_gmsh(int gmsh_type, CellType& out);

// clang-format on
}  // namespace fsci::core
