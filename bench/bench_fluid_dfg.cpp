// DFG benchmark 2D-1 (configs/dfg-2d-1.yaml: steady flow around a cylinder at Re = 20): speed
// against accuracy of the fluid field on the built-in body-fitted dfg-channel meshes.
//
// Table 1, speed vs accuracy: p = 2 (Taylor-Hood Q2/Q1, stabilized Q2/Q2; quadratic cells with
// their mid-edge nodes on the circle) and p = 1 (stabilized Q1/Q1, straight-sided) on families
// of meshes Q x MR (Q cells per quarter of the cylinder, MR radial cells; level 0 is 10 x 6):
// DOFs, Newton iterations, c_D, c_L and their relative errors against the reference, at the
// benchmark's Newton tolerance and fully converged, and the wall times of the setup (config,
// mesh, DOF map, pattern, tabulations, solver objects) and of the solve (Stokes initial guess,
// Newton with assembly, LU and solves, reaction forces and point probes at the commit).
// Table 2, time per Newton step (assembly; factorization or ILUT build + solve) against DOFs for
// UMFPACK, KLU, and GMRES and BiCGSTAB with ILUT (Taylor-Hood Q2/Q1).
// --umfpack-study adds a table of UMFPACK control settings on one Jacobian (level 0, or the
// mesh of --umfpack-case).
//
// Reference (John & Matthies 2001 high-accuracy values, as in tests/fluid/verification/
// test_dfg.cpp): c_D = 5.57953523384, c_L = 0.010618948146.
//
// Times are wall clock; every case is run --repeat times (default 3, a fresh field each time,
// so each run pays for its own symbolic analysis) and the minimum is kept: load from other
// processes only ever adds time. Compare ratios within one run, not absolute figures.
//
// Usage: bench_fluid_dfg [--out FILE.md] [--csv FILE.csv] [--repeat N] [--quick]
//                        [--no-solver-study] [--no-converged] [--umfpack-study]
//                        [--umfpack-case SPEC]
//                        [--case SPEC]... [--set KEY=VALUE]...
//   --case TECH:ELEMENT:Q:MR[:TOL[:GRADING[:COARSENING]]] replaces the built-in list (TECH: th |
//   stab; ELEMENT: quad4 | quad9; Q, MR: cells per quarter of the cylinder and radial cells, or
//   Q = L<level> with MR ignored; TOL: Newton residual tolerance, default 1e-6; GRADING: radial
//   grading of the O-grid, default 3; COARSENING: downstream coarsening, default 20).
//   --set adds a config override (dotted path, as for `fsci run --set`) to every case.
//   The CSV has one row per case (bench/run_dfg_vs_peer.py reads it).
#include <dlfcn.h>
#include <link.h>
#include <sys/resource.h>
#include <umfpack.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/config/Config.hpp"
#include "core/field/FieldContext.hpp"
#include "core/log/Log.hpp"
#include "core/util/Allocator.hpp"
#include "fluid/FluidConfig.hpp"
#include "fluid/FluidField.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kCd = 5.57953523384, kCl = 0.010618948146;
constexpr double kConvergedTolerance = 1e-10;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string fmtd(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Case {
  std::string tech = "th";  // th: Taylor-Hood Q2/Q1; stab: stabilized equal order
  std::string element = "quad9";
  int level = -1;  // >= 0: generator level; otherwise q and mr
  int q = 0, mr = 0;
  double tol = 1e-6;         // Newton residual tolerance (absolute, l2)
  double grading = 3.0;      // radial grading of the O-grid (the generator's default)
  double coarsening = 20.0;  // downstream coarsening (generator default 5)
  std::string solver = "umfpack";
  std::vector<std::string> extra;  // further config overrides (--set)

  std::string mesh_label() const {
    std::string s = level >= 0 ? "level " + std::to_string(level)
                               : std::to_string(q) + " x " + std::to_string(mr);
    if (grading != 3.0 || coarsening != 20.0) {
      char b[64];
      std::snprintf(b, sizeof b, " (g %g; c %g)", grading, coarsening);
      s += b;
    }
    return s;
  }
  std::string method() const {
    if (tech == "th") return "Q2/Q1 Taylor-Hood";
    return element == "quad9" ? "Q2/Q2 stabilized" : "Q1/Q1 stabilized";
  }
};

struct Result {
  Case c;
  int dofs = 0, iterations = 0;
  double cd = 0, cl = 0;
  double cd_conv = std::numeric_limits<double>::quiet_NaN(), cl_conv = cd_conv;
  double t_setup = std::numeric_limits<double>::infinity();
  double t_solve = std::numeric_limits<double>::infinity();
  bool ok = false;
  std::string failure;
  double err_cd() const { return std::abs(cd - kCd) / kCd; }
  double err_cl() const { return std::abs(cl - kCl) / kCl; }
};

std::vector<std::string> overrides_for(const Case& c) {
  std::vector<std::string> ov;
  ov.push_back("fields.fluid.mesh.element=" + c.element);
  if (c.level >= 0) {
    ov.push_back("fields.fluid.mesh.level=" + std::to_string(c.level));
  } else {
    ov.push_back("fields.fluid.mesh.level=0");
    ov.push_back("fields.fluid.mesh.cells_per_quarter=" + std::to_string(c.q));
    ov.push_back("fields.fluid.mesh.radial_cells=" + std::to_string(c.mr));
  }
  ov.push_back("fields.fluid.mesh.radial_grading=" + fmtd("%.17g", c.grading));
  ov.push_back("fields.fluid.mesh.outflow_coarsening=" + fmtd("%.17g", c.coarsening));
  ov.push_back(std::string("fields.fluid.element.technology=") +
               (c.tech == "th" ? "taylor-hood" : "stabilized"));
  ov.push_back("solver.newton.residual_tolerance=" + fmtd("%.3g", c.tol));
  ov.push_back("solver.newton.relative_tolerance=0");
  ov.push_back("solver.linear.type=" + c.solver);
  ov.insert(ov.end(), c.extra.begin(), c.extra.end());
  return ov;
}

fsci::fluid::FluidConfig load_config(const Case& c) {
  const std::string path = std::string(FSCI_SOURCE_DIR) + "/configs/dfg-2d-1.yaml";
  fsci::core::Config cfg = fsci::core::Config::load(path, overrides_for(c));
  const fsci::core::ConfigNode root = cfg.root();
  fsci::core::FieldContext ctx;
  ctx.dimension = root.get_int("dimension");
  ctx.solver = root.optional_child("solver");
  return fsci::fluid::parse_fluid_config(root.child("fields").child("fluid"), ctx);
}

// One fresh field: setup and solve, timed.
Result run_once(const Case& c) {
  Result r;
  r.c = c;
  auto t0 = Clock::now();
  fsci::fluid::FluidField f(load_config(c));
  r.t_setup = seconds_since(t0);
  r.dofs = f.num_dofs();
  fsci::core::InterfaceData in, out;
  t0 = Clock::now();
  f.prepare_step(1.0, 1.0);
  const auto rep = f.solve_step(in, out);
  if (rep.converged) f.commit_step();
  r.t_solve = seconds_since(t0);
  r.ok = rep.converged;
  r.failure = rep.failure;
  r.iterations = rep.iterations;
  if (std::getenv("BENCH_FLUID_DFG_VERBOSE")) {
    std::printf("  |r|:");
    for (double v : f.last_newton().residual_norms) std::printf(" %.2e", v);
    std::printf("\n");
  }
  if (r.ok) {
    std::map<std::string, double> row;
    f.monitor(row);
    r.cd = row["c_d"];
    r.cl = row["c_l"];
  }
  return r;
}

Result run_case(const Case& c, int repeat, bool converged) {
  Result best;
  for (int k = 0; k < repeat; ++k) {
    Result r = run_once(c);
    if (!r.ok) return r;
    if (k == 0) {
      best = r;
    } else {
      best.t_setup = std::min(best.t_setup, r.t_setup);
      best.t_solve = std::min(best.t_solve, r.t_solve);
    }
  }
  if (converged) {
    Case cc = c;
    cc.tol = kConvergedTolerance;
    const Result r = run_once(cc);
    if (r.ok) best.cd_conv = r.cd, best.cl_conv = r.cl;
  }
  return best;
}

// Time of one Newton step with a given linear solver: evaluation of residual and Jacobian,
// then factorize + solve; minimum over `steps` steps of Newton from the Dirichlet-lifted zero
// state (so the first step is the Stokes problem, later ones Oseen-like).
struct StepTiming {
  int dofs = 0;
  double t_assemble = 0, t_linear = 0;
  int krylov_iterations = 0;
  bool ok = false;
  std::string failure;
};

StepTiming time_newton_steps(const Case& c, int steps) {
  StepTiming st;
  fsci::fluid::FluidField f(load_config(c));
  st.dofs = f.num_dofs();
  f.prepare_step(1.0, 1.0);
  auto solver = fsci::core::make_linear_solver(f.config().linear);
  Eigen::VectorXd r, dx;
  auto& J = f.jacobian();
  double ta = std::numeric_limits<double>::infinity(), tl = ta;
  try {
    for (int k = 0; k < steps; ++k) {
      auto t0 = Clock::now();
      f.evaluate(r, &J);
      ta = std::min(ta, seconds_since(t0));
      t0 = Clock::now();
      solver->factorize(J);
      dx.resize(r.size());
      solver->solve(r, dx);
      tl = std::min(tl, seconds_since(t0));
      st.krylov_iterations = std::max(st.krylov_iterations, solver->stats().last_iterations);
      Eigen::VectorXd x = f.state();
      const auto& dofs = f.dofs();
      for (int d = 0; d < dofs.num_dofs(); ++d)
        if (dofs.equation(d) >= 0) x[d] -= dx[dofs.equation(d)];
      f.set_state(x);
    }
    st.ok = true;
  } catch (const fsci::core::LinearSolverError& e) {
    st.failure = e.what();
  }
  st.t_assemble = ta;
  st.t_linear = tl;
  return st;
}

// UMFPACK control variants on the Jacobian at the converged solution of one case: symbolic
// time, first and repeated numeric factorization, one solve, flops, factor size, page faults.
struct UmfVariant {
  std::string name;
  double strategy, ordering, irstep;
  double scale = UMFPACK_SCALE_SUM;
};

std::string umfpack_study(const Case& c) {
  fsci::fluid::FluidField f(load_config(c));
  fsci::core::InterfaceData in, out;
  f.prepare_step(1.0, 1.0);
  f.solve_step(in, out);
  Eigen::VectorXd r;
  f.evaluate(r, &f.jacobian());
  r.setOnes();  // the residual is ~0 at the solution: solve for a generic right-hand side
  const auto& A = f.jacobian().eigen();
  const SuiteSparse_long n = A.rows();
  std::vector<SuiteSparse_long> Ap(A.outerIndexPtr(), A.outerIndexPtr() + n + 1),
      Ai(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  std::vector<double> Ax(A.valuePtr(), A.valuePtr() + A.nonZeros());
  const std::vector<UmfVariant> variants = {
      {"auto, AMD/COLAMD, irstep 2 (UMFPACK defaults)", UMFPACK_STRATEGY_AUTO, UMFPACK_ORDERING_AMD,
       2},
      {"auto, AMD/COLAMD, irstep 0", UMFPACK_STRATEGY_AUTO, UMFPACK_ORDERING_AMD, 0},
      {"symmetric, AMD, irstep 2", UMFPACK_STRATEGY_SYMMETRIC, UMFPACK_ORDERING_AMD, 2},
      {"symmetric, AMD, irstep 0 (fsci)", UMFPACK_STRATEGY_SYMMETRIC, UMFPACK_ORDERING_AMD, 0},
      {"symmetric, METIS, irstep 0", UMFPACK_STRATEGY_SYMMETRIC, UMFPACK_ORDERING_METIS, 0},
      {"symmetric, CHOLMOD, irstep 0", UMFPACK_STRATEGY_SYMMETRIC, UMFPACK_ORDERING_CHOLMOD, 0},
      {"symmetric, AMD, irstep 0, no scaling", UMFPACK_STRATEGY_SYMMETRIC, UMFPACK_ORDERING_AMD, 0,
       UMFPACK_SCALE_NONE},
  };
  std::ostringstream md;
  md << "\n## UMFPACK control settings (" << c.method() << ", " << c.mesh_label() << ", " << n
     << " equations, " << A.nonZeros() << " nonzeros)\n\n";
  md << "Jacobian at the converged solution. Numeric: first factorization after the symbolic "
        "one, and the minimum of 3 more; solve: one solve including refinement steps; page "
        "faults: minor faults during the last numeric factorization.\n\n";
  md << "| settings | strategy used | symbolic [ms] | numeric first [ms] | numeric min [ms] | "
        "solve [ms] | flops | nnz(L+U) | rel. residual | page faults |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  Eigen::VectorXd x(n);
  for (const auto& v : variants) {
    std::vector<double> control(UMFPACK_CONTROL), info(UMFPACK_INFO);
    umfpack_dl_defaults(control.data());
    control[UMFPACK_STRATEGY] = v.strategy;
    control[UMFPACK_ORDERING] = v.ordering;
    control[UMFPACK_IRSTEP] = v.irstep;
    control[UMFPACK_SCALE] = v.scale;
    void *sym = nullptr, *numeric = nullptr;
    auto t0 = Clock::now();
    SuiteSparse_long st =
        umfpack_dl_symbolic(n, n, Ap.data(), Ai.data(), nullptr, &sym, control.data(), info.data());
    const double ts = seconds_since(t0);
    if (st != UMFPACK_OK) {
      md << "| " << v.name << " | symbolic failed (" << st << ") ||||||||\n";
      continue;
    }
    double tn_first = 0, tn_min = std::numeric_limits<double>::infinity();
    double flops = 0, lu = 0, used = 0;
    long faults = 0;
    for (int k = 0; k < 4; ++k) {
      if (numeric) umfpack_dl_free_numeric(&numeric);
      rusage ru0, ru1;
      getrusage(RUSAGE_SELF, &ru0);
      t0 = Clock::now();
      umfpack_dl_numeric(Ap.data(), Ai.data(), Ax.data(), sym, &numeric, control.data(),
                         info.data());
      const double t = seconds_since(t0);
      getrusage(RUSAGE_SELF, &ru1);
      if (k == 3) faults = ru1.ru_minflt - ru0.ru_minflt;
      if (k == 0)
        tn_first = t;
      else
        tn_min = std::min(tn_min, t);
      flops = info[UMFPACK_FLOPS];
      lu = info[UMFPACK_LNZ] + info[UMFPACK_UNZ];
      used = info[UMFPACK_STRATEGY_USED];
    }
    t0 = Clock::now();
    umfpack_dl_solve(UMFPACK_A, Ap.data(), Ai.data(), Ax.data(), x.data(), r.data(), numeric,
                     control.data(), info.data());
    const double tsol = seconds_since(t0);
    const double res = (A * x - r).norm() / r.norm();
    umfpack_dl_free_numeric(&numeric);
    umfpack_dl_free_symbolic(&sym);
    md << "| " << v.name << " | "
       << (used == UMFPACK_STRATEGY_SYMMETRIC ? "symmetric" : "unsymmetric") << " | "
       << fmtd("%.1f", 1e3 * ts) << " | " << fmtd("%.1f", 1e3 * tn_first) << " | "
       << fmtd("%.1f", 1e3 * tn_min) << " | " << fmtd("%.2f", 1e3 * tsol) << " | "
       << fmtd("%.3g", flops) << " | " << fmtd("%.0f", lu) << " | " << fmtd("%.1e", res) << " | "
       << faults << " |\n";
  }
  return md.str();
}

// The BLAS library the process loaded (OpenBLAS or the reference one), for the report.
std::string loaded_blas() {
  std::string found;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        const std::string name = info->dlpi_name ? info->dlpi_name : "";
        auto* out = static_cast<std::string*>(data);
        if (name.find("blas") != std::string::npos && out->empty()) *out = name;
        return 0;
      },
      &found);
  return found.empty() ? "(none found)" : found;
}

