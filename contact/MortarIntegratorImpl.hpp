#pragma once
// The templated loops behind MortarIntegrator (included by the .cpp files that instantiate the
// face-type pairs; not a public header).
#include <algorithm>
#include <stdexcept>
#include <string>

#include "contact/MortarIntegrator.hpp"
#include "contact/MortarPair2D.hpp"
#include "contact/MortarPair3D.hpp"
#include "contact/MortarPair3DLinearization.hpp"
#include "contact/RigidPlanePair.hpp"

namespace fsci::contact::detail {

// Adds v at key in a small (key, value) list.
inline void add_to(std::vector<std::pair<int, double>>& list, int key, double v) {
  for (auto& e : list)
    if (e.first == key) {
      e.second += v;
      return;
    }
  list.emplace_back(key, v);
}

inline void merge_sorted(std::vector<std::pair<int, double>>& list) {
  if (list.size() < 2) return;
  std::sort(list.begin(), list.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  size_t m = 0;
  for (size_t k = 1; k < list.size(); ++k) {
    if (list[k].first == list[m].first)
      list[m].second += list[k].second;
    else
      list[++m] = list[k];
  }
  list.resize(m + 1);
}

inline int local_index(const std::vector<int>& sorted, int v) {
  return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), v) - sorted.begin());
}

// J(rows, cols) += K (row-major) for the entries whose row and column are equations; every such
// entry must be in J's pattern (MortarContact::extend_pattern reserves them). J is stored by
// columns: the rows are sorted once (into `order`, a workspace), then each column is found by
// one binary search and its rows by a forward walk.
inline void add_to_pattern(core::SparseMatrix& J, const std::vector<int>& rows,
                           const std::vector<int>& cols, const double* K, std::vector<int>& order) {
  const size_t nc = cols.size();
  order.clear();
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i] >= 0) order.push_back(static_cast<int>(i));
  if (order.empty()) return;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return rows[a] < rows[b]; });
  const int* outer = J.eigen().outerIndexPtr();
  const int* inner = J.eigen().innerIndexPtr();
  double* val = J.values();
  auto missing = [&](int r, int c) {
    throw std::logic_error("contact: tangent entry (" + std::to_string(r) + ", " +
                           std::to_string(c) + ") is not in the pattern");
  };
  for (size_t j = 0; j < nc; ++j) {
    const int c = cols[j];
    if (c < 0) continue;
    const int* p = nullptr;
    const int* e = inner + outer[c + 1];
    for (const int i : order) {
      const double v = K[static_cast<size_t>(i) * nc + j];
      if (v == 0.0) continue;
      const int r = rows[i];
      if (!p) p = std::lower_bound(inner + outer[c], e, r);
      while (p != e && *p < r) ++p;
      if (p == e || *p != r) missing(r, c);
      val[p - inner] += v;
    }
  }
}

// The element-level scatter shared by the pair and plane integrators: local columns are the
// slave patch nodes `ls` then the master nodes `lm`, D components each.
template <int D>
struct ElementScatter {
  std::vector<int> rows, cols, order;
  std::vector<double> K;
  void add(const ContactSurface& slave, const ContactSurface* master, std::span<const int> snodes,
           const std::vector<int>& ls, const std::vector<int>& lm, const LinearizationInput& lin,
           const std::vector<double>& dD, const std::vector<double>& dM, core::SparseMatrix& J) {
    const int ns = static_cast<int>(snodes.size()), nl = static_cast<int>(lm.size());
    const int nc = static_cast<int>(ls.size() + lm.size()) * D;
    const auto& z = *lin.z;
    const auto& nrm = *lin.force_normal;
    bool any = false;
    for (int a = 0; a < ns; ++a) any = any || z[snodes[a]] != 0.0;
    if (!any) return;
    const core::DofMap& dofs = *lin.dofs;
    auto eq = [&](int dof) { return dof < 0 ? -1 : dofs.equation(dof); };
    cols.resize(nc);
    for (size_t p = 0; p < ls.size(); ++p)
      for (int i = 0; i < D; ++i) cols[p * D + i] = eq(slave.dofs[ls[p]][i]);
    for (int l = 0; l < nl; ++l)
      for (int i = 0; i < D; ++i)
        cols[(ls.size() + l) * D + i] = master ? eq(master->dofs[lm[l]][i]) : -1;
    const int nr = (ns + nl) * D;
    rows.resize(nr);
    K.assign(static_cast<size_t>(nr) * nc, 0.0);
    for (int a = 0; a < ns; ++a) {
      const int j = snodes[a];
      for (int c = 0; c < D; ++c) {
        rows[a * D + c] = eq(slave.dofs[j][c]);
        const double f = lin.weight * z[j] * nrm[j][c];
        if (f == 0.0) continue;
        double* k = K.data() + static_cast<size_t>(a * D + c) * nc;
        const double* d = dD.data() + static_cast<size_t>(a) * nc;
        for (int q = 0; q < nc; ++q) k[q] += f * d[q];
      }
    }
    for (int l = 0; l < nl; ++l)
      for (int c = 0; c < D; ++c) {
        const int r = (ns + l) * D + c;
        rows[r] = master ? eq(master->dofs[lm[l]][c]) : -1;
        double* k = K.data() + static_cast<size_t>(r) * nc;
        for (int a = 0; a < ns; ++a) {
          const int j = snodes[a];
          const double f = -lin.weight * z[j] * nrm[j][c];
          if (f == 0.0) continue;
          const double* d = dM.data() + (static_cast<size_t>(a) * nl + l) * nc;
          for (int q = 0; q < nc; ++q) k[q] += f * d[q];
        }
      }
    add_to_pattern(J, rows, cols, K.data(), order);
  }
};

