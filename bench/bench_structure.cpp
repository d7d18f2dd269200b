// Structure field benchmark: element kernel and assembly throughput, Cook's membrane
// (compressible Neo-Hooke, plane strain, 10 load steps) mesh convergence with wall times, and
// the time per Newton step against DOFs for the direct and iterative solvers.
//
//   bench_structure [--out FILE.md] [--csv FILE.csv] [--quick] [--kernels-only] [--cooks-only]
//                   [--case Q1:N|Q2:N ...] [--repeat R]
//   bench_structure --solver-study [--max-dofs D] [--direct-limit S] [--out FILE.md]
//
// 1. Kernels: the hex8 Neo-Hooke internal force + tangent on a distorted 16^3 box (kernel only,
//    element data in cache), F-bar and linear elasticity alongside, in elements per second.
// 2. Assembly: StructureField::evaluate (all cells, scatter into the fixed pattern, residual),
//    elements per second; the ratio to the kernel alone is the scatter's share.
// 3. Cook's membrane: u_y(48, 52) for Q1 and Q2 at N = 2 ... 64 (or the --case list) against the
//    deal.II code-gallery series (Pelteret & McBride 2016, doi:10.5281/zenodo.1228964), Newton
//    iterations, setup time, wall time of the 10 load steps and per Newton iteration; --csv
//    writes one row per case (bench/run_cooks_vs_peer.py reads it and runs the FEniCSx peer
//    beside it).
// 4. --solver-study: a hex8 Neo-Hooke cantilever from ~250 to ~1e6 DOFs; assembly and one
//    Newton step's linear solve with CHOLMOD, UMFPACK and CG + incomplete Cholesky. Direct
//    solvers are skipped where the DOFs^2 trend predicts more than --direct-limit seconds.
//
// Kernel and assembly rates use this thread's CPU time (best of 3); Cook's times are wall clock
// (best of 3 for N <= 16 unless --repeat). The machine is noisy: compare rows of one run.
// The BLAS in use (reference or OpenBLAS) and OPENBLAS_NUM_THREADS matter for the supernodal
// CHOLMOD and UMFPACK on the larger meshes.
#include <chrono>
#include <cmath>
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

#include "bench/ClampedBox.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/log/Log.hpp"
#include "core/mesh/generators/Shapes.hpp"
#include "core/mesh/generators/Structured.hpp"
#include "core/util/Allocator.hpp"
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
  int n = 0, dofs = 0, its = 0;
  double uy = 0, t_setup = 1e300, t_solve = 1e300;
  std::string its_per_step;
};

structure::StructureConfig cooks_config(const std::string& element, int n) {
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
  return c;
}

// One Cook's run: t_setup = mesh + field construction (pattern, symbolic set-up), t_solve = the
// 10 load steps; both the minimum over `repeats` fresh runs.
CooksRow cooks(const std::string& element, int n, int repeats) {
  structure::MonitorConfig m;
  m.name = "uy_tip";
  m.component = 1;
  m.point = std::array<double, 3>{48, 52, 0};
  CooksRow row;
  row.element = element;
  row.n = n;
  for (int rep = 0; rep < repeats; ++rep) {
    const double ts = now();
    structure::StructureField f(cooks_config(element, n));
    row.t_setup = std::min(row.t_setup, now() - ts);
    row.dofs = f.dof_map().num_dofs();
    int its = 0;
    std::string per_step;
    const double t0 = now();
    for (int s = 1; s <= 10; ++s) {
      f.prepare_step(0.1 * s, 0.1);
      const auto rep_s = f.solve();
      if (!rep_s.converged)
        std::fprintf(stderr, "cooks %s %d: %s\n", element.c_str(), n, rep_s.failure.c_str());
      its += rep_s.iterations;
      per_step += (s > 1 ? " " : "") + std::to_string(rep_s.iterations);
      f.commit_step();
    }
    row.t_solve = std::min(row.t_solve, now() - t0);
    row.its = its;
    row.its_per_step = per_step;
    row.uy = f.monitor_value(m);
  }
  return row;
}

// The gallery's printed values (their rounding is part of the reference).
// ---- time per Newton step against DOFs (hex8 Neo-Hooke cantilever, 3D) ----

struct SolverStudyOptions {
  double max_dofs = 1.1e6;
  double direct_limit_s = 60.0;  // skip a direct solver whose predicted time exceeds this
};

// A 4 x 1 x 1 box, 4n x n x n hex8 cells, clamped at x = 0, a dead shear traction at x = 4.
structure::StructureConfig cantilever_config(int n) {
  return bench::clamped_box(4, 4 * n, n, 1.0, structure::ScalarFunction(-1e-3));
}

struct SolverTiming {
  bool run = false;
  double first = 0, repeat = 0;  // first call (with analysis), second call (numeric only)
  int its = 0;
  std::string note;
};

