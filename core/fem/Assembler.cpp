#include "core/fem/Assembler.hpp"

namespace fsci::core {

void build_pattern(const Mesh& mesh, const DofMap& dofs, SparseMatrix& out) {
  SparsityBuilder builder(dofs.num_equations());
  std::vector<int> g, e;
  for (const auto& b : mesh.blocks) {
    const int n = dofs.cell_num_dofs(b.type);
    g.resize(n);
    e.resize(n);
    for (int c = 0; c < b.num_cells(); ++c) {
      dofs.cell_dofs(b.cell(c), b.type, g.data());
      for (int i = 0; i < n; ++i) e[i] = g[i] < 0 ? -1 : dofs.equation(g[i]);
      builder.add(e);
    }
  }
  builder.build(out);
}

}  // namespace fsci::core
