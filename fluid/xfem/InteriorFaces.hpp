#pragma once
// The interior faces of a fixed mesh (edges in 2D, faces in 3D) with the two cells they
// separate, for the face terms of the XFEM fluid (ghost penalty). Built once per mesh; cells are
// numbered globally, block after block (as in fluid/cut/CutMesh.hpp).
#include <vector>

#include "core/mesh/Mesh.hpp"

namespace fsci::fluid::xfem {

struct InteriorFace {
  int cell[2] = {-1, -1};        // global cell ids
  int local_face[2] = {-1, -1};  // face index in each cell (core::cell_face_nodes)
};

// Faces shared by exactly two volume cells (matched by their vertex nodes).
std::vector<InteriorFace> interior_faces(const core::Mesh& mesh);

// For every global cell, the indices (into the face list) of its interior faces.
std::vector<std::vector<int>> faces_of_cells(const std::vector<InteriorFace>& faces, int num_cells);

}  // namespace fsci::fluid::xfem
