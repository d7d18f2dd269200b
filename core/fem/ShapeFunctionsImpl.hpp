#pragma once
// Compile-time Lagrange shape functions: the specializations of ShapeFunctions<T> declared in
// ShapeFunctions.hpp (included from its end; do not include directly).
//
// Three families cover all cell types, each written once and instantiated per type:
//  - tensor products of 1D Lagrange bases (line2/3, quad4/9, hex8/27), node a <-> per-axis 1D
//    node index in Gmsh line order (0: -1, 1: +1, 2: 0);
//  - serendipity (quad8, hex20) from the closed-form corner and mid-edge functions;
//  - simplices (tri3/6, tet4/10) in barycentric coordinates, whose gradients are constant.
// The index tables below must agree with cell_reference_nodes() (the tests check the Kronecker
// property at those nodes for every type).
#include <array>

namespace fsci::core::detail {

// ---- 1D Lagrange bases on [-1, 1] (Gmsh line order) -----------------------------------------
template <int P>
inline void lagrange_1d(double x, double* L, double* dL, double* d2L) {
  if constexpr (P == 1) {
    L[0] = 0.5 * (1 - x), L[1] = 0.5 * (1 + x);
    dL[0] = -0.5, dL[1] = 0.5;
    d2L[0] = 0.0, d2L[1] = 0.0;
  } else {
    static_assert(P == 2);
    L[0] = 0.5 * x * (x - 1), L[1] = 0.5 * x * (x + 1), L[2] = 1 - x * x;
    dL[0] = x - 0.5, dL[1] = x + 0.5, dL[2] = -2 * x;
    d2L[0] = 1.0, d2L[1] = 1.0, d2L[2] = -2.0;
  }
}

// Per-node 1D indices of the tensor-product types.
template <CellType T>
struct TensorIndex;
template <>
struct TensorIndex<CellType::line2> {
  static constexpr int order = 1;
  static constexpr std::array<std::array<int, 1>, 2> idx{{{0}, {1}}};
};
template <>
struct TensorIndex<CellType::line3> {
  static constexpr int order = 2;
  static constexpr std::array<std::array<int, 1>, 3> idx{{{0}, {1}, {2}}};
};
template <>
struct TensorIndex<CellType::quad4> {
  static constexpr int order = 1;
  static constexpr std::array<std::array<int, 2>, 4> idx{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
};
template <>
struct TensorIndex<CellType::quad9> {
  static constexpr int order = 2;
  static constexpr std::array<std::array<int, 2>, 9> idx{
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0}, {1, 2}, {2, 1}, {0, 2}, {2, 2}}};
};
template <>
struct TensorIndex<CellType::hex8> {
  static constexpr int order = 1;
  static constexpr std::array<std::array<int, 3>, 8> idx{
      {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
};
template <>
struct TensorIndex<CellType::hex27> {
  static constexpr int order = 2;
  static constexpr std::array<std::array<int, 3>, 27> idx{
      {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1},  // 0-6
       {0, 1, 1}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 2, 0}, {1, 0, 2}, {2, 1, 0},  // 7-13
       {1, 1, 2}, {0, 1, 2}, {2, 0, 1}, {0, 2, 1}, {1, 2, 1}, {2, 1, 1}, {2, 2, 0},  // 14-20
       {2, 0, 2}, {0, 2, 2}, {1, 2, 2}, {2, 1, 2}, {2, 2, 1}, {2, 2, 2}}};           // 21-26
};

