// Schema layer over yaml-cpp: typed reads with file:line:column errors, known-key tracking,
// command-line overrides and the resolved (defaults included) config.
//
// Pitfall this file avoids everywhere: `YAML::Node a = ...; a = b;` rebinds the tree node `a`
// refers to, so handles are only ever copy-constructed or reset(), never assigned.
#include "core/config/Config.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace fsci::core {

namespace detail {
struct ConfigState {
  std::string file;
  YAML::Node root;
  std::vector<std::string> overrides;
  std::set<std::string> asked;  // full paths of every key read or asked for
  // Keys asked for per section, indices stripped ("bodies[].material"), in the order asked:
  // the candidates for "did you mean", shared by all elements of a list.
  std::map<std::string, std::vector<std::string>> asked_in;
  std::map<std::string, std::string> overridden;  // path -> "--set a.b=c" that wrote it
  std::set<std::string> defaulted;                // paths whose value is a written default
};
}  // namespace detail

namespace {

using detail::ConfigState;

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

[[noreturn]] void fail(const SourceLocation& loc, const std::string& path, const std::string& msg) {
  throw InputError(loc, with_path(path, msg));
}

struct Entry {
  YAML::Node key, value;
};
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

// --- typed checks of one value --------------------------------------------------------------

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

// --- loading ---------------------------------------------------------------------------------

// Position of the innermost '[' or '{' still open before `end`, skipping quotes and comments.
std::optional<YAML::Mark> unclosed_bracket(const std::string& text, size_t end) {
  std::vector<YAML::Mark> open;
  YAML::Mark here;
  char in_quote = 0;
  bool comment = false;
  for (size_t i = 0; i < std::min(end, text.size()); ++i) {
    const char c = text[i];
    const char prev = i > 0 ? text[i - 1] : '\n';
    if (c == '\n') {
      ++here.line, here.column = 0, comment = false;
      continue;
    }
    if (comment) {
      // skip to the end of the line
    } else if (in_quote) {
      if (c == '\\' && in_quote == '"')
        ++i, ++here.column;
      else if (c == in_quote)
        in_quote = 0;
    } else if (c == '#' && std::isspace(static_cast<unsigned char>(prev))) {
      comment = true;
    } else if ((c == '"' || c == '\'') &&
               std::string(" \t\n[{,:").find(prev) != std::string::npos) {
      in_quote = c;
    } else if (c == '[' || c == '{') {
      open.push_back(here);
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    }
    ++here.column;
  }
  if (open.empty()) return std::nullopt;
  return open.back();
}

InputError parse_error(const std::string& file, const std::string& text,
                       const YAML::ParserException& e) {
  // yaml-cpp reports a tab in the indentation as "illegal map value" or similar; name it.
  std::istringstream lines(text);
  std::string line;
  for (int n = 0; std::getline(lines, line) && n <= e.mark.line; ++n) {
    if (n < e.mark.line - 1) continue;
    const size_t indent = line.find_first_not_of(" \t");
    const size_t tab = line.find('\t');
    if (tab != std::string::npos && tab < indent && indent != std::string::npos)
      return InputError({file, n + 1, static_cast<int>(tab) + 1},
                        "invalid YAML: tab character in the indentation; YAML indents with "
                        "spaces only (parser: " +
                            e.msg + ")");
  }
  namespace M = YAML::ErrorMsg;
  std::string what = e.msg;
  const std::string& m = e.msg;
  if (m == M::MAP_VALUE)
    what =
        "unexpected ':'; expected this line to be indented like the keys above it (or quote "
        "a value that contains ': ')";
  else if (m == M::END_OF_MAP)
    what = "bad indentation; expected this key to line up with the keys of its section";
  else if (m == M::END_OF_SEQ)
    what = "bad indentation; expected a '- ' item lined up with the items of the list above";
  else if (m == M::END_OF_SEQ_FLOW || m == M::END_OF_MAP_FLOW) {
    const bool seq = m == M::END_OF_SEQ_FLOW;
    what = seq ? "expected ']' to close the list" : "expected '}' to close the mapping";
    if (auto open = unclosed_bracket(text, e.mark.pos < 0 ? text.size() : e.mark.pos))
      what += std::string(" '") + (seq ? "[" : "{") + "' opened at line " +
              std::to_string(open->line + 1) + ", column " + std::to_string(open->column + 1);
  } else if (m == M::FLOW_END)
    what = "unexpected closing bracket; expected it to close an open '[' or '{'";
  else if (m == M::BLOCK_ENTRY)
    what = "unexpected '- ' list item; expected a 'key: value' line here (check the indentation)";
  else if (m == M::EOF_IN_SCALAR)
    what = "end of file inside a quoted string; expected the closing quote";
  else if (m.rfind(M::INVALID_ESCAPE, 0) == 0)
    what =
        "unknown escape in a double-quoted string; expected \\\\, \\\", \\n, ... (or use single "
        "quotes)";
  else if (m == M::TAB_IN_INDENTATION)
    what = "tab character in the indentation; YAML indents with spaces only";
  return InputError(at_mark(file, e.mark),
                    "invalid YAML: " + what + (what == m ? "" : " (parser: " + m + ")"));
}

void check_keys_are_unique(const ConfigState& s, const YAML::Node& node, const std::string& path) {
  if (node.IsMap()) {
    std::map<std::string, int> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar())
        throw InputError(at_mark(s.file, it->first.Mark()), "keys must be plain words, got " +
                                                                describe(it->first) + " as a key " +
                                                                section_phrase(path));
      const std::string& k = it->first.Scalar();
      const auto [pos, fresh] = seen.emplace(k, it->first.Mark().line + 1);
      if (!fresh)
        throw InputError(at_mark(s.file, it->first.Mark()),
                         "duplicate key '" + k + "' " + section_phrase(path) +
                             " (first given at line " + std::to_string(pos->second) + ")");
      check_keys_are_unique(s, it->second, path.empty() ? k : path + "." + k);
    }
  } else if (node.IsSequence()) {
    size_t i = 0;
    for (auto it = node.begin(); it != node.end(); ++it, ++i)
      check_keys_are_unique(s, *it, path + "[" + std::to_string(i) + "]");
  }
}

