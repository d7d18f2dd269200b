// Where one Newton step of the 3D cantilever goes: assembly, symbolic analysis, numeric
// factorization, solve, and the time in the kernel of each.
//
//   bench_structure_step [--n 8 12 ...] [--ordering auto|amd|metis|nesdis|best ...]
//                        [--iterations K] [--out FILE.md]
//
// The problem is the FEniCSx peer's beam_3d.py (the side-by-side run bench/run_beam3d_vs_peer.py
// runs both codes on it): box [0, 10] x [0, 1] x [0, 1], [8n, n, n] hex8 cells (2x2x2 Gauss),
// compressible Neo-Hooke E = 1000, nu = 0.3, clamped at x = 0, dead traction (0, 0, -2 t) on
// x = 10, here the first load step t = 0.2. n = 8 has 15,552 equations (15,795 DOFs), n = 12 has
// 48,672 (49,179 DOFs). CHOLMOD, the shipped thread plan (`auto`).
//
// Per ordering and mesh: Newton iteration 0 from the undeformed state (the first assembly into
// the fresh pattern, the symbolic analysis, the first numeric factorization: first touch of every
// page), then iterations 1..K, of which the table shows the fastest (a Newton step of a run).
// Every phase: wall time (steady clock), user and system CPU time and minor page faults
// (getrusage over the process). One process, the orderings one after the other: compare rows.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/ClampedBox.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/la/OpenMpRegions.hpp"
#include "core/la/ThreadPools.hpp"
#include "core/log/Log.hpp"
#include "core/mesh/generators/Structured.hpp"
#include "core/util/Allocator.hpp"
#include "structure/StructureField.hpp"

namespace {

using namespace fsci;

struct Usage {
  double wall = 0, user = 0, sys = 0;
  long faults = 0;
};

Usage usage_now() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  Usage u;
  u.wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  u.user = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec;
  u.sys = ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
  u.faults = ru.ru_minflt;
  return u;
}

Usage operator-(const Usage& a, const Usage& b) {
  return {a.wall - b.wall, a.user - b.user, a.sys - b.sys, a.faults - b.faults};
}
Usage& operator+=(Usage& a, const Usage& b) {
  a.wall += b.wall;
  a.user += b.user;
  a.sys += b.sys;
  a.faults += b.faults;
  return a;
}

structure::StructureConfig peer_cantilever(int n) {
  return bench::clamped_box(10, 8 * n, n, 1000.0,
                            structure::ScalarFunction(core::Expression("-2*t")));
}

// One Newton iteration's phases.
struct Phases {
  Usage assembly, symbolic_numeric, solve, update;
  double symbolic_wall = 0, numeric_wall = 0;
  Usage total() const {
    Usage t = assembly;
    t += symbolic_numeric;
    t += solve;
    t += update;
    return t;
  }
};

struct Row {
  int n = 0, dofs = 0, equations = 0;
  long long nonzeros = 0;
  std::string ordering, ordering_used;
  double factor_nnz = 0, flops = 0;
  Phases first, best;
  int iterations = 0;
  long inlined_regions = 0;
};

Row profile(int n, core::Ordering ordering, int iterations) {
  Row row;
  row.n = n;
  row.ordering = core::ordering_name(ordering);
  structure::StructureField f(peer_cantilever(n));
  row.dofs = f.dof_map().num_dofs();
  row.equations = f.num_equations();
  core::LinearSolverParams lp;
  lp.kind = core::LinearSolverKind::cholmod;
  lp.ordering = ordering;
  auto solver = core::make_linear_solver(lp);
  f.prepare_step(0.2, 0.2);
  Eigen::VectorXd r, dx(row.equations);
  const long regions0 = core::inlined_openmp_regions();
  double best_total = 1e300;
  for (int k = 0; k <= iterations; ++k) {
    Phases p;
    Usage u0 = usage_now();
    f.evaluate(r, &f.tangent());
    Usage u1 = usage_now();
    p.assembly = u1 - u0;
    const auto s0 = solver->stats();
    solver->factorize(f.tangent());
    Usage u2 = usage_now();
    p.symbolic_numeric = u2 - u1;
    p.symbolic_wall = solver->stats().symbolic_seconds - s0.symbolic_seconds;
    p.numeric_wall = solver->stats().numeric_seconds - s0.numeric_seconds;
    solver->solve(r, dx);
    Usage u3 = usage_now();
    p.solve = u3 - u2;
    f.apply_increment(dx, -1.0);
    p.update = usage_now() - u3;
    std::fprintf(stderr, "n %d %s iteration %d: |r| = %.3e, %.3f s\n", n, row.ordering.c_str(), k,
                 r.norm(), p.total().wall);
    if (k == 0) {
      row.first = p;
    } else if (p.total().wall < best_total) {
      best_total = p.total().wall;
      row.best = p;
    }
  }
  row.iterations = iterations;
  row.nonzeros = f.tangent().nonzeros();
  row.factor_nnz = solver->stats().factor_nonzeros;
  row.flops = solver->stats().factor_flops;
  row.ordering_used = solver->stats().ordering_used;
  row.inlined_regions = (core::inlined_openmp_regions() - regions0) / (iterations + 1);
  return row;
}

