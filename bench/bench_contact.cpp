// Contact benchmark: the time of one Newton iteration in dual mortar contact against the number
// of slave nodes, beside the structure's assembly and linear solve of the same step (issue 10,
// "Must measure": contact <= 30 % of a Newton step at 1e4 slave nodes, search <= 5 %).
//
//   bench_contact [--out FILE.md] [--max-slave N (2D, 1e5)] [--max-slave-3d N (1e4)]
//                 [--min-slave N (0)] [--max-iterations N (12)] [--dims 2,3]
//
// 3D at 1e4 slave nodes is a long run (176k equations; the condensed system's UMFPACK
// factorization dominates): `--dims 3 --min-slave 10000 --max-iterations 1` times that row
// alone, one Newton iteration after the predictor.
//
// The scene: two Neo-Hooke slabs (nu = 0), hex8 (3D) or quad4 (2D), each two cells thick,
// 50 h tall for surface cells h wide, the upper one's bottom (slave, n x n faces) pressed onto
// the lower one's top (master, non-matching: 0.8 n faces per unit length, overhanging by 0.1)
// by a prescribed displacement (1 % strain) of the upper top, the lower bottom fixed: one static
// load step in which every slave node is active and the pressure uniform (no lateral strain
// with nu = 0). Two cells per slab carry few volume cells per slave node, so the contact's
// share is at its largest (the worst case for the target).
//
// Per slave-node count: the step's Newton iterations, then per iteration the contact's parts
// (MortarContact::timings(): geometry = positions and nodal normals, search = boxes and the
// bounding-volume tree, integrate = mortar values and active set, linearize = the derivative
// pass into J, condense = condensation and recovery), the structure's assembly (one
// StructureField::evaluate with the tangent after the step, best of 3, minus the contact's part
// of it) and the rest of the step (the linear solve: UMFPACK factorization and solve, and the
// Newton loop's vector work). Shares are of the measured step time. A step that does not
// converge within the iteration limit is timed all the same and marked. Then, at the final
// state of the same process, one linearization pass over every slave face with the pass the
// step used and (3D) with the Dual-number reference pass (MortarOptions::dual_linearization),
// best of 3 each: ms per slave face, their ratio, and the largest difference of the two
// tangents. All times are this thread's CPU time (the solver runs single-threaded here:
// OPENBLAS_NUM_THREADS=1 is set before anything loads BLAS), so other processes' load on the
// shared machine hardly changes them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "contact/MortarContact.hpp"
#include "core/config/Config.hpp"
#include "core/log/Log.hpp"
#include "coupling/Scene.hpp"
#include "structure/StructureField.hpp"

namespace {

using namespace fsci;

double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

// The two-slab scene with n slave faces per side (side length 1, cells h = 1 / n).
std::string scene_yaml(int dim, int n, int max_iterations) {
  const int m = std::max(2, static_cast<int>(std::lround(0.96 * n)));  // 0.8 n per unit length
  const double h = 1.0 / n, hm = 1.2 / m;
  std::ostringstream y;
  y.precision(12);
  y << "scene: bench-contact\ndimension: " << dim << "\ntime: {end: 1.0, steps: 1}\n"
    << "fields:\n  structure:\n    bodies:\n";
  // The master overhangs the slave by a tenth on every side (slave edges on master edges make
  // a different, harder case: nodes on the rim of the master).
  auto body = [&](const char* name, double a, double b, double z0, double z1, int cells) {
    y << "      - name: " << name
      << "\n        mesh: {generator: " << (dim == 2 ? "rectangle" : "box") << ", lower: [" << a
      << ", " << (dim == 3 ? std::to_string(a) + ", " : "") << z0 << "], upper: [" << b << ", "
      << (dim == 3 ? std::to_string(b) + ", " : "") << z1 << "], cells: [" << cells << ", "
      << (dim == 3 ? std::to_string(cells) + ", " : "")
      << "2], element: " << (dim == 2 ? "quad4" : "hex8") << "}\n"
      << "        material: {model: neo-hooke, youngs_modulus: 1000, poisson_ratio: 0}\n";
  };
  body("upper", 0.0, 1.0, 0.0, 50 * h, n);
  body("lower", -0.1, 1.1, -50 * hm, 0.0, m);
  const std::string lo = dim == 2 ? "ymin" : "zmin", hi = dim == 2 ? "ymax" : "zmax";
  y << "    dirichlet:\n      - {body: lower, boundary: " << lo << ", value: 0}\n"
    << "      - {body: upper, boundary: " << hi << ", value: [0, " << (dim == 3 ? "0, " : "")
    << "\"" << -0.5 * h << "*t\"]}\n"
    << "  contact:\n    pairs:\n      - {slave: upper/" << lo << ", master: lower/" << hi << "}\n"
    << "solver:\n  newton: {max_iterations: " << max_iterations << "}\n";
  return y.str();
}

struct Row {
  int dim = 0, slave_nodes = 0, dofs = 0, iterations = 0;
  bool converged = false;
  double step = 0;  // CPU seconds of the whole step
  contact::MortarContact::Timings c;
  double assembly = 0;  // per evaluation, structure only
  int slave_faces = 0;
  // One linearization pass over all slave faces at the converged state, best of 3: the pass
  // the step used and the Dual-number reference pass (MortarOptions::dual_linearization, 3D).
  double lin_pass = 0, lin_dual = 0;
  double lin_difference = 0;  // max |J_used - J_dual| / max |J_dual| over the tangent's entries
};

// CPU seconds of one MortarIntegrator::linearize over every slave face of pair 0 (best of 3),
// into a copy of the tangent.
double time_linearize(const contact::MortarContact& mc, structure::StructureField& field, bool dual,
                      core::SparseMatrix* result = nullptr) {
  const contact::ContactPair& cp = mc.pair(0);
  contact::MortarOptions opt = mc.params().mortar;
  opt.dual_linearization = dual;
  contact::MortarNodeData data = cp.data;
  core::SparseMatrix J = field.tangent();
  contact::LinearizationInput lin;
  lin.dofs = &field.dof_map();
  lin.z = &cp.z;
  lin.force_normal = &cp.force_normal;
  lin.force_normal_dn = cp.plane ? nullptr : &cp.normals.dn;
  const std::vector<char> all(cp.slave.num_faces(), 1);
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    J.set_zero();
    const double t0 = cpu_now();
    cp.integrator->linearize(cp.input(opt), lin, all, &J, data);
    best = std::min(best, cpu_now() - t0);
  }
  if (result) *result = J;
  return best;
}

