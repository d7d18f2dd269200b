#include "fluid/xfem/HistoryTransfer.hpp"

#include <algorithm>

namespace fsci::fluid::xfem {

HistoryTransfer::HistoryTransfer(const core::Mesh& mesh) {
  const int nn = mesh.num_nodes();
  std::vector<std::vector<int>> adj(nn);
  for (const auto& b : mesh.blocks)
    for (int c = 0; c < b.num_cells(); ++c) {
      auto nodes = b.cell(c);
      for (int a : nodes)
        for (int o : nodes)
          if (o != a) adj[a].push_back(o);
    }
  start_.assign(nn + 1, 0);
  for (int n = 0; n < nn; ++n) {
    std::sort(adj[n].begin(), adj[n].end());
    adj[n].erase(std::unique(adj[n].begin(), adj[n].end()), adj[n].end());
    start_[n + 1] = start_[n] + static_cast<int>(adj[n].size());
  }
  neighbours_.reserve(start_[nn]);
  for (int n = 0; n < nn; ++n) neighbours_.insert(neighbours_.end(), adj[n].begin(), adj[n].end());
}

int HistoryTransfer::extend(const std::vector<char>& old_active,
                            const std::vector<char>& new_active, const core::DofMap& dofs,
                            const std::vector<Eigen::VectorXd*>& vectors) const {
  const int nn = static_cast<int>(new_active.size());
  std::vector<char> known(old_active.begin(), old_active.end());
  std::vector<int> todo;
  for (int n = 0; n < nn; ++n)
    if (new_active[n] && !old_active[n]) todo.push_back(n);
  const int count = static_cast<int>(todo.size());
  // Sweeps: each fills the nodes with a known neighbour; usually one sweep suffices.
  while (!todo.empty()) {
    std::vector<int> left, filled;
    for (int n : todo) {
      int m = 0;
      for (int k = start_[n]; k < start_[n + 1]; ++k) m += known[neighbours_[k]] != 0;
      if (m == 0) {
        left.push_back(n);
        continue;
      }
      for (int f = 0; f < dofs.num_fields(); ++f)
        for (int c = 0; c < dofs.field(f).components; ++c) {
          const int d = dofs.dof(f, n, c);
          if (d < 0) continue;
          for (Eigen::VectorXd* v : vectors) {
            double s = 0;
            int cnt = 0;
            for (int k = start_[n]; k < start_[n + 1]; ++k) {
              const int o = neighbours_[k];
              const int od = dofs.dof(f, o, c);
              if (!known[o] || od < 0) continue;
              s += (*v)[od];
              ++cnt;
            }
            (*v)[d] = cnt ? s / cnt : 0.0;
          }
        }
      filled.push_back(n);
    }
    if (filled.empty()) {  // no active node anywhere near: keep zeros
      for (int n : left)
        for (Eigen::VectorXd* v : vectors)
          for (int f = 0; f < dofs.num_fields(); ++f)
            for (int c = 0; c < dofs.field(f).components; ++c)
              if (dofs.dof(f, n, c) >= 0) (*v)[dofs.dof(f, n, c)] = 0.0;
      break;
    }
    for (int n : filled) known[n] = 1;
    todo.swap(left);
  }
  return count;
}

}  // namespace fsci::fluid::xfem
