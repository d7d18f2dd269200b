#pragma once
// Small helpers of the mapping kinds: bounding boxes and the description of a node in errors.
#include <Eigen/Dense>
#include <cstdio>
#include <string>

#include "core/field/Field.hpp"

namespace fsci::coupling::detail {

inline void bounding_box(const Eigen::Matrix3Xd& x, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = x.rowwise().minCoeff();
  hi = x.rowwise().maxCoeff();
}

// "target node 12 (node 345 of its field) at (0.6, 0.21, 0)".
inline std::string describe_node(const core::InterfaceSurface& s, int k) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "interface node %d (node %d of its field) at (%.6g, %.6g, %.6g)",
                k, s.nodes.empty() ? k : s.nodes[k], s.reference(0, k), s.reference(1, k),
                s.reference(2, k));
  return buf;
}

}  // namespace fsci::coupling::detail
