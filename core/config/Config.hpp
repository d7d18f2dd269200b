#pragma once
// YAML configuration with a schema layer. Every value is read through a ConfigNode, which
// checks type, range and allowed words and reports errors as InputError with file:line:column.
// Every key that is read (or asked for) is recorded; Config::check_unknown_keys() then rejects
// keys nobody asked for, with a "did you mean" suggestion among the keys asked for there. A
// required key that is missing beside a misspelling of it is reported as that typo.
//
// Calling order:
//   Config cfg = Config::load("scene.yaml", {"time.dt=0.005", "coupling.algorithm=monolithic"});
//   ConfigNode root = cfg.root();
//   double dt = root.child("time").get_number("dt", Range::positive());
//   ... parse everything into typed parameter structs, build nothing yet ...
//   cfg.check_unknown_keys();             // still before any work
//   cfg.write_resolved(out_dir + "/config.yaml");   // values after overrides and defaults
//
// Defaults: get_*(key, default) writes the default into the tree, so the resolved config shows
// every value the run used.
//
// Typing is strict so a typo never becomes a value: numbers must be plain (not quoted) decimal
// literals; integers are digits only ("2.5" and "1e3" are rejected); booleans are true/false only
// (YAML 1.1's yes/no/on/off are rejected with a hint: YAML 1.2 reads them as strings, so a
// resolved config read elsewhere would change meaning). Paths name sequence elements 0-based:
// "bodies[1].material.E". error(key, msg) prefixes msg with the dotted path of the key;
// sequence(key) of an absent key is empty.
#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/config/InputError.hpp"