// factorize + solve twice: the second call is what a Newton iteration with a fixed pattern costs.
SolverTiming time_solver(const core::LinearSolverParams& lp, const core::SparseMatrix& K,
                         const Eigen::VectorXd& b) {
  SolverTiming t;
  auto solver = core::make_linear_solver(lp);
  Eigen::VectorXd x(b.size());
  try {
    for (int call = 0; call < 2; ++call) {
      const double t0 = now();
      solver->factorize(K);
      solver->solve(b, x);
      (call == 0 ? t.first : t.repeat) = now() - t0;
    }
    t.run = true;
    t.its = solver->stats().last_iterations;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1e", (K.eigen() * x - b).norm() / b.norm());
    t.note = buf;
  } catch (const core::LinearSolverError& e) {
    t.note = e.what();
  }
  return t;
}

void solver_study(const SolverStudyOptions& o, std::ostringstream& md) {
  core::LinearSolverParams lps[3];
  lps[0].kind = core::LinearSolverKind::cholmod;
  lps[1].kind = core::LinearSolverKind::umfpack;
  lps[2].kind = core::LinearSolverKind::cg;
  lps[2].tolerance = 1e-8;
  lps[2].max_iterations = 20000;
  md << "## Time per Newton step against DOFs (hex8 Neo-Hooke cantilever, 3D)\n\n"
     << "Box 4 x 1 x 1, 4n x n x n hex8 cells (2x2x2 Gauss), Neo-Hooke (E = 1, nu = 0.3), "
        "clamped at x = 0, dead traction at x = 4; tangent at the undeformed state. assembly: "
        "StructureField::evaluate (residual + tangent into the fixed pattern). Solver columns: "
        "numeric factorization + solve as in every Newton iteration after the first (the "
        "symbolic analysis is reused), first call with the analysis in parentheses; CG: "
        "core::CgSolver, incomplete Cholesky (Eigen IncompleteCholesky, AMD order) rebuilt per "
        "call, relative residual 1e-8, iterations in brackets. A direct solver is skipped once "
        "its time predicted from the previous size with t ~ DOFs^2 (3D nested-dissection "
        "scaling) exceeds "
     << o.direct_limit_s << " s. Wall clock, one run each.\n\n"
     << "| n | DOFs | equations | nonzeros | assembly [s] | CHOLMOD [s] | UMFPACK [s] | CG + IC "
        "[s] [its] | true rel. residual (CHOLMOD / UMFPACK / CG) |\n"
     << "|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  double last_dofs[3] = {0, 0, 0}, last_time[3] = {0, 0, 0};
  for (int n : {2, 4, 6, 9, 14, 20, 30, 43}) {
    const double est_dofs = 3.0 * (4 * n + 1) * (n + 1) * (n + 1);
    if (est_dofs > o.max_dofs) break;
    structure::StructureField f(cantilever_config(n));
    f.prepare_step(1.0, 1.0);
    Eigen::VectorXd r;
    f.evaluate(r, &f.tangent());  // first touch of the pattern's pages
    double t_asm = 1e300;
    for (int rep = 0; rep < 2; ++rep) {
      const double t0 = now();
      f.evaluate(r, &f.tangent());
      t_asm = std::min(t_asm, now() - t0);
    }
    const Eigen::VectorXd b = -r;
    const int dofs = f.dof_map().num_dofs();
    std::string cells[3], res[3];
    for (int k = 0; k < 3; ++k) {
      char buf[160];
      const bool direct = k < 2;
      const double predicted =
          last_dofs[k] > 0 ? last_time[k] * std::pow(dofs / last_dofs[k], 2.0) : 0.0;
      if (direct && predicted > o.direct_limit_s) {
        std::snprintf(buf, sizeof buf, "skipped (predicted %.0f)", predicted);
        cells[k] = buf;
        res[k] = "-";
        continue;
      }
      const SolverTiming t = time_solver(lps[k], f.tangent(), b);
      if (!t.run) {
        cells[k] = "failed";
        res[k] = t.note;
        continue;
      }
      if (direct)
        std::snprintf(buf, sizeof buf, "%.3g (%.3g)", t.repeat, t.first);
      else
        std::snprintf(buf, sizeof buf, "%.3g (%.3g) [%d]", t.repeat, t.first, t.its);
      cells[k] = buf;
      res[k] = t.note;
      last_dofs[k] = dofs;
      last_time[k] = t.repeat;
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "| %d | %d | %d | %lld | %.3g | %s | %s | %s | %s / %s / %s |\n", n, dofs,
                  f.num_equations(), static_cast<long long>(f.tangent().nonzeros()), t_asm,
                  cells[0].c_str(), cells[1].c_str(), cells[2].c_str(), res[0].c_str(),
                  res[1].c_str(), res[2].c_str());
    md << line;
    std::printf("%s", line);
    std::fflush(stdout);
  }
  md << "\n";
}

// Empty for meshes the gallery does not list.
const char* gallery(const std::string& e, int n) {
  const int idx = n == 2    ? 0
                  : n == 4  ? 1
                  : n == 8  ? 2
                  : n == 16 ? 3
                  : n == 32 ? 4
                  : n == 64 ? 5
                            : -1;
  if (idx < 0) return "";
  static const char* q1[] = {"8.638", "12.07", "13.86", "14.49", "14.67", "14.72"};
  static const char* q2[] = {"14.30", "14.65", "14.71", "14.73", "14.74", "14.74"};
  return e == "Q1" ? q1[idx] : q2[idx];
}

}  // namespace

