#include "fluid/xfem/CutCellRules.hpp"

#include <algorithm>
#include <cmath>

#include "fluid/FluidAssembler.hpp"

namespace fsci::fluid::xfem {

std::vector<double> cell_vertices(const core::Mesh& mesh, int block, int cell) {
  const auto& b = mesh.blocks[block];
  const int nv = core::cell_num_vertices(b.type);
  std::vector<double> X(3 * static_cast<size_t>(nv));
  for (int a = 0; a < nv; ++a)
    for (int i = 0; i < 3; ++i) X[3 * a + i] = mesh.node(b.cell(cell)[a])[i];
  return X;
}

void CutCellRules::build(const cut::CutMesh& cm, ElementTechnology tech,
                         const EmbeddedParams& params) {
  rules_.clear();
  const core::Mesh& mesh = cm.mesh();
  cut::CutVolumeRule vol;
  for (const cut::ElementCut& e : cm.elements()) {
    if (e.position == cut::Position::fictitious) continue;
    const auto [b, lc] = cm.block_cell(e.cell);
    const core::CellType tu = mesh.blocks[b].type;
    const core::CellType tp = pressure_cell_type(tech, tu);
    const auto Xv = cell_vertices(mesh, b, lc);
    CutCellRule r;
    r.cell = e.cell;
    cut::volume_rule(e, tu, Xv.data(), params.volume_degree, vol);
    r.u = core::tabulate(tu, vol.xi, vol.weights, /*with_hessians=*/true);
    r.p = core::tabulate(tp, vol.xi, vol.weights, false);
    cut::boundary_rule(e, tu, Xv.data(), params.boundary_degree, r.boundary);
    r.ub = core::tabulate(tu, r.boundary.xi, r.boundary.weights, false);
    r.pb = core::tabulate(tp, r.boundary.xi, r.boundary.weights, false);
    r.h = std::pow(e.volume, 1.0 / mesh.dim);
    r.fluid_fraction = e.volume > 0 ? e.fluid_volume / e.volume : 0.0;
    rules_.push_back(std::move(r));
  }
}

const CutCellRule* CutCellRules::find(int cell) const {
  auto it = std::lower_bound(rules_.begin(), rules_.end(), cell,
                             [](const CutCellRule& r, int c) { return r.cell < c; });
  return it != rules_.end() && it->cell == cell ? &*it : nullptr;
}

}  // namespace fsci::fluid::xfem