// The terms of the nodal normals' derivative that need the totals D_j and M_jl:
//   slave rows j:  w z_j D_j dn_j,   master rows l: -w z_j M_jl dn_j.
template <int D>
void add_normal_derivative_terms(const ContactSurface& slave, const ContactSurface* master,
                                 const NodalNormals& nn, const LinearizationInput& lin,
                                 const MortarNodeData& out, core::SparseMatrix& J) {
  const core::DofMap& dofs = *lin.dofs;
  auto eq = [&](int dof) { return dof < 0 ? -1 : dofs.equation(dof); };
  std::vector<int> rows(D), cols, order;
  std::vector<double> K;
  for (int j = 0; j < slave.num_nodes(); ++j) {
    const double zj = (*lin.z)[j];
    if (zj == 0.0) continue;
    const auto patch = nn.patch_of(j);
    const int np = static_cast<int>(patch.size());
    cols.resize(np * D);
    for (int k = 0; k < np; ++k)
      for (int i = 0; i < D; ++i) cols[k * D + i] = eq(slave.dofs[patch[k]][i]);
    K.resize(static_cast<size_t>(D) * np * D);
    auto fill = [&](double f) {
      for (int c = 0; c < D; ++c)
        for (int k = 0; k < np; ++k)
          for (int i = 0; i < D; ++i) K[(c * np + k) * D + i] = f * nn.dn[nn.offsets[j] + k](c, i);
    };
    for (int c = 0; c < D; ++c) rows[c] = eq(slave.dofs[j][c]);
    fill(lin.weight * zj * out.D[j]);
    add_to_pattern(J, rows, cols, K.data(), order);
    if (!master) continue;
    for (const auto& [l, m] : out.M[j]) {
      for (int c = 0; c < D; ++c) rows[c] = eq(master->dofs[l][c]);
      fill(-lin.weight * zj * m);
      add_to_pattern(J, rows, cols, K.data(), order);
    }
  }
}

// Slave face TS against master face TM.
template <core::CellType TS, core::CellType TM>
class PairIntegrator final : public MortarIntegrator {
  static constexpr int ns = FaceInfo<TS>::nodes, nm = FaceInfo<TM>::nodes, D = FaceInfo<TS>::dim;
  using L = PairLayout<ns, nm, D>;
  static constexpr int N = L::size;
  using AD = Dual<N>;
  using PG = PairGradients<ns, nm>;
  using GD = Dual<(ns + nm) * D>;  // positions only: [slave (ns x D), master (nm x D)]
  template <class S>
  using Slave = std::conditional_t<D == 2, Slave2D<TS, S>, Slave3D<TS, S>>;

  template <class S>
  static void prepare(const std::array<Vec<S, D>, ns>& x, const std::array<Vec<S, D>, ns>& n,
                      Slave<S>& s) {
    if constexpr (D == 2)
      prepare_slave_2d<TS>(x, n, s);
    else
      prepare_slave_3d<TS>(x, n, s);
  }
  template <class S>
  static bool integrate(const Slave<S>& s, const std::array<Vec<S, D>, nm>& xm,
                        const MortarOptions& o, PairIntegrals<ns, nm, S>& r) {
    if constexpr (D == 2)
      return integrate_pair_2d<TS, TM>(s, xm, o, r);
    else
      return integrate_pair_3d<TS, TM>(s, xm, o, r);
  }

