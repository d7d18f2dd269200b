// Linear solver benchmark: factorize + solve times of every solver behind LinearSolver on Q1
// finite-element Laplace and linear-elasticity matrices of the unit square / cube (uniform
// grid, Dirichlet boundary eliminated) at several sizes. The matrices are generated here (their
// own pattern and one element matrix scattered into it), independent of the mesh code.
//
// Output: a Markdown table (time per solver, ratio to the fastest solver of the row and to the
// baseline solver, UMFPACK) on stdout and in --out FILE, and one CSV row per run in --csv FILE
// (for bench/run_blas_comparison.sh). The BLAS that was actually loaded is found from the
// process's loaded objects and reported with OpenBLAS's core type and thread count.
// --from-csv FILE renders the Markdown of earlier CSV output (concatenated pieces) instead of
// running anything.
//
// Times are wall clock of the first factorize (analysis + numeric) plus one solve, with a
// fresh solver; runs shorter than --repeat-below seconds (default 1) are repeated up to three
// times and the shortest is kept, since load from other processes only ever adds time.
// Compare ratios within a run, never absolute figures across machines. A solver whose time,
// extrapolated with n^2 from the previous size of the same problem, would exceed --max-seconds
// (default 60) is skipped for the larger sizes.
//
// Usage: bench_linear_solvers [--out FILE] [--csv FILE] [--label TEXT] [--quick]
//                             [--max-seconds S] [--repeat-below S] [--solvers a,b,...]
//                             [--problems a,b,...] [--from-csv FILE]
#include <dlfcn.h>
#include <link.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/la/EigenSolvers.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/la/SparseMatrix.hpp"

