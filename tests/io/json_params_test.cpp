// json_params: parameters set by name from JSON (plain numbers, objects with apply_to), unit
// checking against the components' declared units, and errors that name the offending key.
#include "easy/io/json_params.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "easy/components/aircraft/longitudinal_aero.hpp"
#include "easy/components/aircraft/lateral_aero.hpp"
#include "easy/components/aircraft/rigid_body_6dof_symmetric.hpp"
#include "easy/analysis/harness.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"
#include "easy/components/blocks/analytic_function.hpp"
#include "test_components.hpp"

namespace {

using pair = easy::model<easy::instance<"ol", easy::longitudinal_aero>,
                         easy::instance<"dl", easy::lateral_aero>, easy::external<"zero", "-">,
                         easy::connect<"zero", "ol.qbar">, easy::connect<"zero", "ol.vt">,
                         easy::connect<"zero", "ol.alpha">, easy::connect<"zero", "ol.cos_alpha">,
                         easy::connect<"zero", "ol.sin_alpha">, easy::connect<"zero", "ol.ua">,
                         easy::connect<"zero", "ol.wa">, easy::connect<"zero", "ol.q">,
                         easy::connect<"zero", "dl.qbar">, easy::connect<"zero", "dl.vt">,
                         easy::connect<"zero", "dl.beta">, easy::connect<"zero", "dl.cos_alpha">,
                         easy::connect<"zero", "dl.sin_alpha">, easy::connect<"zero", "dl.ua">,
                         easy::connect<"zero", "dl.va">, easy::connect<"zero", "dl.wa">,
                         easy::connect<"zero", "dl.p">, easy::connect<"zero", "dl.r">>;

std::string error_of(const nlohmann::json& j) {
  easy::system<pair> sys;
  try {
    easy::apply_json_parameters(sys, j);
  } catch (const easy::data_error& e) {
    return e.what();
  }
  return "";
}

TEST(JsonParams, SetsNumbersAndSharedValuesByName) {
  easy::system<pair> sys;
  const auto j = nlohmann::json::parse(R"({
    "ol.cm_alpha": -0.45,
    "mass": {"value": 99.5, "unit": "slug", "apply_to": ["ol.mass", "dl.mass"],
             "source": "estimate"},
    "ol.axes": {"value": 1, "unit": "code"},
    "dl.span": {"value": 20.7, "note": "no unit: not checked"}
  })");
  const auto set = easy::apply_json_parameters(sys, j);
  EXPECT_EQ(set.size(), 5u);
  EXPECT_EQ(sys.parameter("ol.cm_alpha"), -0.45);
  EXPECT_EQ(sys.parameter("ol.mass"), 99.5);
  EXPECT_EQ(sys.parameter("dl.mass"), 99.5);
  EXPECT_EQ(sys.parameter("dl.span"), 20.7);
  EXPECT_EQ(sys.component<"ol">().parameters().axes, easy::derivative_axes::body);
}

TEST(JsonParams, ErrorsNameTheOffendingKey) {
  using nlohmann::json;
  auto has = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  std::string e = error_of(json::parse(R"({"mass": {"value": 45, "unit": "kg", "apply_to": ["ol.mass"]}})"));
  EXPECT_TRUE(has(e, "parameters.mass") && has(e, "\"kg\"") && has(e, "\"slug\"")) << e;
  e = error_of(json::parse(R"({"ol.cm_alfa": -0.4})"));
  EXPECT_TRUE(has(e, "parameters.ol.cm_alfa") && has(e, "(did you mean 'ol.cm_alpha'?)")) << e;
  e = error_of(json::parse(R"({"xyz.nothing_like_it": 1})"));  // no near name: no suggestion
  EXPECT_TRUE(has(e, "no parameter named 'xyz.nothing_like_it'") && !has(e, "did you mean")) << e;
  e = error_of(json::parse(R"({"ol.mass": -3})"));
  EXPECT_TRUE(has(e, "parameters.ol.mass") && has(e, "must be positive")) << e;
  e = error_of(json::parse(R"({"ol.mass": {"unit": "slug"}})"));
  EXPECT_TRUE(has(e, "parameters.ol.mass") && has(e, "\"value\" is missing")) << e;
  e = error_of(json::parse(R"({"ol.mass": {"value": "heavy"}})"));
  EXPECT_TRUE(has(e, "parameters.ol.mass.value") && has(e, "expected a number")) << e;
  e = error_of(json::parse(R"({"x": {"value": 1, "apply_to": "ol.mass"}})"));
  EXPECT_TRUE(has(e, "parameters.x.apply_to")) << e;
  e = error_of(json::parse(R"({"ol.mass": [1, 2]})"));
  EXPECT_TRUE(has(e, "parameters.ol.mass")) << e;
  e = error_of(json::parse(R"([1, 2])"));
  EXPECT_TRUE(has(e, "expected an object")) << e;
  // a misspelt member: the unit was not checked (45 kg taken as 45 slug)
  e = error_of(json::parse(R"({"ol.mass": {"value": 45, "unti": "kg"}})"));
  EXPECT_TRUE(has(e, "parameters.ol.mass.unti: unknown member")) << e;
}

