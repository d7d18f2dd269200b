#include "contact/Condensation.hpp"

#include <cmath>
#include <stdexcept>

namespace fsci::contact {

bool CondensedNode::set_free_basis(const int dofs_in[3], const int eqs[3], const Eigen::Vector3d& n,
                                   int dim) {
  nfree = 0;
  for (int c = 0; c < dim; ++c)
    if (eqs[c] >= 0) {
      eq[nfree] = eqs[c];
      dof[nfree] = dofs_in[c];
      nf[nfree] = n[c];
      ++nfree;
    }
  // The gap row replaces the row of the component the normal is closest to, the tangential rows
  // those of the others, with u_m built from their axes: every replaced row keeps a large
  // diagonal entry (UMFPACK's symmetric strategy pivots on the diagonal; a gap row on a
  // tangential component's diagonal made it fill ~10x more).
  int big = 0;
  for (int k = 1; k < nfree; ++k)
    if (std::abs(nf[k]) > std::abs(nf[big])) big = k;
  std::swap(eq[0], eq[big]);
  std::swap(dof[0], dof[big]);
  std::swap(nf[0], nf[big]);
  nf2 = 0;
  for (int k = 0; k < nfree; ++k) nf2 += nf[k] * nf[k];
  if (nfree == 0 || nf2 < 0.1) return false;
  // Orthonormal complement of n_f in the free components (Gram-Schmidt on unit vectors).
  const double inv = 1.0 / std::sqrt(nf2);
  double basis[3][3] = {};
  for (int k = 0; k < nfree; ++k) basis[0][k] = nf[k] * inv;
  int m = 1;
  for (int e = 0; e < nfree && m < nfree; ++e) {
    double v[3] = {0, 0, 0};
    v[e] = 1.0;
    for (int b = 0; b < m; ++b) {
      double d = 0;
      for (int k = 0; k < nfree; ++k) d += v[k] * basis[b][k];
      for (int k = 0; k < nfree; ++k) v[k] -= d * basis[b][k];
    }
    double len = 0;
    for (int k = 0; k < nfree; ++k) len += v[k] * v[k];
    len = std::sqrt(len);
    if (len < 0.3) continue;
    for (int k = 0; k < nfree; ++k) basis[m][k] = v[k] / len;
    ++m;
  }
  for (int t = 0; t + 1 < nfree; ++t)
    for (int k = 0; k < 3; ++k) u[t][k] = basis[t + 1][k];
  return true;
}

void Condensation::prepare(const core::SparseMatrix& J, const std::vector<char>& slave_eq) {
  pattern_id_ = J.pattern_id();
  const auto& A = J.eigen();
  const int n = static_cast<int>(A.cols());
  columns_.clear();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  for (int c = 0; c < n; ++c)
    for (int p = outer[c]; p < outer[c + 1]; ++p)
      if (slave_eq[inner[p]]) {
        columns_.push_back(c);
        break;
      }
  owner_.assign(n, -1);
  pos_.assign(n, -1);
}

void Condensation::apply(std::vector<CondensedNode>& nodes, Eigen::VectorXd& r,
                         core::SparseMatrix* J) {
  for (size_t i = 0; i < nodes.size(); ++i) {
    CondensedNode& nd = nodes[i];
    nd.s.clear();
    // Gap row scale: the normal stiffness on the node's diagonal over D_j (force units).
    double k = 0;
    if (J)
      for (int c = 0; c < nd.nfree; ++c) {
        const int64_t p = J->find(nd.eq[c], nd.eq[c]);
        if (p >= 0) k += nd.nf[c] * nd.nf[c] * std::abs(J->values()[p]);
      }
    k /= nd.nf2;
    nd.scale = k > 0 && nd.wD != 0 ? k / std::abs(nd.wD) : 1.0;
    // Residual rows.
    double rj[3];
    for (int c = 0; c < nd.nfree; ++c) rj[c] = r[nd.dof[c]];
    double rho = 0;
    for (int c = 0; c < nd.nfree; ++c) rho += nd.nf[c] * rj[c];
    nd.rho = rho / nd.nf2;
    for (size_t t = 0; t < nd.master_dofs.size(); ++t)
      if (nd.master_dofs[t].second >= 0) r[nd.master_dofs[t].first] += nd.master_coef[t] * nd.rho;
    r[nd.dof[0]] = nd.scale * nd.G;
    for (int m = 1; m < nd.nfree; ++m) {
      double v = 0;
      for (int c = 0; c < nd.nfree; ++c) v += nd.u[m - 1][c] * rj[c];
      r[nd.dof[m]] = v;
    }
  }
  if (!J) return;
  if (J->pattern_id() != pattern_id_)
    throw std::logic_error("Condensation::apply: prepare() was not called for this pattern");
  for (size_t i = 0; i < nodes.size(); ++i)
    for (int c = 0; c < nodes[i].nfree; ++c) owner_[nodes[i].eq[c]] = static_cast<int>(i) * 4 + c;
  auto& A = J->eigen();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  double* val = A.valuePtr();
  for (int col : columns_) {
    const int b = outer[col], e = outer[col + 1];
    bool any = false;
    for (int p = b; p < e && !any; ++p) any = owner_[inner[p]] >= 0;
    if (!any) continue;
    for (int p = b; p < e; ++p) pos_[inner[p]] = p;
    for (int p = b; p < e;) {
      const int o = owner_[inner[p]];
      if (o < 0) {
        ++p;
        continue;
      }
      CondensedNode& nd = nodes[o >> 2];
      double v[3] = {0, 0, 0};
      int at[3] = {-1, -1, -1};
      while (p < e && owner_[inner[p]] >= 0 && (owner_[inner[p]] >> 2) == (o >> 2)) {
        const int slot = owner_[inner[p]] & 3;
        v[slot] = val[p];
        at[slot] = p;
        ++p;
      }
      double s = 0;
      for (int c = 0; c < nd.nfree; ++c) s += nd.nf[c] * v[c];
      s /= nd.nf2;
      if (at[0] >= 0) val[at[0]] = 0.0;  // the gap row is added after the sweep
      for (int m = 1; m < nd.nfree; ++m) {
        double t = 0;
        for (int c = 0; c < nd.nfree; ++c) t += nd.u[m - 1][c] * v[c];
        if (at[m] >= 0)
          val[at[m]] = t;
        else if (t != 0.0)
          throw std::logic_error("Condensation: tangential row entry missing in the pattern");
      }
      if (s == 0.0) continue;
      nd.s.emplace_back(col, s);
      for (size_t t = 0; t < nd.master_dofs.size(); ++t) {
        const int meq = nd.master_dofs[t].second;
        if (meq < 0) continue;
        const int64_t q = pos_[meq];
        if (q < 0) throw std::logic_error("Condensation: master row entry missing in the pattern");
        val[q] += nd.master_coef[t] * s;
      }
    }
    for (int p = b; p < e; ++p) pos_[inner[p]] = -1;
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    const CondensedNode& nd = nodes[i];
    for (int c = 0; c < nd.nfree; ++c) owner_[nd.eq[c]] = -1;
    for (const auto& [col, dg] : nd.gap_row) {
      const int64_t q = J->find(nd.eq[0], col);
      if (q < 0) throw std::logic_error("Condensation: gap row entry missing in the pattern");
      J->values()[q] += nd.scale * dg;
    }
  }
}

double Condensation::s_dot(const CondensedNode& n, const Eigen::VectorXd& dx,
                           const std::vector<int>& eq_to_dof) {
  double sdx = 0;
  for (const auto& [col, s] : n.s) sdx += s * dx[eq_to_dof[col]];
  return sdx;
}

}  // namespace fsci::contact
