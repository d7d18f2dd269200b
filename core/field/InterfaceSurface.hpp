#pragma once
// A field's coupling surface (core::Field::interface_surface()): the faces of the boundary tags
// (face sets) the config names for the coupling, with their nodes in the field's numbering and
// their reference and current coordinates. The coupling maps between two fields' surfaces,
// which are meshed independently; the XFEM fluid cuts its mesh with the structure's.
//
// Built once per field with make_interface_surface(mesh, face_sets, tags); the field updates
// `current` after every solve_step() (a fixed fluid mesh keeps current = reference).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/fem/CellType.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::core {

// Faces of one type, nodes in the field's numbering.
struct InterfaceSurface {
  std::vector<std::string> tags;  // the boundary tags (face sets) it is made of
  CellType face_type = CellType::line2;
  std::vector<int> nodes;      // the field's node ids, sorted and unique
  std::vector<int> faces;      // connectivity: indices into `nodes`, cell_num_nodes(face_type) each
  Eigen::Matrix3Xd reference;  // node coordinates in the reference configuration (z = 0 in 2D)
  Eigen::Matrix3Xd current;    // current node coordinates (a fixed fluid mesh: = reference)
  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_faces() const {
    const int n = cell_num_nodes(face_type);
    return n ? static_cast<int>(faces.size()) / n : 0;
  }
};

// The surface made of the mesh's face sets `face_sets` (their names in `mesh`), recorded under
// `tags` (the names the config used; e.g. "right" for the mesh's "flag/right"); current =
// reference. Throws std::invalid_argument when a face set is missing or the face sets have
// different face types.
InterfaceSurface make_interface_surface(const Mesh& mesh, const std::vector<std::string>& face_sets,
                                        std::vector<std::string> tags);

}  // namespace fsci::core