std::string env_or(const char* name, const char* def) {
  const char* v = std::getenv(name);
  return v ? v : def;
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

Case parse_case(const std::string& s) {
  std::vector<std::string> p;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ':');) p.push_back(t);
  if (p.size() < 4) throw std::invalid_argument("--case needs TECH:ELEMENT:Q:MR[:...], got " + s);
  Case c;
  c.tech = p[0];
  c.element = p[1];
  if (p[2][0] == 'L') {
    c.level = std::stoi(p[2].substr(1));
  } else {
    c.q = std::stoi(p[2]);
    c.mr = std::stoi(p[3]);
  }
  if (p.size() > 4) c.tol = std::stod(p[4]);
  if (p.size() > 5) c.grading = std::stod(p[5]);
  if (p.size() > 6) c.coarsening = std::stod(p[6]);
  return c;
}

Case make_case(const char* tech, const char* element, int q, int mr) {
  Case c;
  c.tech = tech;
  c.element = element;
  c.q = q;
  c.mr = mr;
  return c;
}

// Mesh families Q x round(0.6 Q) (the level-0 ratio 10 x 6), radial grading 3, downstream
// coarsening 20 (the accuracy of c_D does not depend on it: 1.35e-5 against 1.46e-5 with the
// default 5 at 10 x 6, with 38 % fewer DOFs).
std::vector<Case> default_cases(bool quick) {
  std::vector<Case> v;
  const std::vector<std::pair<int, int>> th =
      quick ? std::vector<std::pair<int, int>>{{5, 3}, {6, 4}, {8, 5}, {10, 6}}
            : std::vector<std::pair<int, int>>{{5, 3},  {6, 4},  {7, 4},  {8, 5},
                                               {10, 6}, {14, 8}, {20, 12}};
  for (auto [q, mr] : th) v.push_back(make_case("th", "quad9", q, mr));
  const std::vector<std::pair<int, int>> q2 =
      quick ? std::vector<std::pair<int, int>>{{5, 3}, {6, 4}, {8, 5}}
            : std::vector<std::pair<int, int>>{{4, 2}, {5, 3}, {6, 4}, {7, 4}, {8, 5}, {10, 6}};
  for (auto [q, mr] : q2) v.push_back(make_case("stab", "quad9", q, mr));
  const std::vector<std::pair<int, int>> q1 =
      quick ? std::vector<std::pair<int, int>>{{10, 6}, {20, 12}}
            : std::vector<std::pair<int, int>>{{10, 6}, {20, 12}, {40, 24}};
  for (auto [q, mr] : q1) v.push_back(make_case("stab", "quad4", q, mr));
  return v;
}

