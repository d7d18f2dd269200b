// Assembly throughput of the generic cell loop (core/fem/CellLoop.hpp), issue 8 "Must measure":
// hex8 Neo-Hooke residual + tangent scattered into the structure's fixed pattern, in cells per
// second of this thread's CPU time (best of R), every variant in one process on the same mesh,
// pattern and state, so that the ratios are meaningful on a loaded machine.
//
//   bench_assembly [--out FILE.md] [--max-dofs D] [--repeat R]
//
// 1. Loop overhead (16^3 cells, 14739 DOFs, the structure bench's mesh): the kernel alone
//    (element data contiguous per cell, no scatter); the hand-written loop the structure had
//    before the generic loop (per-cell copies of the reference coordinates, gather, kernel,
//    scatter by add_square<24>); core::cell_loop with the same kernel and target; and
//    StructureField::evaluate (what the field runs: cell_loop plus the residual's bookkeeping).
//    The runs alternate (generic, hand, generic, ...) so load changes hit both.
// 2. Scaling (a 4n x n x n cantilever up to --max-dofs, default 1.1e6 DOFs): cell_loop in the
//    mesh's cell order (rows of cells, as make_box numbers them) and along a Morton (Z-order)
//    curve through the cell centroids (morton_order below), the cell renumbering the issue
//    suggests against scatter cache misses; bench/results/assembly.md has the outcome.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/fem/CellLoop.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/mesh/generators/Structured.hpp"
#include "core/util/Allocator.hpp"
#include "structure/StructureField.hpp"
#include "structure/elements/SolidKernel.hpp"

namespace {

using namespace fsci;
using core::CellType;
using Kernel = structure::SolidKernel<CellType::hex8, structure::NeoHooke>;
constexpr int ND = 24;

// Cells sorted along a Morton curve through their centroids (neighbours in space consecutive).
// Spreads the low 21 bits of v to every third bit (bit k -> bit 3k).
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

std::vector<int> morton_order(const core::Mesh& mesh, const core::CellBlock& block) {
  const int nc = block.num_cells();
  std::vector<int> order(static_cast<size_t>(nc));
  std::iota(order.begin(), order.end(), 0);
  if (nc < 2) return order;
  const int nn = block.nodes_per_cell();
  // Centroids and their bounding box.
  std::vector<std::array<double, 3>> c(static_cast<size_t>(nc));
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (int k = 0; k < nc; ++k) {
    std::array<double, 3> x{0, 0, 0};
    for (int n : block.cell(k))
      for (int i = 0; i < 3; ++i) x[i] += mesh.node(n)[i] / nn;
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], x[i]);
      hi[i] = std::max(hi[i], x[i]);
    }
    c[k] = x;
  }
  // One scale for all axes (cubes of the curve stay cubes in space), 2^21 cells per axis.
  double ext = 0;
  for (int i = 0; i < 3; ++i) ext = std::max(ext, hi[i] - lo[i]);
  const double s = ext > 0 ? ((1 << 21) - 1) / ext : 0.0;
  std::vector<std::uint64_t> code(static_cast<size_t>(nc));
  for (int k = 0; k < nc; ++k) {
    std::uint64_t m = 0;
    for (int i = 0; i < 3; ++i)
      m |= spread3(static_cast<std::uint64_t>((c[k][i] - lo[i]) * s)) << i;
    code[k] = m;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return code[a] < code[b]; });
  return order;
}

double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double timed(const std::function<void()>& f) {
  const double t0 = cpu_now();
  f();
  return cpu_now() - t0;
}

structure::StructureConfig box_config(int nx, int ny, int nz, double lx) {
  structure::StructureConfig c;
  c.dim = 3;
  structure::BodyConfig b;
  b.mesh = core::make_box({0, 0, 0}, {lx, 1, 1}, {nx, ny, nz}, CellType::hex8);
  b.material.model = structure::MaterialModel::neo_hooke;
  b.material.elastic = {1.0, 0.3};
  c.bodies.push_back(std::move(b));
  structure::DirichletConfig dc;
  dc.boundary = {0, "xmin", true};
  dc.components = {0, 1, 2};
  dc.values.assign(3, structure::ScalarFunction(0.0));
  c.dirichlet.push_back(dc);
  return c;
}

// A field in a deformed state (small random displacements), its tangent's pattern built.
struct Setup {
  explicit Setup(structure::StructureConfig c) : field(std::move(c)) {
    field.prepare_step(1.0, 1.0);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> r(-0.01, 0.01);
    Eigen::VectorXd dx(field.num_equations());
    for (auto& v : dx) v = r(gen);
    field.apply_increment(dx, 1.0);
    f.setZero(field.dof_map().num_dofs());
  }
  structure::StructureField field;
  Eigen::VectorXd f;
  const structure::NeoHooke mat = structure::NeoHooke::from({1.0, 0.3});
  const core::Tabulation tab = core::tabulate(CellType::hex8, core::quadrature(CellType::hex8, 2));
  const core::CellBlock& cells() const { return field.mesh().blocks[0]; }
};

