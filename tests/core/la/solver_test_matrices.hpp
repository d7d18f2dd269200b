#pragma once
// Small finite-difference matrices on an m x m grid (Dirichlet boundary eliminated) for the
// linear solver tests, assembled into a SparseMatrix through its pattern like the FE code does.
//
//   5-point Laplacian (SPD):      4 + shift on the diagonal, -1 to the four neighbours
//   advection-diffusion (nonsym): central differences of -Lap u + c . grad u (scaled by h^2):
//                                 east -1 + cx, west -1 - cx, north -1 + cy, south -1 - cy
#include <Eigen/Dense>
#include <random>

#include "core/la/SparseMatrix.hpp"

namespace fsci::core::test {

enum class Storage { full, lower, upper };

// Whether entry (row r, column c) is stored.
inline bool stored(Storage storage, int r, int c) {
  return storage == Storage::full || (storage == Storage::lower ? r >= c : r <= c);
}

// The 5-point pattern; `storage` keeps both triangles or one of them.
inline void grid_pattern(SparseMatrix& A, int m, Storage storage = Storage::full) {
  const int n = m * m;
  SparsityBuilder b(n);
  auto keep = [storage](int r, int c) { return stored(storage, r, c); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const int p = i + m * j;
      b.add_entry(p, p);
      const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& q : nb)
        if (q[0] >= 0 && q[0] < m && q[1] >= 0 && q[1] < m && keep(q[0] + m * q[1], p))
          b.add_entry(q[0] + m * q[1], p);
    }
  b.build(A);
}

// Values on an existing grid_pattern of the same storage: entry (row p, column q) couples grid
// points p and q. Entries of the triangle not stored are not added (the checked scatter of Debug
// and sanitizer builds aborts on an entry outside the pattern).
inline void fill_grid(SparseMatrix& A, int m, double shift, double cx, double cy,
                      Storage storage = Storage::full) {
  A.set_zero();
  auto add = [&](int r, int c, double v) {
    if (stored(storage, r, c)) A.add_entry(r, c, v);
  };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const int p = i + m * j;
      add(p, p, 4.0 + shift);
      if (i + 1 < m) add(p, p + 1, -1.0 + cx);
      if (i > 0) add(p, p - 1, -1.0 - cx);
      if (j + 1 < m) add(p, p + m, -1.0 + cy);
      if (j > 0) add(p, p - m, -1.0 - cy);
    }
}

inline void laplacian(SparseMatrix& A, int m, double shift = 0.0, Storage storage = Storage::full) {
  grid_pattern(A, m, storage);
  fill_grid(A, m, shift, 0.0, 0.0, storage);
  A.set_symmetric(true);
}

inline void advection_diffusion(SparseMatrix& A, int m, double cx = 0.4, double cy = 0.25) {
  grid_pattern(A, m);
  fill_grid(A, m, 0.0, cx, cy);
}

inline Eigen::VectorXd random_vector(int n, unsigned seed = 7) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(gen);
  return v;
}

// ||b - A x|| / ||b|| with the matrix as given (full, or one triangle of a symmetric one).
inline double relative_residual(const SparseMatrix& A, const Eigen::VectorXd& x,
                                const Eigen::VectorXd& b, Storage storage = Storage::full) {
  Eigen::VectorXd Ax;
  if (storage == Storage::full)
    Ax = A.eigen() * x;
  else if (storage == Storage::lower)
    Ax = A.eigen().selfadjointView<Eigen::Lower>() * x;
  else
    Ax = A.eigen().selfadjointView<Eigen::Upper>() * x;
  return (b - Ax).norm() / b.norm();
}

}  // namespace fsci::core::test
