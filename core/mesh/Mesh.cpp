#include "core/mesh/Mesh.hpp"

#include <algorithm>
#include <limits>

namespace fsci::core {

namespace {
template <class Map>
std::string join_keys(const Map& m) {
  std::string s;
  for (const auto& [k, v] : m) {
    if (!s.empty()) s += ", ";
    s += k;
  }
  return s.empty() ? "(none)" : s;
}
}  // namespace

int Mesh::num_cells() const {
  int n = 0;
  for (const auto& b : blocks) n += b.num_cells();
  return n;
}

int Mesh::add_node(double x, double y, double z) {
  coords.push_back(x);
  coords.push_back(y);
  coords.push_back(z);
  return num_nodes() - 1;
}

const CellBlock* Mesh::find_block(const std::string& name) const {
  for (const auto& b : blocks)
    if (b.name == name) return &b;
  return nullptr;
}

const CellBlock* Mesh::find_face_set(const std::string& name) const {
  auto it = face_sets.find(name);
  return it == face_sets.end() ? nullptr : &it->second;
}

const std::vector<int>* Mesh::find_node_set(const std::string& name) const {
  auto it = node_sets.find(name);
  return it == node_sets.end() ? nullptr : &it->second;
}

std::string Mesh::face_set_names() const {
  return join_keys(face_sets);
}
std::string Mesh::node_set_names() const {
  return join_keys(node_sets);
}
std::string Mesh::block_names() const {
  std::string s;
  for (const auto& b : blocks) {
    if (!s.empty()) s += ", ";
    s += b.name;
  }
  return s.empty() ? "(none)" : s;
}

std::vector<int> Mesh::face_set_nodes(const std::string& name) const {
  std::vector<int> out;
  if (const CellBlock* f = find_face_set(name)) out = f->connectivity;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<char> Mesh::vertex_mask() const {
  std::vector<char> m(num_nodes(), 0);
  for (const auto& b : blocks) {
    const int nv = cell_num_vertices(b.type);
    for (int c = 0; c < b.num_cells(); ++c) {
      auto nodes = b.cell(c);
      for (int a = 0; a < nv; ++a) m[nodes[a]] = 1;
    }
  }
  return m;
}

void Mesh::bounding_box(double lo[3], double hi[3]) const {
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::numeric_limits<double>::max();
    hi[i] = std::numeric_limits<double>::lowest();
  }
  for (int n = 0; n < num_nodes(); ++n)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], node(n)[i]);
      hi[i] = std::max(hi[i], node(n)[i]);
    }
}

}  // namespace fsci::core
