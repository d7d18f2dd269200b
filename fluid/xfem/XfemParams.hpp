#pragma once
// Choices of the XFEM fluid (fluid/xfem), shared by its config parser, field and kernels.
// Options are plain structs, choices enum classes; only XfemConfig.cpp maps config words.
namespace fsci::fluid::xfem {

// How u = d_dot is imposed on the embedded interface.
//  lagrange_multiplier: the stress-based multiplier of Gerstenberger & Wall (the paper, eq.
//    21-25, 33-40): a stress field sigma, discontinuous per element, condensed on the element
//    (eq. 83); no penalty parameter. Plus the continuity equation's interface term
//    -(q, (u - g).n)_G, which the paper's form lacks (fluid/xfem/StressMultiplier.hpp).
//  nitsche: symmetric Nitsche (Burman & Fernandez; Massing et al. 2014 for Stokes) with the
//    penalty nitsche_penalty * mu / h and an inflow term rho max(-u.n, 0).
enum class EmbeddedMethod { lagrange_multiplier, nitsche };

// Values that newly physical nodes (fictitious at t_n, fluid at t_n+1) get as history.
//  extension: the mean of the old values at the nodes sharing a cell with it that were active
//    at t_n (breadth-first for nodes with no such neighbour), for every history vector.
enum class HistoryMethod { extension };

// Face-oriented ghost penalty (Burman, C. R. Acad. Sci. Paris 348, 2010; Schott & Wall, CMAME
// 276, 2014) on every interior face of a cut cell between two cells that hold fluid:
//   velocity  g_u * (mu h + rho |u| h^2 + rho h^3 alpha0) * ([grad u], [grad v])_F
//   pressure  g_p * h * tau_M / rho                      * ([grad p], [grad q])_F
// (h the cell size |K|^(1/d), tau_M as in the volume stabilization, alpha0 the discrete time
// derivative factor, |u| the speed at the face point interpolated in K0; the Jacobian omits
// the derivatives of |u| and tau_M, so Newton converges linearly where they matter). It extends
// the control of the physical part to the whole cut cell, so the system stays well conditioned
// however small the fluid part of a cell is.
struct GhostPenaltyParams {
  bool enabled = true;
  double velocity = 0.05;
  double pressure = 0.05;
};

struct EmbeddedParams {
  EmbeddedMethod method = EmbeddedMethod::lagrange_multiplier;
  double nitsche_penalty = 30.0;
  // Multiplier: the stress equation's volume terms of a cut cell run over its fluid part plus
  // this weight times its fictitious part (with the polynomial extension of u, p), which keeps
  // the condensed operator bounded as the fluid part vanishes; consistent (the discrete fields
  // are polynomials on the whole cell), and the paper's form as the weight goes to 0.
  double fictitious_weight = 0.05;
  GhostPenaltyParams ghost;
  int volume_degree = 0;    // 0: automatic (fluid/cut/CutQuadrature.hpp)
  int boundary_degree = 0;  // 0: automatic (2p + 1)
  HistoryMethod history = HistoryMethod::extension;
};

}  // namespace fsci::fluid::xfem
