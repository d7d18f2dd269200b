#include "coupling/Scene.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/config/SolverConfig.hpp"
#include "core/log/Log.hpp"
#include "coupling/CouplingFactory.hpp"
#include "coupling/StructureContact.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::coupling {

namespace {

std::vector<std::string> kind_names() {
  std::vector<std::string> n;
  for (const auto& k : field_kinds()) n.push_back(k.name);
  return n;
}

// At most this many steps, given as `steps` or implied by `dt`: a run of more does not end.
constexpr double kMaxSteps = 1e9;

core::TimeLoopParams parse_time(const core::ConfigNode& t) {
  core::TimeLoopParams p;
  p.start = t.get_number("start", 0.0);
  p.end = t.get_number("end");
  if (p.end <= p.start) t.error_for({"end", "start"}, "time.end must be greater than time.start");
  const double span = p.end - p.start;
  if (!std::isfinite(span))
    t.error_for({"end", "start"}, "time.end - time.start overflows; give a smaller time span");
  const std::string step_key = t.one_of({"dt", "steps"}, true, " (number of steps)");
  if (step_key == "dt") {
    p.dt = t.get_number("dt", core::Range::positive());
    if (const double n = span / p.dt; n > kMaxSteps)
      t.error_for({"dt", "end", "start"},
                  fmt::format("dt = {:.6g} gives {} steps over [{:.6g}, {:.6g}]; at most 1e9 steps "
                              "are allowed (give a larger dt or a shorter time span)",
                              p.dt, std::isfinite(n) ? fmt::format("{:.3g}", n) : "over 1e308",
                              p.start, p.end));
  } else {
    p.dt = span / t.get_int("steps", core::Range::closed(1, kMaxSteps));
  }
  // Below this the time values cannot tell one step from the next.
  const double resolution = 1e-12 * std::max(std::abs(p.start), std::abs(p.end));
  if (p.dt < resolution)
    t.error_for({step_key, "start", "end"},
                fmt::format("the time step {:.6g} is below the resolution of time values near "
                            "t = {:.6g} ({:.3g}); shift time.start towards 0 or give a larger step",
                            p.dt, std::max(std::abs(p.start), std::abs(p.end)), resolution));
  // Adaptive stepping: `adapt: true` (the defaults) or a map of them; cut-backs on by default.
  const bool adapt_map = t.has("adapt") && t.yaml()["adapt"].IsMap();
  if (adapt_map || (t.has("adapt") && t.get_bool("adapt"))) {
    p.easy_iterations = 4;
    p.grow_factor = 1.5;
    p.dt_max = p.dt;
    if (adapt_map) {
      const core::ConfigNode a = t.child("adapt");
      p.easy_iterations = a.get_int("easy_iterations", 4, core::Range::closed(1, 1000));
      p.grow_factor = a.get_number("grow_factor", 1.5, core::Range{1.0, 10.0, true, false});
      p.dt_max = a.get_number("dt_max", p.dt, core::Range::positive());
      if (p.dt_max < p.dt)
        a.error_for({"dt_max"}, fmt::format("dt_max = {:.6g} is below the initial time step {:.6g}",
                                            p.dt_max, p.dt));
    }
  }
  p.max_cutbacks = t.get_int("max_cutbacks", p.adaptive() ? 5 : 0, core::Range::closed(0, 50));
  p.cutback_factor = t.get_number("cutback_factor", 0.5, core::Range{0.0, 1.0, true, true});
  p.dt_min = t.get_number("dt_min", 0.0, core::Range::non_negative());
  if (p.dt_min > p.dt)
    t.error_for({"dt_min", step_key},
                fmt::format("dt_min = {:.6g} exceeds the time step {:.6g}", p.dt_min, p.dt));
  return p;
}

}  // namespace

