#pragma once
// Scalar expressions of space and time from the config, compiled once to a small byte code
// and evaluated cheaply many times (boundary conditions, loads, initial fields):
//   "4*U*y*(H - y)/H^2 * (t < 2 ? 0.5*(1 - cos(pi*t/2)) : 1)"
// Variables: x, y, z, t, plus named constants given at compile time. Operators: + - * / ^
// (right-associative power), unary -, comparisons < <= > >= == != (1 or 0), && ||, and
// c ? a : b. Functions: sin cos tan asin acos atan atan2 sinh cosh tanh exp log log10 sqrt abs
// floor ceil min max pow. Constants: pi, e.
// A parse error throws ExpressionError with the 0-based character position (UTF-8 characters
// count once) and what was expected there; callers turn it into an InputError at the config
// location. A constant expression that is not finite ("1/0", "log(0)") is a parse error too;
// first_non_finite() finds where a variable one fails (check it at the nodes it will be used
// on, at the start time).
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsci::core {

class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(size_t position, const std::string& message)
      : std::runtime_error(message), position_(position) {}
  size_t position() const { return position_; }

 private:
  size_t position_;
};

class Expression {
 public:
  Expression() = default;  // evaluates to 0
  explicit Expression(double constant);
  // Throws ExpressionError.
  Expression(const std::string& text, const std::map<std::string, double>& constants = {});

  double operator()(double x, double y, double z, double t) const;
  double operator()(const double* X, double t) const { return (*this)(X[0], X[1], X[2], t); }
  bool is_constant() const { return constant_; }
  // The first point of xyz (x, y, z triples) where the value at time t is NaN or infinite.
  std::optional<std::array<double, 3>> first_non_finite(const std::vector<double>& xyz,
                                                        double t) const;
  bool depends_on_time() const { return uses_t_; }
  const std::string& text() const { return text_; }

 private:
  struct Op {
    int code;
    double value;
  };
  std::vector<Op> code_;
  std::string text_;
  bool constant_ = true, uses_t_ = false;
  int max_stack_ = 1;
  friend class ExpressionCompiler;
};

}  // namespace fsci::core