 public:
  void values(const IntegrationInput& in, MortarNodeData& out) override {
    const ContactSurface& sl = *in.slave;
    const ContactSurface& ms = *in.master;
    out.reset(sl.num_nodes());
    Slave<double> s;
    std::array<Vec<double, D>, ns> xs, n;
    std::array<Vec<double, D>, nm> xm;
    PairIntegrals<ns, nm, double> r;
    for (int f = 0; f < sl.num_faces(); ++f) {
      const int b = (*in.cand_offsets)[f], e = (*in.cand_offsets)[f + 1];
      if (b == e) continue;
      const auto face = sl.face(f);
      for (int a = 0; a < ns; ++a)
        for (int i = 0; i < D; ++i) {
          xs[a][i] = sl.x(i, face[a]);
          n[a][i] = in.normals->n[face[a]][i];
        }
      prepare<double>(xs, n, s);
      for (int k = b; k < e; ++k) {
        const auto mf = ms.face((*in.cand_master)[k]);
        for (int l = 0; l < nm; ++l)
          for (int i = 0; i < D; ++i) xm[l][i] = ms.x(i, mf[l]);
        r.zero();
        if (!integrate<double>(s, xm, in.options, r)) continue;
        for (int a = 0; a < ns; ++a) {
          out.D[face[a]] += r.D[a];
          out.G[face[a]] += r.G[a];
          for (int l = 0; l < nm; ++l) add_to(out.M[face[a]], mf[l], r.M[a][l]);
        }
      }
    }
  }

