#include "fluid/StaticCondensation.hpp"

#include <stdexcept>

namespace fsci::fluid {

namespace {

// Local node index of the cell's interior (centre) node, or -1.
int interior_node(core::CellType t) {
  switch (t) {
    case core::CellType::quad9:
      return 8;
    case core::CellType::hex27:
      return 26;
    default:
      return -1;
  }
}

constexpr int kMaxInterior = 3;  // velocity components of one centre node
constexpr int kMaxDofs = 128;    // element DOFs (hex27 equal order: 108)

}  // namespace

StaticCondensation::StaticCondensation(const core::Mesh& mesh, core::DofMap& dofs,
                                       const std::vector<char>& dirichlet)
    : dofs_(dofs) {
  const int nb = static_cast<int>(mesh.blocks.size());
  slot_.resize(nb);
  local_interior_.resize(nb);
  ndof_.assign(nb, 0);
  std::vector<int> gd;
  for (int b = 0; b < nb; ++b) {
    const core::CellBlock& blk = mesh.blocks[b];
    slot_[b].assign(blk.num_cells(), -1);
    const int a = interior_node(blk.type);
    if (a < 0) continue;
    const int dim = core::cell_dim(blk.type);
    for (int i = 0; i < dim; ++i) local_interior_[b].push_back(a * dim + i);
    ndof_[b] = dofs.cell_num_dofs(blk.type);
    if (ndof_[b] > kMaxDofs) throw std::logic_error("StaticCondensation: too many cell DOFs");
    gd.resize(ndof_[b]);
    for (int c = 0; c < blk.num_cells(); ++c) {
      dofs.cell_dofs(blk.cell(c), blk.type, gd.data());
      bool free = true;
      for (int l : local_interior_[b]) free = free && gd[l] >= 0 && !dirichlet[gd[l]];
      if (!free) continue;
      slot_[b][c] = num_cells_++;
      slot_block_.push_back(b);
      slot_dofs_.push_back(gd);
      X_off_.push_back(X_.size());
      y_off_.push_back(y_.size());
      X_.resize(X_.size() + local_interior_[b].size() * ndof_[b], 0.0);
      y_.resize(y_.size() + local_interior_[b].size(), 0.0);
      for (int l : local_interior_[b]) dofs.constrain(gd[l]), ++num_dofs_;
    }
  }
}

void StaticCondensation::condense(int block, int cell, int n, double* K, double* R, bool store) {
  const int s = slot_[block][cell];
  if (s < 0) return;
  const std::vector<int>& I = local_interior_[block];
  const int ni = static_cast<int>(I.size());
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxInterior,
                              kMaxInterior>;
  Small Kii(ni, ni);
  for (int r = 0; r < ni; ++r)
    for (int c = 0; c < ni; ++c) Kii(r, c) = K[I[r] * n + I[c]];
  const Eigen::PartialPivLU<Small> lu(Kii);
  // X = K_II^-1 K_I* (ni x n), y = K_II^-1 R_I.
  double* X = &X_[X_off_[s]];
  double* y = &y_[y_off_[s]];
  double Xtmp[kMaxInterior * kMaxDofs], ytmp[kMaxInterior];
  double* Xw = store ? X : Xtmp;
  double* yw = store ? y : ytmp;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxInterior, 1> rhs(ni), sol(ni);
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < ni; ++r) rhs[r] = K[I[r] * n + c];
    sol = lu.solve(rhs);
    for (int r = 0; r < ni; ++r) Xw[r * n + c] = sol[r];
  }
  for (int r = 0; r < ni; ++r) rhs[r] = R[I[r]];
  sol = lu.solve(rhs);
  for (int r = 0; r < ni; ++r) yw[r] = sol[r];
  // K_s = K_BB - K_BI X_IB, R_s = R_B - K_BI y on the rows of B.
  char is_i[kMaxDofs] = {};
  for (int l : I) is_i[l] = 1;
  for (int r = 0; r < n; ++r) {
    if (is_i[r]) continue;
    double* Kr = K + static_cast<size_t>(r) * n;
    for (int k = 0; k < ni; ++k) {
      const double kri = Kr[I[k]];
      if (kri == 0.0) continue;
      const double* Xk = Xw + k * n;
      for (int c = 0; c < n; ++c) Kr[c] -= kri * Xk[c];
      R[r] -= kri * yw[k];
    }
  }
}

void StaticCondensation::recover(const Eigen::VectorXd& dx, double theta,
                                 Eigen::VectorXd& x) const {
  for (int s = 0; s < num_cells_; ++s) {
    const int b = slot_block_[s];
    const std::vector<int>& I = local_interior_[b];
    const std::vector<int>& gd = slot_dofs_[s];
    const int n = ndof_[b], ni = static_cast<int>(I.size());
    const double* X = &X_[X_off_[s]];
    const double* y = &y_[y_off_[s]];
    for (int k = 0; k < ni; ++k) {
      double d = y[k];
      const double* Xk = X + k * n;
      for (int c = 0; c < n; ++c) {
        const int e = gd[c] >= 0 ? dofs_.equation(gd[c]) : -1;
        if (e >= 0) d += Xk[c] * dx[e];
      }
      x[gd[I[k]]] -= theta * d;
    }
  }
}

}  // namespace fsci::fluid