// The structure's element loop before the generic loop (557f258:structure/StructureAssembly.cpp,
// element_loop): coordinates from a per-cell copy made once, DOFs and values gathered, the
// kernel, the residual by DOF, the tangent by equation through add_square<24>.
void hand_loop(Setup& s, const std::vector<double>& X_cells) {
  const core::CellBlock& cells = s.cells();
  const core::DofMap& dofs = s.field.dof_map();
  const Eigen::VectorXd& d = s.field.displacement();
  core::SparseMatrix& K = s.field.tangent();
  std::array<int, ND> gd, eq;
  std::array<double, ND> u;
  Eigen::Matrix<double, ND, 1> r;
  Eigen::Matrix<double, ND, ND, Eigen::RowMajor> Ke;
  for (int c = 0; c < cells.num_cells(); ++c) {
    dofs.cell_dofs(cells.cell(c), cells.type, gd.data());
    for (int i = 0; i < ND; ++i) {
      u[i] = gd[i] >= 0 ? d[gd[i]] : 0.0;
      eq[i] = gd[i] >= 0 ? dofs.equation(gd[i]) : -1;
    }
    r.setZero();
    Ke.setZero();
    Kernel::internal_force(s.mat, s.tab, nullptr, X_cells.data() + static_cast<size_t>(c) * ND,
                           u.data(), 1.0, r.data(), Ke.data());
    for (int i = 0; i < ND; ++i)
      if (gd[i] >= 0) s.f[gd[i]] += r[i];
    K.add_square<ND>(eq.data(), Ke.data());
  }
}

void generic_loop(Setup& s, std::span<const int> order) {
  core::CellSource src(s.cells(), s.field.dof_map(), s.field.mesh().coords.data());
  src.states[0] = &s.field.displacement();
  src.subset = order;
  const core::CellTarget target(core::MatrixBlock(s.field.tangent()), core::ScatterBy::equation,
                                s.f.data(), core::ScatterBy::dof);
  auto kernel = [&](const auto& cell, const core::Tabulation& tab, double* r, double* Ke) {
    Kernel::internal_force(s.mat, tab, nullptr, cell.X, cell.values[0], 1.0, r, Ke);
  };
  core::cell_loop<CellType::hex8, 3, ND>(src, core::uniform_rule(s.tab), kernel, target);
}

std::vector<double> cell_coordinates(const Setup& s) {
  std::vector<double> X;
  const core::CellBlock& cells = s.cells();
  for (int c = 0; c < cells.num_cells(); ++c)
    for (int n : cells.cell(c))
      for (int i = 0; i < 3; ++i) X.push_back(s.field.mesh().node(n)[i]);
  return X;
}

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