std::string cell(const Usage& u) {
  char b[96];
  std::snprintf(b, sizeof b, "%.3f (%.3f, %.3f, %ld)", u.wall, u.user, u.sys, u.faults);
  return b;
}

void table(std::ostringstream& md, const std::vector<Row>& rows, bool first) {
  md << "| mesh | DOFs | ordering (used) | nnz(L) | flops | assembly | symbolic | numeric "
        "| factorize: wall (user, sys, faults) | solve | update | Newton step total | sys / wall "
        "|\n"
     << "|---|---:|---|---:|---:|---|---:|---:|---|---|---|---|---:|\n";
  for (const Row& r : rows) {
    const Phases& p = first ? r.first : r.best;
    const Usage t = p.total();
    char head[256];
    std::snprintf(head, sizeof head, "| [%d, %d, %d] | %d | %s (%s) | %.3g | %.3g | ", 8 * r.n, r.n,
                  r.n, r.dofs, r.ordering.c_str(), r.ordering_used.c_str(), r.factor_nnz, r.flops);
    char mid[96];
    std::snprintf(mid, sizeof mid, " | %.3f | %.3f | ", p.symbolic_wall, p.numeric_wall);
    char tail[32];
    std::snprintf(tail, sizeof tail, " | %.1f %% |\n", t.wall > 0 ? 100 * t.sys / t.wall : 0.0);
    md << head << cell(p.assembly) << mid << cell(p.symbolic_numeric) << " | " << cell(p.solve)
       << " | " << cell(p.update) << " | " << cell(t) << tail;
  }
  md << "\n";
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
  core::keep_freed_memory_mapped();
  std::vector<int> ns;
  std::vector<core::Ordering> orderings;
  int iterations = 4;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto values = [&](auto add) {
      while (i + 1 < argc && std::strncmp(argv[i + 1], "--", 2) != 0) add(argv[++i]);
    };
    if (a == "--n") {
      values([&](const char* v) { ns.push_back(std::atoi(v)); });
    } else if (a == "--ordering") {
      values([&](const char* v) {
        core::Ordering o;
        if (!core::ordering_from_name(v, o)) {
          std::fprintf(stderr, "bench_structure_step: unknown ordering '%s'\n", v);
          std::exit(2);
        }
        orderings.push_back(o);
      });
    } else if (a == "--iterations" && i + 1 < argc) {
      iterations = std::atoi(argv[++i]);
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: bench_structure_step [--n N ...] [--ordering WORD ...] "
                   "[--iterations K] [--out FILE.md]\n");
      return 2;
    }
  }
  if (ns.empty()) ns = {8, 12};
  if (orderings.empty()) orderings = {core::Ordering::automatic};
  core::configure_logging(core::ConsoleLevel::quiet);
  const std::string load_before = load_average();
  std::vector<Row> rows;
  for (int n : ns)
    for (core::Ordering o : orderings) rows.push_back(profile(n, o, iterations));

  std::ostringstream md;
  md << "## One Newton step of the 3D cantilever, phase by phase\n\n"
     << "`bench_structure_step`: the peer's cantilever (beam_3d.py: [8n, n, n] hex8, Neo-Hooke "
        "E = 1000, nu = 0.3, dead traction (0, 0, -2 t) at x = 10), first load step, CHOLMOD, "
        "threads `auto` ("
     << core::thread_plan().describe()
     << "). Each cell: wall [s] (user [s], system [s], minor page faults). assembly = residual "
        "and tangent into the fixed pattern; factorize = CHOLMOD's call (symbolic analysis when "
        "the pattern is new, and numeric factorization), its wall time split into the symbolic "
        "and numeric columns; solve = the two triangular solves; update = the increment applied. "
        "Load average before: "
     << load_before << ", after: " << load_average() << ".\n\n"
     << "Iteration 0 (the first assembly into the fresh pattern, the symbolic analysis, the "
        "first numeric factorization: the first touch of every page):\n\n";
  table(md, rows, true);
  md << "A Newton step as every later one of a run costs (the fastest of iterations 1.."
     << iterations << "):\n\n";
  table(md, rows, false);
  md << "OpenMP regions CHOLMOD opened per iteration, run on the calling thread "
        "(core/la/OpenMpRegions.hpp):";
  for (const Row& r : rows) md << " " << r.inlined_regions;
  md << ".\n";
  std::printf("%s", md.str().c_str());
  if (!out.empty()) {
    std::ofstream f(out);
    f << md.str();
  }
  return 0;
}
