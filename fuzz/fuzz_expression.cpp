// The expression compiler and evaluator on arbitrary text: compile with the constants a fluid
// section may define, evaluate at a few points and times, look for a non-finite value. A parse
// error must be core::ExpressionError; anything else is a finding. Seeds: corpus/expression/.
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "core/expr/Expression.hpp"
#include "fuzz/FuzzSupport.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fsci::fuzz::set_up();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::map<std::string, double> constants = {{"U", 1.5}, {"H", 0.41}, {"U_m", 1.5}};
  try {
    const fsci::core::Expression e(fsci::fuzz::text(data, size), constants);
    volatile double sink = 0;
    for (double t : {0.0, 0.5, 1e300}) sink = sink + e(0.1, -2.0, 3.0, t) + e(0.0, 0.0, 0.0, t);
    (void)e.first_non_finite({0, 0, 0, 1, 1, 1, -1e308, 1e308, 0}, 0.0);
  } catch (const fsci::core::ExpressionError&) {
  }
  return 0;
}
