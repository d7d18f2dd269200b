#pragma once
// The runs of a `fsci bench` study: varied keys, each with a list of values, combined as their
// product (every combination) or, zipped, element by element. A value is a label and the
// config overrides it stands for: `--vary time.dt=0.1,0.05` gives the labels 0.1 and 0.05 with
// the overrides time.dt=0.1 and time.dt=0.05; the coupling study's key `algorithm` has labels
// such as dn-aitken standing for several overrides each.
//
//   std::vector<StudyKey> keys = {parse_vary("fields.fluid.mesh.level=0,1,2")};
//   std::vector<StudyPoint> points = combine(keys, /*zip=*/false);   // throws StudyError
//   ... points[i].variant runs through run_variants() (BenchRunner.hpp)
#include <stdexcept>
#include <string>
#include <vector>

#include "app/bench/BenchRunner.hpp"

namespace fsci::app {

// Bad study input (an option the user wrote): the message says what was expected.
struct StudyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StudyValue {
  std::string label;
  std::vector<std::string> overrides;  // "key=value"
};

struct StudyKey {
  std::string name;
  std::vector<StudyValue> values;
};

struct StudyPoint {
  std::vector<int> index;  // per key: which value
  std::vector<std::string> labels;
  BenchVariant variant;  // name "key=label,key=label", the overrides of every key's value
};

// "KEY=v1,v2,..." (commas inside [], {} or quotes belong to the value: cells=[2,2],[4,4]);
// "KEY1+KEY2=a1+b1,a2+b2" varies two keys together (element+technology=quad4+fbar,...).
StudyKey parse_vary(const std::string& arg);

// Splits at top-level occurrences of `sep` (not inside brackets, braces or quotes).
std::vector<std::string> split_top_level(const std::string& s, char sep);

// Product of the keys (the last key varies fastest) or, with `zip`, the i-th value of every key
// together (all keys need as many values).
std::vector<StudyPoint> combine(const std::vector<StudyKey>& keys, bool zip);

}  // namespace fsci::app
