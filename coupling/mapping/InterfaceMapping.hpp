#pragma once
// Transfer of interface data between two independently meshed interface surfaces (the
// structure's and a fluid's, each in its own numbering; core::InterfaceSurface).
//
// Every mapping here is linear: one sparse matrix M (target nodes x source nodes) interpolates
// values at the source nodes onto the target nodes (consistent: displacements, velocities,
// positions), and its transpose carries nodal forces back (conservative):
//   target = M source,      f_source = M^T f_target.
// The conservative direction preserves the total force whenever the rows of M sum to one
// (every mapping here reproduces constants), and the total moment whenever M reproduces linear
// fields at the target nodes (matching nodes always; projection when the target nodes lie on
// the source surface; RBF always, by its linear polynomial). Using M^T for the forces makes the
// interface work the same on both sides: f_s . d_s = f_t . (M d_s) (Farhat, Lesoinne &
// LeTallec, CMAME 157, 1998; preCICE's conservative mappings are the same construction).
//
// Kinds (built in the reference configuration, once):
//   matching            target node k takes the value of the source node at its position
//   nearest-projection  the closest point on the source faces; the face's shape functions there
//   rbf                 Wendland C2 radial basis functions with compact support plus a linear
//                       polynomial (interpolation in the sense of the RBF, not of the faces)
// A target node without a partner (no source node at its position, no source face near it, no
// source node within the support radius) is an error: MappingError names it.
//
// Calling order: auto map = build_mapping(params, source, target); then per exchange
// map.consistent(source_values, target_values) / map.conservative(target_forces, source_forces).
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <stdexcept>
#include <string>

#include "core/field/Field.hpp"

namespace fsci::coupling {

enum class MappingKind { matching, nearest_projection, rbf };

struct MappingParams {
  MappingKind kind = MappingKind::matching;
  // matching: a partner is closer than tolerance * (shortest source face edge);
  // nearest-projection: the projection lies within tolerance * (that face's size) of the node.
  // Negative: the kind's default (1e-6 for matching, 0.1 for projection).
  double tolerance = -1.0;
  // rbf: support radius of the Wendland C2 function (0: 5 x the longest source face).
  double support_radius = 0.0;
};

class MappingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using MappingMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

class InterfaceMapping {
 public:
  InterfaceMapping() = default;
  explicit InterfaceMapping(MappingMatrix M) : M_(std::move(M)) {}
  int source_size() const { return static_cast<int>(M_.cols()); }
  int target_size() const { return static_cast<int>(M_.rows()); }
  // Columns are nodes (rows x, y, z), as in core::InterfaceData.
  void consistent(const Eigen::Matrix3Xd& source, Eigen::Matrix3Xd& target) const {
    target = source * M_.transpose();
  }
  void conservative(const Eigen::Matrix3Xd& target, Eigen::Matrix3Xd& source) const {
    source = target * M_;
  }
  const MappingMatrix& matrix() const { return M_; }

 private:
  MappingMatrix M_;
};

// Throws MappingError when a target node has no partner (the message names the node, its
// position and its distance to the source).
InterfaceMapping build_mapping(const MappingParams& params, const core::InterfaceSurface& source,
                               const core::InterfaceSurface& target);

// The kinds, one function each (MatchingNodes.cpp, NearestProjection.cpp, RbfMapping.cpp).
MappingMatrix matching_nodes_matrix(const core::InterfaceSurface& source,
                                    const core::InterfaceSurface& target, double tolerance);
MappingMatrix nearest_projection_matrix(const core::InterfaceSurface& source,
                                        const core::InterfaceSurface& target, double tolerance);
MappingMatrix rbf_matrix(const core::InterfaceSurface& source, const core::InterfaceSurface& target,
                         double support_radius);

// Config word <-> kind: "matching", "nearest-projection", "rbf".
const char* mapping_word(MappingKind kind);
bool mapping_from_word(const std::string& word, MappingKind& out);

// Face geometry helpers shared by the kinds.
double longest_face_edge(const core::InterfaceSurface& s);
double shortest_face_edge(const core::InterfaceSurface& s);

}  // namespace fsci::coupling
