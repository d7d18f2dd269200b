#include "fluid/xfem/StressMultiplier.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include "core/fem/Geometry.hpp"
#include "fluid/FluidAssembler.hpp"

namespace fsci::fluid::xfem {

namespace {

// Exponents of the sigma basis: tensor Q_p (quadrilaterals, hexahedra) or P_p (simplices).
std::vector<std::array<int, 3>> exponents(int dim, int order, bool simplex) {
  std::vector<std::array<int, 3>> e;
  const int zmax = dim == 3 ? order : 0;
  for (int c = 0; c <= zmax; ++c)
    for (int b = 0; b <= order; ++b)
      for (int a = 0; a <= order; ++a)
        if (!simplex || a + b + c <= order) e.push_back({a, b, c});
  return e;
}

void basis(const std::vector<std::array<int, 3>>& ex, const double* xc, double h, const double* x,
           double* phi) {
  const double X[3] = {(x[0] - xc[0]) / h, (x[1] - xc[1]) / h, (x[2] - xc[2]) / h};
  for (size_t k = 0; k < ex.size(); ++k)
    phi[k] = std::pow(X[0], ex[k][0]) * std::pow(X[1], ex[k][1]) * std::pow(X[2], ex[k][2]);
}

// The tensors the multiplier is expanded in (3 x 3, unused rows zero in 2D): symmetric
// (xx, yy, [zz], xy, [yz, xz] with both off-diagonal entries 1) for the Cauchy stress of the
// symmetric viscous form, all D^2 unit tensors e_i (x) e_j for the pseudo-stress of the
// Laplacian form.
struct TensorBasis {
  std::vector<std::array<std::array<double, 3>, 3>> T;
  double kappa_factor = 2;  // sigma + p I = kappa_factor * mu * G(u)
};

TensorBasis tensor_basis(int dim, bool symmetric) {
  TensorBasis b;
  using M3 = std::array<std::array<double, 3>, 3>;
  if (symmetric) {
    b.kappa_factor = 2;
    for (int i = 0; i < dim; ++i) {
      M3 t{};
      t[i][i] = 1;
      b.T.push_back(t);
    }
    const int off[3][2] = {{0, 1}, {1, 2}, {0, 2}};
    for (int k = 0; k < (dim == 2 ? 1 : 3); ++k) {
      M3 t{};
      t[off[k][0]][off[k][1]] = t[off[k][1]][off[k][0]] = 1;
      b.T.push_back(t);
    }
  } else {
    b.kappa_factor = 1;
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j) {
        M3 t{};
        t[i][j] = 1;
        b.T.push_back(t);
      }
  }
  return b;
}

// The state-independent load of the interface points of one cut cell from the Dirichlet values
// g (3 per point): cvec = (n^f.gamma, g)_G (sigma rows) and qg = (q, g.n^f)_G (by local DOF).
void interface_load(int D, const CutCellRule& rule, const std::vector<double>& gq,
                    const std::vector<std::array<int, 3>>& ex, const TensorBasis& tb,
                    const double* xc, double h, const int* L, int nv, int np, double* phi,
                    Eigen::VectorXd& cvec, Eigen::VectorXd& qg) {
  const int nphi = static_cast<int>(ex.size());
  const auto& br = rule.boundary;
  for (int q = 0; q < br.size(); ++q) {
    basis(ex, xc, h, &br.x[3 * q], phi);
    double nf[3];
    for (int i = 0; i < 3; ++i) nf[i] = -br.normal[3 * q + i];
    const double w = br.weights[q];
    double gn = 0;
    for (int i = 0; i < D; ++i) gn += gq[3 * q + i] * nf[i];
    const double* Pq = rule.pb.values(q);
    for (int l = 0; l < np; ++l)
      if (L[nv + l] >= 0) qg[L[nv + l]] += w * Pq[l] * gn;
    for (int c = 0; c < static_cast<int>(tb.T.size()); ++c) {
      double ng = 0;  // (T_c n^f) . g
      for (int i = 0; i < D; ++i)
        for (int j = 0; j < D; ++j) ng += tb.T[c][i][j] * nf[j] * gq[3 * q + i];
      if (ng != 0)
        for (int k = 0; k < nphi; ++k) cvec[c * nphi + k] += w * phi[k] * ng;
    }
  }
}

}  // namespace

