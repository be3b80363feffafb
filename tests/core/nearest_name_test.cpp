// nearest_name: the optimal-string-alignment distance against hand-counted cases, and the
// nearest name only when it is a plausible misspelling.
#include "easy/core/nearest_name.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

TEST(NearestName, EditDistanceCountsEditsAndSwaps) {
  EXPECT_EQ(easy::edit_distance("", ""), 0u);
  EXPECT_EQ(easy::edit_distance("abc", ""), 3u);
  EXPECT_EQ(easy::edit_distance("sink_rat", "sink_rate"), 1u);   // one deletion
  EXPECT_EQ(easy::edit_distance("film_gapp", "film_gap"), 1u);   // one insertion
  EXPECT_EQ(easy::edit_distance("wiegth", "weight"), 2u);        // two swaps of neighbours
  EXPECT_EQ(easy::edit_distance("wieght", "weight"), 1u);        // one swap of neighbours
  EXPECT_EQ(easy::edit_distance("kitten", "sitting"), 3u);       // the textbook case
  EXPECT_EQ(easy::edit_distance("roll", "pitch_min"), 9u);       // nothing in common: the longer length
}

TEST(NearestName, NearestNameOnlyWhenPlausible) {
  const std::vector<std::string> known{"sink_rate", "seed", "weight", "wind"};
  EXPECT_EQ(easy::nearest_name("sink_rat", known), "sink_rate");
  EXPECT_EQ(easy::nearest_name("wieght", known), "weight");
  EXPECT_EQ(easy::nearest_name("sede", known), "seed");
  EXPECT_EQ(easy::nearest_name("turbulence", known), "");  // nothing near: no guess
}

}  // namespace
