// fsci — the command line.
//
//   fsci run SCENE.yaml [--output DIR] [--set key=value]... [--restart] [--quiet|--verbose]
//   fsci check SCENE.yaml [--set key=value]...
//   fsci bench accuracy SCENE.yaml --vary KEY=v1,v2,... [--reference COL=V] [--target COL=TOL]
//   fsci bench coupling SCENE.yaml [--steps N] [--sweep KEY=v1,v2,...] [--out DIR]
//   fsci version
//   fsci help [COMMAND]         (or --help after any command)
//
// Exit codes: 0 success, 1 bad input (config, mesh, options), 2 the run failed.
#include <algorithm>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "app/bench/AccuracyBench.hpp"
#include "app/bench/CouplingBench.hpp"
#include "core/util/Allocator.hpp"
#include "coupling/Simulation.hpp"

namespace {

constexpr const char* kUsage =
    "fsci — fluid-structure-contact interaction (Mayer, Gerstenberger & Wall)\n"
    "\n"
    "usage:\n"
    "  fsci run SCENE.yaml [options]    run a scene; writes out/<scene>/ (or --output DIR)\n"
    "  fsci check SCENE.yaml [--set ..] validate the config and its meshes; run nothing\n"
    "  fsci bench coupling SCENE.yaml   the scene with every coupling algorithm, one table\n"
    "  fsci version                     print the version\n"
    "  fsci help [run|check]            this text, or a command's options\n"
    "\n"
    "exit codes: 0 success, 1 bad input (config, mesh, options), 2 the run failed\n";

constexpr const char* kRunHelp =
    "usage: fsci run SCENE.yaml [options]\n"
    "\n"
    "Runs the scene. The result (last step's monitor values) goes to stdout, progress and\n"
    "logs to stderr. Writes to the output folder: config.yaml (the resolved config), run.log,\n"
    "monitor.csv (one row per step), <field>.xdmf + .h5 (open the .xdmf in ParaView),\n"
    "checkpoint.h5.\n"
    "\n"
    "options:\n"
    "  -o, --output DIR     output folder (default: out/<scene>)\n"
    "  -s, --set KEY=VALUE  override a config value by its dotted path, e.g.\n"
    "                       --set time.dt=0.005 --set fields.structure.bodies[0].mesh.cells=32\n"
    "                       (repeatable; VALUE is YAML: 3, 1e-6, word, [1, 2])\n"
    "      --restart        continue from the checkpoint in the output folder\n"
    "      --steps N        stop after N time steps\n"
    "  -q, --quiet          only warnings, errors and the result on the console\n"
    "  -v, --verbose        also Newton iterations on the console\n"
    "  -h, --help           this text\n"
    "\n"
    "Ctrl-C (or SIGTERM) stops at the end of the current Newton iteration (a step that has\n"
    "not converged is rolled back), writes a checkpoint of the last accepted step and exits\n"
    "130 (143); continue with --restart. A second Ctrl-C stops at once.\n";

constexpr const char* kCheckHelp =
    "usage: fsci check SCENE.yaml [--set KEY=VALUE]...\n"
    "\n"
    "Reads and validates the config (every key, type, range and word) and builds its meshes\n"
    "(checking tags and inverted cells); runs nothing. Exit 0 when the scene is valid, 1 with\n"
    "a message naming file:line:column otherwise.\n";

constexpr const char* kBenchHelp =
    "usage: fsci bench accuracy SCENE.yaml --vary KEY=V1,V2,... [options]\n"
    "       fsci bench coupling SCENE.yaml [options]\n"
    "\n"
    "Studies of one scene, every run a child process of fsci (a failing run is a row with its\n"
    "reason): 'accuracy' measures error against cost over any config choices, 'coupling'\n"
    "compares the coupling algorithms. fsci bench accuracy --help, fsci bench coupling --help.\n";

int bad_usage(const std::string& msg, const char* help) {
  std::cerr << "error: " << msg << "\n\n" << help;
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  fsci::core::keep_freed_memory_mapped();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kUsage;
    return 1;
  }
  const std::string cmd = args[0];
  if (cmd == "help" || cmd == "--help" || cmd == "-h") {
    if (args.size() > 1 && args[1] == "run")
      std::cout << kRunHelp;
    else if (args.size() > 1 && args[1] == "check")
      std::cout << kCheckHelp;
    else if (args.size() > 2 && args[1] == "bench" && args[2] == "accuracy")
      std::cout << fsci::app::kBenchAccuracyHelp;
    else if (args.size() > 1 && args[1] == "bench")
      std::cout << kBenchHelp << "\n" << fsci::app::kBenchCouplingHelp;
    else
      std::cout << kUsage;
    return 0;
  }
  if (cmd == "version" || cmd == "--version") {
    std::cout << "fsci " << FSCI_VERSION << " (" << FSCI_GIT_HASH << ")\n";
    return 0;
  }
  if (cmd == "bench") {
    const std::vector<std::string> rest(args.begin() + std::min<size_t>(2, args.size()),
                                        args.end());
    if (args.size() > 1 && args[1] == "accuracy") return fsci::app::bench_accuracy(rest);
    if (args.size() > 1 && args[1] == "coupling") return fsci::app::bench_coupling(rest);
    if (args.size() > 1 && (args[1] == "-h" || args[1] == "--help")) {
      std::cout << kBenchHelp;
      return 0;
    }
    return bad_usage("'fsci bench' needs a study: accuracy or coupling", kBenchHelp);
  }
  if (cmd != "run" && cmd != "check") return bad_usage("unknown command '" + cmd + "'", kUsage);

  const char* help = cmd == "run" ? kRunHelp : kCheckHelp;
  fsci::coupling::RunOptions opt;
  opt.check_only = cmd == "check";
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* what) -> const std::string* {
      if (i + 1 >= args.size()) return nullptr;
      (void)what;
      return &args[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << help;
      return 0;
    } else if (a == "-s" || a == "--set") {
      const std::string* v = value("KEY=VALUE");
      if (!v) return bad_usage(a + " needs KEY=VALUE", help);
      opt.overrides.push_back(*v);
    } else if (a.rfind("--set=", 0) == 0) {
      opt.overrides.push_back(a.substr(6));
    } else if (!opt.check_only && (a == "-o" || a == "--output")) {
      const std::string* v = value("DIR");
      if (!v) return bad_usage(a + " needs a folder", help);
      opt.output_dir = *v;
    } else if (!opt.check_only && a.rfind("--output=", 0) == 0) {
      opt.output_dir = a.substr(9);
    } else if (!opt.check_only && a == "--restart") {
      opt.restart = true;
    } else if (!opt.check_only && a == "--steps") {
      const std::string* v = value("N");
      if (!v || v->find_first_not_of("0123456789") != std::string::npos || v->empty() ||
          std::stoll(*v) < 1 || std::stoll(*v) > 1000000000)
        return bad_usage("--steps needs a positive whole number", help);
      opt.max_steps = std::stoi(*v);
    } else if (a == "-q" || a == "--quiet") {
      opt.quiet = true;
    } else if (a == "-v" || a == "--verbose") {
      opt.verbose = true;
    } else if (!a.empty() && a[0] == '-') {
      return bad_usage("unknown option '" + a + "' for 'fsci " + cmd + "'", help);
    } else if (opt.config.empty()) {
      opt.config = a;
    } else {
      return bad_usage("more than one scene file given ('" + opt.config + "' and '" + a + "')",
                       help);
    }
  }
  if (opt.config.empty()) return bad_usage("no scene file given", help);
  return fsci::coupling::run_simulation(opt);
}