void record_override(ConfigState& s, const std::string& path, const std::string& where) {
  // A later override of a section replaces what earlier overrides wrote inside it.
  for (auto it = s.overridden.begin(); it != s.overridden.end();) {
    const std::string& p = it->first;
    const bool inside = p.size() > path.size() && p.compare(0, path.size(), path) == 0 &&
                        (p[path.size()] == '.' || p[path.size()] == '[');
    it = inside ? s.overridden.erase(it) : std::next(it);
  }
  s.overridden[path] = where;
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

void apply_override(ConfigState& s, const std::string& text) {
  const SourceLocation loc{"--set " + text, 0, 0};
  const auto bad = [&loc](const std::string& msg) { fail(loc, "", msg); };
  const size_t eq = text.find('=');
  if (eq == std::string::npos) bad("expected key.path=value (no '=' found)");
  const std::string path = trim(text.substr(0, eq)), raw = trim(text.substr(eq + 1));
  if (path.empty()) bad("empty key path before '='; expected key.path=value");
  if (raw.empty())
    bad("empty value after '='; expected key.path=value (write '' for an empty string)");

  struct Segment {
    std::string name;
    std::optional<size_t> index;
  };
  std::vector<Segment> segs;
  for (size_t b = 0;;) {
    const size_t dot = path.find('.', b);
    const std::string part = path.substr(b, dot == std::string::npos ? std::string::npos : dot - b);
    Segment seg{part, std::nullopt};
    if (const size_t lb = part.find('['); lb != std::string::npos) {
      const std::string idx = part.substr(lb + 1, part.size() - lb - 2);
      if (part.back() != ']' || idx.empty() ||
          idx.find_first_not_of("0123456789") != std::string::npos)
        bad("bad list index in '" + part + "'; expected name[number], e.g. bodies[0]");
      seg = Segment{part.substr(0, lb), std::stoul(idx)};
    }
    if (seg.name.empty()) bad("empty key name in the path '" + path + "'");
    segs.push_back(seg);
    if (dot == std::string::npos) break;
    b = dot + 1;
  }

  YAML::Node value;
  try {
    value.reset(YAML::Load(raw));
  } catch (const YAML::Exception& e) {
    bad("the value '" + raw + "' is not valid YAML: " + e.msg);
  }

  YAML::Node cur(s.root);
  std::string cur_path;
  for (size_t i = 0; i < segs.size(); ++i) {
    const Segment& seg = segs[i];
    const bool last = i + 1 == segs.size();
    if (!cur.IsMap() && !cur.IsNull()) {
      if (cur.IsSequence())
        bad("cannot set '" + path + "': '" + cur_path + "' is a list; name an element as " +
            cur_path + "[0]");
      bad("cannot set '" + path + "': '" + cur_path + "' is a value (" + describe(cur) +
          "), not a section");
    }
    const std::string key_path = cur_path.empty() ? seg.name : cur_path + "." + seg.name;
    const bool exists = find_entry(cur, seg.name).has_value();
    if (last && !seg.index) {
      cur[seg.name] = value;
      record_override(s, key_path, loc.file);
      return;
    }
    if (!exists) {
      if (seg.index) bad("cannot set '" + path + "': the list '" + key_path + "' does not exist");
      cur[seg.name] = YAML::Node(YAML::NodeType::Map);
      record_override(s, key_path, loc.file);
    }
    YAML::Node next = cur[seg.name];
    cur.reset(next);
    cur_path = key_path;
    if (seg.index) {
      if (!cur.IsSequence()) bad("cannot set '" + path + "': '" + cur_path + "' is not a list");
      if (*seg.index >= cur.size())
        bad("cannot set '" + path + "': the list '" + cur_path + "' has " +
            std::to_string(cur.size()) + " elements (indices start at 0)");
      cur_path += "[" + std::to_string(*seg.index) + "]";
      if (last) {
        cur[*seg.index] = value;
        record_override(s, cur_path, loc.file);
        return;
      }
      YAML::Node elem = cur[*seg.index];
      cur.reset(elem);
    }
  }
}

void check_known(const ConfigState& s, const YAML::Node& node, const std::string& path) {
  if (node.IsSequence()) {
    size_t i = 0;
    for (auto it = node.begin(); it != node.end(); ++it, ++i)
      check_known(s, *it, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string key_path = path.empty() ? key : path + "." + key;
    if (s.asked.count(key_path)) {
      check_known(s, it->second, key_path);
      continue;
    }
    // Suggest among the keys asked for here that the user has not written (a default written
    // because of the typo is exactly the one to suggest).
    std::vector<std::string> candidates;
    if (auto a = s.asked_in.find(generic_path(path)); a != s.asked_in.end())
      for (const auto& c : a->second)
        if (!find_entry(node, c) || s.defaulted.count(path.empty() ? c : path + "." + c))
          candidates.push_back(c);
    std::string msg = "unknown key '" + key + "' " + section_phrase(path);
    if (const std::string hint = closest_match(key, candidates); !hint.empty())
      msg += "; did you mean '" + hint + "'?";
    else if (!candidates.empty())
      msg += "; other keys read here: " + join(candidates);
    throw InputError(find_override(s, key_path).value_or(at_mark(s.file, it->first.Mark())), msg);
  }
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

void ConfigNode::missing(const std::string& key) const {
  throw InputError(location(), "missing required key '" + key + "' " + section_phrase(path_));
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

// --- Config ----------------------------------------------------------------------------------

Config Config::load(const std::string& path, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError({path, 0, 0}, "cannot read config file '" + path + "': it does not exist");
  if (fs::is_directory(path, ec))
    throw InputError({path, 0, 0},
                     "cannot read config file '" + path + "': it is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot read config file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();  // sets failbit on an empty file, which is a valid (empty) config
  return from_string(text.str(), path, overrides);
}

Config Config::from_string(const std::string& text, const std::string& name,
                           const std::vector<std::string>& overrides) {
  auto s = std::make_shared<detail::ConfigState>();
  s->file = name;
  s->overrides = overrides;
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw parse_error(name, text, e);
  } catch (const YAML::Exception& e) {
    throw InputError(at_mark(name, e.mark), "invalid YAML: " + e.msg);
  }
  if (docs.size() > 1)
    throw InputError(at_mark(name, docs[1].Mark()),
                     "expected one YAML document, found a second one (remove the '---')");
  if (docs.empty() || docs[0].IsNull())
    s->root.reset(YAML::Node(YAML::NodeType::Map));
  else
    s->root.reset(docs[0]);
  if (!s->root.IsMap())
    throw InputError(
        at_mark(name, s->root.Mark()),
        "expected the top level to be 'key: value' lines (sections), got " + describe(s->root));
  check_keys_are_unique(*s, s->root, "");
  for (const auto& o : overrides) apply_override(*s, o);
  Config c;
  c.state_ = std::move(s);
  return c;
}

ConfigNode Config::root() const {
  if (!state_) throw std::logic_error("Config used before load()");
  return ConfigNode(state_, state_->root, "");
}

const std::string& Config::file() const {
  if (!state_) throw std::logic_error("Config used before load()");
  return state_->file;
}

void Config::check_unknown_keys() const {
  if (!state_) throw std::logic_error("Config used before load()");
  check_known(*state_, state_->root, "");
}

std::string Config::resolved() const {
  if (!state_) throw std::logic_error("Config used before load()");
  YAML::Emitter out;
  out.SetIndent(2);
  out << state_->root;
  std::string head = "# Resolved configuration of " + state_->file + "\n";
  for (const auto& o : state_->overrides) head += "#   --set " + o + "\n";
  head += "# Every value the run used, defaults included.\n";
  return head + out.c_str() + "\n";
}

void Config::write_resolved(const std::string& path) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const fs::path dir = fs::path(path).parent_path(); !dir.empty())
    fs::create_directories(dir, ec);
  std::ofstream out(path, std::ios::binary);
  if (!(out << resolved()))
    throw InputError({path, 0, 0}, "cannot write the resolved config to '" + path + "'");
}

// --- suggestions -----------------------------------------------------------------------------

// Optimal string alignment: Levenshtein plus transposition of neighbours ("tolerence" is one
// edit from "tolerance", "lenght" one from "length").
int edit_distance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<int> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (size_t j = 0; j <= m; ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

// Within max(2, len/3) edits, compared without case so "Tolerance" finds "tolerance"; a
// candidate that shares nothing with the word ("x" for "U", "dt" for "a") is no suggestion.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  const auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string w = lower(word);
  const int limit = std::max(2, static_cast<int>(word.size()) / 3);
  std::string best;
  int best_d = limit + 1;
  for (const auto& c : candidates) {
    const int d = edit_distance(w, lower(c));
    if (d < best_d && d < static_cast<int>(std::max(word.size(), c.size()))) best_d = d, best = c;
  }
  return best;
}

}  // namespace fsci::core
