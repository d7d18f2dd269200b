// Structured meshes of the parameter square/cube and mesh gluing (see Structured.hpp).
//
// One code path serves every cell type: cells are first described by their corner (vertex)
// positions on an integer lattice of the parameter domain (doubled for quadratic types so mid-edge,
// mid-face and centre nodes are lattice points too). The position of every cell node follows from
// the linear shape functions of the cell evaluated at the node's reference coordinates
// (cell_reference_nodes), so the Gmsh node order is taken from the one table that defines it.
// Quads/hexes are lattice boxes; triangles/tetrahedra are the Kuhn (Freudenthal) split of each box
// around its diagonal from parameter corner (0,..,0) to (1,..,1), which is conforming across boxes.
// A cell the map turns inside out (negative det J at its centre) gets its vertex order mirrored,
// so every cell is positively oriented; faces are then read from cell_face_nodes of the parent, so
// they are outward by construction.
#include "core/mesh/generators/Structured.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "core/fem/Geometry.hpp"
#include "core/fem/ShapeFunctions.hpp"

namespace fsci::core {

namespace {

const std::array<const char*, 6> kSideNames = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};

template <int D>
using Lat = std::array<int, D>;

// Reference centroid of a cell shape (where the orientation is checked).
std::array<double, 3> reference_centroid(CellType t) {
  switch (cell_shape(t)) {
    case Shape::triangle:
      return {1.0 / 3, 1.0 / 3, 0.0};
    case Shape::tetrahedron:
      return {0.25, 0.25, 0.25};
    default:
      return {0.0, 0.0, 0.0};
  }
}

// Vertex permutation that mirrors a cell (reverses its orientation) but keeps it the same cell.
std::vector<int> mirror_permutation(CellType t) {
  switch (cell_shape(t)) {
    case Shape::triangle:
      return {0, 2, 1};
    case Shape::tetrahedron:
      return {0, 2, 1, 3};
    case Shape::quadrilateral:
      return {1, 0, 3, 2};
    case Shape::hexahedron:
      return {1, 0, 3, 2, 5, 4, 7, 6};
    default:
      return {0};
  }
}

template <int D>
Mesh make_structured(
    const StructuredParams& p,
    const std::function<std::array<double, 3>(const std::array<double, D>&)>& map) {
  const CellType type = p.type;
  if (cell_dim(type) != D)
    throw std::invalid_argument("make_structured_" + std::to_string(D) + "d: cell type " +
                                std::string(cell_name(type)) + " is not a " + std::to_string(D) +
                                "D volume cell");
  const int m = cell_order(type);  // lattice points per cell edge interval
  const int nv = cell_num_vertices(type), nn = cell_num_nodes(type);
  const CellType lin = linear_cell_type(type);
  const bool simplex = is_simplex(type);

  // Parameter coordinate of every lattice index, per axis.
  std::array<std::vector<double>, D> par;
  std::array<int, D> L{};
  for (int k = 0; k < D; ++k) {
    if (p.n[k] < 1)
      throw std::invalid_argument("make_structured: need at least one cell per direction (got " +
                                  std::to_string(p.n[k]) + ")");
    const auto t = graded_breakpoints(p.n[k], p.grading[k]);
    L[k] = m * p.n[k] + 1;
    par[k].resize(L[k]);
    for (int i = 0; i < L[k]; ++i)
      par[k][i] = (i % m == 0) ? t[i / m] : 0.5 * (t[i / m] + t[i / m + 1]);
  }
  auto lattice_id = [&](const Lat<D>& q) {
    long id = 0;
    for (int k = D - 1; k >= 0; --k) id = id * L[k] + q[k];
    return id;
  };
  long num_lattice = 1;
  for (int k = 0; k < D; ++k) num_lattice *= L[k];

  // Cells by vertex lattice positions (Gmsh vertex order of the linear type).
  std::vector<Lat<D>> vertices;  // nv per cell
  std::array<int, 3> nc{1, 1, 1};
  for (int k = 0; k < D; ++k) nc[k] = p.n[k];
  for (int kz = 0; kz < nc[2]; ++kz)
    for (int jy = 0; jy < nc[1]; ++jy)
      for (int ix = 0; ix < nc[0]; ++ix) {
        const int o[3] = {ix, jy, kz};
        auto corner = [&](int dx, int dy, int dz) {
          Lat<D> q;
          const int d[3] = {dx, dy, dz};
          for (int k = 0; k < D; ++k) q[k] = m * (o[k] + d[k]);
          return q;
        };
        if (!simplex) {
          // Counter-clockwise bottom square, then (3D) the top square above it.
          constexpr int sq[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
          for (int dz = 0; dz < (D == 3 ? 2 : 1); ++dz)
            for (const auto& s : sq) vertices.push_back(corner(s[0], s[1], dz));
        } else {
          // Kuhn split: one simplex per axis permutation, walking from corner 0 to corner 1.
          std::array<int, D> perm;
          std::iota(perm.begin(), perm.end(), 0);
          do {
            int d[3] = {0, 0, 0};
            vertices.push_back(corner(0, 0, 0));
            for (int s = 0; s < D; ++s) {
              d[perm[s]] = 1;
              vertices.push_back(corner(d[0], d[1], d[2]));
            }
          } while (std::next_permutation(perm.begin(), perm.end()));
        }
      }
  const int num_cells = static_cast<int>(vertices.size()) / nv;

  // Lattice position of every node of a cell from its vertices (linear interpolation at the
  // node's reference coordinates; exact integers on the lattice).
  const auto ref = cell_reference_nodes(type);
  std::vector<double> lin_weights(static_cast<size_t>(nn) * nv);
  for (int a = 0; a < nn; ++a) shape_values(lin, ref.data() + 3 * a, lin_weights.data() + a * nv);
  auto cell_nodes_lattice = [&](const Lat<D>* v, Lat<D>* out) {
    for (int a = 0; a < nn; ++a)
      for (int k = 0; k < D; ++k) {
        double s = 0;
        for (int b = 0; b < nv; ++b) s += lin_weights[a * nv + b] * v[b][k];
        out[a][k] = static_cast<int>(std::lround(s));
      }
  };

  // Number the lattice points that carry a node, in lattice order, and place them by the map.
  std::vector<int> node_of(num_lattice, -1);
  std::vector<Lat<D>> cell_lat(static_cast<size_t>(num_cells) * nn);
  for (int c = 0; c < num_cells; ++c) {
    cell_nodes_lattice(&vertices[static_cast<size_t>(c) * nv],
                       &cell_lat[static_cast<size_t>(c) * nn]);
    for (int a = 0; a < nn; ++a) node_of[lattice_id(cell_lat[static_cast<size_t>(c) * nn + a])] = 0;
  }
  Mesh mesh;
  mesh.dim = D;
  for (long id = 0; id < num_lattice; ++id) {
    if (node_of[id] < 0) continue;
    long r = id;
    std::array<double, D> u;
    for (int k = 0; k < D; ++k) u[k] = par[k][r % L[k]], r /= L[k];
    const auto x = map(u);
    node_of[id] = mesh.add_node(x[0], x[1], x[2]);
  }

  CellBlock block;
  block.name = p.block_name;
  block.type = type;
  block.connectivity.resize(static_cast<size_t>(num_cells) * nn);
  const auto centre = reference_centroid(type);
  std::vector<double> dN(static_cast<size_t>(nn) * D), X(static_cast<size_t>(nn) * D);
  shape_gradients(type, centre.data(), dN.data());
  const auto mirror = mirror_permutation(type);
  for (int c = 0; c < num_cells; ++c) {
    Lat<D>* v = &vertices[static_cast<size_t>(c) * nv];
    Lat<D>* q = &cell_lat[static_cast<size_t>(c) * nn];
    int* conn = &block.connectivity[static_cast<size_t>(c) * nn];
    for (int pass = 0; pass < 2; ++pass) {
      for (int a = 0; a < nn; ++a) {
        conn[a] = node_of[lattice_id(q[a])];
        for (int k = 0; k < D; ++k) X[a * D + k] = mesh.node(conn[a])[k];
      }
      PointGeometry<D> g;
      compute_jacobian<D>(nn, X.data(), dN.data(), g);
      if (g.detJ >= 0 || pass == 1) break;
      std::vector<Lat<D>> w(v, v + nv);
      for (int b = 0; b < nv; ++b) v[b] = w[mirror[b]];
      cell_nodes_lattice(v, q);
    }
  }

  // Faces of the parameter sides, read from the parent cells so their orientation is outward.
  for (int side = 0; side < 2 * D; ++side) {
    const int axis = side / 2, value = side % 2 == 0 ? 0 : L[axis] - 1;
    const std::string& rename = p.side_names[side];
    const std::string name = rename.empty() ? kSideNames[side] : rename;
    CellBlock& fs = mesh.face_sets[name];
    fs.name = name;
    for (int c = 0; c < num_cells; ++c) {
      const Lat<D>* q = &cell_lat[static_cast<size_t>(c) * nn];
      for (int f = 0; f < cell_num_faces(type); ++f) {
        const CellType ft = cell_face_type(type, f);
        const auto local = cell_face_nodes(type, f);
        bool on = true;
        for (int i = 0; i < cell_num_vertices(ft) && on; ++i) on = q[local[i]][axis] == value;
        if (!on) continue;
        fs.type = ft;
        for (int l : local)
          fs.connectivity.push_back(block.connectivity[static_cast<size_t>(c) * nn + l]);
        fs.parent_block.push_back(0);
        fs.parent_cell.push_back(c);
        fs.parent_face.push_back(f);
      }
    }
  }
  mesh.blocks.push_back(std::move(block));
  return mesh;
}

// ---- merging ------------------------------------------------------------------------------------
struct CellKey {
  long x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellKeyHash {
  size_t operator()(const CellKey& k) const {
    return static_cast<size_t>(k.x) * 73856093u ^ static_cast<size_t>(k.y) * 19349663u ^
           static_cast<size_t>(k.z) * 83492791u;
  }
};

// Nodes within `tol` of an earlier node map to it; buckets of width h >= tol, so a match lies in
// one of the 27 buckets around a point.
class NodeMerger {
 public:
  NodeMerger(Mesh& out, double tol, double h) : out_(out), tol2_(tol * tol), h_(h) {}
  int insert(const double* x) {
    const CellKey k = key(x);
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          auto it = buckets_.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == buckets_.end()) continue;
          for (int n : it->second) {
            const double* y = out_.node(n);
            const double d2 = (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                              (x[2] - y[2]) * (x[2] - y[2]);
            if (d2 <= tol2_) return n;
          }
        }
    const int n = out_.add_node(x[0], x[1], x[2]);
    buckets_[k].push_back(n);
    return n;
  }

 private:
  CellKey key(const double* x) const {
    return {static_cast<long>(std::floor(x[0] / h_)), static_cast<long>(std::floor(x[1] / h_)),
            static_cast<long>(std::floor(x[2] / h_))};
  }
  Mesh& out_;
  double tol2_, h_;
  std::unordered_map<CellKey, std::vector<int>, CellKeyHash> buckets_;
};

}  // namespace

std::vector<double> graded_breakpoints(int n, double ratio) {
  if (n < 1) throw std::invalid_argument("graded_breakpoints: need n >= 1 intervals");
  if (!(ratio > 0) || !std::isfinite(ratio))
    throw std::invalid_argument("graded_breakpoints: grading ratio must be > 0 (got " +
                                std::to_string(ratio) + ")");
  // Geometric sizes h_i = q^i with q^(n-1) = ratio.
  const double q = n > 1 ? std::pow(ratio, 1.0 / (n - 1)) : 1.0;
  std::vector<double> t(n + 1, 0.0);
  double h = 1.0;
  for (int i = 0; i < n; ++i) t[i + 1] = t[i] + h, h *= q;
  const double total = t[n];
  for (double& v : t) v /= total;
  t[n] = 1.0;
  return t;
}

Mesh make_structured_2d(const StructuredParams& p, const Map2D& map) {
  return make_structured<2>(p, [&](const std::array<double, 2>& u) {
    const auto x = map(u[0], u[1]);
    return std::array<double, 3>{x[0], x[1], 0.0};
  });
}

Mesh make_structured_3d(const StructuredParams& p, const Map3D& map) {
  return make_structured<3>(p,
                            [&](const std::array<double, 3>& u) { return map(u[0], u[1], u[2]); });
}

Mesh make_rectangle(double x0, double y0, double x1, double y1, int nx, int ny, CellType type,
                    double grading_x, double grading_y) {
  StructuredParams p;
  p.n = {nx, ny, 1};
  p.grading = {grading_x, grading_y, 1.0};
  p.type = type;
  return make_structured_2d(p, [=](double u, double v) {
    return std::array<double, 2>{x0 + u * (x1 - x0), y0 + v * (y1 - y0)};
  });
}

Mesh make_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
              const std::array<int, 3>& n, CellType type, const std::array<double, 3>& grading) {
  StructuredParams p;
  p.n = n;
  p.grading = grading;
  p.type = type;
  return make_structured_3d(p, [=](double u, double v, double w) {
    return std::array<double, 3>{lo[0] + u * (hi[0] - lo[0]), lo[1] + v * (hi[1] - lo[1]),
                                 lo[2] + w * (hi[2] - lo[2])};
  });
}