std::string solver_study(bool quick) {
  std::ostringstream md;
  md << "\n## Time per Newton step vs DOFs (Q2/Q1 Taylor-Hood)\n\n";
  md << "One Newton step = residual + Jacobian assembly (column `assembly`), then factorization "
        "and solve (UMFPACK, KLU, Eigen's SparseLU) or ILUT build (drop tolerance 1e-4, fill "
        "factor 10) and Krylov "
        "solve to a relative residual of 1e-10 (GMRES(50), BiCGSTAB; iterations in brackets), "
        "from the Dirichlet-lifted zero state; minimum over 3 steps (2 beyond 50k DOFs). A solver "
        "is skipped for larger sizes once a step takes more than 10 s.\n\n";
  md << "| mesh | DOFs | assembly [s] | UMFPACK [s] | KLU [s] | Eigen SparseLU [s] | "
        "GMRES+ILUT [s] | BiCGSTAB+ILUT [s] |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<std::pair<int, int>> sizes = {{5, 3}, {10, 6}, {20, 12}};
  if (!quick) sizes.push_back({40, 24});
  if (const char* s = std::getenv("BENCH_FLUID_DFG_STUDY_SIZES"))  // e.g. "6:4,8:5"
    sizes.clear(), sizes = [&] {
      std::vector<std::pair<int, int>> v;
      std::stringstream ss(s);
      for (std::string t; std::getline(ss, t, ',');)
        v.push_back({std::stoi(t.substr(0, t.find(':'))), std::stoi(t.substr(t.find(':') + 1))});
      return v;
    }();
  const std::vector<const char*> solvers = {"umfpack", "klu", "sparse-lu", "gmres", "bicgstab"};
  std::map<std::string, bool> skip;
  for (auto [q, mr] : sizes) {
    Case base = make_case("th", "quad9", q, mr);
    double tass = std::numeric_limits<double>::quiet_NaN();
    int dofs = 0;
    std::string cells;
    for (const char* s : solvers) {
      Case c = base;
      c.solver = s;
      if (skip[s]) {
        cells += "skipped | ";
        continue;
      }
      const StepTiming st = time_newton_steps(c, q >= 40 ? 2 : 3);
      dofs = st.dofs;
      if (std::string(s) == "umfpack") tass = st.t_assemble;
      if (st.ok) {
        cells += fmtd("%.4f", st.t_linear);
        if (std::string(s) == "gmres" || std::string(s) == "bicgstab")
          cells += " (" + std::to_string(st.krylov_iterations) + ")";
        if (st.t_linear > 10) skip[s] = true;
      } else {
        cells += "failed";
        skip[s] = true;
      }
      cells += " | ";
      std::printf("  step timing %s %s: %d DOFs assembly %.4f s linear %.4f s %s\n",
                  base.mesh_label().c_str(), s, st.dofs, st.t_assemble, st.t_linear,
                  st.ok ? "" : st.failure.c_str());
      std::fflush(stdout);
    }
    md << "| " << base.mesh_label() << " | " << dofs << " | " << fmtd("%.4f", tass) << " | "
       << cells << "\n";
  }
  return md.str();
}

}  // namespace

