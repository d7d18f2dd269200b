// Schema layer over yaml-cpp, the reading half: Range, the ConfigNode bookkeeping (known-key
// recording, source locations, defaults), structure (sections, lists) and scalar getters, and
// the typed checks of one value (number, integer, bool, string, word). The helpers shared with
// ConfigLoad.cpp (loading, overrides, unknown keys, Config, suggestions) are defined here and
// declared in ConfigState.hpp.
//
// Pitfall this file avoids everywhere: `YAML::Node a = ...; a = b;` rebinds the tree node `a`
// refers to, so handles are only ever copy-constructed or reset(), never assigned.
#include "core/config/Config.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/config/ConfigState.hpp"

namespace fsci::core {

namespace {

std::string format_number(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Decimal literal with optional sign and exponent; no hex, no inf/nan spelled as words.
bool parse_double(const std::string& s, double& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  const char* first = (b != e && *b == '-') ? b + 1 : b;
  // from_chars also reads "inf", "nan" and "+-1"; none of them is a config number.
  if (first == e || !(std::isdigit(static_cast<unsigned char>(*first)) || *first == '.'))
    return false;
  const auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

enum class IntParse { ok, not_int, too_large };
IntParse parse_int(const std::string& s, int& out) {
  size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (i == s.size()) return IntParse::not_int;
  for (size_t k = i; k < s.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(s[k]))) return IntParse::not_int;
  long long v = 0;
  const char* b = s.data() + (s[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(b, s.data() + s.size(), v);
  if (r.ec != std::errc() || v > std::numeric_limits<int>::max() ||
      v < std::numeric_limits<int>::min())
    return IntParse::too_large;
  out = static_cast<int>(v);
  return IntParse::ok;
}

std::string quote(const std::string& s) {
  return "'" + (s.size() > 60 ? s.substr(0, 57) + "..." : s) + "'";
}

std::string parent_path(const std::string& path) {
  const size_t cut = path.find_last_of(".[");
  return cut == std::string::npos ? std::string() : path.substr(0, cut);
}

// Callers write messages like "mesh file 'x' does not exist"; the path is prepended unless the
// message already names it.
std::string with_path(const std::string& path, const std::string& msg) {
  if (path.empty()) return msg;
  if (path.find_first_of(".[") != std::string::npos && msg.find(path) != std::string::npos)
    return msg;
  return path + ": " + msg;
}

}  // namespace

// --- helpers shared with ConfigLoad.cpp ------------------------------------------------------

namespace detail {

std::string describe(const YAML::Node& v) {
  if (!v.IsDefined()) return "nothing";
  switch (v.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Scalar:
      return quote(v.Scalar());
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a section (key: value lines)";
    default:
      return "nothing";
  }
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
  return s;
}

std::string section_phrase(const std::string& path) {
  return path.empty() ? "at the top level" : "in section '" + path + "'";
}

// "bodies[1].material" -> "bodies[].material": all elements of a list share their key names.
std::string generic_path(const std::string& path) {
  std::string g;
  bool in_index = false;
  for (char c : path) {
    if (c == '[') in_index = true, g += "[]";
    if (!in_index) g += c;
    if (c == ']') in_index = false;
  }
  return g;
}

[[noreturn]] void fail(const SourceLocation& loc, const std::string& path, const std::string& msg) {
  throw InputError(loc, with_path(path, msg));
}

std::optional<Entry> find_entry(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return std::nullopt;
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return Entry{it->first, it->second};
  return std::nullopt;
}

SourceLocation at_mark(const std::string& file, const YAML::Mark& m) {
  if (m.is_null() || m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

std::optional<SourceLocation> find_override(const ConfigState& s, const std::string& path) {
  if (s.overridden.empty()) return std::nullopt;
  for (std::string p = path;; p = parent_path(p)) {
    if (auto it = s.overridden.find(p); it != s.overridden.end())
      return SourceLocation{it->second, 0, 0};
    if (p.empty()) return std::nullopt;
  }
}

int override_rank(const ConfigState& s, const std::string& path) {
  if (s.override_rank.empty()) return -1;
  for (std::string p = path;; p = parent_path(p)) {
    if (auto it = s.override_rank.find(p); it != s.override_rank.end()) return it->second;
    if (p.empty()) return -1;
  }
}

bool is_inside(const std::string& p, const std::string& path) {
  if (path.empty()) return true;
  if (p.size() < path.size() || p.compare(0, path.size(), path) != 0) return false;
  return p.size() == path.size() || p[path.size()] == '.' || p[path.size()] == '[';
}

}  // namespace detail

using namespace detail;

namespace {

// --- typed checks of one value --------------------------------------------------------------

constexpr double kMaxMagnitude = 1e100;

double check_number(const YAML::Node& v, const std::string& path, const SourceLocation& loc,
                    const Range& range) {
  if (!v.IsScalar()) fail(loc, path, "expected a number, got " + describe(v));
  const std::string& s = v.Scalar();
  if (v.Tag() == "!")
    fail(loc, path,
         "expected a number, got the quoted string " + quote(s) + " (remove the quotes)");
  double d = 0;
  if (!parse_double(s, d)) fail(loc, path, "expected a number, got " + quote(s));
  if (!std::isfinite(d)) fail(loc, path, "expected a finite number, got " + quote(s));
  // No input needs more; products of larger values overflow (E = 1e308 made the stiffness
  // matrix infinite and the solver report a "singular matrix" instead of naming the input).
  if (std::abs(d) > kMaxMagnitude)
    fail(loc, path,
         "got " + s +
             "; values beyond 1e100 in magnitude are not accepted (products of such "
             "values overflow double precision); give the value in other units");
  if (!range.contains(d)) fail(loc, path, "must be " + range.describe() + ", got " + s);
  return d;
}

int check_int(const YAML::Node& v, const std::string& path, const SourceLocation& loc,
              const Range& range) {
  if (!v.IsScalar()) fail(loc, path, "expected an integer, got " + describe(v));
  const std::string& s = v.Scalar();
  if (v.Tag() == "!")
    fail(loc, path,
         "expected an integer, got the quoted string " + quote(s) + " (remove the quotes)");
  int i = 0;
  switch (parse_int(s, i)) {
    case IntParse::not_int:
      fail(loc, path, "expected an integer, got " + quote(s));
    case IntParse::too_large:
      fail(loc, path, "expected an integer, got " + quote(s) + " (too large for an int)");
    case IntParse::ok:
      break;
  }
  if (!range.contains(i)) fail(loc, path, "must be " + range.describe() + ", got " + s);
  return i;
}

bool check_bool(const YAML::Node& v, const std::string& path, const SourceLocation& loc) {
  if (!v.IsScalar()) fail(loc, path, "expected true or false, got " + describe(v));
  const std::string& s = v.Scalar();
  if (v.Tag() != "!") {
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  std::string lower = s;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* w : {"yes", "on", "y"})
    if (lower == w) fail(loc, path, "expected true or false, got " + quote(s) + " (write true)");
  for (const char* w : {"no", "off", "n"})
    if (lower == w) fail(loc, path, "expected true or false, got " + quote(s) + " (write false)");
  fail(loc, path, "expected true or false, got " + describe(v));
}

std::string check_string(const YAML::Node& v, const std::string& path, const SourceLocation& loc) {
  if (v.IsScalar()) return v.Scalar();
  fail(
      loc, path,
      "expected a string, got " + describe(v) + (v.IsNull() ? " (write '' for an empty one)" : ""));
}

std::string check_word(const YAML::Node& v, const std::string& path, const SourceLocation& loc,
                       const std::vector<std::string>& allowed) {
  if (!v.IsScalar()) fail(loc, path, "must be one of: " + join(allowed) + "; got " + describe(v));
  const std::string& s = v.Scalar();
  if (std::find(allowed.begin(), allowed.end(), s) != allowed.end()) return s;
  const std::string hint = closest_match(s, allowed);
  fail(loc, path,
       "must be one of: " + join(allowed) + " (got " + quote(s) + ")" +
           (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
}

}  // namespace

// --- Range -----------------------------------------------------------------------------------

bool Range::contains(double v) const {
  if (lo && (lo_open ? !(v > *lo) : !(v >= *lo))) return false;
  if (hi && (hi_open ? !(v < *hi) : !(v <= *hi))) return false;
  return true;
}

std::string Range::describe() const {
  if (lo && hi)
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(*lo) + ", " +
           format_number(*hi) + (hi_open ? ")" : "]");
  if (lo) return (lo_open ? "> " : ">= ") + format_number(*lo);
  if (hi) return (hi_open ? "< " : "<= ") + format_number(*hi);
  return "any number";
}

// --- ConfigNode: bookkeeping -----------------------------------------------------------------

ConfigNode::ConfigNode(std::shared_ptr<detail::ConfigState> state, YAML::Node node,
                       std::string path)
    : state_(std::move(state)), node_(node), path_(std::move(path)) {}

ConfigNode& ConfigNode::operator=(const ConfigNode& other) {
  if (this == &other) return *this;
  state_ = other.state_;
  node_.reset(other.node_);
  path_ = other.path_;
  key_line_ = other.key_line_;
  key_column_ = other.key_column_;
  return *this;
}

ConfigNode& ConfigNode::operator=(ConfigNode&& other) {
  return *this = static_cast<const ConfigNode&>(other);
}

detail::ConfigState& ConfigNode::state() const {
  if (!state_) throw std::logic_error("ConfigNode used without a Config");
  return *state_;
}

std::string ConfigNode::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigNode::record(const std::string& key) const {
  auto& s = state();
  s.asked.insert(child_path(key));
  auto& keys = s.asked_in[generic_path(path_)];
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
}

std::optional<SourceLocation> ConfigNode::override_location(const std::string& path) const {
  return find_override(state(), path);
}

SourceLocation ConfigNode::mark_location(const YAML::Mark& mark) const {
  return at_mark(state().file, mark);
}

SourceLocation ConfigNode::location() const {
  if (auto o = override_location(path_)) return *o;
  if (key_line_ >= 0) return {state().file, key_line_ + 1, key_column_ + 1};
  return mark_location(node_.Mark());
}

SourceLocation ConfigNode::location(const std::string& key) const {
  if (auto o = override_location(child_path(key))) return *o;
  if (auto e = find_entry(node_, key)) return mark_location(e->key.Mark());
  return location();
}

SourceLocation ConfigNode::value_location(const std::string& key) const {
  if (auto o = override_location(child_path(key))) return *o;
  if (auto e = find_entry(node_, key)) {
    // An empty value's mark is wherever the parser went next; the key is where the user looks.
    if (!e->value.IsNull() && !e->value.Mark().is_null()) return mark_location(e->value.Mark());
    return mark_location(e->key.Mark());
  }
  return location();
}

SourceLocation ConfigNode::self_value_location() const {
  if (auto o = override_location(path_)) return *o;
  if (!node_.IsNull() && !node_.Mark().is_null()) return mark_location(node_.Mark());
  return location();
}

void ConfigNode::error(const std::string& message) const {
  throw InputError(location(), with_path(path_, message));
}

void ConfigNode::error(const std::string& key, const std::string& message) const {
  throw InputError(location(key), with_path(child_path(key), message));
}

void ConfigNode::error_for(const std::vector<std::string>& keys, const std::string& message) const {
  if (keys.empty()) error(message);
  std::string blamed = keys[0];
  int best = -1;
  for (const auto& k : keys)
    if (const int r = override_rank(state(), child_path(k)); r > best) best = r, blamed = k;
  throw InputError(location(blamed), with_path(child_path(keys[0]), message));
}

std::optional<std::string> ConfigNode::typo_of(const std::string& key) const {
  if (!node_.IsMap()) return std::nullopt;
  std::optional<std::string> best;
  int best_d = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const std::string& w = it->first.Scalar();
    if (w == key || state().asked.count(child_path(w))) continue;
    if (closest_match(w, {key}).empty()) continue;
    const int d = edit_distance(w, key);
    if (!best || d < best_d) best = w, best_d = d;
  }
  return best;
}

void ConfigNode::typo_error(const std::string& typo, const std::string& key,
                            const std::string& why) const {
  throw InputError(location(typo), "unknown key '" + typo + "' " + section_phrase(path_) +
                                       "; did you mean '" + key + "'? (" + why + ")");
}

void ConfigNode::missing(const std::string& key) const {
  if (auto it = state().removed.find(child_path(key)); it != state().removed.end())
    throw InputError({it->second, 0, 0}, "missing required key '" + key + "' " +
                                             section_phrase(path_) + " (this --set removed it)");
  if (auto typo = typo_of(key)) typo_error(*typo, key, "'" + key + "' is required and missing");
  throw InputError(location(), "missing required key '" + key + "' " + section_phrase(path_));
}

std::string ConfigNode::one_of(const std::vector<std::string>& keys, bool required,
                               const std::string& what) const {
  require_map("keys");
  std::string list;
  for (size_t i = 0; i < keys.size(); ++i)
    list +=
        std::string(i == 0 ? "" : (i + 1 == keys.size() ? " and " : ", ")) + "'" + keys[i] + "'";
  std::vector<std::string> given;
  for (const auto& k : keys)
    if (has(k)) given.push_back(k);
  if (given.empty()) {
    if (!required) return "";
    for (const auto& k : keys)
      if (auto typo = typo_of(k)) typo_error(*typo, k, "one of " + list + " is required");
    for (const auto& k : keys)
      if (auto it = state().removed.find(child_path(k)); it != state().removed.end())
        throw InputError(
            {it->second, 0, 0},
            with_path(path_, "give one of " + list + what + " (this --set removed '" + k + "')"));
    error("give one of " + list + what);
  }
  if (given.size() == 1) return given[0];
  // The latest --set among them wins if it wrote exactly one of them.
  std::string winner;
  int best = -1, ties = 0;
  for (const auto& k : given) {
    const int r = override_rank(state(), child_path(k));
    if (r > best)
      best = r, winner = k, ties = 1;
    else if (r == best)
      ++ties;
  }
  if (best < 0 || ties > 1) error_for(given, "give only one of " + list + what + ", not both");
  YAML::Node self(node_);
  for (const auto& k : given)
    if (k != winner) self.remove(k);
  return winner;
}

void ConfigNode::require_map(const char* what) const {
  if (node_.IsMap() || node_.IsNull()) return;
  throw InputError(self_value_location(), with_path(path_, std::string("expected a section with ") +
                                                               what + ", got " + describe(node_)));
}

void ConfigNode::set_default(const std::string& key, const YAML::Node& value) const {
  YAML::Node self(node_);  // a handle to the same tree node
  self[key] = value;
  state().defaulted.insert(child_path(key));
}

YAML::Node ConfigNode::value(const std::string& key) const {
  record(key);
  if (auto e = find_entry(node_, key)) return e->value;
  return YAML::Node(YAML::NodeType::Undefined);
}

ConfigNode ConfigNode::make_child(const std::string& key, const YAML::Node& value) const {
  ConfigNode c(state_, value, child_path(key));
  if (auto e = find_entry(node_, key); e && !e->key.Mark().is_null()) {
    c.key_line_ = e->key.Mark().line;
    c.key_column_ = e->key.Mark().column;
  }
  return c;
}

ConfigNode ConfigNode::make_section(const std::string& key, const YAML::Node& value) const {
  if (value.IsNull()) {
    // `output:` with nothing after it is an empty section, so defaults can be written into it.
    YAML::Node self(node_);
    self[key] = YAML::Node(YAML::NodeType::Map);
    return make_child(key, find_entry(node_, key)->value);
  }
  if (!value.IsMap())
    fail(value_location(key), child_path(key),
         "expected a section (key: value lines), got " + describe(value));
  return make_child(key, value);
}

// --- ConfigNode: structure -------------------------------------------------------------------

bool ConfigNode::is_map() const {
  return node_.IsMap();
}
bool ConfigNode::is_sequence() const {
  return node_.IsSequence();
}
bool ConfigNode::is_scalar() const {
  return node_.IsScalar();
}

bool ConfigNode::has(const std::string& key) const {
  record(key);
  return find_entry(node_, key).has_value();
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap())
    for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

ConfigNode ConfigNode::child(const std::string& key) const {
  require_map("sub-sections");
  const YAML::Node v = value(key);
  if (!v.IsDefined()) missing(key);
  return make_section(key, v);
}

std::optional<ConfigNode> ConfigNode::optional_child(const std::string& key) const {
  require_map("sub-sections");
  const YAML::Node v = value(key);
  if (!v.IsDefined()) return std::nullopt;
  return make_section(key, v);
}

std::vector<ConfigNode> ConfigNode::sequence(const std::string& key) const {
  require_map("sub-sections");
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return {};
  if (!v.IsSequence())
    fail(value_location(key), child_path(key),
         "expected a list ('- item' lines or [a, b]), got " + describe(v));
  return make_child(key, v).elements();
}

std::vector<ConfigNode> ConfigNode::elements() const {
  if (node_.IsNull()) return {};
  if (!node_.IsSequence())
    fail(self_value_location(), path_,
         "expected a list ('- item' lines or [a, b]), got " + describe(node_));
  std::vector<ConfigNode> out;
  size_t i = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it, ++i)
    out.emplace_back(state_, *it, path_ + "[" + std::to_string(i) + "]");
  return out;
}

// --- ConfigNode: scalars ---------------------------------------------------------------------

YAML::Node ConfigNode::required(const std::string& key) const {
  require_map("keys");
  YAML::Node v = value(key);
  if (!v.IsDefined()) missing(key);
  return v;
}

std::optional<YAML::Node> ConfigNode::given(const std::string& key, const YAML::Node& def) const {
  require_map("keys");
  YAML::Node v = value(key);
  if (v.IsDefined()) return v;
  set_default(key, def);
  return std::nullopt;
}

double ConfigNode::get_number(const std::string& key, const Range& range) const {
  return check_number(required(key), child_path(key), value_location(key), range);
}

double ConfigNode::get_number(const std::string& key, double def, const Range& range) const {
  const auto v = given(key, YAML::Node(format_number(def)));
  return v ? check_number(*v, child_path(key), value_location(key), range) : def;
}

int ConfigNode::get_int(const std::string& key, const Range& range) const {
  return check_int(required(key), child_path(key), value_location(key), range);
}

int ConfigNode::get_int(const std::string& key, int def, const Range& range) const {
  const auto v = given(key, YAML::Node(std::to_string(def)));
  return v ? check_int(*v, child_path(key), value_location(key), range) : def;
}

bool ConfigNode::get_bool(const std::string& key) const {
  return check_bool(required(key), child_path(key), value_location(key));
}

bool ConfigNode::get_bool(const std::string& key, bool def) const {
  const auto v = given(key, YAML::Node(std::string(def ? "true" : "false")));
  return v ? check_bool(*v, child_path(key), value_location(key)) : def;
}

std::string ConfigNode::get_string(const std::string& key) const {
  return check_string(required(key), child_path(key), value_location(key));
}

std::string ConfigNode::get_string(const std::string& key, const std::string& def) const {
  const auto v = given(key, YAML::Node(def));
  return v ? check_string(*v, child_path(key), value_location(key)) : def;
}

std::string ConfigNode::get_word(const std::string& key,
                                 const std::vector<std::string>& allowed) const {
  return check_word(required(key), child_path(key), value_location(key), allowed);
}

std::string ConfigNode::get_word(const std::string& key, const std::vector<std::string>& allowed,
                                 const std::string& def) const {
  const auto v = given(key, YAML::Node(def));
  return v ? check_word(*v, child_path(key), value_location(key), allowed) : def;
}

std::vector<double> ConfigNode::numbers_of(const YAML::Node& v, const std::string& key, int size,
                                           const Range& range) const {
  const std::string path = child_path(key);
  const std::string what = size < 0    ? std::string("a list of numbers")
                           : size == 1 ? std::string("a list of 1 number")
                                       : "a list of " + std::to_string(size) + " numbers";
  if (!v.IsSequence()) {
    std::string example = "[";
    for (int i = 0; i < (size < 0 ? 2 : size); ++i) example += (i ? ", " : "") + std::to_string(i);
    fail(value_location(key), path,
         "expected " + what + " like " + example + "], got " + describe(v));
  }
  if (size >= 0 && static_cast<int>(v.size()) != size)
    fail(value_location(key), path,
         "expected " + what + ", got " + std::to_string(v.size()) +
             (v.size() == 1 ? " number" : " numbers"));
  std::vector<double> out;
  size_t i = 0;
  for (auto it = v.begin(); it != v.end(); ++it, ++i) {
    const std::string elem_path = path + "[" + std::to_string(i) + "]";
    const SourceLocation loc = override_location(elem_path).value_or(mark_location(it->Mark()));
    out.push_back(check_number(*it, elem_path, loc, range));
  }
  return out;
}

std::vector<double> ConfigNode::get_numbers(const std::string& key, int size,
                                            const Range& range) const {
  return numbers_of(required(key), key, size, range);
}

std::vector<double> ConfigNode::get_numbers(const std::string& key, const std::vector<double>& def,
                                            int size, const Range& range) const {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (double d : def) seq.push_back(format_number(d));
  seq.SetStyle(YAML::EmitterStyle::Flow);
  const auto v = given(key, seq);
  return v ? numbers_of(*v, key, size, range) : def;
}

std::vector<std::string> ConfigNode::get_strings(const std::string& key) const {
  const YAML::Node v = required(key);
  const std::string path = child_path(key);
  if (!v.IsSequence())
    fail(value_location(key), path, "expected a list of strings like [a, b], got " + describe(v));
  std::vector<std::string> out;
  size_t i = 0;
  for (auto it = v.begin(); it != v.end(); ++it, ++i) {
    const std::string elem_path = path + "[" + std::to_string(i) + "]";
    out.push_back(check_string(*it, elem_path,
                               override_location(elem_path).value_or(mark_location(it->Mark()))));
  }
  return out;
}

double ConfigNode::as_number(const Range& range) const {
  return check_number(node_, path_, self_value_location(), range);
}

std::string ConfigNode::as_string() const {
  return check_string(node_, path_, self_value_location());
}

}  // namespace fsci::core
