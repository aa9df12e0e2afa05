// Tests of design/input/key_suggestion.hpp: the one "did you mean" of every unknown key.
#include "input/key_suggestion.hpp"

#include <gtest/gtest.h>

namespace truckopt {
namespace {

TEST(KeySuggestion, FindsTheKeyAMissingLetterOrAnUnderscoreSpoils) {
  const std::vector<std::string> track = {"tangent_length", "spiral_length", "curve_length", "degree_of_curve",
                                          "radius", "superelevation"};
  EXPECT_EQ(did_you_mean("degre_of_curve", track), " (did you mean 'degree_of_curve'?)");
  EXPECT_EQ(did_you_mean("super_elevation", track), " (did you mean 'superelevation'?)");
}

TEST(KeySuggestion, SuggestsNothingWhenNoKeyIsClose) {
  EXPECT_EQ(did_you_mean("colour", {"tangent_length", "radius"}), "");
  EXPECT_EQ(closest_key("radius", {"radius"}), "");  // the key itself is no suggestion
}

TEST(KeySuggestion, PrefersTheNearestAndTheFirstOfEquals) {
  EXPECT_EQ(closest_key("mas", {"max_step", "mass"}), "mass");
  EXPECT_EQ(closest_key("ab", {"ac", "ad"}), "ac");
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

}  // namespace
}  // namespace truckopt