std::vector<StressPatch> build_stress_patches(const CutCellRules& rules) {
  std::vector<StressPatch> out;
  for (const CutCellRule& r : rules.rules()) {
    if (r.boundary.size() == 0) continue;
    StressPatch p;
    p.root = r.cell;
    p.cells.push_back(r.cell);
    out.push_back(std::move(p));
  }
  return out;
}

StressMultiplier::StressMultiplier(const core::Mesh& mesh, const core::DofMap& dofs,
                                   ElementTechnology tech)
    : mesh_(mesh), dofs_(dofs), tech_(tech) {
  int total = 0;
  for (const auto& b : mesh.blocks) {
    block_start_.push_back(total);
    total += b.num_cells();
  }
}

namespace {

std::pair<int, int> block_cell(const std::vector<int>& start, int cell) {
  const int b =
      static_cast<int>(std::upper_bound(start.begin(), start.end(), cell) - start.begin()) - 1;
  return {b, cell - start[b]};
}

// The patch's DOFs (sorted, unique) and, per member, the patch index of each element DOF.
void patch_dofs(const core::Mesh& mesh, const core::DofMap& dofs, const std::vector<int>& start,
                const StressPatch& p, std::vector<int>& all, std::vector<std::vector<int>>& local,
                std::vector<std::vector<int>>& elem) {
  all.clear();
  elem.assign(p.cells.size(), {});
  for (size_t m = 0; m < p.cells.size(); ++m) {
    const auto [b, c] = block_cell(start, p.cells[m]);
    const auto& blk = mesh.blocks[b];
    elem[m].resize(dofs.cell_num_dofs(blk.type));
    dofs.cell_dofs(blk.cell(c), blk.type, elem[m].data());
    for (int d : elem[m])
      if (d >= 0) all.push_back(d);
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  local.assign(p.cells.size(), {});
  for (size_t m = 0; m < p.cells.size(); ++m)
    for (int d : elem[m])
      local[m].push_back(
          d < 0 ? -1 : static_cast<int>(std::lower_bound(all.begin(), all.end(), d) - all.begin()));
}

}  // namespace

void StressMultiplier::extend_pattern(const std::vector<StressPatch>& patches,
                                      const CutCellRules& /*rules*/,
                                      core::SparsityBuilder& builder) const {
  std::vector<int> all, eqs;
  std::vector<std::vector<int>> local, elem;
  for (const auto& p : patches) {
    if (p.cells.size() < 2) continue;  // one cell: within the cell pattern
    patch_dofs(mesh_, dofs_, block_start_, p, all, local, elem);
    eqs.resize(all.size());
    for (size_t i = 0; i < all.size(); ++i) eqs[i] = dofs_.equation(all[i]);
    builder.add(eqs);
  }
}

void StressMultiplier::invalidate() {
  cache_.clear();
}

void StressMultiplier::evaluate(const KernelParams& kp, const std::vector<StressPatch>& patches,
                                const CutCellRules& rules, const PointValues& g,
                                const std::vector<core::Tabulation>& whole_u,
                                const std::vector<core::Tabulation>& whole_p,
                                double fictitious_weight, const Eigen::VectorXd& x,
                                core::SparseMatrix* K, Eigen::VectorXd* r) {
  const int D = mesh_.dim;
  const TensorBasis tb = tensor_basis(D, kp.form == ViscousForm::symmetric);
  const auto rules_span = rules.rules();
  const bool want_sigma = !K && !r;
  const CacheKey key{kp.viscosity, kp.form == ViscousForm::symmetric, fictitious_weight};
  if (!want_sigma && cache_.size() == patches.size() && cache_key_ == key) {
    // Cached: r_l = K_l x - W cvec + qg with only the loads recomputed (they depend on g).
    std::vector<double> phi;
    Eigen::VectorXd cvec, qg, xloc, rl;
    for (size_t pi = 0; pi < patches.size(); ++pi) {
      const PatchTerms& pt = cache_[pi];
      const int nloc = static_cast<int>(pt.dofs.size());
      if (K) K->add(std::span<const int>(pt.eqs), pt.K.data());
      if (!r) continue;
      const Sigma& sg = sigma_[pi];
      const auto ex = exponents(D, sg.order, sg.simplex);
      phi.resize(ex.size());
      cvec.setZero(pt.W.cols());
      qg.setZero(nloc);
      xloc.resize(nloc);
      for (int i = 0; i < nloc; ++i) xloc[i] = x[pt.dofs[i]];
      for (const auto& [ri, L] : pt.interface_cells)
        interface_load(D, rules_span[ri], g[ri], ex, tb, sg.xc, sg.h, L.data(), pt.nv, pt.np,
                       phi.data(), cvec, qg);
      rl.noalias() = pt.K * xloc;
      rl.noalias() -= pt.W * cvec;
      rl += qg;
      for (int i = 0; i < nloc; ++i)
        if (pt.eqs[i] >= 0) (*r)[pt.eqs[i]] += rl[i];
    }
    return;
  }
  const int nsym = static_cast<int>(tb.T.size());
  const double mu = kp.viscosity;
  const double kappa = tb.kappa_factor * mu;  // sigma + p I = kappa G(u)
  symmetric_ = kp.form == ViscousForm::symmetric;
  rule_patch_.assign(rules_span.size(), -1);
  sigma_.assign(patches.size(), {});
  if (!want_sigma) {
    cache_.assign(patches.size(), {});
    cache_key_ = key;
  }

  std::vector<int> all, eqs;
  std::vector<std::vector<int>> local, elem;
  std::vector<double> phi, X;
  // The nonzero products T_c : T_cc of the tensor basis (point-independent).
  std::vector<std::tuple<int, int, double>> tt_pairs;
  for (int c = 0; c < nsym; ++c)
    for (int cc = 0; cc < nsym; ++cc) {
      double tt = 0;
      for (int i = 0; i < D; ++i)
        for (int j = 0; j < D; ++j) tt += tb.T[c][i][j] * tb.T[cc][i][j];
      if (tt != 0) tt_pairs.emplace_back(c, cc, tt);
    }
  for (size_t pi = 0; pi < patches.size(); ++pi) {
    const StressPatch& p = patches[pi];
    patch_dofs(mesh_, dofs_, block_start_, p, all, local, elem);
    const int nloc = static_cast<int>(all.size());
    // Basis about the root.
    Sigma& sg = sigma_[pi];
    {
      const auto [b, c] = block_cell(block_start_, p.root);
      const auto& blk = mesh_.blocks[b];
      const int nv = core::cell_num_vertices(blk.type);
      double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
      for (int a = 0; a < nv; ++a)
        for (int i = 0; i < 3; ++i) {
          const double v = mesh_.node(blk.cell(c)[a])[i];
          sg.xc[i] += v / nv;
          lo[i] = std::min(lo[i], v);
          hi[i] = std::max(hi[i], v);
        }
      sg.h = 0;
      for (int i = 0; i < D; ++i) sg.h = std::max(sg.h, hi[i] - lo[i]);
      sg.order = core::cell_order(blk.type);
      sg.simplex = core::is_simplex(blk.type);
    }
    const auto ex = exponents(D, sg.order, sg.simplex);
    const int nphi = static_cast<int>(ex.size());
    const int ns = nphi * nsym;
    phi.resize(nphi);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(ns, ns);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(ns, nloc), B = Eigen::MatrixXd::Zero(ns, nloc);
    Eigen::VectorXd cvec = Eigen::VectorXd::Zero(ns), xloc(nloc);
    // The continuity equation's interface term -(q, (u - g).n^f)_G: Q x - qg.
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(nloc, nloc);
    Eigen::VectorXd qg = Eigen::VectorXd::Zero(nloc);
    for (int i = 0; i < nloc; ++i) xloc[i] = x[all[i]];
    auto row = [&](int k, int c) { return c * nphi + k; };
    PatchTerms* pt = want_sigma ? nullptr : &cache_[pi];

    for (size_t m = 0; m < p.cells.size(); ++m) {
      const int cell = p.cells[m];
      const auto [b, lc] = block_cell(block_start_, cell);
      const auto& blk = mesh_.blocks[b];
      const int nu = blk.nodes_per_cell();
      const core::CellType tp = pressure_cell_type(tech_, blk.type);
      const int np = core::cell_num_nodes(tp);
      const int nv = nu * D;
      X.resize(static_cast<size_t>(nu) * D);
      for (int a = 0; a < nu; ++a)
        for (int i = 0; i < D; ++i) X[a * D + i] = mesh_.node(blk.cell(lc)[a])[i];
      const CutCellRule* rule = rules.find(cell);
      if (rule) rule_patch_[rule - rules_span.data()] = static_cast<int>(pi);
      const auto& L = local[m];
      std::vector<double> dN(static_cast<size_t>(nu) * D);
      // Volume terms: over the fluid part, plus fictitious_weight times the rest of a cut cell
      // (as (1 - w) over the fluid part plus w over the whole cell).
      auto volume = [&](const core::Tabulation& tu, const core::Tabulation& tp_tab, double weight) {
        for (int q = 0; q < tu.num_points; ++q) {
          double xq[3] = {0, 0, 0};
          const double* Nq = tu.values(q);
          for (int a = 0; a < nu; ++a)
            for (int i = 0; i < D; ++i) xq[i] += Nq[a] * X[a * D + i];
          basis(ex, sg.xc, sg.h, xq, phi.data());
          double wJ;
          if (D == 2) {
            core::PointGeometry<2> geo;
            core::compute_jacobian<2>(nu, X.data(), tu.gradients(q), geo);
            core::physical_gradients<2>(nu, tu.gradients(q), geo, dN.data());
            wJ = weight * tu.weights[q] * geo.detJ;
          } else {
            core::PointGeometry<3> geo;
            core::compute_jacobian<3>(nu, X.data(), tu.gradients(q), geo);
            core::physical_gradients<3>(nu, tu.gradients(q), geo, dN.data());
            wJ = weight * tu.weights[q] * geo.detJ;
          }
          const double* Pq = tp_tab.values(q);
          for (int k = 0; k < nphi; ++k) {
            for (int l = 0; l < nphi; ++l) {
              const double v = wJ * phi[k] * phi[l] / kappa;
              for (const auto& [c, cc, tt] : tt_pairs) M(row(k, c), row(l, cc)) += tt * v;
            }
            for (int c = 0; c < nsym; ++c) {
              const auto& T = tb.T[c];
              // gamma : G(N_a e_m) = sum_j T_mj dN_a/dx_j (G = eps or grad; T symmetric for eps).
              for (int a = 0; a < nu; ++a)
                for (int mm = 0; mm < D; ++mm) {
                  double t = 0;
                  for (int j = 0; j < D; ++j) t += T[mm][j] * dN[a * D + j];
                  if (t != 0) C(row(k, c), L[a * D + mm]) += wJ * phi[k] * t;
                }
              double tr = 0;
              for (int i = 0; i < D; ++i) tr += T[i][i];
              if (tr != 0)
                for (int l = 0; l < np; ++l)
                  if (L[nv + l] >= 0) C(row(k, c), L[nv + l]) -= wJ * phi[k] * tr * Pq[l] / kappa;
            }
          }
        }
      };
      if (!rule) {
        volume(whole_u[b], whole_p[b], 1.0);
      } else {
        volume(rule->u, rule->p, rule->fluid_fraction < 1 ? 1.0 - fictitious_weight : 1.0);
        if (rule->fluid_fraction < 1 && fictitious_weight > 0)
          volume(whole_u[b], whole_p[b], fictitious_weight);
      }
      // Interface terms.
      if (!rule) continue;
      const auto& br = rule->boundary;
      const int ri = static_cast<int>(rule - rules_span.data());
      interface_load(D, *rule, g[ri], ex, tb, sg.xc, sg.h, L.data(), nv, np, phi.data(), cvec, qg);
      if (pt) {
        pt->interface_cells.emplace_back(ri, L);
        pt->nv = nv;
        pt->np = np;
      }
      for (int q = 0; q < br.size(); ++q) {
        basis(ex, sg.xc, sg.h, &br.x[3 * q], phi.data());
        const double* Nq = rule->ub.values(q);
        double nf[3];
        for (int i = 0; i < 3; ++i) nf[i] = -br.normal[3 * q + i];
        const double w = br.weights[q];
        const double* Pq = rule->pb.values(q);
        for (int l = 0; l < np; ++l) {
          const int pl = L[nv + l];
          if (pl < 0) continue;
          for (int a = 0; a < nu; ++a)
            for (int i = 0; i < D; ++i) Q(pl, L[a * D + i]) += w * Pq[l] * Nq[a] * nf[i];
        }
        for (int k = 0; k < nphi; ++k)
          for (int c = 0; c < nsym; ++c) {
            // (gamma n^f)_i = sum_j T_ij n_j
            double nS[3] = {0, 0, 0};
            for (int i = 0; i < D; ++i)
              for (int j = 0; j < D; ++j) nS[i] += tb.T[c][i][j] * nf[j];
            for (int a = 0; a < nu; ++a)
              for (int i = 0; i < D; ++i)
                if (nS[i] != 0) B(row(k, c), L[a * D + i]) += w * phi[k] * Nq[a] * nS[i];
          }
      }
    }
    C -= B;
    const Eigen::LDLT<Eigen::MatrixXd> Mf(M);
    if (want_sigma) {
      sg.coef = Mf.solve(C * xloc + cvec);
      continue;
    }
    eqs.resize(nloc);
    for (int i = 0; i < nloc; ++i) eqs[i] = dofs_.equation(all[i]);
    pt->eqs = eqs;
    pt->dofs = all;
    pt->W = Mf.solve(B).transpose();  // B^T M^-1 (M symmetric)
    pt->K = -pt->W * C - Q;
    if (K) K->add(std::span<const int>(pt->eqs), pt->K.data());
    if (r) {
      const Eigen::VectorXd rl = pt->K * xloc - pt->W * cvec + qg;
      for (int i = 0; i < nloc; ++i)
        if (eqs[i] >= 0) (*r)[eqs[i]] += rl[i];
    }
  }
}

void StressMultiplier::traction(const CutCellRules& rules, int rule_index,
                                std::vector<double>& t) const {
  const CutCellRule& rule = rules.rules()[rule_index];
  const auto& br = rule.boundary;
  t.assign(3 * static_cast<size_t>(br.size()), 0.0);
  const int pi = rule_patch_.empty() ? -1 : rule_patch_[rule_index];
  if (pi < 0) return;
  const Sigma& sg = sigma_[pi];
  const int D = mesh_.dim;
  const TensorBasis tb = tensor_basis(D, symmetric_);
  const int nsym = static_cast<int>(tb.T.size());
  const auto ex = exponents(D, sg.order, sg.simplex);
  const int nphi = static_cast<int>(ex.size());
  std::vector<double> phi(nphi);
  for (int q = 0; q < br.size(); ++q) {
    basis(ex, sg.xc, sg.h, &br.x[3 * q], phi.data());
    double s[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (int c = 0; c < nsym; ++c) {
      double v = 0;
      for (int k = 0; k < nphi; ++k) v += phi[k] * sg.coef[c * nphi + k];
      for (int i = 0; i < D; ++i)
        for (int j = 0; j < D; ++j) s[i][j] += v * tb.T[c][i][j];
    }
    const double* n = &br.normal[3 * q];  // n^s
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) t[3 * q + i] += s[i][j] * n[j];
  }
}

}  // namespace fsci::fluid::xfem
