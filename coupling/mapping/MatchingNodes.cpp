// Matching nodes: both interfaces have their nodes at the same positions (a conforming mesh
// cut in two); M is a permutation (a selection, when the target has fewer nodes).
#include <limits>
#include <vector>

#include "coupling/mapping/BoxGrid.hpp"
#include "coupling/mapping/InterfaceMapping.hpp"
#include "coupling/mapping/MappingUtil.hpp"

namespace fsci::coupling {

MappingMatrix matching_nodes_matrix(const core::InterfaceSurface& source,
                                    const core::InterfaceSurface& target, double tolerance) {
  const double h = source.num_faces() > 0 ? shortest_face_edge(source) : 0.0;
  Eigen::Vector3d lo, hi;
  detail::bounding_box(source.reference, lo, hi);
  const double diag = (hi - lo).norm();
  const double tol = tolerance * (h > 0 ? h : std::max(diag, 1.0));
  BoxGrid grid(lo, hi, h > 0 ? h : diag);
  for (int j = 0; j < source.num_nodes(); ++j)
    grid.insert(j, source.reference.col(j), source.reference.col(j));
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < target.num_nodes(); ++k) {
    const Eigen::Vector3d p = target.reference.col(k);
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    grid.visit(p, tol, [&](int j) {
      const double d = (source.reference.col(j) - p).norm();
      if (d < best_d) best_d = d, best = j;
    });
    if (best < 0 || best_d > tol)
      throw MappingError("matching nodes: " + detail::describe_node(target, k) +
                         " has no partner node within " + std::to_string(tol) +
                         " on the other interface (meshes that do not match need "
                         "mapping: nearest-projection or rbf)");
    t.emplace_back(k, best, 1.0);
  }
  MappingMatrix M(target.num_nodes(), source.num_nodes());
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

}  // namespace fsci::coupling
