#pragma once
// A scene's `reference:` block: published or exact values of its monitor columns, with the
// source they come from. `fsci run` prints the last step's relative error against them;
// `fsci bench accuracy` measures every run of a study against them.
//
//   reference:
//     source: "Schäfer & Turek 1996; John & Matthies 2001 high-accuracy values"
//     values:
//       c_d: 5.57953523384                       # a number, or
//       c_l: {value: 0.010618948146, source: "Nabh 1998"}   # with its own source
//
// Calling order: parse_reference(root) while the config is parsed (before check_unknown_keys);
// check_reference_columns() once the fields are built and their monitor columns known.
#include <optional>
#include <string>
#include <vector>

#include "core/config/Config.hpp"

namespace fsci::coupling {

struct ReferenceValue {
  std::string column;
  double value = 0;
  std::string source;  // the value's own source, else the block's
};

struct SceneReference {
  std::string source;
  std::vector<ReferenceValue> values;  // in file order
  const ReferenceValue* find(const std::string& column) const;
};

// The block, or nothing when the config has none (InputError for a malformed one).
std::optional<SceneReference> parse_reference(const core::ConfigNode& root);

// InputError at reference.values.<column> for a column the scene does not monitor.
void check_reference_columns(const core::ConfigNode& root, const SceneReference& ref,
                             const std::vector<std::string>& columns);

// Relative error (q - ref) / |ref|, or the absolute error q - ref when ref is 0.
double reference_error(double q, double ref);

}  // namespace fsci::coupling
