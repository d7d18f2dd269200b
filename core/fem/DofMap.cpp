#include "core/fem/DofMap.hpp"

#include <algorithm>
#include <stdexcept>

namespace fsci::core {

int DofMap::add_field(const FieldSpec& spec) {
  if (spec.components < 1) throw std::invalid_argument("DofMap: field needs >= 1 component");
  fields_.push_back(spec);
  return num_fields() - 1;
}

void DofMap::distribute(const Mesh& mesh) {
  num_nodes_ = mesh.num_nodes();
  const size_t nf = fields_.size();
  first_.assign(static_cast<size_t>(num_nodes_) * nf, -1);
  std::vector<char> used(num_nodes_, 0), vertex(num_nodes_, 0);
  for (const auto& b : mesh.blocks) {
    const int nv = cell_num_vertices(b.type);
    for (int c = 0; c < b.num_cells(); ++c) {
      auto nodes = b.cell(c);
      for (int a = 0; a < static_cast<int>(nodes.size()); ++a) {
        used[nodes[a]] = 1;
        if (a < nv) vertex[nodes[a]] = 1;
      }
    }
  }
  int next = 0;
  for (int n = 0; n < num_nodes_; ++n) {
    for (size_t f = 0; f < nf; ++f) {
      const bool carries = fields_[f].nodes == NodeSubset::all ? used[n] != 0 : vertex[n] != 0;
      if (!carries) continue;
      first_[n * nf + f] = next;
      next += fields_[f].components;
    }
  }
  num_dofs_ = next;
  index_sets_.clear();
  constrained_.assign(num_dofs_, 0);
  number_equations();
}

void DofMap::unconstrain_all() {
  std::fill(constrained_.begin(), constrained_.end(), 0);
}

void DofMap::number_equations() {
  equation_.assign(num_dofs_, -1);
  int e = 0;
  for (int d = 0; d < num_dofs_; ++d)
    if (!constrained_[d]) equation_[d] = e++;
  num_equations_ = e;
  ++numbering_version_;
}

std::vector<int> DofMap::field_dofs(int field) const {
  std::vector<int> out;
  for (int n = 0; n < num_nodes_; ++n) {
    const int base = first_[static_cast<size_t>(n) * fields_.size() + field];
    if (base < 0) continue;
    for (int c = 0; c < fields_[field].components; ++c) out.push_back(base + c);
  }
  return out;
}

std::vector<int> DofMap::constrained_dofs() const {
  std::vector<int> out;
  for (int d = 0; d < num_dofs_; ++d)
    if (constrained_[d]) out.push_back(d);
  return out;
}

std::vector<int> DofMap::free_dofs() const {
  std::vector<int> out;
  out.reserve(num_equations_);
  for (int d = 0; d < num_dofs_; ++d)
    if (equation_[d] >= 0) out.push_back(d);
  return out;
}

std::vector<int> DofMap::node_dofs(std::span<const int> nodes, int field) const {
  std::vector<int> out;
  for (int n : nodes)
    for (int f = 0; f < num_fields(); ++f) {
      if (field >= 0 && f != field) continue;
      const int base = first_[static_cast<size_t>(n) * fields_.size() + f];
      if (base < 0) continue;
      for (int c = 0; c < fields_[f].components; ++c) out.push_back(base + c);
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> DofMap::equations_of(std::span<const int> dofs) const {
  std::vector<int> out;
  out.reserve(dofs.size());
  for (int d : dofs)
    if (d >= 0 && equation_[d] >= 0) out.push_back(equation_[d]);
  return out;
}

void DofMap::define_index_set(const std::string& name, std::vector<int> dofs) {
  std::sort(dofs.begin(), dofs.end());
  dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
  if (!dofs.empty() && (dofs.front() < 0 || dofs.back() >= num_dofs_))
    throw std::invalid_argument("DofMap: index set '" + name + "' has DOFs out of range");
  index_sets_[name] = std::move(dofs);
}

bool DofMap::has_index_set(const std::string& name) const {
  return index_sets_.count(name) != 0;
}

const std::vector<int>& DofMap::index_set(const std::string& name) const {
  const auto it = index_sets_.find(name);
  if (it == index_sets_.end()) throw std::invalid_argument("DofMap: no index set '" + name + "'");
  return it->second;
}

int DofMap::cell_field_nodes(CellType type, int field) const {
  return fields_[field].nodes == NodeSubset::all ? cell_num_nodes(type) : cell_num_vertices(type);
}

int DofMap::cell_field_offset(CellType type, int field) const {
  int off = 0;
  for (int f = 0; f < field; ++f) off += cell_field_nodes(type, f) * fields_[f].components;
  return off;
}

int DofMap::cell_num_dofs(CellType type) const {
  return cell_field_offset(type, num_fields());
}

int DofMap::cell_dofs(std::span<const int> cell_nodes, CellType type, int* out) const {
  int k = 0;
  for (int f = 0; f < num_fields(); ++f) {
    const int nn = cell_field_nodes(type, f);
    const int nc = fields_[f].components;
    for (int a = 0; a < nn; ++a) {
      const int base = first_[static_cast<size_t>(cell_nodes[a]) * fields_.size() + f];
      for (int c = 0; c < nc; ++c) out[k++] = base < 0 ? -1 : base + c;
    }
  }
  return k;
}

}  // namespace fsci::core
