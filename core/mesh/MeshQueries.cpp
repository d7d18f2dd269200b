// Whole-mesh queries declared in Mesh.hpp: the boundary (facets owned by one cell), inverted-cell
// detection and the volume. Setup code: run-time cell types, but every Jacobian is fixed-size.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/mesh/CellLength.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::core {

namespace {

// A facet is identified by its sorted corner nodes (at most 4), padded with -1.
using FacetKey = std::array<int, 4>;
struct FacetKeyHash {
  size_t operator()(const FacetKey& k) const {
    size_t h = 1469598103934665603ull;
    for (int v : k) h = (h ^ static_cast<size_t>(static_cast<unsigned>(v))) * 1099511628211ull;
    return h;
  }
};

FacetKey facet_key(std::span<const int> cell, CellType type, int face) {
  const auto local = cell_face_nodes(type, face);
  const int nv = cell_num_vertices(cell_face_type(type, face));
  FacetKey k{-1, -1, -1, -1};
  for (int i = 0; i < nv; ++i) k[i] = cell[local[i]];
  std::sort(k.begin(), k.begin() + nv);
  return k;
}

// Gathers the first D coordinates of a cell's nodes: X[a*D + i].
template <int D>
void gather(const Mesh& mesh, std::span<const int> cell, double* X) {
  for (size_t a = 0; a < cell.size(); ++a)
    for (int i = 0; i < D; ++i) X[a * D + i] = mesh.node(cell[a])[i];
}

// Smallest det J of cell c over the points whose reference gradients are tabulated in dN.
template <int D>
double min_det(const Mesh& mesh, const CellBlock& b, int c, const std::vector<double>& dN, int npts,
               std::vector<double>& X) {
  const int n = b.nodes_per_cell();
  gather<D>(mesh, b.cell(c), X.data());
  double m = std::numeric_limits<double>::max();
  PointGeometry<D> g;
  for (int q = 0; q < npts; ++q) {
    compute_jacobian<D>(n, X.data(), dN.data() + static_cast<size_t>(q) * n * D, g);
    m = std::min(m, g.detJ);
  }
  return m;
}

template <int D>
void inverted_cells(const Mesh& mesh, int max_report, std::vector<InvertedCell>& out) {
  for (int bi = 0; bi < static_cast<int>(mesh.blocks.size()); ++bi) {
    const CellBlock& b = mesh.blocks[bi];
    if (cell_dim(b.type) != D) continue;
    const int n = b.nodes_per_cell();
    // Check points: every node of the reference cell, then the Gauss points of a degree-2 rule.
    std::vector<double> pts;
    const auto ref = cell_reference_nodes(b.type);
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < D; ++i) pts.push_back(ref[3 * a + i]);
    const QuadratureRule& rule = quadrature(b.type, 2);
    pts.insert(pts.end(), rule.points.begin(), rule.points.end());
    const int npts = static_cast<int>(pts.size()) / D;
    std::vector<double> dN(static_cast<size_t>(npts) * n * D), X(static_cast<size_t>(n) * D);
    for (int q = 0; q < npts; ++q)
      shape_gradients(b.type, pts.data() + q * D, dN.data() + static_cast<size_t>(q) * n * D);
    for (int c = 0; c < b.num_cells(); ++c) {
      const double m = min_det<D>(mesh, b, c, dN, npts, X);
      if (m <= 0.0) {
        if (max_report > 0 && static_cast<int>(out.size()) >= max_report) return;
        out.push_back({bi, c, m});
      }
    }
  }
}

template <int D>
double volume(const Mesh& mesh) {
  double v = 0.0;
  for (const CellBlock& b : mesh.blocks) {
    if (cell_dim(b.type) != D) continue;
    // The Jacobian determinant of an isoparametric cell of order p is a polynomial of degree
    // <= D p (per variable on tensor cells), so this rule integrates it exactly.
    const Tabulation tab = tabulate(b.type, quadrature(b.type, D * cell_order(b.type)));
    const int n = tab.num_nodes;
    std::vector<double> X(static_cast<size_t>(n) * D);
    PointGeometry<D> g;
    for (int c = 0; c < b.num_cells(); ++c) {
      gather<D>(mesh, b.cell(c), X.data());
      for (int q = 0; q < tab.num_points; ++q) {
        compute_jacobian<D>(n, X.data(), tab.gradients(q), g);
        v += g.detJ * tab.weights[q];
      }
    }
  }
  return v;
}

}  // namespace