  void linearize(const IntegrationInput& in, const LinearizationInput& lin,
                 const std::vector<char>& select, core::SparseMatrix* J,
                 MortarNodeData& out) override {
    const ContactSurface& sl = *in.slave;
    const ContactSurface& ms = *in.master;
    const NodalNormals& nn = *in.normals;
    for (auto& g : out.dG) g.clear();
    Slave<AD> s;
    std::array<Vec<AD, D>, ns> xs, n;
    std::array<Vec<AD, D>, nm> xm;
    // 3D without Dual points: Dual<GN> over the positions only (linearize_pair_3d's layout).
    const bool fast = D == 3 && !in.options.dual_linearization;
    Slave<GD> sg;
    std::array<Vec<GD, D>, ns> xg, ng;
    std::array<Vec<GD, D>, nm> xmg;
    std::vector<int> ls, lm;
    for (int f = 0; f < sl.num_faces(); ++f) {
      if (!select[f]) continue;
      const int b = (*in.cand_offsets)[f], e = (*in.cand_offsets)[f + 1];
      if (b == e) continue;
      const auto face = sl.face(f);
      if (fast) {
        for (int a = 0; a < ns; ++a)
          for (int i = 0; i < D; ++i) {
            xg[a][i] = GD::variable(sl.x(i, face[a]), a * D + i);
            ng[a][i] = GD(nn.n[face[a]][i]);
          }
        prepare<GD>(xg, ng, sg);
      } else {
        for (int a = 0; a < ns; ++a)
          for (int i = 0; i < D; ++i) {
            xs[a][i] = AD::variable(sl.x(i, face[a]), L::slave_x + a * D + i);
            n[a][i] = AD::variable(nn.n[face[a]][i], L::slave_n + a * D + i);
          }
        prepare<AD>(xs, n, s);
      }
      results_.clear();
      grads_.clear();
      masters_.clear();
      for (int k = b; k < e; ++k) {
        const int m = (*in.cand_master)[k];
        const auto mf = ms.face(m);
        if constexpr (D == 3) {
          if (fast) {
            for (int l = 0; l < nm; ++l)
              for (int i = 0; i < D; ++i)
                xmg[l][i] = GD::variable(ms.x(i, mf[l]), (ns + l) * D + i);
            grads_.emplace_back();
            if (linearize_pair_3d<TS, TM>(sg, xmg, in.options, grads_.back()))
              masters_.push_back(m);
            else
              grads_.pop_back();
            continue;
          }
        }
        for (int l = 0; l < nm; ++l)
          for (int i = 0; i < D; ++i)
            xm[l][i] = AD::variable(ms.x(i, mf[l]), L::master_x + l * D + i);
        results_.emplace_back();
        results_.back().zero();
        if (integrate<AD>(s, xm, in.options, results_.back()))
          masters_.push_back(m);
        else
          results_.pop_back();
      }
      if (masters_.empty()) continue;
      ls.clear();
      for (int a = 0; a < ns; ++a)
        for (int p : nn.patch_of(face[a])) ls.push_back(p);
      std::sort(ls.begin(), ls.end());
      ls.erase(std::unique(ls.begin(), ls.end()), ls.end());
      lm.clear();
      for (int m : masters_)
        for (int l : ms.face(m)) lm.push_back(l);
      std::sort(lm.begin(), lm.end());
      lm.erase(std::unique(lm.begin(), lm.end()), lm.end());
      const int nc = static_cast<int>(ls.size() + lm.size()) * D;
      const int nl = static_cast<int>(lm.size());
      dD_.assign(static_cast<size_t>(ns) * nc, 0.0);
      dG_.assign(static_cast<size_t>(ns) * nc, 0.0);
      dM_.assign(static_cast<size_t>(ns) * nl * nc, 0.0);
      // Local columns of the face's nodes and of their normals' patches.
      int ca[ns], pb[ns + 1];
      pcol_.clear();
      for (int a = 0; a < ns; ++a) {
        ca[a] = local_index(ls, face[a]) * D;
        pb[a] = static_cast<int>(pcol_.size());
        const int j = face[a];
        for (int k = nn.offsets[j]; k < nn.offsets[j + 1]; ++k)
          pcol_.push_back(local_index(ls, nn.patch[k]) * D);
      }
      pb[ns] = static_cast<int>(pcol_.size());
      // Chain rule: gradient slots -> local columns (normals through their patch derivative).
      // In 3D only the weighted gaps depend on the nodal normals (the segmentation projects
      // along n0); in 2D the segment ends are projected along them, so D and M do too.
      auto scatter = [&](const double* F, double* row, const int* mcol, bool normals) {
        for (int a = 0; a < ns; ++a) {
          for (int i = 0; i < D; ++i) row[ca[a] + i] += F[L::slave_x + a * D + i];
          if (D == 3 && !normals) continue;
          const int k0 = nn.offsets[face[a]];
          for (int k = pb[a]; k < pb[a + 1]; ++k) {
            const int cp = pcol_[k];
            const Eigen::Matrix3d& B = nn.dn[k0 + k - pb[a]];
            for (int c = 0; c < D; ++c) {
              const double g = F[L::slave_n + a * D + c];
              if (g == 0.0) continue;
              for (int i = 0; i < D; ++i) row[cp + i] += g * B(c, i);
            }
          }
        }
        for (int l = 0; l < nm; ++l)
          for (int i = 0; i < D; ++i) row[mcol[l] + i] += F[L::master_x + l * D + i];
      };
      for (size_t p = 0; p < masters_.size(); ++p) {
        const auto mf = ms.face(masters_[p]);
        int mcol[nm], mloc[nm];
        for (int l = 0; l < nm; ++l) {
          mloc[l] = local_index(lm, mf[l]);
          mcol[l] = static_cast<int>(ls.size() + mloc[l]) * D;
        }
        const bool fast = !grads_.empty();
        for (int a = 0; a < ns; ++a) {
          const double* dD = fast ? grads_[p].g[PG::D(a)].data() : results_[p].D[a].d.data();
          const double* dG = fast ? grads_[p].g[PG::G(a)].data() : results_[p].G[a].d.data();
          scatter(dD, dD_.data() + static_cast<size_t>(a) * nc, mcol, false);
          scatter(dG, dG_.data() + static_cast<size_t>(a) * nc, mcol, true);
          for (int l = 0; l < nm; ++l) {
            const double* dM =
                fast ? grads_[p].g[PG::M(a, l)].data() : results_[p].M[a][l].d.data();
            scatter(dM, dM_.data() + (static_cast<size_t>(a) * nl + mloc[l]) * nc, mcol, false);
          }
        }
      }
      for (int a = 0; a < ns; ++a) {
        auto& g = out.dG[face[a]];
        const double* row = dG_.data() + static_cast<size_t>(a) * nc;
        for (size_t p = 0; p < ls.size(); ++p)
          for (int i = 0; i < D; ++i)
            if (row[p * D + i] != 0.0 && sl.dofs[ls[p]][i] >= 0)
              g.emplace_back(sl.dofs[ls[p]][i], row[p * D + i]);
        for (int l = 0; l < nl; ++l)
          for (int i = 0; i < D; ++i) {
            const double v = row[(ls.size() + l) * D + i];
            if (v != 0.0 && ms.dofs[lm[l]][i] >= 0) g.emplace_back(ms.dofs[lm[l]][i], v);
          }
      }
      if (J) scatter_.add(sl, &ms, face, ls, lm, lin, dD_, dM_, *J);
    }
    for (auto& g : out.dG) merge_sorted(g);
    if (J) add_normal_derivative_terms<D>(sl, &ms, nn, lin, out, *J);
  }