int main(int argc, char** argv) {
  core::keep_freed_memory_mapped();
  std::string out, csv;
  bool quick = false, kernels = true, cook = true, solvers = false;
  int repeat = 0;  // 0: 3 for N <= 16, else 1
  std::vector<std::pair<std::string, int>> cases;
  SolverStudyOptions study;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_structure: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--out") {
      out = next();
    } else if (a == "--csv") {
      csv = next();
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--kernels-only") {
      cook = false;
    } else if (a == "--cooks-only") {
      kernels = false;
    } else if (a == "--repeat") {
      repeat = std::atoi(next().c_str());
    } else if (a == "--case") {
      const std::string v = next();
      const auto colon = v.find(':');
      if (colon == std::string::npos ||
          (v.substr(0, colon) != "Q1" && v.substr(0, colon) != "Q2")) {
        std::fprintf(stderr, "bench_structure: --case wants Q1:N or Q2:N, got '%s'\n", v.c_str());
        return 2;
      }
      cases.emplace_back(v.substr(0, colon), std::atoi(v.c_str() + colon + 1));
      kernels = false;
    } else if (a == "--solver-study") {
      solvers = true;
      kernels = cook = false;
    } else if (a == "--max-dofs") {
      study.max_dofs = std::atof(next().c_str());
    } else if (a == "--direct-limit") {
      study.direct_limit_s = std::atof(next().c_str());
    } else {
      std::fprintf(stderr,
                   "usage: bench_structure [--out FILE.md] [--csv FILE.csv] [--quick] "
                   "[--kernels-only] [--cooks-only] [--case Q1:N|Q2:N ...] [--repeat N] "
                   "[--solver-study [--max-dofs D] [--direct-limit S]]\n");
      return 2;
    }
  }
  core::configure_logging(core::ConsoleLevel::quiet);
  std::ostringstream md;
  const char* blas = std::getenv("OPENBLAS_CORETYPE");
  const char* blas_threads = std::getenv("OPENBLAS_NUM_THREADS");
  md << "# Structure benchmark (bench/bench_structure.cpp)\n\nShared 2-core machine; BLAS as "
        "installed (OpenBLAS through Debian's alternatives when present), OPENBLAS_CORETYPE="
     << (blas ? blas : "(unset)")
     << ", OPENBLAS_NUM_THREADS=" << (blas_threads ? blas_threads : "(unset)")
     << ". Kernel/assembly rates: thread CPU time, best of 3; Cook's and solver study: wall "
        "clock.\n\n";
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
    if (cases.empty())
      for (const char* e : {"Q1", "Q2"})
        for (int n : {2, 4, 8, 16, 32, 64})
          if (!quick || n <= 16) cases.emplace_back(e, n);
    md << "## Cook's membrane (Neo-Hooke, plane strain, 10 load steps)\n\n"
       << "u_y at (48, 52) mm against the deal.II code gallery (Pelteret & McBride 2016); Newton "
          "to ||R|| < 1e-10 N; t_setup: mesh + field (DOFs, pattern, solver objects); t_solve: "
          "the 10 load steps.\n\n"
       << "| element | N | DOFs | u_y [mm] | gallery [mm] | diff [mm] | rel. err vs 14.74 | Newton "
          "its | t_setup [s] | t_solve [s] | t/it [ms] |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    std::ofstream csv_out;
    if (!csv.empty()) {
      csv_out.open(csv);
      csv_out << "element,N,dofs,newton_its,its_per_step,uy_mm,rel_err_vs_14.74,t_setup_s,"
                 "t_solve_s\n";
    }
    for (const auto& [e, n] : cases) {
      const CooksRow r = cooks(e, n, repeat > 0 ? repeat : (n <= 16 ? 3 : 1));
      char buf[256];
      const char* g = gallery(e, n);
      char diff[32] = "";
      if (*g) std::snprintf(diff, sizeof diff, "%+.4f", r.uy - std::atof(g));
      std::snprintf(buf, sizeof buf,
                    "| %s | %d | %d | %.5f | %s | %s | %+.3e | %d | %.4f | %.4f | %.2f |\n",
                    e.c_str(), n, r.dofs, r.uy, g, diff, (r.uy - 14.74) / 14.74, r.its, r.t_setup,
                    r.t_solve, 1e3 * r.t_solve / r.its);
      md << buf;
      std::printf("%s", buf);
      std::fflush(stdout);
      if (csv_out) {
        char line[256];
        std::snprintf(line, sizeof line, "%s,%d,%d,%d,%s,%.9f,%.6e,%.6f,%.6f\n", e.c_str(), n,
                      r.dofs, r.its, r.its_per_step.c_str(), r.uy, (r.uy - 14.74) / 14.74,
                      r.t_setup, r.t_solve);
        csv_out << line;
      }
    }
  }
  if (solvers) solver_study(study, md);
  if (!out.empty()) std::ofstream(out) << md.str();
  return 0;
}