CellBlock extract_boundary(const Mesh& mesh, const std::string& name) {
  struct Seen {
    int count = 0, block = -1, cell = -1, face = -1;
  };
  std::unordered_map<FacetKey, Seen, FacetKeyHash> facets;
  size_t total = 0;
  for (const CellBlock& b : mesh.blocks) total += static_cast<size_t>(b.num_cells()) * 6;
  facets.reserve(total);
  for (int bi = 0; bi < static_cast<int>(mesh.blocks.size()); ++bi) {
    const CellBlock& b = mesh.blocks[bi];
    if (cell_dim(b.type) != mesh.dim) continue;
    for (int c = 0; c < b.num_cells(); ++c)
      for (int f = 0; f < cell_num_faces(b.type); ++f) {
        Seen& s = facets[facet_key(b.cell(c), b.type, f)];
        if (s.count++ == 0) s.block = bi, s.cell = c, s.face = f;
      }
  }
  CellBlock out;
  out.name = name;
  bool typed = false;
  // Walk the cells again so the output order is deterministic (block, cell, face).
  for (int bi = 0; bi < static_cast<int>(mesh.blocks.size()); ++bi) {
    const CellBlock& b = mesh.blocks[bi];
    if (cell_dim(b.type) != mesh.dim) continue;
    for (int c = 0; c < b.num_cells(); ++c)
      for (int f = 0; f < cell_num_faces(b.type); ++f) {
        const Seen& s = facets.at(facet_key(b.cell(c), b.type, f));
        if (s.count != 1) continue;
        const CellType ft = cell_face_type(b.type, f);
        if (!typed) {
          out.type = ft, typed = true;
        } else if (ft != out.type) {
          throw std::invalid_argument("extract_boundary: boundary mixes face types " +
                                      std::string(cell_name(out.type)) + " and " +
                                      std::string(cell_name(ft)) + "; one face set holds one type");
        }
        for (int l : cell_face_nodes(b.type, f)) out.connectivity.push_back(b.cell(c)[l]);
        out.parent_block.push_back(bi);
        out.parent_cell.push_back(c);
        out.parent_face.push_back(f);
      }
  }
  if (!typed)  // no boundary (empty or closed mesh): still a well-typed, empty face set
    for (const CellBlock& b : mesh.blocks)
      if (cell_dim(b.type) == mesh.dim && cell_num_faces(b.type) > 0) {
        out.type = cell_face_type(b.type, 0);
        break;
      }
  return out;
}

std::vector<InvertedCell> find_inverted_cells(const Mesh& mesh, int max_report) {
  std::vector<InvertedCell> out;
  if (mesh.dim == 2) inverted_cells<2>(mesh, max_report, out);
  if (mesh.dim == 3) inverted_cells<3>(mesh, max_report, out);
  return out;
}

double mesh_volume(const Mesh& mesh) {
  if (mesh.dim == 2) return volume<2>(mesh);
  if (mesh.dim == 3) return volume<3>(mesh);
  return 0.0;
}

double smallest_cell_length(const Mesh& mesh) {
  double h2 = std::numeric_limits<double>::infinity();
  for (const CellBlock& b : mesh.blocks) {
    const int nv = cell_num_vertices(b.type);
    for (int c = 0; c < b.num_cells(); ++c) {
      const auto cell = b.cell(c);
      for (int i = 0; i < nv; ++i)
        for (int j = i + 1; j < nv; ++j) {
          const double* a = mesh.node(cell[i]);
          const double* d = mesh.node(cell[j]);
          const double dx = a[0] - d[0], dy = a[1] - d[1], dz = a[2] - d[2];
          h2 = std::min(h2, dx * dx + dy * dy + dz * dz);
        }
    }
  }
  return std::isfinite(h2) ? std::sqrt(h2) : 0.0;
}

double largest_cell_aspect_ratio(const Mesh& mesh) {
  double ratio = 0;
  for (const CellBlock& b : mesh.blocks) {
    const CellType lt = linear_cell_type(b.type);
    const int nf = cell_num_faces(lt);
    for (int c = 0; c < b.num_cells(); ++c) {
      const auto cell = b.cell(c);
      double lo = std::numeric_limits<double>::infinity(), hi = 0;
      // The edges: consecutive vertices of each facet (a facet is itself an edge in 2D).
      for (int f = 0; f < nf; ++f) {
        const auto fn = cell_face_nodes(lt, f);
        const int m = static_cast<int>(fn.size());
        for (int k = 0; k < (m == 2 ? 1 : m); ++k) {
          const double* a = mesh.node(cell[fn[k]]);
          const double* d = mesh.node(cell[fn[(k + 1) % m]]);
          const double dx = a[0] - d[0], dy = a[1] - d[1], dz = a[2] - d[2];
          const double l2 = dx * dx + dy * dy + dz * dz;
          lo = std::min(lo, l2);
          hi = std::max(hi, l2);
        }
      }
      if (lo > 0 && std::isfinite(lo)) ratio = std::max(ratio, std::sqrt(hi / lo));
    }
  }
  return ratio;
}

}  // namespace fsci::core
