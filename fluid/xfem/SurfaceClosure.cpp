#include "fluid/xfem/SurfaceClosure.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsci::fluid::xfem {

SurfaceClosure::SurfaceClosure(const core::InterfaceSurface& open, int dim) : closed_(open) {
  open_nodes_ = open.num_nodes();
  open_faces_ = open.num_faces();
  if (dim == 3) {
    // A surface with a free boundary would need a cap, which this class does not build: every
    // edge between two corners must belong to two faces.
    const int nn = core::cell_num_nodes(open.face_type);
    const int nv = core::cell_num_vertices(open.face_type);
    std::map<std::pair<int, int>, int> edges;
    for (int f = 0; f < open_faces_; ++f)
      for (int a = 0; a < nv; ++a) {
        const int i = open.faces[static_cast<size_t>(f) * nn + a];
        const int j = open.faces[static_cast<size_t>(f) * nn + (a + 1) % nv];
        ++edges[{std::min(i, j), std::max(i, j)}];
      }
    for (const auto& [e, count] : edges)
      if (count != 2)
        throw std::invalid_argument(
            "embedded interface: in 3D the surface must be closed, but the edge between nodes " +
            std::to_string(open.nodes[e.first]) + " and " + std::to_string(open.nodes[e.second]) +
            " belongs to " + std::to_string(count) + " face(s)");
    return;
  }
  if (open.face_type != core::CellType::line2 && open.face_type != core::CellType::line3)
    throw std::invalid_argument(std::string("embedded interface: 2D faces must be lines, not ") +
                                std::string(core::cell_name(open.face_type)));
  // Faces run from node 0 to node 1 (line3: node 2 in the middle); a consistently oriented
  // chain has every inner node once as a start and once as an end.
  const int nn = core::cell_num_nodes(open.face_type);
  std::vector<int> starts(open_nodes_, 0), ends(open_nodes_, 0);
  for (int f = 0; f < open_faces_; ++f) {
    ++starts[open.faces[static_cast<size_t>(f) * nn]];
    ++ends[open.faces[static_cast<size_t>(f) * nn + 1]];
  }
  int firsts = 0, lasts = 0;
  for (int k = 0; k < open_nodes_; ++k) {
    if (starts[k] > 1 || ends[k] > 1)
      throw std::invalid_argument(
          "embedded interface: node " + std::to_string(open.nodes[k]) +
          " starts or ends two faces (a branching or inconsistently oriented polyline)");
    if (starts[k] == 1 && ends[k] == 0) first_ = k, ++firsts;
    if (ends[k] == 1 && starts[k] == 0) last_ = k, ++lasts;
  }
  if (firsts == 0 && lasts == 0) return;  // closed already
  if (firsts != 1 || lasts != 1)
    throw std::invalid_argument("embedded interface: the polyline has " + std::to_string(firsts) +
                                " open chains; the XFEM fluid closes exactly one");
  added_ = true;
  closed_.faces.push_back(last_);
  closed_.faces.push_back(first_);
  if (nn == 3) {
    closed_.faces.push_back(open_nodes_);
    closed_.nodes.push_back(-1);  // no node of the structure
    closed_.reference.conservativeResize(3, open_nodes_ + 1);
    closed_.reference.col(open_nodes_) =
        0.5 * (open.reference.col(first_) + open.reference.col(last_));
    closed_.current = closed_.reference;
  }
}

void SurfaceClosure::update(const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xd& velocities,
                            Eigen::Matrix3Xd& closed_velocities) {
  if (positions.cols() != open_nodes_ || velocities.cols() != open_nodes_)
    throw std::invalid_argument("embedded interface: got values for " +
                                std::to_string(positions.cols()) + " nodes, the surface has " +
                                std::to_string(open_nodes_));
  const int n = closed_.num_nodes();
  closed_.current.leftCols(open_nodes_) = positions;
  closed_velocities.resize(3, n);
  closed_velocities.leftCols(open_nodes_) = velocities;
  if (n > open_nodes_) {
    closed_.current.col(open_nodes_) = 0.5 * (positions.col(first_) + positions.col(last_));
    closed_velocities.col(open_nodes_) = 0.5 * (velocities.col(first_) + velocities.col(last_));
  }
}

Eigen::Matrix3Xd SurfaceClosure::fold_forces(const Eigen::Matrix3Xd& closed_forces) const {
  Eigen::Matrix3Xd f = closed_forces.leftCols(open_nodes_);
  if (closed_forces.cols() > open_nodes_) {
    // The mid node's value is the ends' mean, so its force splits evenly between them.
    f.col(first_) += 0.5 * closed_forces.col(open_nodes_);
    f.col(last_) += 0.5 * closed_forces.col(open_nodes_);
  }
  return f;
}

}  // namespace fsci::fluid::xfem
