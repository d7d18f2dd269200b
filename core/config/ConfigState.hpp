#pragma once
// Private to the Config implementation (Config.cpp, ConfigLoad.cpp); not part of the public
// API, include it nowhere else. Holds the state shared by all ConfigNodes of one Config and the
// helpers both halves use: Config.cpp (typed reads through ConfigNode) and ConfigLoad.cpp
// (parsing, overrides, the unknown-key walk) must describe values, name sections, find keys
// and place errors the same way, so these live here once.
#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/config/InputError.hpp"

namespace fsci::core::detail {

struct ConfigState {
  std::string file;
  YAML::Node root;
  std::vector<std::string> overrides;
  std::set<std::string> asked;  // full paths of every key read or asked for
  // Keys asked for per section, indices stripped ("bodies[].material"), in the order asked:
  // the candidates for "did you mean", shared by all elements of a list.
  std::map<std::string, std::vector<std::string>> asked_in;
  std::map<std::string, std::string> overridden;  // path -> "--set a.b=c" that wrote it
  std::map<std::string, int> override_rank;       // path -> index of that --set (later wins)
  std::map<std::string, std::string> removed;     // path -> "--set a.b=null" that removed it
  std::set<std::string> defaulted;                // paths whose value is a written default
};

// What the user wrote, for messages: "'abc'", "a list", "an empty value", ...
std::string describe(const YAML::Node& v);
std::string join(const std::vector<std::string>& words);  // "a, b, c"
std::string section_phrase(const std::string& path);      // "in section 'a.b'" / "at the top level"
// "bodies[1].material" -> "bodies[].material": all elements of a list share their key names.
std::string generic_path(const std::string& path);
// Throws InputError at loc; msg is prefixed with path unless it already names it.
[[noreturn]] void fail(const SourceLocation& loc, const std::string& path, const std::string& msg);

struct Entry {
  YAML::Node key, value;
};
// The key/value pair of `key` in a mapping (none for a non-map or an absent key).
std::optional<Entry> find_entry(const YAML::Node& map, const std::string& key);
// 1-based file:line:column of a yaml-cpp mark ({file, 0, 0} for a null mark).
SourceLocation at_mark(const std::string& file, const YAML::Mark& m);
// The "--set ..." that wrote path or one of its parents, if any.
std::optional<SourceLocation> find_override(const ConfigState& s, const std::string& path);
// Index of that --set among the overrides (-1: the value comes from the file).
int override_rank(const ConfigState& s, const std::string& path);
// True for p == path or p inside it ("a.b" is inside "a"; so are "a[0]" and "a.b.c").
bool is_inside(const std::string& p, const std::string& path);

}  // namespace fsci::core::detail