int main(int argc, char** argv) {
  fsci::core::keep_freed_memory_mapped();
  fsci::core::configure_logging(fsci::core::ConsoleLevel::quiet);
  std::string out_md, out_csv;
  int repeat = 3;
  bool quick = false, with_solver_study = true, with_umfpack_study = false, converged = true;
  std::vector<Case> cases;
  std::vector<std::string> sets;
  Case umf_case = make_case("th", "quad9", 10, 6);
  umf_case.coarsening = 5;  // level 0
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(1);
      }
      return argv[++i];
    };
    if (a == "--out") {
      out_md = next();
    } else if (a == "--csv") {
      out_csv = next();
    } else if (a == "--repeat") {
      repeat = std::max(1, std::stoi(next()));
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--no-solver-study") {
      with_solver_study = false;
    } else if (a == "--umfpack-study") {
      with_umfpack_study = true;
    } else if (a == "--umfpack-case") {
      with_umfpack_study = true;
      umf_case = parse_case(next());
    } else if (a == "--no-converged") {
      converged = false;
    } else if (a == "--case") {
      cases.push_back(parse_case(next()));
    } else if (a == "--set") {
      sets.push_back(next());
    } else {
      std::fprintf(stderr, "unknown option %s (see the header of bench_fluid_dfg.cpp)\n",
                   a.c_str());
      return 1;
    }
  }
  if (cases.empty()) cases = default_cases(quick);
  for (Case& c : cases) c.extra.insert(c.extra.end(), sets.begin(), sets.end());
  const std::string load_before = load_average();

  std::vector<Result> results;
  for (const Case& c : cases) {
    Result r = run_case(c, repeat, converged);
    if (r.ok)
      std::printf(
          "%-18s %-9s %7d DOFs  %d Newton  c_D %.8f (%.2e)  c_L %.6f (%.2e)  setup %.3f s  "
          "solve %.3f s\n",
          c.method().c_str(), c.mesh_label().c_str(), r.dofs, r.iterations, r.cd, r.err_cd(), r.cl,
          r.err_cl(), r.t_setup, r.t_solve);
    else
      std::printf("%-18s %-9s FAILED: %s\n", c.method().c_str(), c.mesh_label().c_str(),
                  r.failure.c_str());
    std::fflush(stdout);
    results.push_back(r);
  }

  std::ostringstream md;
  md << "# DFG 2D-1 (steady, Re = 20): fsci speed vs accuracy\n\n";
  md << "Written by `bench/bench_fluid_dfg` (bench/bench_fluid_dfg.cpp). Scene "
        "configs/dfg-2d-1.yaml with overrides (mesh, element technology, Newton tolerance); "
        "Newton from a Stokes initial guess, UMFPACK (symmetric strategy). Reference: c_D = "
        "5.57953523384, c_L = 0.010618948146 (John & Matthies 2001).\n\n";
  md << "* BLAS: " << loaded_blas()
     << "; OPENBLAS_CORETYPE=" << env_or("OPENBLAS_CORETYPE", "(unset)")
     << ", OPENBLAS_NUM_THREADS=" << env_or("OPENBLAS_NUM_THREADS", "(unset)")
     << "; hardware threads: " << std::thread::hardware_concurrency()
     << "; load average (1, 5, 15 min) before: " << load_before << ", after: " << load_average()
     << "\n";
  md << "* Mesh `Q x MR`: dfg-channel with Q cells per quarter of the cylinder and MR radial "
        "cells (level 0 = 10 x 6; all Cartesian counts scale with Q / 10), radial grading 3, "
        "downstream coarsening 20 (unless noted as `(g; c)`); quadratic cells have their "
        "mid-edge nodes on the circle (isoparametric), Q1 cells are straight-sided.\n";
  md << "* c_D, c_L: consistent reaction forces at Newton residual tolerance `tol` (l2, "
        "absolute); `err conv.`: the relative c_D error of the same mesh converged to 1e-10.\n";
  md << "* t_setup: config + mesh + DOF map + pattern + tabulations + solver objects; t_solve: "
        "Stokes guess + Newton (assembly, LU, solves) + reaction forces and point probes; "
        "minimum of "
     << repeat << " runs, each with a fresh field.\n\n";
  md << "| method | mesh | DOFs | Newton its | tol | c_D | rel. err c_D | err conv. | c_L | "
        "rel. err c_L | t_setup [s] | t_solve [s] |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Result& r : results) {
    if (!r.ok) {
      md << "| " << r.c.method() << " | " << r.c.mesh_label() << " | failed: " << r.failure
         << " ||||||||||\n";
      continue;
    }
    const std::string conv =
        std::isnan(r.cd_conv) ? "" : fmtd("%.2e", std::abs(r.cd_conv - kCd) / kCd);
    md << "| " << r.c.method() << " | " << r.c.mesh_label() << " | " << r.dofs << " | "
       << r.iterations << " | " << fmtd("%.0e", r.c.tol) << " | " << fmtd("%.8f", r.cd) << " | "
       << fmtd("%.2e", r.err_cd()) << " | " << conv << " | " << fmtd("%.6f", r.cl) << " | "
       << fmtd("%.2e", r.err_cl()) << " | " << fmtd("%.3f", r.t_setup) << " | "
       << fmtd("%.3f", r.t_solve) << " |\n";
  }
  if (with_solver_study) md << solver_study(quick);
  if (with_umfpack_study) md << umfpack_study(umf_case);

  std::cout << "\n" << md.str();
  if (!out_md.empty()) {
    std::ofstream f(out_md);
    f << md.str();
  }
  if (!out_csv.empty()) {
    std::ofstream f(out_csv);
    f << "method,mesh,tech,element,level,q,mr,grading,coarsening,tol,dofs,newton_its,cd,cl,"
         "rel_err_cd,rel_err_cl,cd_converged,t_setup_s,t_solve_s,ok\n";
    for (const Result& r : results)
      f << r.c.method() << "," << r.c.mesh_label() << "," << r.c.tech << "," << r.c.element << ","
        << r.c.level << "," << r.c.q << "," << r.c.mr << "," << r.c.grading << "," << r.c.coarsening
        << "," << fmtd("%.3g", r.c.tol) << "," << r.dofs << "," << r.iterations << ","
        << fmtd("%.10f", r.cd) << "," << fmtd("%.10f", r.cl) << "," << fmtd("%.4e", r.err_cd())
        << "," << fmtd("%.4e", r.err_cl()) << "," << fmtd("%.10f", r.cd_conv) << ","
        << fmtd("%.4f", r.t_setup) << "," << fmtd("%.4f", r.t_solve) << "," << (r.ok ? 1 : 0)
        << "\n";
  }
  return 0;
}
