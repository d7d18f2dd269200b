#pragma once
// A scene is what one config describes: its name and dimension, the time frame, the fields the
// config names (and only those), and the output cadence. build_scene() parses the whole config
// first — every field's section, meshes, boundary tags, solver settings — and rejects unknown
// keys, so bad input stops before anything is assembled; then it builds the fields.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/field/Field.hpp"
#include "core/field/FieldContext.hpp"
#include "core/la/ThreadPlan.hpp"
#include "core/time/TimeLoop.hpp"
#include "core/time/TimeScale.hpp"
#include "core/util/MemoryEstimate.hpp"
#include "coupling/CouplingAlgorithm.hpp"
#include "coupling/CouplingParams.hpp"
#include "coupling/SceneReference.hpp"

namespace fsci::coupling {

struct OutputParams {
  int every = 1;              // write fields every N accepted steps (0 = only the last)
  int checkpoint_every = 10;  // checkpoint every N steps (and always at the end)
  bool write_fields = true;
};

struct Scene {
  std::string name;
  int dimension = 2;
  core::TimeLoopParams time;
  OutputParams output;
  core::ThreadRequest threads;  // solver.threads (the run applies it before the first step)
  std::vector<std::unique_ptr<core::Field>> fields;
  // Present when the config has a `coupling` section (built after the fields).
  std::optional<CouplingParams> coupling_params;
  std::unique_ptr<CouplingAlgorithm> coupling;
  std::optional<SceneReference> reference;  // the config's `reference:` block
  std::string summary;                      // one paragraph for `fsci check` and run.log
  core::MemoryEstimate memory;              // of all fields, before they are built
  double available_memory = 0;              // bytes (0: unknown)
};

// Parses and validates everything (throws core::InputError), including the coupling: both
// fields name an interface (or the fluid embeds the structure's: FieldKind::embed_surface) and
// the mapping finds a partner for every node; estimates the memory
// the fields will need and rejects a scene that does not fit in the available memory (an
// InputError at `fields` with the estimate and a remedy); then, if `build_fields`, builds the
// fields and the coupling algorithm (`fsci check` stops after validation).
// A `reference:` block is parsed with the rest; its columns are checked against the monitor
// columns once the fields are built.
Scene build_scene(const core::Config& config, bool build_fields = true);

// The columns of monitor.csv after step and time: iterations, the coupling's and the fields'
// columns, dofs (the fields' unknowns, prescribed ones included), wall_time. Needs the fields.
std::vector<std::string> monitor_columns(const Scene& scene);

// The registry of field kinds: a parse phase (all InputErrors) and a build phase per kind.
// Fields register in FieldRegistry.cpp; the scene builder builds only those the config names.
struct FieldKind {
  std::string name;  // "structure", "fluid"
  // Parses the section; returns an opaque handle that build() turns into the field.
  std::function<std::shared_ptr<void>(const core::ConfigNode&, const core::FieldContext&)> parse;
  std::function<std::unique_ptr<core::Field>(std::shared_ptr<void>)> build;
  // The memory the field will need, from its parsed section (meshes, unknowns, solver); may be
  // empty for kinds without an estimate.
  std::function<core::MemoryEstimate(const std::shared_ptr<void>&)> estimate;
  // The interface surface the parsed section describes (reference configuration, the field's
  // node numbering), or nothing when the section names no interface.
  std::function<std::optional<core::InterfaceSurface>(const std::shared_ptr<void>&)> surface;
  // Why the parsed section cannot take part in the monolithic coupling ("" when it can).
  std::function<std::string(const std::shared_ptr<void>&)> monolithic_refusal;
  // The field's physical time scale over the scene's time frame (core/time/TimeScale.hpp), or
  // nothing (statics, stationary flow): time.dt far below it is warned about or rejected.
  std::function<std::optional<core::TimeScale>(const std::shared_ptr<void>&,
                                               const core::TimeLoopParams&)>
      time_scale;
  // A field that embeds its coupling partner's surface (the XFEM fluid: the structure's interface
  // cuts its fixed mesh) takes the partner's surface here, before it is built, and returns true;
  // its surface() is then that same surface (same nodes: the mapping is the identity). Empty or
  // false: the field has its own interface. Throws std::invalid_argument for a surface it cannot
  // embed (the scene builder reports it at fields.structure.interface).
  std::function<bool(const std::shared_ptr<void>&, const core::InterfaceSurface&)> embed_surface;
};
const std::vector<FieldKind>& field_kinds();

}  // namespace fsci::coupling
