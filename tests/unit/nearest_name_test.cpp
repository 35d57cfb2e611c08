// "Did you mean": edit distances and the plausible-typo threshold that rule
// ids, subcommands and options share.
#include "core/nearest_name.h"

#include <gtest/gtest.h>

namespace tierlint {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(EditDistance("", ""), 0u);
  EXPECT_EQ(EditDistance("lint", "lint"), 0u);
  EXPECT_EQ(EditDistance("lnt", "lint"), 1u);         // one insertion
  EXPECT_EQ(EditDistance("--gpuu", "--gpu"), 1u);     // one deletion
  EXPECT_EQ(EditDistance("analyse", "analyze"), 1u);  // one substitution
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(EditDistance("", "diff"), 4u);
}

TEST(NearestName, SuggestsOnlyPlausibleTypos) {
  const std::vector<std::string> commands = {"analyze", "compare", "lint", "diff", "render"};
  EXPECT_EQ(NearestName("lnt", commands), "lint");
  EXPECT_EQ(NearestName("analyse", commands), "analyze");
  EXPECT_EQ(NearestName("rendr", commands), "render");
  // At least 2 edits are allowed for a short word; a word near nothing gets "".
  EXPECT_EQ(NearestName("dif", commands), "diff");
  EXPECT_EQ(NearestName("shaders", commands), "");
  EXPECT_EQ(NearestName("xyzzy", commands), "");
  EXPECT_EQ(NearestName("lint", {}), "");
}

TEST(NearestName, TheFirstOfEquallyNearCandidatesWins) {
  EXPECT_EQ(NearestName("ab", {"abc", "abd"}), "abc");
}

}  // namespace
}  // namespace tierlint