Mesh merge_meshes(const std::vector<Mesh>& parts, double tolerance) {
  Mesh out;
  if (parts.empty()) return out;
  out.dim = parts[0].dim;
  double extent = 0.0;
  for (const Mesh& m : parts) {
    if (m.dim != out.dim)
      throw std::invalid_argument("merge_meshes: parts of dimension " + std::to_string(out.dim) +
                                  " and " + std::to_string(m.dim) + " cannot be glued");
    if (m.num_nodes() == 0) continue;
    double lo[3], hi[3];
    m.bounding_box(lo, hi);
    for (int i = 0; i < 3; ++i) extent = std::max({extent, std::abs(lo[i]), std::abs(hi[i])});
  }
  // The bucket width is at least the tolerance, and not so small that bucket indices overflow.
  const double h = std::max({tolerance, 1e-12 * extent, 1e-300});
  NodeMerger merger(out, std::max(tolerance, 0.0), h);

  std::map<std::string, int> block_index;
  for (const Mesh& m : parts) {
    std::vector<int> node_map(m.num_nodes());
    for (int n = 0; n < m.num_nodes(); ++n) node_map[n] = merger.insert(m.node(n));
    std::vector<int> bmap(m.blocks.size()), cell_offset(m.blocks.size());
    for (size_t b = 0; b < m.blocks.size(); ++b) {
      const CellBlock& src = m.blocks[b];
      auto [it, fresh] = block_index.emplace(src.name, static_cast<int>(out.blocks.size()));
      if (fresh) {
        out.blocks.emplace_back();
        out.blocks.back().name = src.name;
        out.blocks.back().type = src.type;
      }
      CellBlock& dst = out.blocks[it->second];
      if (dst.type != src.type)
        throw std::invalid_argument("merge_meshes: block '" + src.name + "' holds " +
                                    std::string(cell_name(dst.type)) + " and " +
                                    std::string(cell_name(src.type)) + " cells");
      bmap[b] = it->second;
      cell_offset[b] = dst.num_cells();
      for (int n : src.connectivity) dst.connectivity.push_back(node_map[n]);
    }
    for (const auto& [name, src] : m.face_sets) {
      auto [it, fresh] = out.face_sets.try_emplace(name);
      CellBlock& dst = it->second;
      if (fresh) dst.name = name, dst.type = src.type;
      if (src.num_cells() == 0) continue;
      if (dst.num_cells() == 0) dst.type = src.type;
      if (dst.type != src.type)
        throw std::invalid_argument("merge_meshes: face set '" + name + "' holds " +
                                    std::string(cell_name(dst.type)) + " and " +
                                    std::string(cell_name(src.type)) + " faces");
      // Parents survive only if every contribution has them.
      const bool keep_parents = src.has_parents() && (dst.num_cells() == 0 || dst.has_parents());
      if (!keep_parents) dst.parent_block.clear(), dst.parent_cell.clear(), dst.parent_face.clear();
      for (int n : src.connectivity) dst.connectivity.push_back(node_map[n]);
      if (keep_parents)
        for (int f = 0; f < src.num_cells(); ++f) {
          const int pb = src.parent_block[f];
          dst.parent_block.push_back(bmap[pb]);
          dst.parent_cell.push_back(cell_offset[pb] + src.parent_cell[f]);
          dst.parent_face.push_back(src.parent_face[f]);
        }
    }
    for (const auto& [name, src] : m.node_sets) {
      auto& dst = out.node_sets[name];
      for (int n : src) dst.push_back(node_map[n]);
    }
  }
  for (auto& [name, ns] : out.node_sets) {
    std::sort(ns.begin(), ns.end());
    ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
  }
  // Internal faces (present twice once glued) leave the '_' face sets.
  for (auto& entry : out.face_sets) {
    // Not a structured binding: clang before 16 cannot capture one in the lambda below.
    const std::string& name = entry.first;
    CellBlock& fs = entry.second;
    if (name.empty() || name[0] != '_' || fs.num_cells() == 0) continue;
    const int npc = fs.nodes_per_cell(), nv = cell_num_vertices(fs.type);
    auto key = [&](int f) {
      std::vector<int> k(fs.connectivity.begin() + static_cast<long>(f) * npc,
                         fs.connectivity.begin() + static_cast<long>(f) * npc + nv);
      std::sort(k.begin(), k.end());
      return k;
    };
    std::map<std::vector<int>, int> count;
    for (int f = 0; f < fs.num_cells(); ++f) ++count[key(f)];
    CellBlock kept;
    kept.name = fs.name;
    kept.type = fs.type;
    const bool parents = fs.has_parents();
    for (int f = 0; f < fs.num_cells(); ++f) {
      if (count[key(f)] > 1) continue;
      auto face = fs.cell(f);
      kept.connectivity.insert(kept.connectivity.end(), face.begin(), face.end());
      if (parents) {
        kept.parent_block.push_back(fs.parent_block[f]);
        kept.parent_cell.push_back(fs.parent_cell[f]);
        kept.parent_face.push_back(fs.parent_face[f]);
      }
    }
    fs = std::move(kept);
  }
  return out;
}

}  // namespace fsci::core
