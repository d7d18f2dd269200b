// Expression: values against hand-computed numbers (precedence, associativity, functions,
// constants), folding flags, and parse errors with their positions and messages.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/expr/Expression.hpp"

namespace fsci::core {
namespace {

double eval(const std::string& text, double x = 0, double y = 0, double z = 0, double t = 0,
            const std::map<std::string, double>& constants = {}) {
  return Expression(text, constants)(x, y, z, t);
}

TEST(Expression, ArithmeticPrecedenceAndAssociativity) {
  EXPECT_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_EQ(eval("10 - 4 - 3"), 3.0);  // left-associative
  EXPECT_EQ(eval("8 / 4 / 2"), 1.0);
  EXPECT_EQ(eval("2 + 12 / 4 * 3"), 11.0);
  EXPECT_EQ(eval("2^3^2"), 512.0);  // right-associative: 2^(3^2)
  EXPECT_EQ(eval("(2^3)^2"), 64.0);
  EXPECT_EQ(eval("2*3^2"), 18.0);
  EXPECT_EQ(eval("2^-1"), 0.5);
  EXPECT_EQ(eval("1.5e2 + .5 + 2.5E-1"), 150.75);
}

TEST(Expression, UnaryMinus) {
  EXPECT_EQ(eval("-2^2"), -4.0);  // -(2^2), as in mathematics
  EXPECT_EQ(eval("-x", 3), -3.0);
  EXPECT_EQ(eval("--x", 3), 3.0);
  EXPECT_EQ(eval("2 * -x", 3), -6.0);
  EXPECT_EQ(eval("-x^2", 3), -9.0);
  EXPECT_EQ(eval("+x - -y", 3, 4), 7.0);
  EXPECT_EQ(eval("(-x)^2", 3), 9.0);
}

TEST(Expression, ComparisonsAndLogic) {
  EXPECT_EQ(eval("x < y", 1, 2), 1.0);
  EXPECT_EQ(eval("x < y", 2, 2), 0.0);
  EXPECT_EQ(eval("x <= y", 2, 2), 1.0);
  EXPECT_EQ(eval("x > y", 3, 2), 1.0);
  EXPECT_EQ(eval("x >= y", 1, 2), 0.0);
  EXPECT_EQ(eval("x == y", 2, 2), 1.0);
  EXPECT_EQ(eval("x != y", 2, 2), 0.0);
  EXPECT_EQ(eval("1 + 1 == 2"), 1.0);      // arithmetic binds tighter than comparison
  EXPECT_EQ(eval("1 < 2 == 2 < 3"), 1.0);  // relational tighter than equality
  EXPECT_EQ(eval("x > 0 && y > 0", 1, -1), 0.0);
  EXPECT_EQ(eval("x > 0 || y > 0", 1, -1), 1.0);
  EXPECT_EQ(eval("0 && 1 || 1"), 1.0);  // && tighter than ||
  EXPECT_EQ(eval("1 || 0 && 0"), 1.0);
  EXPECT_EQ(eval("x && 2", 0.5), 1.0);
}

TEST(Expression, Conditional) {
  const Expression sign("x < 0 ? -1 : x == 0 ? 0 : 1");  // right-associative
  EXPECT_EQ(sign(-2, 0, 0, 0), -1.0);
  EXPECT_EQ(sign(0, 0, 0, 0), 0.0);
  EXPECT_EQ(sign(5, 0, 0, 0), 1.0);
  EXPECT_EQ(eval("x > 1 ? x > 2 ? 3 : 2 : 1", 2.5), 3.0);
  EXPECT_EQ(eval("x > 1 ? x > 2 ? 3 : 2 : 1", 1.5), 2.0);
  EXPECT_EQ(eval("1 + (t < 1 ? 10 : 20)", 0, 0, 0, 2), 21.0);
  // The branch not taken may be NaN; the result is the taken one.
  EXPECT_EQ(eval("x > 0 ? sqrt(x) : sqrt(-x)", 4), 2.0);
}

TEST(Expression, Functions) {
  const double pi = std::numbers::pi;
  EXPECT_NEAR(eval("sin(pi/6)"), 0.5, 1e-15);
  EXPECT_NEAR(eval("cos(pi/3)"), 0.5, 1e-15);
  EXPECT_NEAR(eval("tan(pi/4)"), 1.0, 1e-15);
  EXPECT_NEAR(eval("asin(1)"), pi / 2, 1e-15);
  EXPECT_EQ(eval("acos(1)"), 0.0);
  EXPECT_NEAR(eval("atan(1)"), pi / 4, 1e-15);
  EXPECT_NEAR(eval("atan2(1, -1)"), 3 * pi / 4, 1e-15);
  EXPECT_EQ(eval("sinh(0) + cosh(0) + tanh(0)"), 1.0);
  EXPECT_EQ(eval("exp(0)"), 1.0);
  EXPECT_NEAR(eval("log(e)"), 1.0, 1e-15);
  EXPECT_NEAR(eval("log10(1000)"), 3.0, 1e-15);
  EXPECT_EQ(eval("sqrt(16)"), 4.0);
  EXPECT_EQ(eval("abs(-3)"), 3.0);
  EXPECT_EQ(eval("floor(-2.5)"), -3.0);
  EXPECT_EQ(eval("ceil(2.1)"), 3.0);
  EXPECT_EQ(eval("min(3, 1, 2)"), 1.0);
  EXPECT_EQ(eval("max(x, 1, y)", 3, 7), 7.0);
  EXPECT_EQ(eval("pow(2, 10)"), 1024.0);
  EXPECT_EQ(eval("max(min(x, 1), -1)", 5), 1.0);
  EXPECT_NEAR(eval("pi"), 3.141592653589793, 1e-15);
  EXPECT_NEAR(eval("e"), 2.718281828459045, 1e-15);
}

TEST(Expression, InflowProfileWithConstants) {
  // The header's example: a parabolic inflow with a smooth start over 2 time units. At the
  // channel centre y = H/2 the profile is 4*U*(H/2)^2/H^2 = U.
  const std::map<std::string, double> c = {{"U", 1.5}, {"H", 0.41}};
  const Expression u("4*U*y*(H - y)/H^2 * (t < 2 ? 0.5*(1 - cos(pi*t/2)) : 1)", c);
  EXPECT_NEAR(u(0, 0.205, 0, 3.0), 1.5, 1e-14);
  EXPECT_NEAR(u(0, 0.205, 0, 1.0), 0.75, 1e-14);         // 0.5*(1 - cos(pi/2)) = 0.5
  EXPECT_NEAR(u(0, 0.205, 0, 2.0 / 3.0), 0.375, 1e-14);  // 0.5*(1 - cos(pi/3)) = 0.25
  EXPECT_EQ(u(0, 0.0, 0, 3.0), 0.0);
  const double X[3] = {0.0, 0.1025, 0.0};  // y = H/4: 4*(1/4)*(3/4) = 0.75 of U
  EXPECT_NEAR(u(X, 5.0), 1.125, 1e-14);
  EXPECT_TRUE(u.depends_on_time());
  EXPECT_FALSE(u.is_constant());
}

TEST(Expression, ConstantsAndTimeDependence) {
  const Expression c("2*pi*r^2", {{"r", 0.5}});
  EXPECT_TRUE(c.is_constant());
  EXPECT_FALSE(c.depends_on_time());
  EXPECT_NEAR(c(9, 9, 9, 9), std::numbers::pi / 2, 1e-15);
  EXPECT_FALSE(Expression("x + 1").is_constant());
  EXPECT_FALSE(Expression("x + 1").depends_on_time());
  EXPECT_TRUE(Expression("sin(t)").depends_on_time());
  EXPECT_TRUE(Expression("0*t").depends_on_time());  // no algebraic simplification
  // A constant condition keeps only the branch taken.
  EXPECT_TRUE(Expression("1 > 0 ? 3 : x").is_constant());
  EXPECT_FALSE(Expression("0 ? t : x").depends_on_time());
  EXPECT_EQ(Expression("0 ? t : x")(4, 0, 0, 0), 4.0);
  EXPECT_EQ(Expression().operator()(1, 2, 3, 4), 0.0);
  EXPECT_TRUE(Expression().is_constant());
  EXPECT_EQ(Expression(2.5)(1, 2, 3, 4), 2.5);
  EXPECT_EQ(Expression(2.5).text(), "2.5");
  EXPECT_EQ(Expression(" x ").text(), " x ");
}

TEST(Expression, DeepButBoundedNesting) {
  std::string deep = "x";
  for (int i = 0; i < 40; ++i) deep = "x+(" + deep + ")";
  EXPECT_EQ(Expression(deep)(1, 0, 0, 0), 41.0);
  std::string too_deep = "x";
  for (int i = 0; i < 80; ++i) too_deep = "x+(" + too_deep + ")";
  try {
    Expression{too_deep};
    FAIL() << "expected an ExpressionError";
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.position(), 0u);
    EXPECT_NE(std::string(e.what()).find("is too complex (needs 81 stack slots, at most 64)"),
              std::string::npos)
        << e.what();
  }
}

struct ErrorCase {
  std::string text;
  size_t position;
  std::string message;
};

class ExpressionErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ExpressionErrors, PositionAndMessage) {
  const ErrorCase& c = GetParam();
  try {
    Expression e(c.text, {{"U", 1.0}});
    FAIL() << "no error for '" << c.text << "'";
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.position(), c.position) << c.text;
    EXPECT_EQ(std::string(e.what()), c.message);
  }
}

