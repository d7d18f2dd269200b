#include "core/field/InterfaceSurface.hpp"

#include <algorithm>
#include <stdexcept>

namespace fsci::core {

InterfaceSurface make_interface_surface(const Mesh& mesh, const std::vector<std::string>& face_sets,
                                        std::vector<std::string> tags) {
  InterfaceSurface s;
  s.tags = std::move(tags);
  std::vector<const CellBlock*> sets;
  for (const auto& name : face_sets) {
    const CellBlock* fs = mesh.find_face_set(name);
    if (!fs)
      throw std::invalid_argument("interface: no face set '" + name +
                                  "' (available: " + mesh.face_set_names() + ")");
    if (!sets.empty() && fs->type != sets.front()->type)
      throw std::invalid_argument("interface: face sets '" + sets.front()->name + "' (" +
                                  std::string(cell_name(sets.front()->type)) + ") and '" + name +
                                  "' (" + std::string(cell_name(fs->type)) +
                                  ") have different face types");
    sets.push_back(fs);
  }
  if (!sets.empty()) s.face_type = sets.front()->type;
  for (const CellBlock* fs : sets)
    s.nodes.insert(s.nodes.end(), fs->connectivity.begin(), fs->connectivity.end());
  std::sort(s.nodes.begin(), s.nodes.end());
  s.nodes.erase(std::unique(s.nodes.begin(), s.nodes.end()), s.nodes.end());
  std::vector<int> local(mesh.num_nodes(), -1);
  for (size_t k = 0; k < s.nodes.size(); ++k) local[s.nodes[k]] = static_cast<int>(k);
  for (const CellBlock* fs : sets)
    for (int n : fs->connectivity) s.faces.push_back(local[n]);
  s.reference.resize(3, s.num_nodes());
  for (int k = 0; k < s.num_nodes(); ++k)
    for (int i = 0; i < 3; ++i) s.reference(i, k) = mesh.node(s.nodes[k])[i];
  s.current = s.reference;
  return s;
}

}  // namespace fsci::core
