#pragma once
// The points where a field evaluates the functions its input gives (boundary values, tractions,
// body forces, initial fields), for the check at the start time that they are finite there: an
// expression such as "1/x" on a boundary through x = 0 is reported at its key with the point and
// the value before anything is assembled, not as "residual is not finite" in the first step.
//
//   auto xyz = face_points(mesh, *mesh.find_face_set("left"));       // nodes + Gauss points
//   if (auto msg = non_finite_at(expr, xyz, t_start, mesh.dim)) node.error(key, *msg + ...);
#include <optional>
#include <string>
#include <vector>

#include "core/expr/Expression.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::core {

// x, y, z triples: the nodes of the faces and the Gauss points of each face (a rule exact to
// degree 2 * order + 1, at least as many points as any boundary integral of the fields uses).
std::vector<double> face_points(const Mesh& mesh, const CellBlock& faces);
// x, y, z triples of the given nodes.
std::vector<double> node_points(const Mesh& mesh, const std::vector<int>& nodes);
// Every node of the mesh and the Gauss points of every cell (volume sources, initial fields).
std::vector<double> cell_points(const Mesh& mesh);

// nullopt if `e` is finite at every point at time t, else what a user must read:
// "'1/x' evaluates to inf at (0, 0.5) at t = 0" (dim coordinates).
std::optional<std::string> non_finite_at(const Expression& e, const std::vector<double>& xyz,
                                         double t, int dim);

}  // namespace fsci::core