Row run(int dim, int n, int max_iterations) {
  Row row;
  row.dim = dim;
  coupling::Scene scene = coupling::build_scene(
      core::Config::from_string(scene_yaml(dim, n, max_iterations), "bench.yaml"));
  auto* field = dynamic_cast<structure::StructureField*>(scene.fields.at(0).get());
  contact::MortarContact* mc = nullptr;
  for (const auto& c : field->contributions().items())
    if (auto* m = dynamic_cast<contact::MortarContact*>(c.get())) mc = m;
  if (!field || !mc) throw std::runtime_error("bench_contact: no structure with contact");
  row.dofs = field->num_equations();
  field->prepare_step(scene.time.start + scene.time.dt, scene.time.dt);
  const contact::MortarContact::Timings before = mc->timings();
  const double t0 = cpu_now();
  const core::SolveReport rep = field->solve();
  row.step = cpu_now() - t0;
  row.converged = rep.converged;
  row.iterations = field->last_newton().iterations;
  const contact::MortarContact::Timings& after = mc->timings();
  row.c.geometry = after.geometry - before.geometry;
  row.c.search = after.search - before.search;
  row.c.integrate = after.integrate - before.integrate;
  row.c.linearize = after.linearize - before.linearize;
  row.c.condense = after.condense - before.condense;
  row.c.evaluations = after.evaluations - before.evaluations;
  row.c.tangent_evaluations = after.tangent_evaluations - before.tangent_evaluations;
  row.slave_nodes = mc->pair(0).slave.num_nodes();
  row.slave_faces = mc->pair(0).slave.num_faces();
  // The structure's own assembly: one evaluation with the tangent at the converged state,
  // minus the contact's part of it (best of 3).
  Eigen::VectorXd r;
  row.assembly = 1e300;
  for (int k = 0; k < 3; ++k) {
    const double c0 = mc->timings().total(), a0 = cpu_now();
    field->evaluate(r, &field->tangent());
    row.assembly = std::min(row.assembly, cpu_now() - a0 - (mc->timings().total() - c0));
  }
  core::SparseMatrix Jp, Jd;
  row.lin_pass = time_linearize(*mc, *field, mc->params().mortar.dual_linearization, &Jp);
  if (dim == 3) {
    row.lin_dual = time_linearize(*mc, *field, true, &Jd);
    // The two passes' contact stiffness: the same to round-off.
    const Eigen::Map<const Eigen::VectorXd> a(Jp.values(), Jp.nonzeros()),
        b(Jd.values(), Jd.nonzeros());
    row.lin_difference = (a - b).lpNorm<Eigen::Infinity>() / b.lpNorm<Eigen::Infinity>();
  }
  return row;
}

std::string pct(double part, double whole) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100 * part / whole);
  return b;
}

