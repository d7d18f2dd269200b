// Cost of the cut inside a Newton step of the XFEM fluid (fluid/xfem), and what caching the
// stress multiplier's cell matrices saves. Per scene (the shipped configs): the wall time of one
// re-cut (CutMesh::cut + cut-cell rules + DOF set: XfemFluidField::last_cut_seconds), of the
// first Jacobian assembly after the cut (which builds the multiplier's cached cell matrices),
// of a later assembly (cached), and of one Newton iteration of a stationary solve (solve_step
// time / iterations: assembly + linear solve). The cut's share of a step is cut / (cut + one
// Newton iteration), the share of a moving body that re-cuts once per step with one Newton
// iteration per re-cut (the worst case; more iterations per cut lower it).
//
// Times are wall clock, minimum of --repeat runs (default 3) where a step can be repeated.
// Compare the ratios, not the absolute figures.
//
// Usage: bench_xfem_step [--out FILE.md] [--repeat N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/field/FieldContext.hpp"
#include "fluid/xfem/XfemConfig.hpp"
#include "fluid/xfem/XfemFluidField.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

fsci::fluid::xfem::XfemConfig scene(const std::string& path) {
  fsci::core::Config cfg = fsci::core::Config::load(std::string(FSCI_SOURCE_DIR) + "/" + path);
  const fsci::core::ConfigNode root = cfg.root();
  fsci::core::FieldContext ctx;
  ctx.dimension = root.get_int("dimension");
  ctx.solver = root.optional_child("solver");
  return fsci::fluid::xfem::parse_xfem_config(root.child("fields").child("fluid"), ctx);
}

struct Row {
  std::string name;
  int dofs = 0, cut_cells = 0, iterations = 0;
  double cut = 1e300, asm_first = 1e300, asm_cached = 1e300, newton = 1e300;
};

Row measure(const std::string& name, const std::string& path, int repeat) {
  Row row;
  row.name = name;
  for (int k = 0; k < repeat; ++k) {
    fsci::fluid::xfem::XfemFluidField f(scene(path));
    f.prepare_step(1.0, 1.0);
    row.cut = std::min(row.cut, f.last_cut_seconds());
    auto t0 = Clock::now();
    f.assemble_jacobian();
    row.asm_first = std::min(row.asm_first, seconds_since(t0));
    for (int j = 0; j < 3; ++j) {
      t0 = Clock::now();
      f.assemble_jacobian();
      row.asm_cached = std::min(row.asm_cached, seconds_since(t0));
    }
    fsci::core::InterfaceData in, out;
    t0 = Clock::now();
    const auto rep = f.solve_step(in, out);
    const double t = seconds_since(t0);
    row.iterations = rep.iterations;
    row.newton = std::min(row.newton, t / std::max(1, rep.iterations));
    row.dofs = f.dofs().num_dofs();
    row.cut_cells = f.cut_mesh().statistics().cut_cells;
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else {
      std::cerr << "usage: bench_xfem_step [--out FILE.md] [--repeat N]\n";
      return 1;
    }
  }
  const std::string load0 = load_average();
  std::vector<Row> rows = {
      measure("DFG 2D-1, quad4 (configs/dfg-2d-1-xfem.yaml)", "configs/dfg-2d-1-xfem.yaml", repeat),
      measure("sphere in Stokes flow, hex8 (configs/sphere-stokes-3d.yaml)",
              "configs/sphere-stokes-3d.yaml", repeat)};
  std::ostringstream md;
  md << "# XFEM fluid: the cut's share of a Newton step, cached multiplier matrices\n\n"
     << "bench/bench_xfem_step.cpp, minimum of " << repeat << " runs; load average before " << load0
     << ", after " << load_average() << ". Wall times in ms.\n\n"
     << "| scene | DOFs | cut cells | cut | first assembly (builds the cache) | later assembly "
        "(cached) | first / later | Newton iteration (assembly + solve) | Newton iterations | "
        "cut share of cut + 1 iteration |\n|---|---|---|---|---|---|---|---|---|---|\n";
  char b[512];
  for (const Row& r : rows) {
    std::snprintf(
        b, sizeof b, "| %s | %d | %d | %.1f | %.1f | %.1f | %.2f | %.1f | %d | %.1f %% |\n",
        r.name.c_str(), r.dofs, r.cut_cells, 1e3 * r.cut, 1e3 * r.asm_first, 1e3 * r.asm_cached,
        r.asm_first / r.asm_cached, 1e3 * r.newton, r.iterations, 100 * r.cut / (r.cut + r.newton));
    md << b;
  }
  std::cout << md.str();
  if (!out.empty()) std::ofstream(out) << md.str();
  return 0;
}