Scene build_scene(const core::Config& config, bool build_fields) {
  const core::ConfigNode root = config.root();
  Scene scene;
  scene.name = root.get_string("scene");
  if (scene.name.empty() || scene.name.find('/') != std::string::npos)
    root.error("scene", "the scene name must be a non-empty word without '/'");
  scene.dimension = root.get_int("dimension", core::Range::closed(2, 3));
  scene.time = parse_time(root.child("time"));

  if (auto out = root.optional_child("output")) {
    scene.output.every = out->get_int("every", 1, core::Range::closed(0, 1e9));
    scene.output.checkpoint_every =
        out->get_int("checkpoint_every", 10, core::Range::closed(0, 1e9));
    scene.output.write_fields = out->get_bool("fields", true);
  }

  core::FieldContext ctx;
  ctx.dimension = scene.dimension;
  ctx.config_dir = std::filesystem::path(config.file()).parent_path().string();
  ctx.solver = root.optional_child("solver");
  scene.threads = core::parse_threads(ctx.solver);
  ctx.t_start = scene.time.start;
  ctx.t_end = scene.time.end;
  ctx.dt = scene.time.dt;
  ctx.coupled = root.has("coupling");

  const core::ConfigNode fields = root.child("fields");
  const auto names = fields.keys();
  if (names.empty()) fields.error("the scene names no field (structure, fluid)");
  auto known = kind_names();
  known.push_back("contact");
  std::vector<std::pair<const FieldKind*, std::shared_ptr<void>>> parsed;
  for (const auto& name : names) {
    if (name == "contact") continue;  // joins the structure's Newton loop (StructureContact.hpp)
    const FieldKind* kind = nullptr;
    for (const auto& k : field_kinds())
      if (k.name == name) kind = &k;
    if (!kind) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      std::string hint = core::closest_match(name, known);
      fields.error(name, "unknown field '" + name + "'; available: " + list +
                             (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
    }
    parsed.emplace_back(kind, kind->parse(fields.child(name), ctx));
  }
  std::shared_ptr<void> structure_handle;
  for (const auto& [kind, handle] : parsed)
    if (kind->name == "structure") structure_handle = handle;
  const std::shared_ptr<void> contact = parse_structure_contact(fields, structure_handle, ctx);
  auto find =
      [&](const std::string& name) -> const std::pair<const FieldKind*, std::shared_ptr<void>>* {
    for (const auto& p : parsed)
      if (p.first->name == name) return &p;
    return nullptr;
  };
  if (root.has("coupling")) {
    const core::ConfigNode c = root.child("coupling");
    scene.coupling_params = parse_coupling(c);
    // The coupled pair and its interface, checked before any field is built.
    const auto* s = find("structure");
    const auto* f = find("fluid");
    if (!s || !f)
      root.error("coupling", std::string("a 'coupling' section couples fields.structure and "
                                         "fields.fluid, but the scene has no ") +
                                 (!s ? "structure" : "fluid") + " field");
    const auto ss = s->first->surface(s->second);
    // A fluid that embeds the structure's surface (XFEM) has it as its own: matching nodes.
    bool embedded = false;
    try {
      embedded = ss && f->first->embed_surface && f->first->embed_surface(f->second, *ss);
    } catch (const std::invalid_argument& e) {
      fields.child("structure")
          .error("interface",
                 std::string("the XFEM fluid cannot embed this interface: ") + e.what());
    }
    if (embedded && scene.coupling_params->mapping.kind != MappingKind::matching)
      c.error("mapping",
              "the XFEM fluid embeds the structure's own interface surface, so both sides have "
              "the same nodes: use mapping: matching (the default)");
    const auto fs = f->first->surface(f->second);
    if (!ss || !fs)
      root.error("coupling", std::string("the coupling needs the interface on both sides, but ") +
                                 (!ss ? "fields.structure" : "fields.fluid") +
                                 " names no 'interface' (the boundary tag of its side of the "
                                 "coupling surface, e.g. interface: " +
                                 (!ss ? "wet" : "flag") + ")");
    if (ss->face_type != fs->face_type &&
        scene.coupling_params->mapping.kind == MappingKind::matching)
      c.error("mapping", "the two interfaces have different face types (" +
                             std::string(core::cell_name(ss->face_type)) + ", " +
                             std::string(core::cell_name(fs->face_type)) +
                             "): they cannot match node for node; use mapping: nearest-projection "
                             "or rbf");
    try {
      build_mapping(scene.coupling_params->mapping, *ss, *fs);
    } catch (const MappingError& e) {
      c.error("mapping", std::string("interface mapping from the structure's '") +
                             ss->tags.front() + "' to the fluid's '" + fs->tags.front() +
                             "': " + e.what());
    }
    if (scene.coupling_params->algorithm == CouplingAlgorithmKind::monolithic) {
      // The coupled Newton takes the fields' own blocks (Monolithic.hpp).
      for (const auto* side : {s, f})
        if (side->first->monolithic_refusal) {
          const std::string why = side->first->monolithic_refusal(side->second);
          if (!why.empty()) c.error("algorithm", why);
        }
    }
  } else if (parsed.size() > 1) {
    root.error("fields", "the scene names " + std::to_string(parsed.size()) +
                             " fields but no 'coupling' section that says how they interact");
  }
  scene.reference = parse_reference(root);
  // Before any work: every key in the file must have been asked for.
  config.check_unknown_keys();

  // time.dt against the fields' physical time scales: far below one is a mistake of units or
  // of a digit (warned), or a run that cannot resolve anything (rejected).
  for (const auto& [kind, handle] : parsed) {
    if (!kind->time_scale) continue;
    const auto scale = kind->time_scale(handle, scene.time);
    if (!scale) continue;
    const core::DtCheck dc = core::check_dt(*scale, scene.time.dt);
    if (dc.reject) {
      const core::ConfigNode t = root.child("time");
      t.error_for({t.has("dt") ? "dt" : "steps"}, dc.message);
    }
    if (!dc.message.empty()) core::logger("fsci")->warn("time.dt: {}", dc.message);
  }

  // Before anything large is allocated: will the fields fit in memory?
  for (const auto& [kind, handle] : parsed)
    if (kind->estimate) scene.memory += kind->estimate(handle);
  scene.available_memory = core::available_memory_bytes();
  if (scene.available_memory > 0 && scene.memory.total() > scene.available_memory)
    root.error("fields",
               "this scene needs about " + scene.memory.describe() + " and " +
                   core::format_bytes(scene.available_memory) +
                   " are available; give a coarser mesh (fewer cells, a lower element order) or "
                   "an iterative linear solver, whose preconditioner is smaller than a direct "
                   "factor (solver: {linear: {type: cg}} for a symmetric structure, {type: "
                   "gmres, ilut_fill_factor: 2} otherwise)");

  if (build_fields) {
    for (auto& [kind, handle] : parsed) {
      scene.fields.push_back(kind->build(handle));
      if (kind->name == "structure") attach_structure_contact(*scene.fields.back(), contact);
    }
    if (scene.coupling_params) {
      core::Field* structure = nullptr;
      core::Field* fluid = nullptr;
      for (auto& fld : scene.fields) {
        if (fld->name() == "structure") structure = fld.get();
        if (fld->name() == "fluid") fluid = fld.get();
      }
      scene.coupling = make_coupling(*scene.coupling_params, *structure, *fluid, scene.dimension);
    }
    if (scene.reference) check_reference_columns(root, *scene.reference, monitor_columns(scene));
  }
  scene.summary =
      fmt::format("scene '{}', {}D, t in [{:.6g}, {:.6g}], dt = {:.6g}, fields:", scene.name,
                  scene.dimension, scene.time.start, scene.time.end, scene.time.dt);
  for (const auto& [kind, handle] : parsed) scene.summary += " " + kind->name;
  if (contact) scene.summary += " + contact";
  if (scene.coupling_params) {
    const auto& c = *scene.coupling_params;
    scene.summary += std::string(", coupling: ") + algorithm_word(c.algorithm);
    if (c.algorithm == CouplingAlgorithmKind::dirichlet_neumann)
      scene.summary += std::string(" ") + scheme_word(c.scheme) + ", acceleration " +
                       acceleration_word(c.acceleration.kind);
    scene.summary += std::string(", mapping ") + mapping_word(c.mapping.kind);
  }
  if (scene.memory.total() > 0)
    scene.summary += "; memory estimate " + scene.memory.describe() +
                     (scene.available_memory > 0
                          ? " of " + core::format_bytes(scene.available_memory) + " available"
                          : "");
  return scene;
}

std::vector<std::string> monitor_columns(const Scene& scene) {
  std::vector<std::string> columns = {"iterations"};
  if (scene.coupling)
    for (auto& c : scene.coupling->monitor_columns()) columns.push_back(c);
  for (auto& f : scene.fields)
    for (auto& c : f->monitor_columns()) columns.push_back(c);
  columns.push_back("dofs");
  columns.push_back("wall_time");
  return columns;
}

}  // namespace fsci::coupling