std::string ms(double s) {
  char b[32];
  std::snprintf(b, sizeof b, s < 0.01 ? "%.3f" : (s < 1 ? "%.2f" : "%.0f"), 1e3 * s);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OPENBLAS_NUM_THREADS", "1", 1);
  std::string out;
  long max_slave = 100000, max_slave_3d = 10000, min_slave = 0;
  int max_iterations = 12;
  std::vector<int> dims = {2, 3};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--max-slave" && i + 1 < argc) {
      max_slave = std::atol(argv[++i]);
    } else if (a == "--max-slave-3d" && i + 1 < argc) {
      max_slave_3d = std::atol(argv[++i]);
    } else if (a == "--min-slave" && i + 1 < argc) {
      min_slave = std::atol(argv[++i]);
    } else if (a == "--max-iterations" && i + 1 < argc) {
      max_iterations = std::atoi(argv[++i]);
    } else if (a == "--dims" && i + 1 < argc) {
      dims.clear();
      for (char ch : std::string(argv[++i]))
        if (ch == '2' || ch == '3') dims.push_back(ch - '0');
    } else {
      std::cerr << "usage: bench_contact [--out FILE.md] [--max-slave N] [--max-slave-3d N] "
                   "[--min-slave N] [--max-iterations N] [--dims 2,3]\n";
      return 1;
    }
  }
  core::configure_logging(core::ConsoleLevel::quiet);
  const std::string load_before = load_average();
  std::vector<Row> rows;
  for (int dim : dims)
    for (double target : {1e2, 1e3, 1e4, 1e5}) {
      if (target > static_cast<double>(dim == 3 ? max_slave_3d : max_slave)) continue;
      if (target < static_cast<double>(min_slave)) continue;
      // Slave nodes: n + 1 (2D) or (n + 1)^2 (3D).
      const int n = dim == 2 ? static_cast<int>(target) - 1
                             : static_cast<int>(std::lround(std::sqrt(target))) - 1;
      std::fprintf(stderr, "%dD, %g slave nodes ...\n", dim, target);
      rows.push_back(run(dim, n, max_iterations));
      const Row& w = rows.back();
      std::fprintf(stderr, "  %d DOFs, %d iterations, step %.3f s, contact %.3f s\n", w.dofs,
                   w.iterations, w.step, w.c.total());
    }
  std::ostringstream md;
  md << "# Contact benchmark (bench/bench_contact.cpp)\n\n"
     << "One static load step of two Neo-Hooke slabs (hex8 / quad4, two cells thick) pressed "
        "together, every slave node active (see the file's header). Times are CPU seconds of "
        "the one thread (OPENBLAS_NUM_THREADS=1), per Newton iteration (step total / "
        "iterations); shares are of the whole step. Load average before: "
     << load_before << ", after: " << load_average() << ".\n\n"
     << "| dim | slave nodes | DOFs | its | step/it [ms] | contact/it [ms] | contact share | "
        "search | geometry | integrate | linearize | condense | assembly/it [ms] | assembly "
        "share | solve + rest |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& w : rows) {
    const double it = std::max(1, w.iterations);
    const double per = w.step / it, asm_total = w.assembly * w.c.tangent_evaluations;
    const double rest = w.step - w.c.total() - asm_total;
    md << "| " << w.dim << " | " << w.slave_nodes << " | " << w.dofs << " | " << w.iterations
       << (w.converged ? "" : " (n.c.)") << " | " << ms(per) << " | " << ms(w.c.total() / it)
       << " | " << pct(w.c.total(), w.step) << " | " << pct(w.c.search, w.step) << " | "
       << pct(w.c.geometry, w.step) << " | " << pct(w.c.integrate, w.step) << " | "
       << pct(w.c.linearize, w.step) << " | " << pct(w.c.condense, w.step) << " | "
       << ms(w.assembly) << " | " << pct(asm_total, w.step) << " | " << pct(rest, w.step) << " |\n";
  }
  md << "\n| dim | slave nodes | slave faces | linearize [ms per slave face] | Dual reference "
        "[ms per slave face] | Dual / used | max difference / max entry |\n"
        "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& w : rows) {
    const double f = std::max(1, w.slave_faces);
    char ratio[32] = "-";
    if (w.lin_dual > 0) std::snprintf(ratio, sizeof ratio, "%.1f", w.lin_dual / w.lin_pass);
    md << "| " << w.dim << " | " << w.slave_nodes << " | " << w.slave_faces << " | "
       << ms(w.lin_pass / f) << " | " << (w.lin_dual > 0 ? ms(w.lin_dual / f) : "-") << " | "
       << ratio << " | ";
    if (w.lin_dual > 0) {
      char d[32];
      std::snprintf(d, sizeof d, "%.1e", w.lin_difference);
      md << d;
    } else {
      md << "-";
    }
    md << " |\n";
  }
  md << "\nassembly/it: one structure evaluation with the tangent (best of 3, the contact's "
        "part subtracted); the step has one per tangent evaluation of the contact ("
     << (rows.empty() ? 0 : rows.back().c.tangent_evaluations)
     << " in the last row). solve + rest: the step minus contact and assembly (the "
        "UMFPACK factorizations and solves, the Newton loop's vector work).\n";
  std::cout << md.str();
  if (!out.empty()) std::ofstream(out) << md.str();
  return 0;
}