// Each set_parameter revalidates the whole component: XXI = 955 violates the triangle
// inequality with the default YYI = ZZI = 1 until those are set; the loader retries it.
TEST(JsonParams, OrderOfEntriesDoesNotMatter) {
  easy::harness<easy::rigid_body_6dof_symmetric> h;
  const auto j = nlohmann::json::parse(R"({"unit.xxi": 955, "unit.yyi": 2149, "unit.zzi": 2807})");
  easy::apply_json_parameters(h.system(), j);
  EXPECT_EQ(h.system().parameter("unit.xxi"), 955);
  EXPECT_EQ(h.system().parameter("unit.zzi"), 2807);
  // A combination no order can satisfy is still rejected, naming a key.
  easy::harness<easy::rigid_body_6dof_symmetric> bad;
  try {
    easy::apply_json_parameters(bad.system(),
                                nlohmann::json::parse(R"({"unit.xxi": 10, "unit.yyi": 2, "unit.zzi": 3})"));
    FAIL();
  } catch (const easy::data_error& e) {
    EXPECT_NE(std::string(e.what()).find("parameters.unit.xxi"), std::string::npos) << e.what();
  }
}

TEST(JsonParams, ReadsFilesWithCommentsAndNamesBadFiles) {
  const std::string path = "json_params_test_tmp.json";
  {
    std::ofstream out(path);
    out << "{ // a comment\n \"ol.cbar\": 4.2 }\n";
  }
  easy::system<pair> sys;
  easy::apply_json_parameters(sys, easy::read_json_file(path));
  EXPECT_EQ(sys.parameter("ol.cbar"), 4.2);
  {
    std::ofstream out(path);
    out << "{ \"ol.cbar\": }";
  }
  try {
    (void)easy::read_json_file(path);
    FAIL();
  } catch (const easy::data_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW((void)easy::read_json_file("no_such_file.json"), easy::data_error);
  // a directory opens as a stream on Linux and reads as empty: it was "not valid JSON:
  // unexpected end of input"
  try {
    (void)easy::read_json_file(".");
    FAIL();
  } catch (const easy::data_error& e) {
    EXPECT_EQ(std::string(e.what()), "easy::read_json_file: '.' is a directory, not a JSON file");
  }
}

/// The message of the data_error that reading `text` from a file and applying its
/// "parameters" to a system of `Model` raises ("" if none).
template <class Model = pair>
std::string file_error_of(const std::string& text) {
  const std::string path = "json_params_test_conflicts.json";
  {
    std::ofstream out(path);
    out << text;
  }
  easy::system<Model> sys;
  std::string what;
  try {
    easy::apply_json_file(sys, path, "parameters");
  } catch (const easy::data_error& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}

TEST(JsonParams, ConflictsAndRangeErrorsNameTheFileAndTheKey) {
  auto has = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  const std::string file = "'json_params_test_conflicts.json'";
  // A key written twice: nlohmann would keep the last one silently.
  std::string e = file_error_of(R"({"parameters": {"ol.mass": 90, "ol.mass": 95}})");
  EXPECT_TRUE(has(e, file) && has(e, "'parameters.ol.mass' is written twice")) << e;
  // One parameter set by two entries.
  e = file_error_of(R"({"parameters": {"ol.mass": 90, "mass": {"value": 95, "apply_to": ["ol.mass", "dl.mass"]}}})");
  EXPECT_TRUE(has(e, file) && has(e, "parameters.mass") && has(e, "parameters.ol.mass") && has(e, "also set by")) << e;
  // A number beyond the range of a double.
  e = file_error_of(R"({"parameters": {"ol.mass": 1e999}})");
  EXPECT_TRUE(has(e, file) && has(e, "1e999")) << e;
  // An enumeration (a code) given a fraction, and a code beyond any integer.
  e = file_error_of(R"({"parameters": {"ol.axes": 1.5}})");
  EXPECT_TRUE(has(e, file) && has(e, "parameters.ol.axes") && has(e, "parameter axes = 1.5 is invalid")) << e;
  e = file_error_of(R"({"parameters": {"ol.axes": 1e300}})");
  EXPECT_TRUE(has(e, file) && has(e, "parameters.ol.axes") && has(e, "a code must be a whole number")) << e;
  // A missing top-level key.
  e = file_error_of(R"({"parameter": {"ol.mass": 90}})");
  EXPECT_TRUE(has(e, file) && has(e, "\"parameters\" is missing") && has(e, "\"parameter\"")) << e;
  // An error of the data itself also names the file.
  e = file_error_of(R"({"parameters": {"ol.mass": -1}})");
  EXPECT_TRUE(has(e, file) && has(e, "parameters.ol.mass") && has(e, "must be positive")) << e;
  // Nested objects: the full path of a repeated key.
  e = file_error_of(R"({"parameters": {}, "tables": {"t": {"x": [1], "x": [2]}}})");
  EXPECT_TRUE(has(e, "'tables.t.x' is written twice")) << e;
  EXPECT_EQ(file_error_of(R"({"parameters": {"ol.mass": 90, "dl.mass": 90}})"), "");
}

using coded_model = easy::model<easy::instance<"af", easy::analytic_function>, easy::instance<"box", easy_test::coded>>;

// Integer-coded parameters from a file take the rules of set_parameter (a whole number within the
// field's range; easy/detail/numeric_field.hpp), with its message after the file and the key.
TEST(JsonParams, IntegerParametersTakeOnlyWholeNumbersInTheirRange) {
  auto has = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  std::string e = file_error_of<coded_model>(R"({"parameters": {"af.code": 2.7}})");
  EXPECT_TRUE(has(e, "'json_params_test_conflicts.json'") && has(e, "parameters.af.code: easy::analytic_function (AF) "
                                                                   "\"af\": parameter code = 2.7 is invalid: an integer "
                                                                   "parameter must be a whole number from -2147483648 to "
                                                                   "2147483647"))
      << e;
  // 2^63 is one beyond an int64 (the largest int64 is not a double: a test against it let 2^63 through
  // to an undefined cast), 2^64 beyond a uint64; -1 is no uint32.
  e = file_error_of<coded_model>(R"({"parameters": {"box.count": 9223372036854775808}})");
  EXPECT_TRUE(has(e, "parameters.box.count") && has(e, "count = 9223372036854775808 is invalid")) << e;
  e = file_error_of<coded_model>(R"({"parameters": {"box.samples": {"value": -1, "unit": "-"}}})");
  EXPECT_TRUE(has(e, "parameters.box.samples") && has(e, "from 0 to 4294967295")) << e;
  e = file_error_of<coded_model>(R"({"parameters": {"box.enabled": 2}})");
  EXPECT_TRUE(has(e, "parameters.box.enabled") && has(e, "a switch must be 0 or 1")) << e;
  EXPECT_EQ(file_error_of<coded_model>(
                R"({"parameters": {"af.code": 6, "box.count": -9223372036854775808, "box.enabled": 1, "box.how": 2}})"),
            "");
  easy::system<coded_model> sys;
  easy::apply_json_parameters(sys, nlohmann::json::parse(R"({"box.count": 9007199254740994, "box.how": 2})"));
  EXPECT_EQ(sys.component<"box">().parameters().count, 9007199254740994);  // 2^53 + 2, exactly
  EXPECT_EQ(sys.component<"box">().parameters().how, easy_test::coded_mode::automatic);
}

}  // namespace
