#include "coupling/Simulation.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/io/Checkpoint.hpp"
#include "core/io/CsvMonitor.hpp"
#include "core/la/ThreadPools.hpp"
#include "core/log/Log.hpp"
#include "core/util/StopSignal.hpp"
#include "coupling/Scene.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::coupling {

namespace fs = std::filesystem;

namespace {

// One step of the scene: the coupling algorithm of a coupled scene, else every field on its
// own (an uncoupled scene has exactly one).
class SceneStepper : public core::TimeStepper {
 public:
  SceneStepper(Scene& scene, core::CsvMonitor& monitor, const std::string& out_dir,
               core::CsvMonitor* residuals, double end_time)
      : scene_(scene),
        monitor_(monitor),
        out_dir_(out_dir),
        residuals_(residuals),
        end_time_(end_time) {}

  core::StepOutcome try_step(int /*step*/, double t, double dt) override {
    step_start_ = std::chrono::steady_clock::now();
    core::StepOutcome out;
    if (scene_.coupling) {
      const CouplingReport rep = scene_.coupling->solve_step(t + dt, dt);
      out.converged = rep.converged;
      out.iterations = rep.iterations;
      out.failure = rep.failure;
      last_iterations_ = rep.iterations;
      return out;
    }
    out.converged = true;
    for (auto& f : scene_.fields) {
      f->prepare_step(t + dt, dt);
      core::InterfaceData in, result;
      core::SolveReport rep = f->solve_step(in, result);
      out.iterations = std::max(out.iterations, rep.iterations);
      if (!rep.converged) {
        out.converged = false;
        out.failure = f->name() + ": " + rep.failure;
        break;
      }
    }
    last_iterations_ = out.iterations;
    return out;
  }

  void restore() override {
    if (scene_.coupling) {
      scene_.coupling->reject_step();
      return;
    }
    for (auto& f : scene_.fields) f->reject_step();
  }

  int stop_requested() const override { return core::stop_signal(); }
  void planned_dt(double dt) override { planned_dt_ = dt; }

  void accept(int step, double t_new, double dt) override {
    if (scene_.coupling)
      scene_.coupling->commit_step();
    else
      for (auto& f : scene_.fields) f->commit_step();
    std::map<std::string, double> row;
    row["iterations"] = last_iterations_;
    if (scene_.coupling) {
      scene_.coupling->monitor(row);
      // Every iteration's residual (coupling.csv: the convergence history per step).
      const auto& rep = scene_.coupling->last_report();
      for (size_t k = 0; k < rep.residuals.size() && residuals_; ++k)
        residuals_->write_row(
            step, t_new,
            {{"iteration", static_cast<double>(k + 1)}, {"residual", rep.residuals[k]}});
    }
    double dofs = 0;
    for (auto& f : scene_.fields) {
      f->monitor(row);
      dofs += f->num_dofs();
    }
    row["dofs"] = dofs;
    row["wall_time"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start_).count();
    monitor_.write_row(step, t_new, row);
    last_row_ = std::move(row);
    const auto& o = scene_.output;
    const bool last = std::abs(t_new - end_time_) <= 1e-12 * std::max(1.0, std::abs(t_new));
    if (o.write_fields && ((o.every > 0 && step % o.every == 0) || last)) {
      for (auto& f : scene_.fields) f->write_output(t_new);
      written_step_ = step;
    }
    if ((o.checkpoint_every > 0 && step % o.checkpoint_every == 0) || last)
      write_checkpoint(step, t_new, dt);
    last_step_ = step;
    last_time_ = t_new;
    last_dt_ = dt;
  }

  void write_checkpoint(int step, double t, double dt) {
    core::Checkpoint cp;
    cp.step = step;
    cp.time = t;
    cp.dt = dt;
    cp.scalars["time/dt_next"] = planned_dt_;  // the step a restart tries first
    cp.strings["scene"] = scene_.name;         // a --restart of another scene is refused
    for (auto& f : scene_.fields) f->save(cp);
    if (scene_.coupling) scene_.coupling->save(cp);
    cp.write((fs::path(out_dir_) / "checkpoint.h5").string());
    checkpoint_step_ = step;
  }

