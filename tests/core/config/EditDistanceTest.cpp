// edit_distance (optimal string alignment) and closest_match (the "did you mean" rule).
#include <gtest/gtest.h>

#include "core/config/Config.hpp"

namespace fsci::core {
namespace {

TEST(EditDistance, HandComputedDistances) {
  EXPECT_EQ(edit_distance("", ""), 0);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("abc", ""), 3);
  EXPECT_EQ(edit_distance("same", "same"), 0);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);       // 2 substitutions + 1 insertion
  EXPECT_EQ(edit_distance("tolerence", "tolerance"), 1);  // 1 substitution
  EXPECT_EQ(edit_distance("dt", "dtt"), 1);               // 1 insertion
  EXPECT_EQ(edit_distance("lenght", "length"), 1);        // adjacent transposition
  EXPECT_EQ(edit_distance("ab", "ba"), 1);
  // Optimal string alignment edits each substring at most once: "ca" -> "abc" is 3, not the
  // unrestricted Damerau distance 2 (ca -> ac -> abc).
  EXPECT_EQ(edit_distance("ca", "abc"), 3);
  EXPECT_EQ(edit_distance("abc", "ca"), 3);
}

TEST(EditDistance, ClosestMatchRule) {
  const std::vector<std::string> words = {"tolerance", "max_iterations", "relaxation"};
  EXPECT_EQ(closest_match("tolerence", words), "tolerance");
  EXPECT_EQ(closest_match("relaxtion", words), "relaxation");
  EXPECT_EQ(closest_match("Tolerance", words), "tolerance");  // case is not an edit
  EXPECT_EQ(closest_match("max_iter", words), "");            // 6 edits > max(2, 8/3)
  EXPECT_EQ(closest_match("foo", words), "");
  EXPECT_EQ(closest_match("foo", {}), "");
  // The bound is max(2, len/3): 9 letters allow 3 edits, not 4.
  EXPECT_EQ(closest_match("abcdefxyz", {"abcdefghi"}), "abcdefghi");
  EXPECT_EQ(closest_match("abcdewxyz", {"abcdefghi"}), "");
  // Short words: within 2 edits, but a complete rewrite suggests nothing.
  EXPECT_EQ(closest_match("dx", {"dt"}), "dt");
  EXPECT_EQ(closest_match("a", {"dt"}), "");
  EXPECT_EQ(closest_match("V", {"x", "U"}), "");
  EXPECT_EQ(closest_match("u", {"x", "U"}), "U");
  // Ties go to the first candidate; a closer later one wins.
  EXPECT_EQ(closest_match("sine", {"sin", "sinh"}), "sin");
  EXPECT_EQ(closest_match("cosh", {"cos", "cosh"}), "cosh");
}

}  // namespace
}  // namespace fsci::core
