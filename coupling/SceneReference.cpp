#include "coupling/SceneReference.hpp"

#include <algorithm>
#include <cmath>

namespace fsci::coupling {

const ReferenceValue* SceneReference::find(const std::string& column) const {
  for (const auto& v : values)
    if (v.column == column) return &v;
  return nullptr;
}

std::optional<SceneReference> parse_reference(const core::ConfigNode& root) {
  const auto block = root.optional_child("reference");
  if (!block) return std::nullopt;
  SceneReference ref;
  ref.source = block->get_string("source");
  if (ref.source.empty())
    block->error("source", "name where the reference values come from (a paper, a data set)");
  const core::ConfigNode values = block->child("values");
  const std::vector<std::string> keys = values.keys();
  if (keys.empty()) block->error("values", "give at least one value: {COLUMN: number, ...}");
  for (const auto& k : keys) {
    ReferenceValue v;
    v.column = k;
    v.source = ref.source;
    if (values.yaml()[k].IsMap()) {
      const core::ConfigNode one = values.child(k);
      v.value = one.get_number("value");
      v.source = one.get_string("source", ref.source);
    } else {
      v.value = values.get_number(k);
    }
    ref.values.push_back(v);
  }
  return ref;
}

void check_reference_columns(const core::ConfigNode& root, const SceneReference& ref,
                             const std::vector<std::string>& columns) {
  const core::ConfigNode values = root.child("reference").child("values");
  for (const auto& v : ref.values) {
    if (std::find(columns.begin(), columns.end(), v.column) != columns.end()) continue;
    std::string list;
    for (const auto& c : columns) list += (list.empty() ? "" : ", ") + c;
    values.error(v.column, "the scene monitors no column '" + v.column + "'; its columns: " + list);
  }
}

double reference_error(double q, double ref) {
  return ref == 0 ? q - ref : (q - ref) / std::abs(ref);
}

}  // namespace fsci::coupling
