#pragma once
// What every field's config parser gets besides its own section: the scene's dimension, where
// the config file lives (relative mesh paths), the top-level `solver` section (defaults for
// every field, with optional per-field subsections), the time frame, and whether it is coupled.
#include <optional>
#include <string>

#include "core/config/Config.hpp"

namespace fsci::core {

struct FieldContext {
  int dimension = 2;
  std::string config_dir;            // directory of the scene file ("" = cwd)
  std::optional<ConfigNode> solver;  // top-level `solver:` section, if present
  double t_start = 0.0, t_end = 1.0, dt = 1.0;
  // The scene couples fields (it has a `coupling` section): a field may then take its interface
  // from its partner (the XFEM fluid embeds the structure's surface).
  bool coupled = false;
};

}  // namespace fsci::core
