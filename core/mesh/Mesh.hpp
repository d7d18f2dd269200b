#pragma once
// An unstructured mesh: nodes, cell blocks of one type each, named face sets and node sets.
//
// Coordinates are stored with stride 3 in every dimension (z = 0 in 2D) so output and
// geometry code never branch on the dimension for storage. Volume cells live in `blocks`
// (cell dimension == dim); boundary or interface pieces live in `face_sets` (dimension dim-1),
// each a CellBlock of its own face type. A face set may remember, per face, the volume cell it
// bounds (parent) and which local face it is, when the generator or reader knows it.
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/fem/CellType.hpp"

namespace fsci::core {

struct CellBlock {
  std::string name;
  CellType type = CellType::point1;
  std::vector<int> connectivity;  // num_nodes(type) node ids per cell
  // Optional: for face sets, the bounding volume cell (block index, cell index, local face).
  std::vector<int> parent_block, parent_cell, parent_face;

  int nodes_per_cell() const { return cell_num_nodes(type); }
  int num_cells() const {
    return nodes_per_cell() ? static_cast<int>(connectivity.size()) / nodes_per_cell() : 0;
  }
  std::span<const int> cell(int c) const {
    return {connectivity.data() + static_cast<size_t>(c) * nodes_per_cell(),
            static_cast<size_t>(nodes_per_cell())};
  }
  bool has_parents() const { return parent_cell.size() == static_cast<size_t>(num_cells()); }
};

class Mesh {
 public:
  int dim = 0;                                        // spatial dimension (2 or 3)
  std::vector<double> coords;                         // 3 per node
  std::vector<CellBlock> blocks;                      // volume cells
  std::map<std::string, CellBlock> face_sets;         // named facets (boundaries, interfaces)
  std::map<std::string, std::vector<int>> node_sets;  // named nodes (sorted, unique)

  int num_nodes() const { return static_cast<int>(coords.size() / 3); }
  int num_cells() const;  // over all blocks
  const double* node(int i) const { return coords.data() + 3 * static_cast<size_t>(i); }
  double* node(int i) { return coords.data() + 3 * static_cast<size_t>(i); }
  int add_node(double x, double y, double z = 0.0);

  // Lookup by name; nullptr when absent (callers report the error with the config location).
  const CellBlock* find_block(const std::string& name) const;
  const CellBlock* find_face_set(const std::string& name) const;
  const std::vector<int>* find_node_set(const std::string& name) const;
  // Comma-separated names, for "available: ..." in error messages.
  std::string face_set_names() const;
  std::string node_set_names() const;
  std::string block_names() const;

  // Nodes of a face set (sorted, unique). Adds the node set "<face set name>" view if asked.
  std::vector<int> face_set_nodes(const std::string& name) const;

  // Mark which nodes are corner nodes of some volume cell (for vertex-only fields).
  std::vector<char> vertex_mask() const;

  // Axis-aligned bounding box: lo[3], hi[3].
  void bounding_box(double lo[3], double hi[3]) const;
};

// All facets of the volume blocks that belong to exactly one cell, as a face set with parents.
CellBlock extract_boundary(const Mesh& mesh, const std::string& name = "boundary");

// Facets of the boundary whose nodes all satisfy pred(x) — e.g. x == 0 for a clamped edge.
template <class Pred>
CellBlock select_faces(const Mesh& mesh, const CellBlock& faces, const std::string& name,
                       Pred&& pred) {
  CellBlock out;
  out.name = name;
  out.type = faces.type;
  const bool parents = faces.has_parents();
  for (int f = 0; f < faces.num_cells(); ++f) {
    bool all = true;
    for (int n : faces.cell(f)) all = all && pred(mesh.node(n));
    if (!all) continue;
    for (int n : faces.cell(f)) out.connectivity.push_back(n);
    if (parents) {
      out.parent_block.push_back(faces.parent_block[f]);
      out.parent_cell.push_back(faces.parent_cell[f]);
      out.parent_face.push_back(faces.parent_face[f]);
    }
  }
  return out;
}

// Signed measure checks: the cells whose Jacobian determinant is <= 0 (or changes sign) at
// any node or quadrature point; used to reject inverted meshes before work starts.
struct InvertedCell {
  int block, cell;
  double min_detJ;
};
std::vector<InvertedCell> find_inverted_cells(const Mesh& mesh, int max_report = 10);

// Total volume (area in 2D) of the volume blocks, by quadrature.
double mesh_volume(const Mesh& mesh);

}  // namespace fsci::core
