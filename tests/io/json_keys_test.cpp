// json_keys: unknown keys of a data file are errors naming the file, the key and the nearest
// known key (the edit distance itself: tests/core/nearest_name_test.cpp); a section reader's
// known keys are the ones it read; entries' values, units and whole numbers.
#include "easy/io/json_keys.hpp"

#include <gtest/gtest.h>

#include "error_message.hpp"

#include <string>
#include <vector>

namespace {

using nlohmann::json;

template <class F>
std::string error_of(F&& f) {
  return easy_test::error_message<easy::data_error>(f);
}

TEST(JsonKeys, UnknownKeyNamesFileKeyAndSuggestion) {
  const json run = json::parse(R"({"sink_rate": {"value": 8}, "sink_rat": {"value": 9}})");
  const std::string e = error_of([&] { easy::require_known_keys(run, {"sink_rate", "weight"}, "'a.json': run"); });
  EXPECT_EQ(e, "'a.json': run.sink_rat: unknown key (did you mean \"sink_rate\"?)");
  const json far = json::parse(R"({"colour": 1})");
  EXPECT_EQ(error_of([&] { easy::require_known_keys(far, {"sink_rate", "weight"}, "'a.json': run"); }),
            "'a.json': run.colour: unknown key (the known keys are \"sink_rate\", \"weight\")");
  EXPECT_EQ(error_of([&] { easy::require_known_keys(run, {"sink_rate", "sink_rat"}, "x"); }), "");
  const json top = json::parse(R"({"runn": {}})");
  EXPECT_EQ(error_of([&] { easy::require_known_keys(top, {"run"}, "'a.json':"); }),
            "'a.json': runn: unknown key (did you mean \"run\"?)");
}

TEST(JsonKeys, SectionKnowsTheKeysItRead) {
  const json data = json::parse(R"({"trunk": {"film_gap": {"value": 0.01, "unit": "ft"},
                                              "side_elements": {"value": 3, "unit": "-"},
                                              "film_gapp": {"value": 0.02, "unit": "ft"}}})");
  easy::json_section s(data, "trunk", "'t.json'");
  EXPECT_DOUBLE_EQ(s.number("film_gap", "ft"), 0.01);
  EXPECT_EQ(s.integer<int>("side_elements", "-", 1), 3);
  EXPECT_EQ(error_of([&] { s.finish(); }), "'t.json': trunk.film_gapp: unknown key (did you mean \"film_gap\"?)");
  s.allow("film_gapp");  // a documented extra key
  EXPECT_EQ(error_of([&] { s.finish(); }), "");
}

TEST(JsonKeys, SectionRefusesWrongShapes) {
  const json data = json::parse(R"({"run": "fast", "limits": {"roll": 3, "pitch": {"value": "high"},
      "yaw": {"value": 1, "unti": "deg"}, "n": {"value": 3.7}, "m": {"value": 2147483648},
      "k": {"value": 1e10}, "u": {"value": 2, "unit": "kg"}}})");
  EXPECT_EQ(error_of([&] { easy::json_section(data, "run", "'r.json'"); }),
            "'r.json': run: expected an object of entries, found string \"fast\"");
  EXPECT_EQ(error_of([&] { easy::json_section(data, "flare", "'r.json'"); }),
            "'r.json': the section \"flare\" is missing");
  EXPECT_EQ(error_of([&] { easy::json_section(json::array(), "run", "'r.json'"); }),
            "'r.json': expected an object of sections (\"run\", ...), found array");
  easy::json_section s(data, "limits", "'r.json'");
  EXPECT_EQ(error_of([&] { (void)s.number("roll", "deg"); }),
            "'r.json': limits.roll: expected an entry {\"value\": ..., \"unit\": \"deg\"}, found 3");
  EXPECT_EQ(error_of([&] { (void)s.number("pitch", "deg"); }), "'r.json': limits.pitch.value: expected a number, found \"high\"");
  EXPECT_EQ(error_of([&] { (void)s.number("yaw", "deg"); }),
            "'r.json': limits.yaw.unti: unknown key (did you mean \"unit\"?)");
  EXPECT_EQ(error_of([&] { (void)s.number("u", "lb"); }), "'r.json': limits.u.unit: \"kg\" must be \"lb\"");
  EXPECT_EQ(error_of([&] { (void)s.number("none", "lb"); }), "'r.json': limits.none: the entry is missing");
  EXPECT_EQ(error_of([&] { (void)s.integer<int>("n", "-"); }),
            "'r.json': limits.n.value: 3.7 is not a whole number (write the digits of an integer in "
            "[-2147483648, 2147483647])");
  EXPECT_EQ(error_of([&] { (void)s.integer<int>("m", "-"); }),
            "'r.json': limits.m.value: 2147483648 is outside [-2147483648, 2147483647]");
  EXPECT_NE(error_of([&] { (void)s.integer<int>("k", "-"); }).find("is not a whole number"), std::string::npos);
  EXPECT_EQ(error_of([&] { (void)s.integer<int>("u", "kg", 3, 10); }), "'r.json': limits.u.value: 2 is outside [3, 10]");
}

}  // namespace
