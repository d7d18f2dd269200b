#pragma once
// Shared set-up of the fuzz targets: quiet logging (the fuzzer's own output stays readable), a
// small memory budget, so that a mutated mesh size is refused by the memory guard at once
// instead of spending the fuzzer's time building a large mesh (core/util/MemoryEstimate.hpp),
// and the walk that reads a config the way the parsers do.
#include <cstdlib>
#include <string>

#include "core/config/Config.hpp"
#include "core/log/Log.hpp"
#include "core/mesh/MeshFromConfig.hpp"

namespace fsci::fuzz {

inline void set_up() {
  setenv("FSCI_MEMORY_AVAILABLE", "4M", 1);
  core::configure_logging(core::ConsoleLevel::quiet);
}

inline std::string text(const unsigned char* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Reads every value below `n` as the parsers may: each scalar as a number, an integer, a bool
// and a string, each list as numbers and strings, each `mesh` section with the mesh generators
// or the .msh reader; every InputError is the expected answer to bad input.
inline void walk(const core::ConfigNode& n, int dim, const std::string& dir, int depth = 0) {
  if (depth > 32) return;
  for (const std::string& key : n.keys()) {
    try {
      const YAML::Node v = n.yaml()[key];
      // A key that does not look itself up again (a null or non-scalar key, which keys() gives
      // as text) has no node: the parsers report such keys (check_unknown_keys, "keys must be
      // plain words"); the walk skips them instead of asking an invalid node its type.
      if (!v.IsDefined()) continue;
      if (v.IsMap()) {
        const core::ConfigNode c = n.child(key);
        if (key == "mesh") (void)core::mesh_from_config(c, dim, dir);
        walk(c, dim, dir, depth + 1);
      } else if (v.IsSequence()) {
        for (const auto& e : n.sequence(key)) {
          if (e.is_map()) walk(e, dim, dir, depth + 1);
          try {
            (void)e.as_number();
          } catch (const core::InputError&) {
          }
        }
        try {
          (void)n.get_numbers(key);
        } catch (const core::InputError&) {
        }
        (void)n.get_strings(key);
      } else {
        for (int kind = 0; kind < 4; ++kind) try {
            if (kind == 0) (void)n.get_number(key, core::Range::positive());
            if (kind == 1) (void)n.get_int(key, core::Range::closed(-5, 1e9));
            if (kind == 2) (void)n.get_bool(key);
            if (kind == 3) (void)n.get_string(key);
          } catch (const core::InputError&) {
          }
      }
    } catch (const core::InputError&) {
    }
  }
}

// A whole scene as the core reads it: the tree, every mesh, the unknown-key check and the
// resolved text.
inline void read_scene(const core::Config& config, const std::string& dir) {
  const core::ConfigNode root = config.root();
  int dim = 2;
  try {
    dim = root.get_int("dimension", 2, core::Range::closed(2, 3));
  } catch (const core::InputError&) {
  }
  walk(root, dim, dir);
  try {
    config.check_unknown_keys();
  } catch (const core::InputError&) {
  }
  (void)config.resolved();
}

}  // namespace fsci::fuzz
