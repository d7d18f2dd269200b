#include "core/util/MemoryEstimate.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace fsci::core {

namespace {

// Nodes that share a cell with a node (itself included), averaged over a structured mesh: the
// nonzeros per matrix row divided by the components.
double coupled_nodes(int dim, int nodes_per_cell) {
  struct Entry {
    int dim, nodes_per_cell;
    double coupled;
  };
  static constexpr Entry table[] = {
      {1, 2, 3},  {1, 3, 4},                                         // line2, line3
      {2, 3, 7},  {2, 4, 9},  {2, 6, 15},  {2, 8, 16},  {2, 9, 16},  // tri3..quad9
      {3, 4, 15}, {3, 8, 27}, {3, 10, 45}, {3, 20, 58}, {3, 27, 64}  // tet4..hex27
  };
  for (const auto& e : table)
    if (e.dim == dim && e.nodes_per_cell == nodes_per_cell) return e.coupled;
  return 2.0 * nodes_per_cell + 1;
}

// Nested-dissection fill, nnz(L) = a * dofs * sqrt(components) * g(dofs) with g = log2 in 2D
// and the cube root in 3D: a measured with CHOLMOD's analysis of vector problems on structured
// meshes (quad4, quad9, tri3: a = 2.9 to 3.1; hex8, hex27: 9.2 to 9.5), kept within a factor 2
// by tests/core/util/memory_estimate_test.cpp.
constexpr double kFill2d = 3.0;
constexpr double kFill3d = 9.4;

// Lines "Key: value kB" of /proc/meminfo.
double meminfo_bytes(const std::string& key) {
  std::ifstream f("/proc/meminfo");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind(key + ":", 0) != 0) continue;
    std::istringstream s(line.substr(key.size() + 1));
    double kb = 0;
    s >> kb;
    return kb * 1024.0;
  }
  return 0;
}

// A cgroup v2 limit file ("max" or bytes), 0 when absent or unlimited.
double cgroup_value(const std::string& file) {
  std::ifstream f("/sys/fs/cgroup/" + file);
  std::string v;
  if (!(f >> v) || v == "max") return 0;
  try {
    return std::stod(v);
  } catch (...) {
    return 0;
  }
}

// The process's current virtual size (for the address-space limit).
double virtual_size_bytes() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmSize:", 0) == 0) return std::stod(line.substr(7)) * 1024.0;
  return 0;
}

}  // namespace

MeshSize predicted_mesh_size(double grid_cells, int dim, int nodes_per_cell) {
  MeshSize m;
  m.dim = dim;
  m.nodes_per_cell = nodes_per_cell;
  const bool simplex = (dim == 2 && (nodes_per_cell == 3 || nodes_per_cell == 6)) ||
                       (dim == 3 && (nodes_per_cell == 4 || nodes_per_cell == 10));
  m.cells = grid_cells * (simplex ? (dim == 2 ? 2 : 6) : 1);
  // Nodes per grid cell: 1 for linear elements; a quadratic one adds edge (and face, cell)
  // nodes: 3 (quad8, tri6) or 4 (quad9) in 2D, 4 (hex20), 7 (tet10) or 8 (hex27) in 3D.
  double per_cell = 1;
  if (dim == 2 && (nodes_per_cell == 6 || nodes_per_cell == 8)) per_cell = 3;
  if (dim == 2 && nodes_per_cell == 9) per_cell = 4;
  if (dim == 3 && nodes_per_cell == 20) per_cell = 4;
  if (dim == 3 && nodes_per_cell == 10) per_cell = 7;
  if (dim == 3 && nodes_per_cell == 27) per_cell = 8;
  if (dim == 1) per_cell = nodes_per_cell - 1;
  m.nodes = grid_cells * per_cell;
  return m;
}

MemoryEstimate& MemoryEstimate::operator+=(const MemoryEstimate& o) {
  mesh += o.mesh;
  vectors += o.vectors;
  matrix += o.matrix;
  factor += o.factor;
  nonzeros += o.nonzeros;
  factor_nonzeros += o.factor_nonzeros;
  dofs += o.dofs;
  return *this;
}

