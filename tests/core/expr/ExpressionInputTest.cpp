// Input the expression compiler must reject with a readable message (issue 12): non-ASCII
// characters shown whole with their code point (not as half a UTF-8 byte), look-alikes of
// operators with their ASCII spelling, control bytes, and constant expressions that are not
// finite. first_non_finite() finds where a variable expression fails.
#include <gtest/gtest.h>

#include "core/expr/Expression.hpp"

namespace fsci::core {
namespace {

std::string error_of(const std::string& text) {
  try {
    Expression e(text);
  } catch (const ExpressionError& e) {
    return e.what();
  }
  return "<no error>";
}

size_t position_of(const std::string& text) {
  try {
    Expression e(text);
  } catch (const ExpressionError& e) {
    return e.position();
  }
  return 999;
}

TEST(ExpressionInput, NonAsciiCharacterIsShownWhole) {
  // "x²": the superscript two is two bytes in UTF-8 (C2 B2).
  EXPECT_EQ(error_of("x\xC2\xB2"),
            "unexpected character '\xC2\xB2' (U+00B2) at position 1 in 'x\xC2\xB2'; write '^2' "
            "instead");
  // The minus sign U+2212 (three bytes) after a two-byte character: positions count characters.
  EXPECT_EQ(error_of("\xCF\x80 \xE2\x88\x92 1"),
            "unexpected character '\xCF\x80' (U+03C0) at position 0 in '\xCF\x80 \xE2\x88\x92 1'; "
            "write 'pi' instead");
  EXPECT_EQ(error_of("2 \xE2\x88\x92 x"),
            "unexpected character '\xE2\x88\x92' (U+2212) at position 2 in '2 \xE2\x88\x92 x'; "
            "write '-' instead");
  EXPECT_EQ(position_of("\xC3\xA9 + \xC3\xA9"), 0u);
  EXPECT_EQ(error_of("x \xE2\x82\xAC"),  // the euro sign: no look-alike
            "unexpected character '\xE2\x82\xAC' (U+20AC) at position 2 in 'x \xE2\x82\xAC'; "
            "expressions are written in ASCII");
}

TEST(ExpressionInput, BrokenUtf8AndControlBytes) {
  EXPECT_EQ(error_of("x\xB2"),
            "unexpected byte 0xB2 (not valid UTF-8 text) at position 1 in "
            "'x\xB2'; expressions are written in ASCII");
  EXPECT_EQ(error_of(std::string("x\x01", 2)),
            std::string("unexpected control character 0x01 at position 1 in 'x\x01'"));
  // A sequence cut short at the end of the text.
  EXPECT_EQ(position_of("1+\xE2\x88"), 2u);
}

TEST(ExpressionInput, ConstantThatIsNotFiniteIsAnError) {
  EXPECT_EQ(error_of("1/0"),
            "expression '1/0' evaluates to inf everywhere (a division by zero, or log, sqrt, pow "
            "outside their domain)");
  EXPECT_NE(error_of("log(0)").find("evaluates to -inf"), std::string::npos);
  EXPECT_NE(error_of("sqrt(-1)").find("evaluates to"), std::string::npos);
  EXPECT_NE(error_of("0 ? 1 : 1/0").find("evaluates to inf"), std::string::npos);
  // An unused non-finite branch of a constant condition is fine.
  EXPECT_EQ(Expression("1 ? 2 : 1/0")(0, 0, 0, 0), 2.0);
}

TEST(ExpressionInput, FirstNonFinitePoint) {
  const Expression e("1/x");
  const std::vector<double> ok = {1, 0, 0, 2, 5, 0};
  EXPECT_FALSE(e.first_non_finite(ok, 0.0).has_value());
  const std::vector<double> bad = {1, 0, 0, 0, 5, 0, -1, 0, 0};
  auto p = e.first_non_finite(bad, 0.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ((*p)[0], 0.0);
  EXPECT_EQ((*p)[1], 5.0);
  EXPECT_TRUE(Expression("log(t)").first_non_finite(ok, 0.0).has_value());
  EXPECT_FALSE(Expression("log(t)").first_non_finite(ok, 1.0).has_value());
}

}  // namespace
}  // namespace fsci::core