// What to compute: 0 values, 1 gradients, 2 hessians.
template <CellType T, int What>
inline void tensor_eval(const double* xi, double* out) {
  using TI = TensorIndex<T>;
  constexpr int D = cell_dim(T);
  constexpr int n1 = TI::order + 1;
  double L[3][n1], dL[3][n1], d2L[3][n1];
  for (int i = 0; i < D; ++i) lagrange_1d<TI::order>(xi[i], L[i], dL[i], d2L[i]);
  for (int a = 0; a < cell_num_nodes(T); ++a) {
    const auto& id = TI::idx[a];
    if constexpr (What == 0) {
      double v = 1.0;
      for (int i = 0; i < D; ++i) v *= L[i][id[i]];
      out[a] = v;
    } else if constexpr (What == 1) {
      for (int k = 0; k < D; ++k) {
        double v = 1.0;
        for (int i = 0; i < D; ++i) v *= (i == k ? dL[i][id[i]] : L[i][id[i]]);
        out[a * D + k] = v;
      }
    } else {
      for (int k = 0; k < D; ++k)
        for (int l = 0; l < D; ++l) {
          double v = 1.0;
          for (int i = 0; i < D; ++i) {
            if (i == k && i == l)
              v *= d2L[i][id[i]];
            else if (i == k || i == l)
              v *= dL[i][id[i]];
            else
              v *= L[i][id[i]];
          }
          out[(a * D + k) * D + l] = v;
        }
    }
  }
}

// ---- serendipity quad8 / hex20 ---------------------------------------------------------------
// Node reference coordinates r in {-1, 0, 1}^D; corners have no zero, mid-edge nodes one.
template <CellType T>
struct SerendipityNodes;
template <>
struct SerendipityNodes<CellType::quad8> {
  static constexpr std::array<std::array<int, 2>, 8> r{
      {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}}};
};
template <>
struct SerendipityNodes<CellType::hex20> {
  static constexpr std::array<std::array<int, 3>, 20> r{
      {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1},  {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1},
       {-1, 1, 1},   {0, -1, -1}, {-1, 0, -1}, {-1, -1, 0}, {1, 0, -1},  {1, -1, 0}, {0, 1, -1},
       {1, 1, 0},    {-1, 1, 0},  {0, -1, 1},  {-1, 0, 1},  {1, 0, 1},   {0, 1, 1}}};
};

// Corner: N = 2^-D prod_i A_i (sum_i r_i x_i - (D - 1)), A_i = 1 + r_i x_i.
// Mid-edge on axis z (r_z = 0): N = 2^-(D-1) (1 - x_z^2) prod_{i != z} A_i.
template <CellType T, int What>
inline void serendipity_eval(const double* x, double* out) {
  constexpr int D = cell_dim(T);
  constexpr double c = D == 2 ? 0.25 : 0.125;  // 2^-D
  for (int a = 0; a < cell_num_nodes(T); ++a) {
    const auto& r = SerendipityNodes<T>::r[a];
    double A[D], rx = 0.0;
    int z = -1;
    for (int i = 0; i < D; ++i) {
      A[i] = 1.0 + r[i] * x[i];
      rx += r[i] * x[i];
      if (r[i] == 0) z = i;
    }
    // prod of A over the axes other than i (and j).
    auto prod_except = [&](int i, int j) {
      double p = 1.0;
      for (int k = 0; k < D; ++k)
        if (k != i && k != j) p *= A[k];
      return p;
    };
    if (z < 0) {
      const double S = rx - (D - 1);
      if constexpr (What == 0) {
        out[a] = c * prod_except(-1, -1) * S;
      } else if constexpr (What == 1) {
        // d/dx_i (A_i S) = r_i (S + A_i)
        for (int i = 0; i < D; ++i) out[a * D + i] = c * r[i] * prod_except(i, -1) * (S + A[i]);
      } else {
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < D; ++j)
            out[(a * D + i) * D + j] =
                i == j ? 2 * c * prod_except(i, -1)
                       : c * r[i] * r[j] * prod_except(i, j) *
                             (S + (A[i] + A[j]));  // grouped so H_ij == H_ji exactly
      }
    } else {
      const double cz = 2 * c;
      const double B = 1.0 - x[z] * x[z];
      if constexpr (What == 0) {
        out[a] = cz * B * prod_except(z, -1);
      } else if constexpr (What == 1) {
        for (int i = 0; i < D; ++i)
          out[a * D + i] =
              i == z ? -2 * cz * x[z] * prod_except(z, -1) : cz * r[i] * B * prod_except(z, i);
      } else {
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < D; ++j) {
            double v;
            if (i == z && j == z)
              v = -2 * cz * prod_except(z, -1);
            else if (i == j)
              v = 0.0;  // linear in each non-edge axis
            else if (i == z || j == z) {
              const int o = i == z ? j : i;
              v = -2 * cz * x[z] * r[o] * prod_except(z, o);
            } else {
              v = cz * B * r[i] * r[j];  // 3D only: i, j are the two non-edge axes
            }
            out[(a * D + i) * D + j] = v;
          }
      }
    }
  }
}