namespace fsci::core {

struct Range {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0.0, std::nullopt, true, false}; }
  static Range non_negative() { return {0.0, std::nullopt, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range open_closed(double a, double b) { return {a, b, true, false}; }
  static Range any() { return {}; }
  bool contains(double v) const;
  std::string describe() const;  // "> 0", "in [0, 1]", ...
};

namespace detail {
struct ConfigState;  // shared by all nodes of one Config: file name, used keys, overrides
}

class ConfigNode {
 public:
  ConfigNode() = default;
  ConfigNode(std::shared_ptr<detail::ConfigState> state, YAML::Node node, std::string path);
  // YAML::Node's operator= rebinds the *tree* node it refers to (aliasing two keys); these
  // rebind only the handle, so re-assigning a ConfigNode never edits the config.
  ConfigNode(const ConfigNode&) = default;
  ConfigNode(ConfigNode&&) = default;
  ConfigNode& operator=(const ConfigNode& other);
  ConfigNode& operator=(ConfigNode&& other);
  ~ConfigNode() = default;

  const std::string& path() const { return path_; }       // dotted, "" for the root
  SourceLocation location() const;                        // of this node
  SourceLocation location(const std::string& key) const;  // of a child key (or this node)
  [[noreturn]] void error(const std::string& message) const;
  [[noreturn]] void error(const std::string& key, const std::string& message) const;
  // An error that several keys of this section cause together (end <= start): placed at the
  // latest --set among them if one wrote any, else at the first key; the message names the
  // first key's path.
  [[noreturn]] void error_for(const std::vector<std::string>& keys,
                              const std::string& message) const;

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool has(const std::string& key) const;  // records the key as known
  std::vector<std::string> keys() const;   // in file order; marks none as used
  // Of mutually exclusive keys (dt | steps, file | generator), the one given ("" if none and
  // not required). A --set of one replaces the others given in the file (they are removed from
  // the tree, so the resolved config shows what ran); two given in the file, or by the same
  // --set, is an error; none given, when required, is an error (naming a misspelled key beside
  // it if there is one). `what` follows the list of keys in messages, e.g. " (number of steps)".
  std::string one_of(const std::vector<std::string>& keys, bool required,
                     const std::string& what = "") const;

  // Sub-sections. child() requires the key and a mapping (an empty value counts as an empty
  // mapping); optional_child() returns nothing when the key is absent.
  ConfigNode child(const std::string& key) const;
  std::optional<ConfigNode> optional_child(const std::string& key) const;
  // Sequence elements (for lists of bodies, boundary conditions, ...).
  std::vector<ConfigNode> sequence(const std::string& key) const;
  std::vector<ConfigNode> elements() const;  // this node must be a sequence

  // Scalars. Required unless a default is given.
  double get_number(const std::string& key, const Range& range = Range::any()) const;
  double get_number(const std::string& key, double def, const Range& range = Range::any()) const;
  int get_int(const std::string& key, const Range& range = Range::any()) const;
  int get_int(const std::string& key, int def, const Range& range = Range::any()) const;
  bool get_bool(const std::string& key) const;
  bool get_bool(const std::string& key, bool def) const;
  std::string get_string(const std::string& key) const;
  std::string get_string(const std::string& key, const std::string& def) const;
  // One of `allowed`; the error lists them (and suggests the closest).
  std::string get_word(const std::string& key, const std::vector<std::string>& allowed) const;
  std::string get_word(const std::string& key, const std::vector<std::string>& allowed,
                       const std::string& def) const;
  // Fixed-size or any-size (size < 0) list of numbers.
  std::vector<double> get_numbers(const std::string& key, int size = -1,
                                  const Range& range = Range::any()) const;
  std::vector<double> get_numbers(const std::string& key, const std::vector<double>& def,
                                  int size = -1, const Range& range = Range::any()) const;
  std::vector<std::string> get_strings(const std::string& key) const;

  // Scalar value of this node itself (for sequence elements).
  double as_number(const Range& range = Range::any()) const;
  std::string as_string() const;

  const YAML::Node& yaml() const { return node_; }

 private:
  std::shared_ptr<detail::ConfigState> state_;
  YAML::Node node_;
  std::string path_;
  // The key node's mark (0-based) when this node is the value of a mapping key, else -1:
  // sections report where their key is written, not where their first child is.
  int key_line_ = -1, key_column_ = -1;

  YAML::Node value(const std::string& key) const;  // records the key
  std::string child_path(const std::string& key) const;
  void record(const std::string& key) const;
  detail::ConfigState& state() const;
  std::optional<SourceLocation> override_location(const std::string& path) const;
  SourceLocation value_location(const std::string& key) const;
  SourceLocation self_value_location() const;  // of this node's own value (sequence elements)
  SourceLocation mark_location(const YAML::Mark& mark) const;
  [[noreturn]] void missing(const std::string& key) const;
  // A key written here that nobody asked for and that is a likely misspelling of `key`.
  std::optional<std::string> typo_of(const std::string& key) const;
  [[noreturn]] void typo_error(const std::string& typo, const std::string& key,
                               const std::string& why) const;
  void require_map(const char* what) const;
  void set_default(const std::string& key, const YAML::Node& value) const;
  YAML::Node required(const std::string& key) const;  // the value, or a missing-key error
  // The value if given; otherwise writes `def` as the value and returns nothing.
  std::optional<YAML::Node> given(const std::string& key, const YAML::Node& def) const;
  ConfigNode make_child(const std::string& key, const YAML::Node& value) const;
  ConfigNode make_section(const std::string& key, const YAML::Node& value) const;
  std::vector<double> numbers_of(const YAML::Node& v, const std::string& key, int size,
                                 const Range& range) const;
};

class Config {
 public:
  // Parses the file (malformed YAML -> InputError with the parser's line/column), then applies
  // overrides "a.b.c=value" (value parsed as YAML; a bad override -> InputError naming it).
  static Config load(const std::string& path, const std::vector<std::string>& overrides = {});
  static Config from_string(const std::string& text, const std::string& name = "<string>",
                            const std::vector<std::string>& overrides = {});

  ConfigNode root() const;
  const std::string& file() const;
  // Throws InputError for the first key in the tree that no one read or asked for.
  void check_unknown_keys() const;
  // The tree after overrides and defaults, as YAML text / to a file.
  std::string resolved() const;
  void write_resolved(const std::string& path) const;

 private:
  std::shared_ptr<detail::ConfigState> state_;
};

// Edit distance for "did you mean" suggestions; best match or "" if none is close.
int edit_distance(const std::string& a, const std::string& b);
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace fsci::core
