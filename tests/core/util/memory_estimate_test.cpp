// The memory estimate (core/util/MemoryEstimate.hpp) against what is measured: the mesh sizes a
// generator makes, the nonzeros of the assembled pattern, and the fill CHOLMOD's analysis
// (AMD/METIS, as the solvers use it) predicts for vector problems in 2D and 3D.
#include <cholmod.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <vector>

#include "core/mesh/generators/Structured.hpp"
#include "core/util/MemoryEstimate.hpp"

using fsci::core::CellType;
using fsci::core::Mesh;

namespace {

struct Measured {
  double dofs = 0, nnz = 0, lnz = 0;
};

// The symmetric pattern of a `components`-vector problem on the mesh, analysed by CHOLMOD.
Measured analyse(const Mesh& mesh, int components) {
  const int n = mesh.num_nodes();
  std::vector<std::set<int>> adj(n);
  for (const auto& b : mesh.blocks) {
    const int k = b.nodes_per_cell();
    for (size_t c = 0; c * k < b.connectivity.size(); ++c)
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j)
          adj[b.connectivity[c * k + i]].insert(b.connectivity[c * k + j]);
  }
  const int N = n * components;
  std::vector<int> colptr(N + 1, 0), rows;
  for (int a = 0; a < n; ++a)
    for (int ca = 0; ca < components; ++ca) {
      const int col = a * components + ca;
      for (int b : adj[a])
        for (int cb = 0; cb < components; ++cb) {
          const int row = b * components + cb;
          if (row >= col) rows.push_back(row);  // lower triangle
        }
      colptr[col + 1] = static_cast<int>(rows.size());
    }
  cholmod_common cc;
  cholmod_start(&cc);
  cholmod_sparse* A = cholmod_allocate_sparse(N, N, rows.size(), 1, 1, -1, CHOLMOD_PATTERN, &cc);
  std::copy(colptr.begin(), colptr.end(), static_cast<int*>(A->p));
  std::copy(rows.begin(), rows.end(), static_cast<int*>(A->i));
  cholmod_factor* L = cholmod_analyze(A, &cc);
  Measured m;
  m.dofs = N;
  m.nnz = 2.0 * rows.size() - N;
  m.lnz = cc.lnz;
  cholmod_free_factor(&L, &cc);
  cholmod_free_sparse(&A, &cc);
  cholmod_finish(&cc);
  return m;
}

// The estimate for the generated mesh (as a run makes it) against the measured pattern and fill;
// the size predicted from the cell count before generating, against the mesh.
void compare(const Mesh& mesh, double grid_cells, int dim, int components) {
  const int npc = mesh.blocks.front().nodes_per_cell();
  fsci::core::MeshSize actual;
  actual.nodes = mesh.num_nodes();
  actual.cells = mesh.num_cells();
  actual.nodes_per_cell = npc;
  actual.dim = dim;
  const auto e = fsci::core::estimate_field_memory(actual, components,
                                                   fsci::core::SolverMemory::direct_cholesky);
  const auto predicted = fsci::core::predicted_mesh_size(grid_cells, dim, npc);
  const Measured m = analyse(mesh, components);
  std::printf("%dD npc %2d: nodes %d (predicted %.0f), nnz %.3g (estimate %.3g), lnz %.3g (%.3g)\n",
              dim, npc, mesh.num_nodes(), predicted.nodes, m.nnz, e.nonzeros, m.lnz,
              e.factor_nonzeros);
  // Structured meshes of n^d cells have (n + 1)^d vertices: the prediction is low by the surface.
  EXPECT_NEAR(predicted.nodes / mesh.num_nodes(), 1.0, 0.2);
  EXPECT_NEAR(predicted.cells / mesh.num_cells(), 1.0, 1e-12);
  EXPECT_NEAR(e.nonzeros / m.nnz, 1.0, 0.25);
  EXPECT_GT(e.factor_nonzeros / m.lnz, 0.5);
  EXPECT_LT(e.factor_nonzeros / m.lnz, 2.0);
}

}  // namespace

TEST(MemoryEstimate, MatchesPatternAndCholmodFill2d) {
  compare(fsci::core::make_rectangle(0, 0, 1, 1, 100, 100, CellType::quad4), 1e4, 2, 2);
  compare(fsci::core::make_rectangle(0, 0, 1, 1, 40, 40, CellType::quad9), 1600, 2, 2);
  compare(fsci::core::make_rectangle(0, 0, 1, 1, 60, 60, CellType::tri3), 3600, 2, 3);
}

TEST(MemoryEstimate, MatchesPatternAndCholmodFill3d) {
  compare(fsci::core::make_box({0, 0, 0}, {1, 1, 1}, {16, 16, 16}, CellType::hex8), 4096, 3, 3);
  compare(fsci::core::make_box({0, 0, 0}, {1, 1, 1}, {10, 10, 10}, CellType::hex27), 1000, 3, 3);
  compare(fsci::core::make_box({0, 0, 0}, {1, 1, 1}, {16, 16, 16}, CellType::tet4), 4096, 3, 3);
}

TEST(MemoryEstimate, FormatsAndAddsUp) {
  EXPECT_EQ(fsci::core::format_bytes(12e6), "12 MB");
  EXPECT_EQ(fsci::core::format_bytes(3.4e9), "3.4 GB");
  const auto m = fsci::core::predicted_mesh_size(1e6, 2, 4);
  auto e = fsci::core::estimate_field_memory(m, 2, fsci::core::SolverMemory::direct_lu);
  EXPECT_NEAR(e.total(), e.mesh + e.vectors + e.matrix + e.factor, 1e-6 * e.total());
  const double one = e.total();
  e += e;
  EXPECT_NEAR(e.total(), 2 * one, 1e-6 * one);
  // A million-cell 2D vector problem with a direct LU solver needs gigabytes, not terabytes.
  EXPECT_GT(one, 5e8);
  EXPECT_LT(one, 2e10);
}

TEST(MemoryEstimate, AvailableMemoryIsKnownHere) {
  const double a = fsci::core::available_memory_bytes();
  EXPECT_GT(a, 1e7);
  EXPECT_LT(a, 1e15);
}