// ---- simplices ------------------------------------------------------------------------------
// Mid-edge nodes follow the corners; Gmsh's edge order for tri6 and tet10.
template <CellType T>
struct SimplexEdges {
  static constexpr std::array<std::array<int, 2>, 1> e{{{0, 0}}};
};
template <>
struct SimplexEdges<CellType::tri6> {
  static constexpr std::array<std::array<int, 2>, 3> e{{{0, 1}, {1, 2}, {2, 0}}};
};
template <>
struct SimplexEdges<CellType::tet10> {
  static constexpr std::array<std::array<int, 2>, 6> e{
      {{0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}}};
};

template <CellType T, int What>
inline void simplex_eval(const double* x, double* out) {
  constexpr int D = cell_dim(T);
  constexpr int nv = D + 1;
  // Barycentric coordinates L_0 = 1 - sum x, L_k = x_{k-1}; grad L_0 = -1, grad L_k = e_{k-1}.
  [[maybe_unused]] double L[nv];
  L[0] = 1.0;
  for (int i = 0; i < D; ++i) L[0] -= x[i], L[i + 1] = x[i];
  [[maybe_unused]] auto g = [](int k, int i) { return k == 0 ? -1.0 : (k - 1 == i ? 1.0 : 0.0); };
  if constexpr (cell_order(T) == 1) {
    for (int a = 0; a < nv; ++a) {
      if constexpr (What == 0) out[a] = L[a];
      if constexpr (What == 1)
        for (int i = 0; i < D; ++i) out[a * D + i] = g(a, i);
      if constexpr (What == 2)
        for (int i = 0; i < D * D; ++i) out[a * D * D + i] = 0.0;
    }
  } else {
    for (int a = 0; a < nv; ++a) {  // corners: L (2L - 1)
      if constexpr (What == 0) out[a] = L[a] * (2 * L[a] - 1);
      if constexpr (What == 1)
        for (int i = 0; i < D; ++i) out[a * D + i] = (4 * L[a] - 1) * g(a, i);
      if constexpr (What == 2)
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < D; ++j) out[(a * D + i) * D + j] = 4 * g(a, i) * g(a, j);
    }
    const auto& E = SimplexEdges<T>::e;
    for (int k = 0; k < static_cast<int>(E.size()); ++k) {  // edges: 4 L_p L_q
      const int a = nv + k, p = E[k][0], q = E[k][1];
      if constexpr (What == 0) out[a] = 4 * L[p] * L[q];
      if constexpr (What == 1)
        for (int i = 0; i < D; ++i) out[a * D + i] = 4 * (L[q] * g(p, i) + L[p] * g(q, i));
      if constexpr (What == 2)
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < D; ++j)
            out[(a * D + i) * D + j] = 4 * (g(p, i) * g(q, j) + g(q, i) * g(p, j));
    }
  }
}

template <CellType T, int What>
inline void shape_eval(const double* xi, double* out) {
  if constexpr (T == CellType::point1) {
    if constexpr (What == 0) out[0] = 1.0;  // no derivatives in dimension 0
  } else if constexpr (T == CellType::quad8 || T == CellType::hex20) {
    serendipity_eval<T, What>(xi, out);
  } else if constexpr (is_simplex(T)) {
    simplex_eval<T, What>(xi, out);
  } else {
    tensor_eval<T, What>(xi, out);
  }
}

}  // namespace fsci::core::detail

namespace fsci::core {

template <CellType T>
inline void ShapeFunctions<T>::values(const double* xi, double* N) {
  detail::shape_eval<T, 0>(xi, N);
}
template <CellType T>
inline void ShapeFunctions<T>::gradients(const double* xi, double* dN) {
  detail::shape_eval<T, 1>(xi, dN);
}
template <CellType T>
inline void ShapeFunctions<T>::hessians(const double* xi, double* d2N) {
  detail::shape_eval<T, 2>(xi, d2N);
}

}  // namespace fsci::core
