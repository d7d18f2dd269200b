// Run-time topology tables of the cell types (see CellType.hpp). Node orderings and reference
// coordinates are Gmsh's (checked against gmsh::model::mesh::getElementProperties of Gmsh 4.8).
//
// Faces are written so that, read as a cell of the face type, their right-hand normal points out
// of the cell: 2D edges run counter-clockwise (normal (t_y, -t_x)); 3D faces are counter-clockwise
// seen from outside (normal t_xi x t_eta). Quadratic face lists are valid cells of the face type:
// corners first, then the mid-edge nodes in the face type's own edge order, then the centre.
#include "core/fem/CellType.hpp"

#include <cctype>

namespace fsci::core {

namespace {

constexpr int kNumTypes = static_cast<int>(all_cell_types.size());
constexpr int idx(CellType t) {
  return static_cast<int>(t);
}

// ---- reference node coordinates (3 per node, unused coordinates 0) -------------------------
constexpr double kPoint1[] = {0, 0, 0};
constexpr double kLine2[] = {-1, 0, 0, 1, 0, 0};
constexpr double kLine3[] = {-1, 0, 0, 1, 0, 0, 0, 0, 0};
constexpr double kTri3[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
constexpr double kTri6[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0, 0, 0.5, 0.5, 0, 0, 0.5, 0};
constexpr double kQuad9[] = {
    -1, -1, 0,  // 0
    1,  -1, 0,  // 1
    1,  1,  0,  // 2
    -1, 1,  0,  // 3
    0,  -1, 0,  // 4
    1,  0,  0,  // 5
    0,  1,  0,  // 6
    -1, 0,  0,  // 7
    0,  0,  0,  // 8
};
constexpr double kTet10[] = {
    0,   0,   0,    // 0
    1,   0,   0,    // 1
    0,   1,   0,    // 2
    0,   0,   1,    // 3
    0.5, 0,   0,    // 4
    0.5, 0.5, 0,    // 5
    0,   0.5, 0,    // 6
    0,   0,   0.5,  // 7
    0,   0.5, 0.5,  // 8
    0.5, 0,   0.5,  // 9
};
constexpr double kHex27[] = {
    -1, -1, -1,  // 0
    1,  -1, -1,  // 1
    1,  1,  -1,  // 2
    -1, 1,  -1,  // 3
    -1, -1, 1,   // 4
    1,  -1, 1,   // 5
    1,  1,  1,   // 6
    -1, 1,  1,   // 7
    0,  -1, -1,  // 8
    -1, 0,  -1,  // 9
    -1, -1, 0,   // 10
    1,  0,  -1,  // 11
    1,  -1, 0,   // 12
    0,  1,  -1,  // 13
    1,  1,  0,   // 14
    -1, 1,  0,   // 15
    0,  -1, 1,   // 16
    -1, 0,  1,   // 17
    1,  0,  1,   // 18
    0,  1,  1,   // 19
    0,  0,  -1,  // 20
    0,  -1, 0,   // 21
    -1, 0,  0,   // 22
    1,  0,  0,   // 23
    0,  1,  0,   // 24
    0,  0,  1,   // 25
    0,  0,  0,   // 26
};

static_assert(sizeof(kQuad9) == 27 * sizeof(double) && sizeof(kTet10) == 30 * sizeof(double) &&
              sizeof(kHex27) == 81 * sizeof(double));

struct RefNodes {
  const double* data;
  int count;  // nodes
};
// Lower-order types share the leading nodes of their quadratic relatives (same ordering).
constexpr RefNodes ref_nodes(CellType t) {
  switch (t) {
    case CellType::point1:
      return {kPoint1, 1};
    case CellType::line2:
      return {kLine2, 2};
    case CellType::line3:
      return {kLine3, 3};
    case CellType::tri3:
      return {kTri3, 3};
    case CellType::tri6:
      return {kTri6, 6};
    case CellType::quad4:
      return {kQuad9, 4};
    case CellType::quad8:
      return {kQuad9, 8};
    case CellType::quad9:
      return {kQuad9, 9};
    case CellType::tet4:
      return {kTet10, 4};
    case CellType::tet10:
      return {kTet10, 10};
    case CellType::hex8:
      return {kHex27, 8};
    case CellType::hex20:
      return {kHex27, 20};
    case CellType::hex27:
      return {kHex27, 27};
  }
  return {kPoint1, 1};
}

// ---- faces ----------------------------------------------------------------------------------
constexpr int kLineFaces[2][1] = {{0}, {1}};
constexpr int kTri3Faces[3][2] = {{0, 1}, {1, 2}, {2, 0}};
constexpr int kTri6Faces[3][3] = {{0, 1, 3}, {1, 2, 4}, {2, 0, 5}};
constexpr int kQuad4Faces[4][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
constexpr int kQuad8Faces[4][3] = {{0, 1, 4}, {1, 2, 5}, {2, 3, 6}, {3, 0, 7}};
// Tet faces: z = 0, y = 0, x = 0, then the oblique face.
constexpr int kTet4Faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
constexpr int kTet10Faces[4][6] = {
    {0, 2, 1, 6, 5, 4}, {0, 1, 3, 4, 9, 7}, {0, 3, 2, 7, 8, 6}, {1, 2, 3, 5, 8, 9}};
// Hex faces: z = -1, y = -1, x = -1, x = +1, y = +1, z = +1 (the order of the hex27 face
// centres 20..25).
constexpr int kHex27Faces[6][9] = {
    {0, 3, 2, 1, 9, 13, 11, 8, 20},   {0, 1, 5, 4, 8, 12, 16, 10, 21},
    {0, 4, 7, 3, 10, 17, 15, 9, 22},  {1, 2, 6, 5, 11, 14, 18, 12, 23},
    {2, 3, 7, 6, 13, 15, 19, 14, 24}, {4, 5, 6, 7, 16, 18, 19, 17, 25}};

struct FaceTable {
  const int* data;
  int num_faces;
  int stride;      // ints per face in `data`
  int face_nodes;  // nodes used per face (a prefix of the stride)
  CellType face_type;
};

constexpr FaceTable face_table(CellType t) {
  switch (t) {
    case CellType::point1:
      return {nullptr, 0, 0, 0, CellType::point1};
    case CellType::line2:
    case CellType::line3:
      return {&kLineFaces[0][0], 2, 1, 1, CellType::point1};
    case CellType::tri3:
      return {&kTri3Faces[0][0], 3, 2, 2, CellType::line2};
    case CellType::tri6:
      return {&kTri6Faces[0][0], 3, 3, 3, CellType::line3};
    case CellType::quad4:
      return {&kQuad4Faces[0][0], 4, 2, 2, CellType::line2};
    case CellType::quad8:
    case CellType::quad9:
      return {&kQuad8Faces[0][0], 4, 3, 3, CellType::line3};
    case CellType::tet4:
      return {&kTet4Faces[0][0], 4, 3, 3, CellType::tri3};
    case CellType::tet10:
      return {&kTet10Faces[0][0], 4, 6, 6, CellType::tri6};
    case CellType::hex8:
      return {&kHex27Faces[0][0], 6, 9, 4, CellType::quad4};
    case CellType::hex20:
      return {&kHex27Faces[0][0], 6, 9, 8, CellType::quad8};
    case CellType::hex27:
      return {&kHex27Faces[0][0], 6, 9, 9, CellType::quad9};
  }
  return {nullptr, 0, 0, 0, CellType::point1};
}

constexpr std::string_view kNames[kNumTypes] = {"point1", "line2", "line3", "tri3", "tri6",
                                                "quad4",  "quad8", "quad9", "tet4", "tet10",
                                                "hex8",   "hex20", "hex27"};
constexpr int kGmsh[kNumTypes] = {15, 1, 8, 2, 9, 3, 16, 10, 4, 11, 5, 17, 12};

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

std::string_view cell_name(CellType t) {
  return kNames[idx(t)];
}

bool cell_type_from_name(std::string_view name, CellType& out) {
  for (CellType t : all_cell_types)
    if (iequal(name, kNames[idx(t)])) {
      out = t;
      return true;
    }
  return false;
}

int cell_num_faces(CellType t) {
  return face_table(t).num_faces;
}

CellType cell_face_type(CellType t, int /*face*/) {
  return face_table(t).face_type;
}

std::span<const int> cell_face_nodes(CellType t, int face) {
  const FaceTable f = face_table(t);
  if (face < 0 || face >= f.num_faces) return {};
  return {f.data + static_cast<size_t>(face) * f.stride, static_cast<size_t>(f.face_nodes)};
}

std::span<const double> cell_reference_nodes(CellType t) {
  const RefNodes r = ref_nodes(t);
  return {r.data, static_cast<size_t>(3 * r.count)};
}

double cell_reference_volume(CellType t) {
  switch (cell_shape(t)) {
    case Shape::point:
      return 1.0;  // counting measure: the point rule has weight 1
    case Shape::line:
      return 2.0;
    case Shape::triangle:
      return 0.5;
    case Shape::quadrilateral:
      return 4.0;
    case Shape::tetrahedron:
      return 1.0 / 6.0;
    case Shape::hexahedron:
      return 8.0;
  }
  return 0.0;
}

int gmsh_element_type(CellType t) {
  return kGmsh[idx(t)];
}

bool cell_type_from_gmsh(int gmsh_type, CellType& out) {
  for (CellType t : all_cell_types)
    if (kGmsh[idx(t)] == gmsh_type) {
      out = t;
      return true;
    }
  return false;
}

}  // namespace fsci::core
