// Structure field benchmark: element kernel and assembly throughput, and Cook's membrane
// (compressible Neo-Hooke, plane strain, 10 load steps) mesh convergence with wall times.
//
//   bench_structure [--out FILE] [--quick] [--kernels-only] [--cooks-only]
//
// 1. Kernels: the hex8 Neo-Hooke internal force + tangent on a distorted 16^3 box (kernel only,
//    element data in cache), F-bar and linear elasticity alongside, in elements per second.
// 2. Assembly: StructureField::evaluate (all cells, scatter into the fixed pattern, residual),
//    elements per second; the ratio to the kernel alone is the scatter's share.
// 3. Cook's membrane: u_y(48, 52) for Q1 and Q2 at N = 2 ... 64 against the deal.II code-gallery
//    series (Pelteret & McBride 2016, doi:10.5281/zenodo.1228964), Newton iterations, wall time
//    of the 10 load steps (setup excluded) and per Newton iteration. The FEniCSx 0.5 peer on the
//    same machine type needs 0.074 s for Q2 8x8 and 1.6 s for Q1 64x64 (the same 40 iterations).
//
// Kernel and assembly rates use this thread's CPU time (best of 3); Cook's times are wall clock
// (best of 3 for short runs). The machine is noisy: compare rows of one run.
// The BLAS in use (reference or OpenBLAS) matters for CHOLMOD on the larger meshes.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/fem/Quadrature.hpp"
#include "core/log/Log.hpp"
#include "core/mesh/generators/Shapes.hpp"
#include "core/mesh/generators/Structured.hpp"
#include "structure/StructureField.hpp"
#include "structure/elements/SolidKernel.hpp"

