// Nearest projection: each target node is projected onto the closest source face (Gauss-Newton
// on |x(xi) - p|^2 over the face's reference domain, the iterate clipped to it); its row of M
// holds that face's shape functions at the projection. Exact for every field the source faces
// represent (linear fields on linear faces, quadratics on quadratic faces) at target nodes that
// lie on the source surface.
#include <array>
#include <limits>
#include <vector>

#include "core/fem/ShapeFunctions.hpp"
#include "coupling/mapping/BoxGrid.hpp"
#include "coupling/mapping/InterfaceMapping.hpp"
#include "coupling/mapping/MappingUtil.hpp"

namespace fsci::coupling {

namespace {

constexpr int kMaxFaceNodes = 9;

// Clips a reference point into the face's reference domain.
void clip(core::Shape shape, double* xi) {
  if (shape == core::Shape::triangle) {
    xi[0] = std::max(0.0, xi[0]);
    xi[1] = std::max(0.0, xi[1]);
    const double s = xi[0] + xi[1];
    if (s > 1) {
      xi[0] -= 0.5 * (s - 1);
      xi[1] -= 0.5 * (s - 1);
      xi[0] = std::clamp(xi[0], 0.0, 1.0);
      xi[1] = 1.0 - xi[0];
    }
  } else {
    const int r = shape == core::Shape::line ? 1 : 2;
    for (int i = 0; i < r; ++i) xi[i] = std::clamp(xi[i], -1.0, 1.0);
  }
}

struct Projection {
  double distance = std::numeric_limits<double>::infinity();
  std::array<double, kMaxFaceNodes> N{};
};

Projection project(const core::InterfaceSurface& s, int face, const Eigen::Vector3d& p) {
  const core::CellType t = s.face_type;
  const int nn = core::cell_num_nodes(t), r = core::cell_dim(t);
  const core::Shape shape = core::cell_shape(t);
  const int* f = s.faces.data() + static_cast<size_t>(face) * nn;
  double xi[2] = {shape == core::Shape::triangle ? 1.0 / 3 : 0.0,
                  shape == core::Shape::triangle ? 1.0 / 3 : 0.0};
  Projection out;
  double dN[kMaxFaceNodes * 2];
  for (int it = 0; it < 25; ++it) {
    core::shape_values(t, xi, out.N.data());
    core::shape_gradients(t, xi, dN);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 3, 2> T = Eigen::Matrix<double, 3, 2>::Zero();
    for (int a = 0; a < nn; ++a) {
      x += out.N[a] * s.reference.col(f[a]);
      for (int j = 0; j < r; ++j) T.col(j) += dN[a * r + j] * s.reference.col(f[a]);
    }
    const Eigen::Vector3d g = p - x;
    double step[2] = {0, 0};
    if (r == 1) {
      step[0] = T.col(0).dot(g) / T.col(0).squaredNorm();
    } else {
      const Eigen::Matrix2d G = T.transpose() * T;
      const Eigen::Vector2d d = G.ldlt().solve(T.transpose() * g);
      step[0] = d[0];
      step[1] = d[1];
    }
    const double old[2] = {xi[0], xi[1]};
    xi[0] += step[0];
    xi[1] += step[1];
    clip(shape, xi);
    if (std::abs(xi[0] - old[0]) + std::abs(xi[1] - old[1]) < 1e-14) break;
  }
  core::shape_values(t, xi, out.N.data());
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int a = 0; a < nn; ++a) x += out.N[a] * s.reference.col(f[a]);
  out.distance = (x - p).norm();
  return out;
}

}  // namespace

MappingMatrix nearest_projection_matrix(const core::InterfaceSurface& source,
                                        const core::InterfaceSurface& target, double tolerance) {
  const int nf = source.num_faces();
  if (nf == 0) throw MappingError("nearest projection: the source interface has no faces");
  const int nn = core::cell_num_nodes(source.face_type);
  if (nn > kMaxFaceNodes) throw MappingError("nearest projection: unsupported face type");
  // Faces bucketed by their boxes inflated by the acceptance distance.
  std::vector<double> size(nf, 0.0);
  Eigen::Vector3d lo, hi;
  detail::bounding_box(source.reference, lo, hi);
  BoxGrid grid(lo, hi, longest_face_edge(source));
  for (int e = 0; e < nf; ++e) {
    Eigen::Vector3d a = source.reference.col(source.faces[e * nn]), b = a;
    for (int k = 1; k < nn; ++k) {
      a = a.cwiseMin(source.reference.col(source.faces[e * nn + k]));
      b = b.cwiseMax(source.reference.col(source.faces[e * nn + k]));
    }
    size[e] = (b - a).norm();
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(tolerance * size[e]);
    grid.insert(e, a - pad, b + pad);
  }
  std::vector<Eigen::Triplet<double>> t;
  std::vector<int> seen(nf, -1);
  for (int k = 0; k < target.num_nodes(); ++k) {
    const Eigen::Vector3d p = target.reference.col(k);
    Projection best;
    int best_face = -1;
    grid.visit(p, 0.0, [&](int e) {
      if (seen[e] == k) return;
      seen[e] = k;
      Projection pr = project(source, e, p);
      if (pr.distance <= tolerance * size[e] && pr.distance < best.distance)
        best = pr, best_face = e;
    });
    if (best_face < 0)
      throw MappingError("nearest projection: " + detail::describe_node(target, k) +
                         " is farther than " + std::to_string(tolerance) +
                         " face sizes from every face of the other interface (do the two "
                         "interfaces describe the same surface?)");
    for (int a = 0; a < nn; ++a)
      if (best.N[a] != 0.0) t.emplace_back(k, source.faces[best_face * nn + a], best.N[a]);
  }
  MappingMatrix M(target.num_nodes(), source.num_nodes());
  M.setFromTriplets(t.begin(), t.end());  // sums a node shared by two terms: none here
  return M;
}

}  // namespace fsci::coupling
