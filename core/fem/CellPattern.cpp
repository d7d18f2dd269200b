#include "core/fem/CellPattern.hpp"

#include <stdexcept>
#include <vector>

namespace fsci::core {

void add_cell_couplings(SparsityBuilder& builder, const CellBlock& cells, const DofMap& dofs,
                        ScatterBy by, std::span<const int> subset) {
  if (by == ScatterBy::map)
    throw std::invalid_argument("add_cell_couplings: ScatterBy::map has no pattern numbering");
  const int n = dofs.cell_num_dofs(cells.type);
  std::vector<int> g(n), e(n);
  const int count = subset.empty() ? cells.num_cells() : static_cast<int>(subset.size());
  for (int k = 0; k < count; ++k) {
    const int c = subset.empty() ? k : subset[k];
    dofs.cell_dofs(cells.cell(c), cells.type, g.data());
    if (by == ScatterBy::dof) {
      builder.add(g);
      continue;
    }
    for (int i = 0; i < n; ++i) e[i] = g[i] < 0 ? -1 : dofs.equation(g[i]);
    builder.add(e);
  }
}

void build_pattern(const Mesh& mesh, const DofMap& dofs, SparseMatrix& out) {
  SparsityBuilder builder(dofs.num_equations());
  for (const auto& b : mesh.blocks) add_cell_couplings(builder, b, dofs);
  builder.build(out);
}

}  // namespace fsci::core
