#pragma once
// One side of a contact pair as a mesh of its own: the faces of a boundary tag, their nodes in a
// local numbering, each local node's field node and DOFs, reference and current coordinates, and
// which faces meet at each node (for the averaged normals). A rigid surface (an obstacle mesh)
// has no DOFs; its nodes move only by a prescribed motion.
//
// Calling order: make_surface(...) once, then update(x, t) whenever the displacement changes.
#include <Eigen/Dense>
#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/fem/CellType.hpp"
#include "core/fem/DofMap.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::contact {

// Prescribed displacement of a rigid obstacle: u(X, t).
using RigidMotion = std::function<Eigen::Vector3d(const Eigen::Vector3d& X, double t)>;

struct ContactSurface {
  std::string name;
  core::CellType type = core::CellType::line2;
  int dim = 2;
  std::vector<int> conn;                 // local node ids, cell_num_nodes(type) per face
  std::vector<int> field_node;           // per local node: node of the field mesh, -1 if rigid
  std::vector<std::array<int, 3>> dofs;  // per local node and component: global DOF or -1
  Eigen::Matrix3Xd X, x;                 // reference and current coordinates
  // Coordinates at the last accepted step (empty: the reference ones). The search sweeps every
  // face from there to x, so a face that passed through the other surface within a step (a
  // predictor moving one body deep into the other) still finds its candidates.
  Eigen::Matrix3Xd x_committed;
  std::vector<int> face_offsets, node_faces;  // CSR: faces around each local node
  RigidMotion motion;                         // rigid surfaces only (empty: fixed)

  int nodes_per_face() const { return core::cell_num_nodes(type); }
  int num_faces() const {
    return nodes_per_face() ? static_cast<int>(conn.size()) / nodes_per_face() : 0;
  }
  int num_nodes() const { return static_cast<int>(field_node.size()); }
  bool rigid() const { return field_node.empty() || field_node[0] < 0; }
  std::span<const int> face(int f) const {
    return {conn.data() + static_cast<size_t>(f) * nodes_per_face(),
            static_cast<size_t>(nodes_per_face())};
  }
  std::span<const int> faces_of(int node) const {
    return {node_faces.data() + face_offsets[node],
            static_cast<size_t>(face_offsets[node + 1] - face_offsets[node])};
  }
  // Current coordinates from the displacement over all DOFs (deformable), or the motion at
  // time t (rigid).
  void update(const Eigen::VectorXd& displacement, double t);
  // Mean edge length of the faces in the current configuration (search margins, tolerances).
  double mean_face_size() const;
};

// A deformable surface: the faces of `faces` (a face set of the field mesh), DOFs from `dofs`
// (field 0, components 0..dim-1).
ContactSurface make_surface(const std::string& name, const core::Mesh& mesh,
                            const core::CellBlock& faces, const core::DofMap& dofs);
// A surface without DOFs from any mesh's face set (a rigid obstacle, or a body's face set
// before the field exists, for input checks in the reference configuration).
ContactSurface make_rigid_surface(const std::string& name, const core::Mesh& mesh,
                                  const core::CellBlock& faces, RigidMotion motion = {});

// Is the cell type a supported contact face in dimension dim (line2/line3, tri3/quad4)?
bool supported_contact_face(core::CellType type, int dim);

}  // namespace fsci::contact
