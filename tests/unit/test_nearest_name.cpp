// core/NearestName: the edit distance and the "did you mean" choice of the messages about an
// unknown command, option or case key.
#include <gtest/gtest.h>

#include "core/NearestName.hpp"

using flexwave::edit_distance;
using flexwave::nearest_name;

TEST(NearestName, EditDistanceCountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", "ab"), 2u);
  EXPECT_EQ(edit_distance("panel_sise", "panel_size"), 1u);  // one substitution
  EXPECT_EQ(edit_distance("lenght", "length"), 1u);          // a swap of neighbours
  EXPECT_EQ(edit_distance("nmae", "name"), 1u);
  EXPECT_EQ(edit_distance("ab", "ba"), 1u);
  EXPECT_EQ(edit_distance("abc", "ca"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("hydro", "hydrostatics"), 7u);
}

TEST(NearestName, ChoosesTheNearestWithinATypingMistake) {
  const std::vector<std::string> commands{"run", "modes", "hydro", "hydrostatics", "transfer"};
  EXPECT_EQ(nearest_name("rnu", commands), "run");  // a swap
  EXPECT_EQ(nearest_name("xyn", commands), "");     // 2 edits on 3 letters: too far
  EXPECT_EQ(nearest_name("rum", commands), "run");
  EXPECT_EQ(nearest_name("hydrostatic", commands), "hydrostatics");
  EXPECT_EQ(nearest_name("trasnfer", commands), "transfer");
  EXPECT_EQ(nearest_name("render", commands), "");  // nothing near
  EXPECT_EQ(nearest_name("run", commands), "");     // equal is not a mistake
  EXPECT_EQ(nearest_name("--outt", {"--out", "--quiet"}), "--out");
}
