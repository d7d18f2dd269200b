#pragma once
// A config word <-> enum table: the coupling's kinds (acceleration, predictor, mapping) each
// name their enumerators by the word the config uses, in one constexpr array, and these two
// look-ups read it both ways.
//   constexpr std::pair<Kind, const char*> kWords[] = {{Kind::a, "a"}, {Kind::b, "b"}};
//   word_of(kWords, Kind::b) == "b";   kind_of(kWords, "a", k) -> true, k == Kind::a
#include <cstddef>
#include <string>
#include <utility>

namespace fsci::core {

// The word of `kind`, or "?" when the table does not hold it.
template <class E, std::size_t N>
const char* word_of(const std::pair<E, const char*> (&table)[N], E kind) {
  for (const auto& [k, w] : table)
    if (k == kind) return w;
  return "?";
}

// Sets `out` to the enumerator named `word`; false (out untouched) when no entry has it.
template <class E, std::size_t N>
bool kind_of(const std::pair<E, const char*> (&table)[N], const std::string& word, E& out) {
  for (const auto& [k, w] : table)
    if (word == w) {
      out = k;
      return true;
    }
  return false;
}

}  // namespace fsci::core