const std::string kFunctionList =
    "sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, log10, sqrt, abs, "
    "floor, ceil, min, max, pow";

INSTANTIATE_TEST_SUITE_P(
    Expression, ExpressionErrors,
    ::testing::Values(
        ErrorCase{"", 0, "empty expression; expected a number, a name or '(' at position 0 in ''"},
        ErrorCase{"1 + * 2", 4,
                  "expected a number, a name or '(', found '*' at position 4 in '1 + * 2'"},
        ErrorCase{"1 +", 3,
                  "expected a number, a name or '(', found end of expression at position 3 in "
                  "'1 +'"},
        ErrorCase{"(1 + 2", 6,
                  "expected ')' to close the '(' opened at position 0, found end of expression "
                  "at position 6 in '(1 + 2'"},
        ErrorCase{"sin(x", 5,
                  "expected ',' or ')' in the arguments of 'sin(' opened at position 3, found "
                  "end of expression at position 5 in 'sin(x'"},
        ErrorCase{"2*u", 2,
                  "unknown name 'u' at position 2 in '2*u'; did you mean 'U'?; allowed names: x, "
                  "y, z, t, pi, e, U"},
        ErrorCase{"2*V", 2,  // one letter for another is no suggestion
                  "unknown name 'V' at position 2 in '2*V'; allowed names: x, y, z, t, pi, e, U"},
        ErrorCase{"2*speed", 2,
                  "unknown name 'speed' at position 2 in '2*speed'; allowed names: x, y, z, t, "
                  "pi, e, U"},
        ErrorCase{"Pi/2", 0,
                  "unknown name 'Pi' at position 0 in 'Pi/2'; did you mean 'pi'?; allowed names: "
                  "x, y, z, t, pi, e, U"},
        ErrorCase{"1 + sine(x)", 4,
                  "unknown function 'sine' at position 4 in '1 + sine(x)'; did you mean 'sin'?; "
                  "functions: " +
                      kFunctionList},
        ErrorCase{"x(2)", 0,
                  "'x' is a variable, not a function at position 0 in 'x(2)'; write x*(...) to "
                  "multiply"},
        ErrorCase{"sin + 1", 0,
                  "function 'sin' needs its arguments in parentheses at position 0 in 'sin + "
                  "1', e.g. sin(x)"},
        ErrorCase{"atan2(1)", 0,
                  "function 'atan2' takes 2 arguments, got 1 at position 0 in 'atan2(1)'"},
        ErrorCase{"2*sin(1, 2)", 2,
                  "function 'sin' takes 1 argument, got 2 at position 2 in '2*sin(1, 2)'"},
        ErrorCase{"min(x)", 0,
                  "function 'min' takes at least 2 arguments, got 1 at position 0 in 'min(x)'"},
        ErrorCase{"cos()", 0, "function 'cos' takes 1 argument, got 0 at position 0 in 'cos()'"},
        ErrorCase{"x = 1", 2,
                  "'=' is not an operator at position 2 in 'x = 1'; use '==' to compare"},
        ErrorCase{"x & y", 2, "'&' is not an operator at position 2 in 'x & y'; use '&&'"},
        ErrorCase{"2x", 1,
                  "unexpected 'x' after a complete expression at position 1 in '2x'; expected an "
                  "operator (write 2*x, not 2x)"},
        ErrorCase{"(x) )", 4,
                  "unexpected ')' after a complete expression at position 4 in '(x) )'; expected "
                  "an operator"},
        ErrorCase{"t > 1 ? 2", 9,
                  "expected ':' to complete the conditional 'c ? a : b' started by '?' at "
                  "position 6, found end of expression at position 9 in 't > 1 ? 2'"},
        ErrorCase{"x # 2", 2, "unexpected character '#' at position 2 in 'x # 2'"},
        ErrorCase{"1e999", 0, "number '1e999' is out of range at position 0 in '1e999'"}));

TEST(Expression, ReservedConstantNames) {
  try {
    Expression e("x", {{"t", 1.0}});
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_EQ(std::string(e.what()),
              "the constant name 't' is reserved (variables x, y, z, t; built-ins pi, e)");
  }
}

}  // namespace
}  // namespace fsci::core