  // The monitor values of the last accepted step, in the column order of the fields, for the
  // closing summary (so a short run shows its result without opening monitor.csv).
  std::string last_row_summary(const std::vector<std::string>& columns) const {
    std::string s;
    for (const auto& c : columns) {
      if (c == "iterations" || c == "wall_time" || c == "dofs") continue;
      auto it = last_row_.find(c);
      if (it == last_row_.end()) continue;
      s += (s.empty() ? "" : ", ") + c + " = " + fmt::format("{:.10g}", it->second);
    }
    return s;
  }

  // The last step against the config's reference values: "c_d -1.5e-05 (of 5.57953523384)".
  std::string reference_summary(const SceneReference& ref) const {
    std::string s;
    for (const auto& v : ref.values) {
      auto it = last_row_.find(v.column);
      if (it == last_row_.end()) continue;
      s += fmt::format("{}{} {:+.2e} (of {:.12g})", s.empty() ? "" : ", ", v.column,
                       reference_error(it->second, v.value), v.value);
    }
    return s;
  }

  // After a failure: the fields are back at the last accepted state; make sure it is on disk.
  void write_last_good_state() {
    if (last_step_ < 0) return;
    if (scene_.output.write_fields && written_step_ != last_step_)
      for (auto& f : scene_.fields) f->write_output(last_time_);
    if (checkpoint_step_ != last_step_) write_checkpoint(last_step_, last_time_, last_dt_);
  }

 private:
  Scene& scene_;
  core::CsvMonitor& monitor_;
  std::string out_dir_;
  core::CsvMonitor* residuals_;
  double end_time_;  // of this run (--steps may end it before the scene's end)
  std::chrono::steady_clock::time_point step_start_;
  int last_iterations_ = 0, last_step_ = -1, written_step_ = -1, checkpoint_step_ = -1;
  double last_time_ = 0, last_dt_ = 0, planned_dt_ = 0;
  std::map<std::string, double> last_row_;
};

// The threads the solvers will use and why (solver.threads, the environment, auto), and the
// pools they set: a run on a busy machine is slow for a reason the log should show.
void log_threads(const core::ThreadRequest& request) {
  auto log = core::logger("fsci.threads");
  const core::ThreadPlan& plan = core::configure_threads(request);
  log->info("threads: {}; from {}; usable cores: {}", plan.describe(), plan.source,
            core::thread_cores().describe());
  for (const auto& note : plan.notes) log->warn("threads: {}", note);
  const core::ThreadRuntimes& rt = core::thread_runtimes();
  log->debug("thread pools: BLAS {}; OpenMP {}", rt.blas, rt.openmp);
}

// CPU time beside wall time: system time or page faults far above user time point at threads
// spinning in the kernel or at fresh memory being touched, not at the numerics.
void log_resources(std::chrono::steady_clock::time_point start) {
  rusage ru{};
  if (getrusage(RUSAGE_SELF, &ru) != 0) return;
  auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  core::logger("fsci")->info(
      "cpu time: user {:.2f} s, system {:.2f} s, wall {:.2f} s; page faults {} minor, {} major",
      seconds(ru.ru_utime), seconds(ru.ru_stime), wall, ru.ru_minflt, ru.ru_majflt);
}

// A word as a POSIX shell reads it back unchanged (quoted only when it needs to be).
std::string shell_word(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                        "0123456789_-.,:/=+@%") == std::string::npos)
    return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// What to try after a failed step: a step that Newton (or the coupling) could not take is most
// often too large for it (a load step that inverts cells, a nearly incompressible solid, a
// strong flow change), so first a smaller or adaptive step; then what the failure names.
std::string failure_remedy(const core::TimeLoopParams& tp, const std::string& failure) {
  std::string r;
  if (tp.max_cutbacks == 0)
    r = "retry a failed step with a smaller dt: time.adapt: true (or time.max_cutbacks: 5), or a "
        "smaller time.dt";
  else
    r = fmt::format(
        "the step failed after {} cut-backs: allow more (time.max_cutbacks) or a smaller "
        "time.dt_min, or start with a smaller time.dt",
        tp.max_cutbacks);
  if (failure.find("inverted") != std::string::npos)
    r += "; a cell inverted: smaller load steps, a finer mesh there, or for a nearly "
         "incompressible solid technology: fbar (quad4, hex8) or quadratic cells";
  else if (failure.find("linear solver failed") != std::string::npos)
    r += "; the linear solver failed: check the boundary conditions (a body free to move makes "
         "the tangent singular) or choose another solver (solver.linear.type)";
  else if (failure.find("coupling") != std::string::npos)
    r += "; the coupling did not converge: a stronger acceleration (coupling.acceleration: "
         "iqn-ils) or coupling.algorithm: monolithic for strong added mass";
  return r;
}

