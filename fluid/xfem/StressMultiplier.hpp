#pragma once
// The paper's embedded Dirichlet condition (Gerstenberger & Wall, CMAME 197, 2008; the paper,
// eq. 21-25 and 33-44): an additional stress field sigma (symmetric tensor) on the cut cells,
// discontinuous between cells, with test function gamma, and the weak coupling
//   momentum:   - (v, n^f . sigma)_G                                      [G_u-sigma, eq. 36]
//   stress:     - (gamma, (sigma + p I) / (2 mu))_O+ + (gamma, eps(u))_O+
//               - (n^f . gamma, u - g)_G = 0              [eq. 33-35, 37, 39; g = d_dot]
//   continuity: - (q, (u - g) . n^f)_G                    [not in the paper; see below]
// (n^f the fluid's outward normal on the interface G, O+ the cell's fluid part). The stress
// equation is linear and local, so sigma is condensed exactly (eq. 83): with the cell matrices
//   M = (gamma, sigma/(2 mu))_O+,  C = (gamma, eps(u))_O+ - (gamma, p I/(2 mu))_O+ - (n^f.gamma,
//   u)_G, B = (n^f.gamma, v)_G,  c = (n^f.gamma, g)_G: sigma = M^-1 (C x + c),   R_u += -B^T sigma,
//   J += -B^T M^-1 C    (A_uu, A_up, eq. 84-85),  R_p += -Q x + q_g,  J += -Q  (A_pu)
// with Q = (q, v.n^f)_G, q_g = (q, g.n^f)_G. Condensed, the momentum term is the consistency
// flux (the projection of the stress is exact: eps(u_h), p_h lie in the sigma space) plus the
// positive lifting penalty 2 mu |R(u - g)|^2, which makes the method stable without a parameter.
//
// The continuity term. In the paper's form the pressure test functions do not see the
// interface: the momentum equation has the pressure's interface term (v.n^f, p)_G (inside
// n^f.sigma) but the continuity equation not its partner, so the pressure-velocity coupling of a
// cut cell is not skew-symmetric and the discrete pressure near the interface depends on how the
// interface cuts the cell. Measured without it: DFG 2D-1 lift errors -34, +18, +45, +12 % over
// h = 8e-3 ... 2.5e-3, and a moving circle's drag oscillating by up to 60 % per third of a cell;
// with it -5.0, -0.05, +6.6, +0.4 % (as Nitsche's +26, +3.8, +2.5, +1.7 %) and a smooth drag
// (tests/fluid/xfem/xfem_dfg_long.cpp, xfem_moving_test.cpp). Scaling the lifting penalty up
// (x3, x10, x30) without the term only halves the scatter (+18, +9, +6 % at h = 3.5e-3); with it
// the scaling does not help, so the method stays parameter-free. The same term is Nitsche's
// (fluid/xfem/NitscheInterface.hpp) and the adjoint pressure term of the viscous-stress variant
// of this multiplier in 4C (Schott's MHVS). It makes q = 1 give int_O+ div u_h = int_G (u_h -
// g).n^f: mass balance with the body's flux, no longer int div u_h = 0.
//
// sigma space: per cell, the tensor polynomials of the cell's order (Q_p on quadrilaterals and
// hexahedra, P_p on simplices) in physical coordinates, scaled about the cell's centre — on
// straight-sided cells the span of the cell's own shape functions, as in the paper. (The loops
// are written for patches of cells sharing one stress field; today every patch is one cell.)
// Small cuts: the volume terms (M and C) of a cut cell run over its fluid part plus
// EmbeddedParams::fictitious_weight w times its fictitious part, with the polynomial extension of
// the cell's u and p there. The extension is exact (u_h, p_h are polynomials on the whole cell),
// so the method stays consistent, and M >= w M_K keeps the condensed penalty bounded by ~1/w
// times that of an uncut cell; without it (w = 0, the paper's form) the penalty grows like
// |G_K|^2 / |O+_K| and the condition number without bound as the cut fraction goes to zero.
// Measured (tests/fluid/xfem/xfem_small_cut_test.cpp, cuts down to 1e-8): the Jacobian's
// condition estimate saturates with w = 0.05 and grows like 1/eps with w = 0 and no ghost
// penalty. Agglomerating small cells' stress fields with a neighbour's (tried first) also
// bounds it.

