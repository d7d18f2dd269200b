// core/util/WordTable.hpp: both directions of the config word <-> enum look-up, and the
// answers for a word or an enumerator the table does not hold.
#include <gtest/gtest.h>

#include "core/util/WordTable.hpp"

namespace {

enum class Colour { red, green, blue };
constexpr std::pair<Colour, const char*> kWords[] = {{Colour::red, "red"},
                                                     {Colour::green, "green"}};

TEST(WordTable, BothDirections) {
  using fsci::core::kind_of;
  using fsci::core::word_of;
  EXPECT_STREQ(word_of(kWords, Colour::green), "green");
  Colour c = Colour::blue;
  ASSERT_TRUE(kind_of(kWords, "red", c));
  EXPECT_EQ(c, Colour::red);
}

TEST(WordTable, UnknownEntries) {
  using fsci::core::kind_of;
  using fsci::core::word_of;
  EXPECT_STREQ(word_of(kWords, Colour::blue), "?");
  Colour c = Colour::blue;
  EXPECT_FALSE(kind_of(kWords, "Red", c));  // words are case-sensitive, as the config is
  EXPECT_EQ(c, Colour::blue);               // untouched on failure
}

}  // namespace