void loop_overhead(int repeat, std::ostringstream& md) {
  Setup s(box_config(16, 16, 16, 1.0));
  const int nc = s.cells().num_cells();
  const std::vector<double> X = cell_coordinates(s);
  // Kernel alone: the element data contiguous per cell (as the hand loop's coordinates).
  std::vector<double> U;
  {
    std::array<int, ND> gd;
    for (int c = 0; c < nc; ++c) {
      s.field.dof_map().cell_dofs(s.cells().cell(c), CellType::hex8, gd.data());
      for (int i = 0; i < ND; ++i) U.push_back(gd[i] >= 0 ? s.field.displacement()[gd[i]] : 0.0);
    }
  }
  double t_kernel = 1e300, t_hand = 1e300, t_generic = 1e300, t_field = 1e300;
  double sink = 0;
  Eigen::VectorXd r;
  for (int k = 0; k < repeat; ++k) {
    t_kernel = std::min(t_kernel, timed([&] {
                          Eigen::Matrix<double, ND, 1> re;
                          Eigen::Matrix<double, ND, ND, Eigen::RowMajor> Ke;
                          for (int c = 0; c < nc; ++c) {
                            re.setZero();
                            Ke.setZero();
                            Kernel::internal_force(s.mat, s.tab, nullptr, X.data() + 24 * c,
                                                   U.data() + 24 * c, 1.0, re.data(), Ke.data());
                            sink += re[0] + Ke(0, 0);
                          }
                        }));
    s.field.tangent().set_zero();
    t_generic = std::min(t_generic, timed([&] { generic_loop(s, {}); }));
    s.field.tangent().set_zero();
    t_hand = std::min(t_hand, timed([&] { hand_loop(s, X); }));
    t_field = std::min(t_field, timed([&] { s.field.evaluate(r, &s.field.tangent()); }));
  }
  if (sink == 12345.678) std::printf(" ");
  // The two loops assemble the same matrix (same cell order): check before reporting.
  s.field.tangent().set_zero();
  s.f.setZero();
  generic_loop(s, {});
  const Eigen::VectorXd f_generic = s.f;
  const core::SparseMatrixType K_generic = s.field.tangent().eigen();
  s.field.tangent().set_zero();
  s.f.setZero();
  hand_loop(s, X);
  const double dK = (K_generic - s.field.tangent().eigen()).norm() / K_generic.norm();
  const double df = (f_generic - s.f).norm() / f_generic.norm();
  md << "## Loop overhead (hex8 Neo-Hooke, 16^3 cells, " << s.field.dof_map().num_dofs()
     << " DOFs, residual + tangent)\n\n"
     << "Thread CPU time, best of " << repeat
     << " alternating runs. The generic and the hand-written loop give the same matrix and "
        "vector (relative difference "
     << fmt("%.1e / %.1e", dK, df) << ").\n\n"
     << "| loop | cells/s | / hand-written |\n|---|---:|---:|\n"
     << fmt("| kernel alone (no gather, no scatter) | %.3g | %.3f |\n", nc / t_kernel,
            t_hand / t_kernel)
     << fmt("| hand-written loop (before the generic loop) | %.3g | 1 |\n", nc / t_hand)
     << fmt("| core::cell_loop | %.3g | %.3f |\n", nc / t_generic, t_hand / t_generic)
     << fmt("| StructureField::evaluate | %.3g | %.3f |\n", nc / t_field, t_hand / t_field) << "\n";
  std::printf("%s", md.str().c_str());
  std::fflush(stdout);
}

void scaling(double max_dofs, int repeat, std::ostringstream& md) {
  md << "## Scaling with the mesh (4n x n x n hex8 cantilever, residual + tangent)\n\n"
     << "core::cell_loop with the Neo-Hooke kernel, thread CPU time, best of " << repeat
     << " after one untimed pass (first touch of the pattern). mesh order: cells as make_box "
        "numbers them (x fastest); Morton: cells sorted along the Morton curve of their "
        "centroids.\n\n"
     << "| n | cells | DOFs | nonzeros | mesh order [cells/s] | Morton [cells/s] | Morton / mesh "
        "|\n|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int n : {6, 10, 14, 20, 26, 30, 36, 43}) {
    const double est = 3.0 * (4 * n + 1) * (n + 1) * (n + 1);
    if (est > max_dofs) break;
    Setup s(box_config(4 * n, n, n, 4.0));
    const int nc = s.cells().num_cells();
    const std::vector<int> morton = morton_order(s.field.mesh(), s.cells());
    generic_loop(s, {});
    double t_mesh = 1e300, t_morton = 1e300;
    for (int k = 0; k < repeat; ++k) {
      s.field.tangent().set_zero();
      t_mesh = std::min(t_mesh, timed([&] { generic_loop(s, {}); }));
      s.field.tangent().set_zero();
      t_morton = std::min(t_morton, timed([&] { generic_loop(s, morton); }));
    }
    char line[256];
    std::snprintf(line, sizeof line, "| %d | %d | %d | %lld | %.3g | %.3g | %.2f |\n", n, nc,
                  s.field.dof_map().num_dofs(),
                  static_cast<long long>(s.field.tangent().nonzeros()), nc / t_mesh, nc / t_morton,
                  t_mesh / t_morton);
    md << line;
    std::printf("%s", line);
    std::fflush(stdout);
  }
  md << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  core::keep_freed_memory_mapped();
  std::string out;
  double max_dofs = 1.1e6;
  int repeat = 5;
  bool do_overhead = true, do_scaling = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--max-dofs" && i + 1 < argc) {
      max_dofs = std::atof(argv[++i]);
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--overhead-only") {
      do_scaling = false;
    } else if (a == "--scaling-only") {
      do_overhead = false;
    } else {
      std::fprintf(stderr,
                   "usage: bench_assembly [--out FILE.md] [--max-dofs D] [--repeat R] "
                   "[--overhead-only | --scaling-only]\n");
      return 1;
    }
  }
  std::ostringstream md;
  md << "# Assembly throughput (bench/bench_assembly.cpp)\n\n";
  if (do_overhead) loop_overhead(repeat, md);
  if (do_scaling) scaling(max_dofs, std::max(2, repeat / 2), md);
  if (!out.empty()) std::ofstream(out) << md.str();
  return 0;
}