// The force of the fluid on the structure at an interface point is sigma n^s (n^s = -n^f,
// the structure's outward normal): h_FSI of the paper (the traction above eq. 51).
//
// sigma is the stress whose flux the fluid's viscous form has: with viscous_form symmetric the
// symmetric Cauchy stress -p I + 2 mu eps(u) of the paper (eq. 1, 22); with laplacian the
// pseudo-stress -p I + mu grad u (a full tensor; the same strong equations for incompressible
// flow). Only the matching pair is consistent where the interface does not move rigidly, and
// coercive: condensed, the term is >= mu |G(u)|^2 + kappa |R(u - g)|^2 with G the form's
// gradient (Kovasznay rates with the mismatched pair drop to L2 1.6).
#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "core/fem/DofMap.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/mesh/Mesh.hpp"
#include "fluid/FluidParams.hpp"
#include "fluid/cut/CutMesh.hpp"
#include "fluid/xfem/CutCellRules.hpp"
#include "fluid/xfem/InteriorFaces.hpp"

namespace fsci::fluid::xfem {

struct StressPatch {
  int root = -1;           // global cell: centre and size of the sigma basis
  std::vector<int> cells;  // members (root first); those with interface points carry G terms
};

// One patch per interface cell (a cell with boundary points in `rules`).
std::vector<StressPatch> build_stress_patches(const CutCellRules& rules);

class StressMultiplier {
 public:
  // `whole`: per block, the tabulations (velocity with Hessians unused, pressure) of the full
  // cell rule, for patch members that are not cut.
  StressMultiplier(const core::Mesh& mesh, const core::DofMap& dofs, ElementTechnology tech);

  // The Dirichlet values at the interface points of each rule (3 per point, in rule order).
  using PointValues = std::vector<std::vector<double>>;  // per rule index in `rules`

  // With K or r: adds the condensed terms of every patch at the state x (all DOFs) to r (by
  // equation) and, if K, to K (by equation). The terms are linear in x and g: the first call
  // after invalidate() builds and keeps the state-independent cell matrices (the condensed
  // Jacobian K_l = -B^T M^-1 C - Q and W = B^T M^-1 per patch, ~(n_u + n_sigma) n_u doubles:
  // 3 KB per 2D, 20-26 KB per 3D hex8 cell), later calls only the Dirichlet loads
  // (r_l = K_l x - W c(g) + q(g)). Without K and r: computes sigma of every patch for
  // traction() (not cached; once per step).
  void evaluate(const KernelParams& kp, const std::vector<StressPatch>& patches,
                const CutCellRules& rules, const PointValues& g,
                const std::vector<core::Tabulation>& whole_u,
                const std::vector<core::Tabulation>& whole_p, double fictitious_weight,
                const Eigen::VectorXd& x, core::SparseMatrix* K, Eigen::VectorXd* r);

  // The cut changed (patches, rules or cell geometry): drop the cached matrices.
  void invalidate();

  // Pattern entries of the patch couplings.
  void extend_pattern(const std::vector<StressPatch>& patches, const CutCellRules& rules,
                      core::SparsityBuilder& builder) const;

  // Traction n^s . sigma (3 per point) at the interface points of rule `rule_index` from the
  // last evaluate() without K and r.
  void traction(const CutCellRules& rules, int rule_index, std::vector<double>& t) const;

 private:
  const core::Mesh& mesh_;
  const core::DofMap& dofs_;
  ElementTechnology tech_;
  std::vector<int> block_start_;
  // Last sigma per interface rule: the patch basis (root centre, size, order, simplex) and the
  // coefficients, so tractions can be evaluated at any point of the patch.
  struct Sigma {
    double xc[3] = {0, 0, 0};
    double h = 1;
    int order = 1;
    bool simplex = false;
    Eigen::VectorXd coef;  // nphi * nsym
  };
  bool symmetric_ = true;        // tensor basis of the last evaluate()
  std::vector<int> rule_patch_;  // per rule: patch index (-1: none)
  std::vector<Sigma> sigma_;     // per patch: basis (and coefficients after a sigma evaluate)
  // The state-independent terms of a patch (evaluate with K or r).
  struct PatchTerms {
    std::vector<int> dofs, eqs;  // patch DOFs and their equations (-1: none)
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> K;  // -B^T M^-1 C - Q
    Eigen::MatrixXd W;                                                         // B^T M^-1
    std::vector<std::pair<int, std::vector<int>>> interface_cells;  // rule index, local DOFs
    int nv = 0, np = 0;  // velocity and pressure DOFs of a member cell
  };
  struct CacheKey {
    double viscosity = 0;
    bool symmetric = false;
    double fictitious_weight = 0;
    bool operator==(const CacheKey&) const = default;
  };
  std::vector<PatchTerms> cache_;  // per patch; empty: to be built
  CacheKey cache_key_;
};

}  // namespace fsci::fluid::xfem