// A run stopped by SIGINT/SIGTERM: where it stopped, what is on disk, how to continue.
void report_stop(const core::TimeLoopResult& result, const RunOptions& opt, const fs::path& out) {
  auto log = core::logger("fsci");
  const std::string name = core::signal_name(result.stop_signal);
  const fs::path cp = out / "checkpoint.h5";
  if (fs::exists(cp)) {
    std::string again = "fsci run " + shell_word(opt.config) + " --restart";
    if (!opt.output_dir.empty()) again += " -o " + shell_word(opt.output_dir);
    for (const auto& o : opt.overrides) again += " --set " + shell_word(o);
    log->warn(
        "interrupted by {} after step {} at t = {:.6g}; checkpoint of that step in {}; "
        "continue with: {}",
        name, result.last_step, result.last_time, cp.string(), again);
  } else {
    log->warn("interrupted by {} before the first step; nothing to continue from", name);
  }
  core::flush_logs();
}

}  // namespace

int run_simulation(const RunOptions& opt) {
  core::configure_logging(opt.quiet     ? core::ConsoleLevel::quiet
                          : opt.verbose ? core::ConsoleLevel::verbose
                                        : core::ConsoleLevel::normal);
  auto log = core::logger("fsci");
  const auto start = std::chrono::steady_clock::now();
  if (!opt.check_only) core::install_stop_handlers();
  Scene scene;
  core::Config config;
  try {
    config = core::Config::load(opt.config, opt.overrides);
    scene = build_scene(config, !opt.check_only);
  } catch (const core::InputError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory while setting up the scene (its meshes, DOF maps and matrix "
                 "patterns); give a coarser mesh, or an iterative linear solver (solver: {linear: "
                 "{type: cg}} for a symmetric structure, {type: gmres} otherwise)\n";
    return 2;
  }
  if (const int sig = core::stop_signal(); sig && !opt.check_only) {
    std::cerr << "fsci: interrupted by " << core::signal_name(sig)
              << " while setting up the scene; nothing was written\n";
    return 128 + sig;
  }
  if (opt.check_only) {
    std::cout << opt.config << ": ok — " << scene.summary << "\n";
    return 0;
  }

  const fs::path out =
      opt.output_dir.empty() ? fs::path("out") / scene.name : fs::path(opt.output_dir);
  const fs::path cp_path = out / "checkpoint.h5";
  core::Checkpoint cp;
  if (opt.restart) {
    if (!fs::exists(cp_path)) {
      std::cerr << "error: --restart: no checkpoint at " << cp_path.string()
                << " (run the scene without --restart first, or pass --output DIR)\n";
      return 1;
    }
    try {
      cp = core::Checkpoint::read(cp_path.string());
    } catch (const std::exception& e) {
      std::cerr << "error: --restart: cannot read " << cp_path.string() << ": " << e.what() << "\n";
      return 1;
    }
    // Before anything in the folder is overwritten: is it this scene's checkpoint?
    if (const auto it = cp.strings.find("scene");
        it != cp.strings.end() && it->second != scene.name) {
      std::cerr << "error: --restart: " << cp_path.string() << " is a checkpoint of scene '"
                << it->second << "', not of '" << scene.name
                << "'; restart from that scene's config, or give this one its own --output\n";
      return 1;
    }
    try {
      for (auto& f : scene.fields) f->load(cp);
    } catch (const std::exception& e) {
      std::cerr << "error: --restart: " << cp_path.string() << " does not fit this scene's fields ("
                << e.what() << "); was the mesh or an element changed since it was written?\n";
      return 1;
    }
    const double end = scene.time.end;
    if (cp.time >= end - 1e-12 * std::max(1.0, std::abs(end))) {
      std::cerr << "fsci: --restart: the checkpoint is at step " << cp.step
                << ", t = " << fmt::format("{:.6g}", cp.time) << ", the end time of the scene ("
                << fmt::format("{:.6g}", end)
                << "); nothing left to run (raise time.end to continue, e.g. --set time.end="
                << fmt::format("{:.6g}", 2 * end - scene.time.start) << ")\n";
      return 0;
    }
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::cerr << "error: cannot create output folder " << out.string() << ": " << ec.message()
              << "\n";
    return 1;
  }
  core::log_to_file((out / "run.log").string(), opt.restart);
  log->info("{}", scene.summary);
  log->info("output folder: {}", out.string());
  log_threads(scene.threads);

  try {
    config.write_resolved((out / "config.yaml").string());
    const std::vector<std::string> columns = monitor_columns(scene);

    int steps_done = 0;
    double t0 = scene.time.start, dt_start = 0.0;
    core::TimeLoopParams tp = scene.time;
    if (scene.coupling) scene.coupling->initialize(t0);
    if (opt.restart) {
      // The fields loaded the checkpoint above; the coupling's state follows its initialize().
      if (scene.coupling) scene.coupling->load(cp);
      steps_done = cp.step;
      t0 = cp.time;
      // A run that was cut back or adapted continues with the step it would have taken next
      // (checkpoints written before time/dt_next existed: grown back from the last step).
      const auto planned = cp.scalars.find("time/dt_next");
      dt_start = planned != cp.scalars.end() && planned->second > 0 ? planned->second
                                                                    : core::next_dt(tp, cp.dt);
      log->info("restarting from step {} at t = {} with dt = {} ({})", cp.step, cp.time, dt_start,
                cp_path.string());
    }
    tp.max_steps = opt.max_steps;  // a count of steps, whatever their length (cut-backs, adapt)
    for (auto& f : scene.fields) f->open_output(out.string(), opt.restart, t0);
    core::CsvMonitor monitor((out / "monitor.csv").string(), columns,
                             opt.restart ? steps_done : -1);
    std::optional<core::CsvMonitor> residuals;
    if (scene.coupling)
      residuals.emplace((out / "coupling.csv").string(),
                        std::vector<std::string>{"iteration", "residual"},
                        opt.restart ? steps_done : -1);
    SceneStepper stepper(scene, monitor, out.string(), residuals ? &*residuals : nullptr, tp.end);
    if (!opt.restart && scene.output.write_fields)
      for (auto& f : scene.fields) f->write_output(t0);  // the initial state

    auto result = core::run_time_loop(tp, stepper, steps_done, t0, "fsci.time", dt_start);
    if (!result.completed) {
      stepper.write_last_good_state();
      if (result.stop_signal) {  // SIGINT/SIGTERM: stopped cleanly, not failed
        report_stop(result, opt, out);
        return 128 + result.stop_signal;
      }
      log->error("run failed: {}", result.failure);
      log->error("last good state: step {} at t = {} (written to {})", result.last_step,
                 result.last_time, out.string());
      log->error("remedy: {}", failure_remedy(tp, result.failure));
      core::flush_logs();
      return 2;
    }
    stepper.write_last_good_state();  // --steps: the output and checkpoint of the last step
    log_resources(start);
    // The result on stdout (kept by -q; `fsci run x.yaml > result.txt` captures it).
    core::log_result(fmt::format("done: {} steps, t = {:.6g}", result.last_step, result.last_time));
    if (const std::string m = stepper.last_row_summary(columns); !m.empty())
      core::log_result(
          fmt::format("last step: {} (all steps: {})", m, (out / "monitor.csv").string()));
    if (scene.reference)
      if (const std::string r = stepper.reference_summary(*scene.reference); !r.empty())
        core::log_result(
            fmt::format("error against the reference ({}): {}", scene.reference->source, r));
  } catch (const core::InputError& e) {
    log->error("{}", e.what());
    core::flush_logs();
    return 1;
  } catch (const std::bad_alloc&) {
    // The estimate let the run start, yet an allocation failed (the machine's other work, or
    // a factor that filled more than estimated).
    log->error(
        "run failed: out of memory (the estimate was {}{}); give a coarser mesh or an "
        "iterative linear solver (solver: {{linear: {{type: cg}}}} or {{type: gmres}})",
        scene.memory.describe(),
        scene.available_memory > 0
            ? " of " + core::format_bytes(scene.available_memory) + " available"
            : "");
    core::flush_logs();
    return 2;
  } catch (const std::exception& e) {
    log->error("run failed: {}", e.what());
    core::flush_logs();
    return 2;
  }
  core::flush_logs();
  return 0;
}

}  // namespace fsci::coupling
