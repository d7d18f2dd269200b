#pragma once
// What the mortar integration of one slave/master element pair yields, and its options.
//
// For slave element s and master element m (their overlap, found by segmentation):
//   D_j  += int Phi_j dgamma                (lumped D, eq. 63; = int N_j over a fully covered s)
//   M_jl += int Phi_j N_l dgamma            (eq. 64)
//   G_j  += int Phi_j g dgamma              (weighted gap, eq. 69; g = n . (x_m - x_s))
// integrated over the same points, so sum_l M_jl = D_j holds exactly (constants are transferred
// exactly: the patch test). With scalar Dual<N> every value carries its derivative with respect
// to the pair's variables, laid out as [slave positions (ns x dim), slave nodal normals
// (ns x dim), master positions (nm x dim)].
#include <array>

namespace fsci::contact {

struct MortarOptions {
  int segment_gauss_points = 5;  // 2D: Gauss-Legendre points per segment
  int triangle_degree = 5;       // 3D: exactness degree of the rule on each integration triangle
  // Slack in parameter space for points that project onto an element's edge.
  double projection_tolerance = 1e-8;
  // 3D clipping: vertices closer than this times the slave element's size to an edge line (or
  // to a vertex) lie on it (PolygonClipping.hpp).
  double clip_tolerance = 1e-10;
  // 3D: linearize with Dual numbers through every quadrature point (integrate_pair_3d in
  // Dual<N>) instead of linearize_pair_3d (MortarPair3DLinearization.hpp). Same derivatives,
  // about ten times slower: the reference the tests and bench/bench_contact compare against.
  bool dual_linearization = false;
};

template <int NS, int NM, class S>
struct PairIntegrals {
  std::array<S, NS> D, G;
  std::array<std::array<S, NM>, NS> M;
  void zero() {
    for (int j = 0; j < NS; ++j) {
      D[j] = 0.0;
      G[j] = 0.0;
      for (int l = 0; l < NM; ++l) M[j][l] = 0.0;
    }
  }
};

// Offsets of the variable blocks in the Dual gradients of a pair.
template <int NS, int NM, int D>
struct PairLayout {
  static constexpr int slave_x = 0, slave_n = NS * D, master_x = 2 * NS * D;
  static constexpr int size = (2 * NS + NM) * D;
};

}  // namespace fsci::contact
