// Schema layer over yaml-cpp, the loading half: reading the file and mapping yaml-cpp's parser
// errors to messages that say what was expected, the duplicate-key check, command-line
// overrides ("--set a.b=c"), the walk that rejects unknown keys, the Config class methods, and
// the edit distance / closest_match behind "did you mean". The typed reads are in Config.cpp;
// the shared state and helpers are declared in ConfigState.hpp.
//
// Pitfall this file avoids everywhere: `YAML::Node a = ...; a = b;` rebinds the tree node `a`
// refers to, so handles are only ever copy-constructed or reset(), never assigned.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <yaml-cpp/eventhandler.h>

#include "core/config/Config.hpp"
#include "core/config/ConfigState.hpp"

namespace fsci::core {

using namespace detail;

namespace {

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

// Records where each YAML document starts (its first node, else its start marker); the nodes
// themselves come from YAML::Load.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    content_ = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  bool content_ = false;
  void node(const YAML::Mark& m) {
    if (!content_ && !starts.empty()) starts.back() = m;
    content_ = true;
  }
};

// The first YAML document of `text`, and where a second one starts (if any). Not YAML::LoadAll:
// yaml-cpp 0.7's LoadAll never returns on a ',' at the top level (", a": every document it
// reads there is empty and consumes nothing; found by fuzz/fuzz_config), so at most two
// documents are read.
YAML::Node first_document(const std::string& text, std::optional<YAML::Mark>& second) {
  YAML::Node first = YAML::Load(text);
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts docs;
  if (parser.HandleNextDocument(docs) && parser.HandleNextDocument(docs) && docs.starts.size() > 1)
    second = docs.starts[1];
  return first;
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

// Forget what earlier overrides wrote or removed inside `path` (a later override of a section
// replaces all of it).
void forget_inside(ConfigState& s, const std::string& path) {
  const auto erase = [&](auto& map) {
    for (auto it = map.begin(); it != map.end();)
      it = is_inside(it->first, path) ? map.erase(it) : std::next(it);
  };
  erase(s.overridden);
  erase(s.override_rank);
  erase(s.removed);
}

void record_override(ConfigState& s, const std::string& path, const std::string& where, int rank) {
  forget_inside(s, path);
  s.overridden[path] = where;
  s.override_rank[path] = rank;
}

void record_removal(ConfigState& s, const std::string& path, const std::string& where) {
  forget_inside(s, path);
  s.removed[path] = where;
}

std::vector<std::string> map_keys(const YAML::Node& map) {
  std::vector<std::string> keys;
  if (map.IsMap())
    for (auto it = map.begin(); it != map.end(); ++it)
      if (it->first.IsScalar()) keys.push_back(it->first.Scalar());
  return keys;
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// "a.b=value" sets (or adds) a value; "a.b=null" (or ~) removes the key, so that e.g. 'steps'
// can give way to 'dt'. A null list element stays a null element (lists keep their indices).
void apply_override(ConfigState& s, const std::string& text, int rank) {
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

  const bool remove = value.IsNull();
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
    if (remove && !exists) {
      const std::string hint = closest_match(seg.name, map_keys(cur));
      bad("cannot remove '" + path + "': there is no key '" + seg.name + "' " +
          section_phrase(cur_path) + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
    }
    if (last && !seg.index) {
      if (remove) {
        cur.remove(seg.name);
        record_removal(s, key_path, loc.file);
        return;
      }
      cur[seg.name] = value;
      record_override(s, key_path, loc.file, rank);
      return;
    }
    if (!exists) {
      if (seg.index) bad("cannot set '" + path + "': the list '" + key_path + "' does not exist");
      cur[seg.name] = YAML::Node(YAML::NodeType::Map);
      record_override(s, key_path, loc.file, rank);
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
        record_override(s, cur_path, loc.file, rank);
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
    // Only a close key is a hint; a list of unrelated keys sends the reader the wrong way.
    if (const std::string hint = closest_match(key, candidates); !hint.empty())
      msg += "; did you mean '" + hint + "'?";
    throw InputError(find_override(s, key_path).value_or(at_mark(s.file, it->first.Mark())), msg);
  }
}

}  // namespace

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
  YAML::Node doc;
  std::optional<YAML::Mark> second;
  try {
    doc = first_document(text, second);
  } catch (const YAML::ParserException& e) {
    throw parse_error(name, text, e);
  } catch (const YAML::Exception& e) {
    throw InputError(at_mark(name, e.mark), "invalid YAML: " + e.msg);
  }
  if (second) {
    // A document marker at the start of a line, or text yaml-cpp cannot place (a stray ',').
    const bool marker = text.rfind("---", 0) == 0 || text.find("\n---") != std::string::npos ||
                        text.rfind("...", 0) == 0 || text.find("\n...") != std::string::npos;
    throw InputError(at_mark(name, *second),
                     marker ? "expected one YAML document, found a second one (remove the '---')"
                            : "invalid YAML: text outside any 'key: value' line (a ',' outside "
                              "[...] or {...}?)");
  }
  if (!doc || doc.IsNull())
    s->root.reset(YAML::Node(YAML::NodeType::Map));
  else
    s->root.reset(doc);
  if (!s->root.IsMap())
    throw InputError(
        at_mark(name, s->root.Mark()),
        "expected the top level to be 'key: value' lines (sections), got " + describe(s->root));
  check_keys_are_unique(*s, s->root, "");
  for (size_t i = 0; i < overrides.size(); ++i)
    apply_override(*s, overrides[i], static_cast<int>(i));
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
