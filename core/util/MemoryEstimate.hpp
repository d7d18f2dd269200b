#pragma once
// What a run will need in memory, from sizes alone, before anything large is allocated: the
// mesh arrays, the field's vectors, its sparse matrix (pattern, values and the pattern build's
// column lists), and the linear solver's factor — a direct factorization's fill from the
// nested-dissection growth (nnz(L) ~ n log n in 2D, ~ n^(4/3) in 3D, constants measured against
// CHOLMOD's analysis, tests/core/util/memory_estimate_test.cpp), an iterative solver's ILUT
// and Krylov vectors.
//
//   MeshSize m = mesh_size(mesh);  or  predicted_mesh_size(grid_cells, dim, nodes_per_cell)
//   MemoryEstimate e = estimate_field_memory(m, components, solver);
//   if (e.total() > available_memory_bytes()) ... stop with e.describe() and a remedy
#include <string>

namespace fsci::core {

struct MeshSize {
  double nodes = 0, cells = 0;
  int nodes_per_cell = 0;
  int dim = 2;
};

// A structured mesh of `grid_cells` quadrilaterals/hexahedra (split into 2 triangles or 6
// tetrahedra for simplex elements), before it is generated.
MeshSize predicted_mesh_size(double grid_cells, int dim, int nodes_per_cell);

struct MemoryEstimate {
  double mesh = 0, vectors = 0, matrix = 0, factor = 0;  // bytes
  double nonzeros = 0, factor_nonzeros = 0, dofs = 0;
  double total() const { return mesh + vectors + matrix + factor; }
  MemoryEstimate& operator+=(const MemoryEstimate& o);
  // "1.2 GB (mesh 12 MB, vectors 3 MB, matrix 40 MB for 2.1e+06 nonzeros, factor 1.1 GB)"
  std::string describe() const;
};

enum class SolverMemory { direct_cholesky, direct_lu, iterative };

// The mesh's coordinates and connectivity (and the generator's working copy).
double mesh_bytes(const MeshSize& m);
// A field with `components` unknowns per node, its matrix and the solver's factor.
// `krylov_vectors` and `ilut_fill` (preconditioner nonzeros per matrix nonzero) only matter for
// iterative solvers.
MemoryEstimate estimate_field_memory(const MeshSize& m, int components, SolverMemory solver,
                                     int krylov_vectors = 50, int ilut_fill = 10);
// The fill of a direct Cholesky factorization (nonzeros of L) of a field with `dofs` unknowns,
// `components` per node, on a mesh of dimension `dim`; LU stores about twice as much.
double direct_factor_nonzeros(double dofs, int components, int dim);

// Memory this process may still allocate: MemAvailable of /proc/meminfo, lowered by a cgroup
// memory limit and by the address-space limit (ulimit -v) when set; 0 when unknown. The
// environment variable FSCI_MEMORY_AVAILABLE (bytes, or with a suffix k, M, G, T: "8G") replaces
// it: for a machine whose limits the process cannot see, or to let a run that the conservative
// estimate refuses try anyway (an allocation that then fails still ends the run with exit 2).
double available_memory_bytes();
// "512 kB", "12 MB", "3.4 GB".
std::string format_bytes(double bytes);

}  // namespace fsci::core