namespace {

using namespace fsci;
using core::CellType;

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU time of this thread: on a shared machine, other processes' load inflates wall time but
// hardly this (single-threaded) measurement.
double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double best_of(int n, const std::function<void()>& f) {
  double best = 1e300;
  for (int i = 0; i < n; ++i) {
    const double t0 = cpu_now();
    f();
    best = std::min(best, cpu_now() - t0);
  }
  return best;
}

// Element data (coordinates, displacements) of a distorted box, hex8.
struct KernelData {
  int cells = 0;
  std::vector<double> X, u;
};

KernelData kernel_data(int n) {
  core::Mesh m = core::make_box({0, 0, 0}, {1, 1, 1}, {n, n, n}, CellType::hex8);
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> r(-0.05, 0.05);
  KernelData d;
  const auto& b = m.blocks[0];
  d.cells = b.num_cells();
  for (int c = 0; c < b.num_cells(); ++c)
    for (int node : b.cell(c))
      for (int i = 0; i < 3; ++i) {
        d.X.push_back(m.node(node)[i] + 0.2 * r(gen) / n);
        d.u.push_back(r(gen));
      }
  return d;
}

template <class Mat, structure::Technology Tech>
double kernel_rate(const KernelData& d, const Mat& mat, bool tangent) {
  using K = structure::SolidKernel<CellType::hex8, Mat, Tech>;
  const auto tab = core::tabulate(CellType::hex8, core::quadrature(CellType::hex8, 2));
  const auto ctab = core::tabulate(CellType::hex8, std::vector<double>{0, 0, 0}, {8.0});
  typename structure::CellDims<CellType::hex8>::ElementMatrix Ke;
  typename structure::CellDims<CellType::hex8>::ElementVector re;
  double sink = 0;
  const double t = best_of(3, [&] {
    for (int c = 0; c < d.cells; ++c) {
      re.setZero();
      if (tangent) Ke.setZero();
      K::internal_force(mat, tab, &ctab, d.X.data() + 24 * c, d.u.data() + 24 * c, 1.0, re.data(),
                        tangent ? Ke.data() : nullptr);
      sink += re[0] + (tangent ? Ke(0, 0) : 0.0);
    }
  });
  if (sink == 12345.678) std::printf(" ");
  return d.cells / t;
}

double assembly_rate(int n, structure::Technology tech, int& cells) {
  structure::StructureConfig c;
  c.dim = 3;
  structure::BodyConfig b;
  b.mesh = core::make_box({0, 0, 0}, {1, 1, 1}, {n, n, n}, CellType::hex8);
  b.material.model = structure::MaterialModel::neo_hooke;
  b.material.elastic = {1.0, 0.3};
  b.technology = tech;
  cells = b.mesh.num_cells();
  c.bodies.push_back(std::move(b));
  structure::DirichletConfig dc;
  dc.boundary = {0, "xmin", true};
  dc.components = {0, 1, 2};
  dc.values.assign(3, structure::ScalarFunction(0.0));
  c.dirichlet.push_back(dc);
  structure::StructureField f(std::move(c));
  f.prepare_step(1.0, 1.0);
  Eigen::VectorXd dx = Eigen::VectorXd::Random(f.num_equations()) * 0.01;
  f.apply_increment(dx, 1.0);
  Eigen::VectorXd r;
  const double t = best_of(3, [&] { f.evaluate(r, &f.tangent()); });
  return cells / t;
}

struct CooksRow {
  std::string element;
  int n, dofs, its;
  double uy, t_solve;
};

CooksRow cooks(const std::string& element, int n) {
  structure::StructureConfig c;
  c.dim = 2;
  c.newton.abs_residual = 1e-10;
  c.newton.rel_residual = 1e-12;
  structure::BodyConfig b;
  CellType t = element == "Q1" ? CellType::quad4 : CellType::quad9;
  b.mesh = core::make_cooks_membrane(n, t);
  b.material.model = structure::MaterialModel::neo_hooke;
  b.material.elastic = {1.0985, 0.3};
  c.bodies.push_back(std::move(b));
  structure::DirichletConfig dc;
  dc.boundary = {0, "left", true};
  dc.components = {0, 1};
  dc.values.assign(2, structure::ScalarFunction(0.0));
  c.dirichlet.push_back(dc);
  structure::NeumannConfig nc;
  nc.boundary = {0, "right", true};
  nc.traction = structure::VectorFunction(std::array<structure::ScalarFunction, 3>{
      structure::ScalarFunction(0.0), structure::ScalarFunction(core::Expression("0.0625*t")),
      structure::ScalarFunction(0.0)});
  c.neumann.push_back(nc);
  structure::MonitorConfig m;
  m.name = "uy_tip";
  m.component = 1;
  m.point = std::array<double, 3>{48, 52, 0};
  CooksRow row{element, n, 0, 0, 0, 0};
  const int repeats = n <= 16 ? 3 : 1;
  row.t_solve = 1e300;
  for (int rep = 0; rep < repeats; ++rep) {
    structure::StructureField f(c);
    row.dofs = f.dof_map().num_dofs();
    int its = 0;
    const double t0 = now();
    for (int s = 1; s <= 10; ++s) {
      f.prepare_step(0.1 * s, 0.1);
      const auto rep_s = f.solve();
      if (!rep_s.converged)
        std::fprintf(stderr, "cooks %s %d: %s\n", element.c_str(), n, rep_s.failure.c_str());
      its += rep_s.iterations;
      f.commit_step();
    }
    row.t_solve = std::min(row.t_solve, now() - t0);
    row.its = its;
    row.uy = f.monitor_value(m);
  }
  return row;
}

// The gallery's printed values (their rounding is part of the reference).
const char* gallery(const std::string& e, int n) {
  const int idx = n == 2 ? 0 : n == 4 ? 1 : n == 8 ? 2 : n == 16 ? 3 : n == 32 ? 4 : 5;
  static const char* q1[] = {"8.638", "12.07", "13.86", "14.49", "14.67", "14.72"};
  static const char* q2[] = {"14.30", "14.65", "14.71", "14.73", "14.74", "14.74"};
  return e == "Q1" ? q1[idx] : q2[idx];
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  bool quick = false, kernels = true, cook = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out = argv[++i];
    else if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--kernels-only"))
      cook = false;
    else if (!std::strcmp(argv[i], "--cooks-only"))
      kernels = false;
  }
  core::configure_logging(core::ConsoleLevel::quiet);
  std::ostringstream md;
  const char* blas = std::getenv("OPENBLAS_CORETYPE");
  md << "# Structure benchmark (bench/bench_structure.cpp)\n\nShared 2-core machine; BLAS as "
        "installed (OpenBLAS through Debian's alternatives when present), OPENBLAS_CORETYPE="
     << (blas ? blas : "(unset)")
     << ". Kernel/assembly rates: thread CPU time, best of 3; Cook's: wall clock.\n\n";
  if (kernels) {
    const KernelData d = kernel_data(quick ? 8 : 16);
    const structure::NeoHooke nh = structure::NeoHooke::from({1.0, 0.3});
    const structure::LinearElastic le = structure::LinearElastic::from({1.0, 0.3});
    using structure::Technology;
    md << "## hex8 element kernels (" << d.cells << " cells, data in cache)\n\n"
       << "| kernel | elements/s |\n|---|---:|\n";
    auto row = [&](const char* name, double rate) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "| %s | %.3g |\n", name, rate);
      md << buf;
      std::printf("%s", buf);
    };
    row("Neo-Hooke residual + tangent",
        kernel_rate<structure::NeoHooke, Technology::standard>(d, nh, true));
    row("Neo-Hooke residual only",
        kernel_rate<structure::NeoHooke, Technology::standard>(d, nh, false));
    row("Neo-Hooke F-bar residual + tangent",
        kernel_rate<structure::NeoHooke, Technology::fbar>(d, nh, true));
    row("linear elastic residual + tangent",
        kernel_rate<structure::LinearElastic, Technology::standard>(d, le, true));
    int cells = 0;
    const int n = quick ? 8 : 16;
    const double ar = assembly_rate(n, Technology::standard, cells);
    md << "\n## Assembly into the pattern (StructureField::evaluate, hex8 Neo-Hooke, " << cells
       << " cells)\n\n| technology | elements/s |\n|---|---:|\n";
    row("standard", ar);
    row("F-bar", assembly_rate(n, Technology::fbar, cells));
    md << "\n";
  }
  if (cook) {
    md << "## Cook's membrane (Neo-Hooke, plane strain, 10 load steps)\n\n"
       << "u_y at (48, 52) mm against the deal.II code gallery (Pelteret & McBride 2016); t_solve: "
          "the 10 load steps after setup.\n\n"
       << "| element | N | DOFs | u_y [mm] | gallery [mm] | diff [mm] | rel. err vs 14.74 | Newton "
          "its | "
          "t_solve [s] | t/it [ms] |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const char* e : {"Q1", "Q2"})
      for (int n : {2, 4, 8, 16, 32, 64}) {
        if (quick && n > 16) continue;
        const CooksRow r = cooks(e, n);
        char buf[256];
        const char* g = gallery(e, n);
        std::snprintf(buf, sizeof buf,
                      "| %s | %d | %d | %.5f | %s | %+.4f | %+.3e | %d | %.4f | %.2f |\n", e, n,
                      r.dofs, r.uy, g, r.uy - std::atof(g), (r.uy - 14.74) / 14.74, r.its,
                      r.t_solve, 1e3 * r.t_solve / r.its);
        md << buf;
        std::printf("%s", buf);
        std::fflush(stdout);
      }
    md << "\nFEniCSx 0.5.2 peer (same machine type, MUMPS, reference BLAS; the project's peer "
          "baseline run): Q2 8x8 0.070 s, Q1 64x64 1.468 s, Q2 64x64 10.25 s for the 10 load "
          "steps (40 Newton iterations), same u_y to the printed digits.\n";
  }
  if (!out.empty()) std::ofstream(out) << md.str();
  return 0;
}