 private:
  std::vector<PairIntegrals<ns, nm, AD>> results_;  // the Dual pass (2D; 3D reference)
  std::vector<PairGradients<ns, nm>> grads_;        // the 3D pass without Dual points
  std::vector<int> masters_, pcol_;
  std::vector<double> dD_, dG_, dM_;
  ElementScatter<D> scatter_;
};

// Slave face TS against a rigid plane (contact normal = -plane normal, constant).
template <core::CellType TS>
class PlaneIntegrator final : public MortarIntegrator {
  static constexpr int ns = FaceInfo<TS>::nodes, D = FaceInfo<TS>::dim, N = ns * D;
  using AD = Dual<N>;

 public:
  void values(const IntegrationInput& in, MortarNodeData& out) override {
    const ContactSurface& sl = *in.slave;
    out.reset(sl.num_nodes());
    Vec<double, D> p0, np;
    for (int i = 0; i < D; ++i) p0[i] = in.plane->point[i], np[i] = in.plane->normal[i];
    std::array<Vec<double, D>, ns> x;
    std::array<double, ns> Dv, Gv;
    for (int f = 0; f < sl.num_faces(); ++f) {
      const auto face = sl.face(f);
      for (int a = 0; a < ns; ++a)
        for (int i = 0; i < D; ++i) x[a][i] = sl.x(i, face[a]);
      integrate_rigid_plane<TS>(x, p0, np, Dv, Gv);
      for (int a = 0; a < ns; ++a) {
        out.D[face[a]] += Dv[a];
        out.G[face[a]] += Gv[a];
      }
    }
  }

  void linearize(const IntegrationInput& in, const LinearizationInput& lin,
                 const std::vector<char>& select, core::SparseMatrix* J,
                 MortarNodeData& out) override {
    const ContactSurface& sl = *in.slave;
    for (auto& g : out.dG) g.clear();
    Vec<double, D> p0, np;
    for (int i = 0; i < D; ++i) p0[i] = in.plane->point[i], np[i] = in.plane->normal[i];
    std::array<Vec<AD, D>, ns> x;
    std::array<AD, ns> Dv, Gv;
    std::vector<int> ls, lm;
    for (int f = 0; f < sl.num_faces(); ++f) {
      if (!select[f]) continue;
      const auto face = sl.face(f);
      for (int a = 0; a < ns; ++a)
        for (int i = 0; i < D; ++i) x[a][i] = AD::variable(sl.x(i, face[a]), a * D + i);
      integrate_rigid_plane<TS>(x, p0, np, Dv, Gv);
      ls.assign(face.begin(), face.end());
      std::sort(ls.begin(), ls.end());
      const int nc = ns * D;
      dD_.assign(static_cast<size_t>(ns) * nc, 0.0);
      for (int a = 0; a < ns; ++a) {
        auto& g = out.dG[face[a]];
        for (int b = 0; b < ns; ++b) {
          const int cb = local_index(ls, face[b]) * D;
          for (int i = 0; i < D; ++i) {
            dD_[a * nc + cb + i] = Dv[a].d[b * D + i];
            const double v = Gv[a].d[b * D + i];
            const int dof = sl.dofs[face[b]][i];
            if (v != 0.0 && dof >= 0) g.emplace_back(dof, v);
          }
        }
      }
      if (J) scatter_.add(sl, nullptr, face, ls, lm, lin, dD_, dM_, *J);
    }
    for (auto& g : out.dG) merge_sorted(g);
  }

 private:
  std::vector<double> dD_, dM_;
  ElementScatter<D> scatter_;
};

}  // namespace fsci::contact::detail