namespace {

using fsci::core::LinearSolver;
using fsci::core::LinearSolverParams;
using fsci::core::SparseMatrix;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// ---- matrices ---------------------------------------------------------------------------------

struct Problem {
  std::string name;  // lap2d, elas2d, lap3d, elas3d
  int dim;
  int components;          // 1: Laplace, dim: elasticity
  std::vector<int> cells;  // cells per direction, one entry per size
};

// Q1 element matrix on the unit cell, 2 Gauss points per direction: the Laplacian
// (components = 1) or isotropic linear elasticity with E = 1, nu = 0.3 (components = dim;
// plane strain in 2D). Local DOF a * components + i for vertex a (bit d of a = offset along d).
RowMatrix q1_element(int dim, int components) {
  const int nv = 1 << dim;
  const int nd = nv * components;
  const double nu = 0.3, lambda = nu / ((1 + nu) * (1 - 2 * nu)), mu = 1 / (2 * (1 + nu));
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  RowMatrix K = RowMatrix::Zero(nd, nd);
  Eigen::MatrixXd G(dim, nv);  // gradients of the vertex functions at a Gauss point
  for (int q = 0; q < nv; ++q) {
    double xi[3];
    for (int d = 0; d < dim; ++d) xi[d] = g[(q >> d) & 1];
    const double w = std::pow(0.5, dim);
    for (int a = 0; a < nv; ++a)
      for (int d = 0; d < dim; ++d) {
        double v = 1;
        for (int e = 0; e < dim; ++e) {
          const bool hi = (a >> e) & 1;
          v *= e == d ? (hi ? 1.0 : -1.0) : (hi ? xi[e] : 1.0 - xi[e]);
        }
        G(d, a) = v;
      }
    for (int a = 0; a < nv; ++a)
      for (int b = 0; b < nv; ++b) {
        const double dot = G.col(a).dot(G.col(b));
        if (components == 1) {
          K(a, b) += w * dot;
          continue;
        }
        for (int i = 0; i < dim; ++i)
          for (int j = 0; j < dim; ++j)
            K(a * components + i, b * components + j) +=
                w * (lambda * G(i, a) * G(j, b) + mu * G(j, a) * G(i, b) + (i == j ? mu * dot : 0));
      }
  }
  return K;
}

// The Dirichlet-constrained Q1 matrix on m^dim cells: unknowns at the (m-1)^dim interior nodes,
// DOF = node * components + component. The pattern is built from the node neighbourhoods
// (sorted by construction), the values by scattering the element matrix.
void assemble(const Problem& p, int m, SparseMatrix& A) {
  const int dim = p.dim, nc = p.components;
  const int mi = m - 1;  // interior nodes per direction
  const int nodes = dim == 2 ? mi * mi : mi * mi * mi;
  const int n = nodes * nc;
  auto node_id = [&](int i, int j, int k) {  // grid node -> interior node or -1
    if (i < 1 || i > mi || j < 1 || j > mi || (dim == 3 && (k < 1 || k > mi))) return -1;
    return (i - 1) + mi * ((j - 1) + (dim == 3 ? mi * (k - 1) : 0));
  };

  std::vector<std::vector<int>> columns(n);
  const int kr = dim == 3 ? 1 : 0;
  for (int k = (dim == 3 ? 1 : 0); k <= (dim == 3 ? mi : 0); ++k)
    for (int j = 1; j <= mi; ++j)
      for (int i = 1; i <= mi; ++i) {
        const int q = node_id(i, j, k);
        std::vector<int> rows;
        for (int dk = -kr; dk <= kr; ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
              const int r = node_id(i + di, j + dj, k + dk);
              if (r < 0) continue;
              for (int c = 0; c < nc; ++c) rows.push_back(r * nc + c);
            }
        for (int c = 0; c < nc; ++c) columns[q * nc + c] = rows;
      }
  A.set_pattern(n, columns);
  A.set_symmetric(true);

  const RowMatrix Ke = q1_element(dim, nc);
  const int nv = 1 << dim;
  std::vector<int> idx(nv * nc);
  for (int k = 0; k < (dim == 3 ? m : 1); ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        for (int a = 0; a < nv; ++a) {
          const int v = node_id(i + (a & 1), j + ((a >> 1) & 1), dim == 3 ? k + ((a >> 2) & 1) : 0);
          for (int c = 0; c < nc; ++c) idx[a * nc + c] = v < 0 ? -1 : v * nc + c;
        }
        A.add(idx, Ke.data());
      }
}

// ---- solvers --------------------------------------------------------------------------------

const std::vector<std::string> kAllSolvers = {"umfpack",   "cholmod", "klu",          "sparse-lu",
                                              "cg-jacobi", "cg-ic",   "bicgstab-ilut"};
const char* kBaseline = "umfpack";

std::unique_ptr<LinearSolver> make_solver(const std::string& name, double tol) {
  LinearSolverParams p;
  p.tolerance = tol;
  p.max_iterations = 20000;
  using fsci::core::CgPreconditioner;
  using fsci::core::LinearSolverKind;
  if (name == "cg-jacobi")
    return std::make_unique<fsci::core::CgSolver>(p, CgPreconditioner::diagonal);
  if (name == "cg-ic")
    return std::make_unique<fsci::core::CgSolver>(p, CgPreconditioner::incomplete_cholesky);
  if (name == "bicgstab-ilut")
    p.kind = LinearSolverKind::bicgstab;
  else if (!fsci::core::linear_solver_kind_from_name(name, p.kind))
    return nullptr;
  return fsci::core::make_linear_solver(p);
}

// ---- which BLAS is loaded -------------------------------------------------------------------

std::string loaded_blas() {
  std::string found;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        const std::string path = info->dlpi_name ? info->dlpi_name : "";
        const auto slash = path.rfind('/');
        const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
        if (base.rfind("libblas.so", 0) == 0 || base.rfind("libopenblas", 0) == 0) {
          auto& out = *static_cast<std::string*>(data);
          if (!out.empty()) out += ", ";
          // Resolve Debian's alternatives symlinks to the library that is really mapped.
          char* real = realpath(path.c_str(), nullptr);
          out += real ? real : path;
          std::free(real);
        }
        return 0;
      },
      &found);
  return found.empty() ? "none found" : found;
}

std::string openblas_info() {
  using StrFn = char* (*)();
  using IntFn = int (*)();
  auto config = reinterpret_cast<StrFn>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
  auto core = reinterpret_cast<StrFn>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  auto threads = reinterpret_cast<IntFn>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  if (!config) return "not loaded";
  std::ostringstream s;
  s << config() << "; core " << (core ? core() : "?") << "; threads " << (threads ? threads() : -1);
  return s.str();
}

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

// ---- the run ------------------------------------------------------------------------------

struct Result {
  double t_factorize = 0, t_solve = 0, residual = 0;
  int iterations = 0;
  std::string status = "ok";  // ok, skipped, failed: ...
  double total() const { return t_factorize + t_solve; }
};

