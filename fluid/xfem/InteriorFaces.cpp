#include "fluid/xfem/InteriorFaces.hpp"

#include <array>
#include <map>
#include <utility>

namespace fsci::fluid::xfem {

std::vector<InteriorFace> interior_faces(const core::Mesh& mesh) {
  std::map<std::array<int, 4>, std::pair<int, int>> open;  // sorted vertices -> (cell, face)
  std::vector<InteriorFace> out;
  int cid = 0;
  for (const auto& b : mesh.blocks) {
    const int nf = core::cell_num_faces(b.type);
    for (int c = 0; c < b.num_cells(); ++c, ++cid) {
      auto nodes = b.cell(c);
      for (int f = 0; f < nf; ++f) {
        const auto fn = core::cell_face_nodes(b.type, f);
        const int nv = core::cell_num_vertices(core::cell_face_type(b.type, f));
        std::array<int, 4> key{-1, -1, -1, -1};
        for (int k = 0; k < nv; ++k) key[k] = nodes[fn[k]];
        // Insertion sort (std::sort on a 4-array trips GCC 12's -Warray-bounds).
        for (int i = 1; i < nv; ++i)
          for (int j = i; j > 0 && key[j - 1] > key[j]; --j) std::swap(key[j - 1], key[j]);
        auto [it, inserted] = open.try_emplace(key, cid, f);
        if (!inserted) {
          InteriorFace face;
          face.cell[0] = it->second.first;
          face.local_face[0] = it->second.second;
          face.cell[1] = cid;
          face.local_face[1] = f;
          out.push_back(face);
          open.erase(it);
        }
      }
    }
  }
  return out;
}

std::vector<std::vector<int>> faces_of_cells(const std::vector<InteriorFace>& faces,
                                             int num_cells) {
  std::vector<std::vector<int>> out(num_cells);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int s = 0; s < 2; ++s) out[faces[f].cell[s]].push_back(f);
  return out;
}

}  // namespace fsci::fluid::xfem
