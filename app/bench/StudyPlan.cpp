#include "app/bench/StudyPlan.hpp"

#include <set>

namespace fsci::app {

std::vector<std::string> split_top_level(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : s) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == sep && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  out.push_back(cur);
  return out;
}

StudyKey parse_vary(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw StudyError("--vary needs KEY=V1,V2,... (got '" + arg + "')");
  StudyKey k;
  k.name = arg.substr(0, eq);
  // KEY1+KEY2=a1+b1,a2+b2: two keys varied together (pairs that only make sense together).
  const std::vector<std::string> names = split_top_level(k.name, '+');
  for (const auto& n : names)
    if (n.empty() || n.find_first_of(" \t,{}\"'") != std::string::npos)
      throw StudyError("--vary '" + arg + "': '" + n + "' is not a dotted config path");
  std::set<std::string> seen;
  for (const auto& v : split_top_level(arg.substr(eq + 1), ',')) {
    if (v.empty()) throw StudyError("--vary " + k.name + ": an empty value in '" + arg + "'");
    if (!seen.insert(v).second)
      throw StudyError("--vary " + k.name + ": the value '" + v + "' is listed twice");
    const std::vector<std::string> parts =
        names.size() > 1 ? split_top_level(v, '+') : std::vector<std::string>{v};
    if (parts.size() != names.size())
      throw StudyError("--vary " + k.name + ": the value '" + v + "' has " +
                       std::to_string(parts.size()) + " parts joined by '+', the key " +
                       std::to_string(names.size()));
    StudyValue sv{v, {}};
    for (size_t j = 0; j < names.size(); ++j) {
      if (parts[j].empty())
        throw StudyError("--vary " + k.name + ": an empty part in the value '" + v + "'");
      sv.overrides.push_back(names[j] + "=" + parts[j]);
    }
    k.values.push_back(sv);
  }
  return k;
}

std::vector<StudyPoint> combine(const std::vector<StudyKey>& keys, bool zip) {
  std::vector<StudyPoint> points;
  if (keys.empty()) return points;
  std::set<std::string> names;
  for (const auto& k : keys) {
    if (k.values.empty()) throw StudyError("the key '" + k.name + "' has no values");
    if (!names.insert(k.name).second)
      throw StudyError("the key '" + k.name +
                       "' is varied twice; list all its values in one --vary");
  }
  size_t count = 1;
  if (zip) {
    count = keys[0].values.size();
    for (const auto& k : keys)
      if (k.values.size() != count)
        throw StudyError("--zip pairs the values element by element, but '" + keys[0].name +
                         "' has " + std::to_string(count) + " values and '" + k.name + "' has " +
                         std::to_string(k.values.size()));
  } else {
    for (const auto& k : keys) count *= k.values.size();
  }
  for (size_t n = 0; n < count; ++n) {
    StudyPoint p;
    p.index.assign(keys.size(), 0);
    size_t rest = n;
    for (size_t j = keys.size(); j-- > 0;) {
      const size_t m = keys[j].values.size();
      p.index[j] = static_cast<int>(zip ? n : rest % m);
      if (!zip) rest /= m;
    }
    for (size_t j = 0; j < keys.size(); ++j) {
      const StudyValue& v = keys[j].values[p.index[j]];
      p.labels.push_back(v.label);
      p.variant.name += (j ? "," : "") + keys[j].name + "=" + v.label;
      p.variant.overrides.insert(p.variant.overrides.end(), v.overrides.begin(), v.overrides.end());
    }
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace fsci::app