struct Row {
  std::string problem;
  int dofs;
  long long nnz;
  std::map<std::string, Result> results;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string markdown(const std::vector<Row>& rows, const std::vector<std::string>& solvers,
                     const std::string& label, double tol, double repeat_below) {
  std::ostringstream o;
  o << "# Linear solver benchmark" << (label.empty() ? "" : " — " + label) << "\n\n";
  o << "- BLAS loaded: `" << loaded_blas() << "`\n";
  o << "- OpenBLAS: " << openblas_info() << "\n";
  o << "- OPENBLAS_CORETYPE=" << env_or("OPENBLAS_CORETYPE", "(unset)")
    << ", OPENBLAS_NUM_THREADS=" << env_or("OPENBLAS_NUM_THREADS", "(unset)") << "\n";
  o << "- Matrices: Q1 finite elements on a uniform grid of the unit square/cube, Dirichlet "
       "boundary eliminated; lap = Laplace, elas = linear elasticity (E = 1, nu = 0.3).\n";
  o << "- Time: first factorize (analysis + numeric) + one solve with a fresh solver, wall "
       "clock in seconds; best of 3 runs when a run takes less than "
    << repeat_below << " s, else one run. Iterative: relative residual " << fmt("%.0e", tol)
    << ", zero initial guess.\n";
  o << "- (xR) = ratio to the fastest solver of the row; the second table divides by the "
       "baseline `"
    << kBaseline << "` of the same run.\n\n";

  auto header = [&](const char* first) {
    o << "| problem | DOFs | nnz |";
    for (const auto& s : solvers) o << " " << s << " |";
    o << " " << first << " |\n|---|---:|---:|";
    for (size_t i = 0; i < solvers.size(); ++i) o << "---:|";
    o << "---|\n";
  };
  header("fastest");
  for (const auto& r : rows) {
    double best = 1e300;
    std::string best_name = "-";
    for (const auto& s : solvers) {
      const auto& x = r.results.at(s);
      if (x.status == "ok" && x.total() < best) {
        best = x.total();
        best_name = s;
      }
    }
    o << "| " << r.problem << " | " << r.dofs << " | " << r.nnz << " |";
    for (const auto& s : solvers) {
      const auto& x = r.results.at(s);
      if (x.status == "ok")
        o << " " << fmt("%.3g", x.total()) << " (x" << fmt("%.1f", x.total() / best) << ") |";
      else
        o << " " << (x.status == "skipped" ? "skipped" : "failed") << " |";
    }
    o << " " << best_name << " |\n";
  }
  o << "\nRatio to `" << kBaseline << "` (below 1: faster than the baseline)\n\n";
  header("iterations (cg-jacobi / cg-ic / bicgstab-ilut)");
  for (const auto& r : rows) {
    const auto& base = r.results.at(kBaseline);
    o << "| " << r.problem << " | " << r.dofs << " | " << r.nnz << " |";
    for (const auto& s : solvers) {
      const auto& x = r.results.at(s);
      if (x.status == "ok" && base.status == "ok")
        o << " " << fmt("%.2f", x.total() / base.total()) << " |";
      else
        o << " - |";
    }
    std::string its;
    for (const char* s : {"cg-jacobi", "cg-ic", "bicgstab-ilut"}) {
      auto it = r.results.find(s);
      if (!its.empty()) its += " / ";
      its += it != r.results.end() && it->second.status == "ok"
                 ? std::to_string(it->second.iterations)
                 : "-";
    }
    o << " " << its << " |\n";
  }
  bool any_failed = false;
  for (const auto& r : rows)
    for (const auto& [s, x] : r.results)
      if (x.status.rfind("failed", 0) == 0) {
        if (!any_failed) o << "\nFailures:\n\n";
        any_failed = true;
        o << "- " << r.problem << " n=" << r.dofs << " " << s << ": " << x.status << "\n";
      }
  return o.str();
}

// One timed factorize + solve with a fresh solver; the answer is checked, a wrong one fast is
// no result (direct solvers must reach round-off, iterative ones their tolerance).
Result run_one(const std::string& name, const SparseMatrix& A, const Eigen::VectorXd& b, double tol,
               Eigen::VectorXd& x) {
  Result res;
  auto solver = make_solver(name, tol);
  try {
    const auto t0 = std::chrono::steady_clock::now();
    solver->factorize(A);
    const auto t1 = std::chrono::steady_clock::now();
    solver->solve(b, x);
    const auto t2 = std::chrono::steady_clock::now();
    res.t_factorize = std::chrono::duration<double>(t1 - t0).count();
    res.t_solve = std::chrono::duration<double>(t2 - t1).count();
    res.iterations = solver->stats().last_iterations;
    res.residual = (b - A.eigen() * x).norm() / b.norm();
    const bool iterative = name.rfind("cg", 0) == 0 || name.rfind("bicgstab", 0) == 0;
    if (res.residual > (iterative ? 1.01 * tol : 1e-8))
      res.status = "failed: residual " + fmt("%.2e", res.residual);
  } catch (const std::exception& e) {
    res.status = std::string("failed: ") + e.what();
  }
  return res;
}

// Rows and solver order (as first seen) from CSV files written by --csv; header lines skipped.
bool read_csv(const std::string& path, std::vector<Row>& rows, std::vector<std::string>& solvers) {
  std::ifstream f(path);
  if (!f) return false;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line.rfind("problem,", 0) == 0) continue;
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) c.push_back(item);
    if (c.size() != 10) {
      std::cerr << "bench_linear_solvers: " << path << ": bad line '" << line << "'\n";
      return false;
    }
    const int dofs = std::stoi(c[1]);
    auto it = std::find_if(rows.begin(), rows.end(),
                           [&](const Row& r) { return r.problem == c[0] && r.dofs == dofs; });
    if (it == rows.end()) {
      rows.push_back(Row{c[0], dofs, std::stoll(c[2]), {}});
      it = rows.end() - 1;
    }
    Result r;
    r.t_factorize = std::stod(c[4]);
    r.t_solve = std::stod(c[5]);
    r.residual = std::stod(c[7]);
    r.iterations = std::stoi(c[8]);
    r.status = c[9];
    it->results[c[3]] = r;
    if (std::find(solvers.begin(), solvers.end(), c[3]) == solvers.end()) solvers.push_back(c[3]);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_path, csv_path, label, from_csv;
  bool quick = false;
  double max_seconds = 60, repeat_below = 1.0;
  std::vector<std::string> solvers = kAllSolvers;
  std::vector<std::string> problem_names = {"lap2d", "elas2d", "lap3d", "elas3d"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "bench_linear_solvers: " << a << " needs a value\n";
        std::exit(1);
      }
      return argv[++i];
    };
    if (a == "--out")
      out_path = value();
    else if (a == "--csv")
      csv_path = value();
    else if (a == "--label")
      label = value();
    else if (a == "--quick")
      quick = true;
    else if (a == "--max-seconds")
      max_seconds = std::stod(value());
    else if (a == "--repeat-below")
      repeat_below = std::stod(value());
    else if (a == "--solvers")
      solvers = split(value());
    else if (a == "--problems")
      problem_names = split(value());
    else if (a == "--from-csv")
      from_csv = value();
    else {
      std::cerr << "usage: bench_linear_solvers [--out FILE] [--csv FILE] [--label TEXT] [--quick]"
                   " [--max-seconds S] [--repeat-below S] [--solvers a,b]"
                   " [--problems lap2d,elas2d,lap3d,elas3d] [--from-csv FILE]\n";
      return 1;
    }
  }
  const double tol = 1e-8;
  std::vector<Row> rows;

  if (!from_csv.empty()) {
    solvers.clear();
    if (!read_csv(from_csv, rows, solvers)) {
      std::cerr << "bench_linear_solvers: cannot read " << from_csv << "\n";
      return 1;
    }
    if (std::find(solvers.begin(), solvers.end(), kBaseline) == solvers.end()) {
      std::cerr << "bench_linear_solvers: " << from_csv << " has no " << kBaseline << " rows\n";
      return 1;
    }
  } else {
    for (const auto& s : solvers)
      if (!make_solver(s, tol)) {
        std::cerr << "bench_linear_solvers: unknown solver '" << s << "'\n";
        return 1;
      }
    if (std::find(solvers.begin(), solvers.end(), kBaseline) == solvers.end())
      solvers.insert(solvers.begin(), kBaseline);

    // Cells per direction: up to ~1e5 DOFs in 2D and ~3e4 in 3D.
    const std::vector<Problem> all = {
        {"lap2d", 2, 1, quick ? std::vector<int>{51} : std::vector<int>{101, 201, 317}},
        {"elas2d", 2, 2, quick ? std::vector<int>{36} : std::vector<int>{72, 159, 225}},
        {"lap3d", 3, 1, quick ? std::vector<int>{13} : std::vector<int>{21, 26, 31}},
        {"elas3d", 3, 3, quick ? std::vector<int>{9} : std::vector<int>{13, 17, 22}},
    };
    for (const auto& pname : problem_names)
      if (std::none_of(all.begin(), all.end(), [&](const Problem& p) { return p.name == pname; })) {
        std::cerr << "bench_linear_solvers: unknown problem '" << pname << "'\n";
        return 1;
      }

    // Warm-up: the first calls pay for lazy binding, BLAS thread start and first-touch page
    // faults, which would land on whichever solver happens to be timed first.
    {
      SparseMatrix W;
      assemble(all[3], 6, W);
      Eigen::VectorXd b = Eigen::VectorXd::Ones(W.rows()), x;
      for (const auto& s : solvers) run_one(s, W, b, tol, x);
    }

    for (const auto& pname : problem_names) {
      const Problem& prob =
          *std::find_if(all.begin(), all.end(), [&](const Problem& p) { return p.name == pname; });
      std::map<std::string, std::pair<double, int>> last;  // solver -> (time, dofs), last size
      for (int m : prob.cells) {
        SparseMatrix A;
        assemble(prob, m, A);
        Row row{prob.name, A.rows(), static_cast<long long>(A.nonzeros()), {}};
        std::mt19937 gen(42);
        std::uniform_real_distribution<double> u(-1, 1);
        Eigen::VectorXd b(A.rows()), x;
        for (int i = 0; i < A.rows(); ++i) b[i] = u(gen);
        for (const auto& s : solvers) {
          Result res;
          auto prev = last.find(s);
          const double f =
              prev == last.end() ? 0.0 : static_cast<double>(A.rows()) / prev->second.second;
          if (prev != last.end() && prev->second.first * f * f > max_seconds) {
            res.status = "skipped";
          } else {
            res = run_one(s, A, b, tol, x);
            for (int rep = 1; rep < 3 && res.status == "ok" && res.total() < repeat_below; ++rep) {
              const Result again = run_one(s, A, b, tol, x);
              if (again.status == "ok" && again.total() < res.total()) res = again;
            }
            last[s] = {res.total(), A.rows()};
          }
          std::fprintf(stderr, "%-7s n=%7d nnz=%9lld %-14s %9.4f s  res %.1e  it %d  %s\n",
                       row.problem.c_str(), row.dofs, row.nnz, s.c_str(), res.total(), res.residual,
                       res.iterations, res.status.c_str());
          row.results[s] = res;
        }
        rows.push_back(std::move(row));
      }
    }
  }

  // Rows missing a solver (CSV pieces with different solver sets) show it as not run.
  for (auto& r : rows)
    for (const auto& s : solvers)
      if (!r.results.count(s)) r.results[s].status = "skipped";

  const std::string md = markdown(rows, solvers, label, tol, repeat_below);
  std::cout << md;
  if (!out_path.empty()) {
    std::ofstream f(out_path);
    if (!f) {
      std::cerr << "bench_linear_solvers: cannot write " << out_path << "\n";
      return 1;
    }
    f << md;
  }
  if (!csv_path.empty()) {
    std::ofstream f(csv_path);
    if (!f) {
      std::cerr << "bench_linear_solvers: cannot write " << csv_path << "\n";
      return 1;
    }
    f << "problem,dofs,nnz,solver,t_factorize,t_solve,t_total,residual,iterations,status\n";
    for (const auto& r : rows)
      for (const auto& s : solvers) {
        const auto& x = r.results.at(s);
        std::string st = x.status;
        std::replace(st.begin(), st.end(), ',', ';');
        f << r.problem << "," << r.dofs << "," << r.nnz << "," << s << "," << x.t_factorize << ","
          << x.t_solve << "," << x.total() << "," << x.residual << "," << x.iterations << "," << st
          << "\n";
      }
  }
  return 0;
}