std::string MemoryEstimate::describe() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2g", nonzeros);
  std::string s = format_bytes(total()) + " (mesh " + format_bytes(mesh) + ", vectors " +
                  format_bytes(vectors) + ", matrix " + format_bytes(matrix) + " for " + buf +
                  " nonzeros";
  if (factor > 0) {
    std::snprintf(buf, sizeof buf, "%.2g", factor_nonzeros);
    s += ", factor " + format_bytes(factor) + " for " + buf + " nonzeros";
  }
  return s + ")";
}

double mesh_bytes(const MeshSize& m) {
  // 3 coordinates per node, the connectivity, and as much again while a generator or reader
  // builds it (growing vectors, node maps).
  return 2.0 * (m.nodes * 3 * sizeof(double) + m.cells * m.nodes_per_cell * sizeof(int));
}

double direct_factor_nonzeros(double dofs, int components, int dim) {
  if (dofs < 2) return dofs;
  const double growth = dim == 3 ? std::cbrt(dofs) : std::log2(dofs);
  return (dim == 3 ? kFill3d : kFill2d) * dofs * std::sqrt(components) * growth;
}

MemoryEstimate estimate_field_memory(const MeshSize& m, int components, SolverMemory solver,
                                     int krylov_vectors, int ilut_fill) {
  MemoryEstimate e;
  e.mesh = mesh_bytes(m);
  e.dofs = m.nodes * components;
  e.nonzeros = e.dofs * components * coupled_nodes(m.dim, m.nodes_per_cell);
  // The solution, its history, residual and increment: a dozen vectors.
  e.vectors = 12.0 * e.dofs * sizeof(double);
  // Values and row indices (12 bytes a nonzero), the per-column lists the pattern is built
  // from (4 bytes a nonzero and a vector a column), and a solver's copy of the values.
  e.matrix = e.nonzeros * (12 + 4 + 8) + e.dofs * 32;
  switch (solver) {
    case SolverMemory::direct_cholesky:
      e.factor_nonzeros = direct_factor_nonzeros(e.dofs, components, m.dim);
      e.factor = e.factor_nonzeros * 12;
      break;
    case SolverMemory::direct_lu:  // L and U
      e.factor_nonzeros = 2 * direct_factor_nonzeros(e.dofs, components, m.dim);
      e.factor = e.factor_nonzeros * 12;
      break;
    case SolverMemory::iterative:
      e.factor_nonzeros = static_cast<double>(ilut_fill) * e.nonzeros;
      e.factor = e.factor_nonzeros * 12 + krylov_vectors * e.dofs * sizeof(double);
      break;
  }
  return e;
}

double available_memory_bytes() {
  if (const char* env = std::getenv("FSCI_MEMORY_AVAILABLE"); env && *env) {
    char* end = nullptr;
    double v = std::strtod(env, &end);
    // An optional suffix k, M, G, T (either case).
    static const std::string suffixes = "kmgt";
    if (end && *end) {
      const size_t i = suffixes.find(static_cast<char>(std::tolower(*end)));
      v = i == std::string::npos ? 0 : v * std::pow(1e3, static_cast<double>(i + 1));
    }
    if (std::isfinite(v) && v > 0) return v;
  }
  double avail = meminfo_bytes("MemAvailable");
  if (const double limit = cgroup_value("memory.max"); limit > 0) {
    const double left = std::max(0.0, limit - cgroup_value("memory.current"));
    avail = avail > 0 ? std::min(avail, left) : left;
  }
  rlimit rl{};
  if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
    const double left = std::max(0.0, static_cast<double>(rl.rlim_cur) - virtual_size_bytes());
    avail = avail > 0 ? std::min(avail, left) : left;
  }
  return avail;
}

std::string format_bytes(double b) {
  char buf[32];
  if (b < 1e6)
    std::snprintf(buf, sizeof buf, "%.0f kB", b / 1e3);
  else if (b < 1e9)
    std::snprintf(buf, sizeof buf, "%.0f MB", b / 1e6);
  else if (b < 1e12)
    std::snprintf(buf, sizeof buf, "%.2g GB", b / 1e9);
  else
    std::snprintf(buf, sizeof buf, "%.3g TB", b / 1e12);
  return buf;
}

}  // namespace fsci::core
