// parameter_listing (FMWRIT): every parameter of every instance with its value, unit and, where
// the component gives parameter_meaning, its meaning; compared with the exact expected text.
#include "easy/io/parameter_listing.hpp"

#include <gtest/gtest.h>

#include <array>
#include <sstream>
#include <string>
#include <vector>

#include "easy/components/blocks/first_order_lag.hpp"
#include "easy/core/dual.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"

// Outside the anonymous namespace: a system holding these is a type of the headers
// (-Wsubobject-linkage).
namespace listing_test {

enum class fan_mode { stat = 1, dynamic = 2 };

struct curve {  // stands for a table type: anything with values()
  std::vector<double> v{1, 2, 3, 4};
  [[nodiscard]] const std::vector<double>& values() const { return v; }
};

struct segment {
  double x = 0;
};

/// A component of every parameter kind, with meanings.
template <class T = double>
struct explained {
  static constexpr easy::component_info info{"explained", "EX"};
  static constexpr easy::input<"u", "any"> u{};
  static constexpr easy::output<"y", "any"> y{};
  static constexpr easy::port_list ports{u, y};
  struct params {
    T area = 2.5;
    int stages = 3;
    fan_mode mode = fan_mode::dynamic;
    std::array<T, 2> gains{0.5, 0.25};
    std::vector<double> pressures{14.7, 15, 15.5};
    curve fan{};
    std::vector<segment> segments{segment{}, segment{}};
    double t_on = 0.1;
  };
  static constexpr easy::parameter_table<8> parameter_info{{{"area", "ft^2"},
                                                            {"stages", "-"},
                                                            {"mode", "code"},
                                                            {"gains", "-"},
                                                            {"pressures", "psia"},
                                                            {"fan", "table"},
                                                            {"segments", "table"},
                                                            {"t_on", "s"}}};
  static constexpr std::array<std::string_view, 8> parameter_meaning{
      "cushion area", "fan stages", "fan model: 1 static, 2 dynamic", "feedback gains",
      "relief pressures", "fan curve", "trunk segments", "switch-on time"};
  explicit explained(const params& p = {}) : p_(p) {}
  const params& parameters() const { return p_; }
  template <class Ctx>
  void outputs(Ctx& c) const {
    c[y] = p_.area * c[u];
  }
  params p_;
};

/// A component whose parameters include plain structs (listed as braced field values).
struct valve_geometry {
  double diameter = 0.5;
  std::array<double, 2> lift{0.1, 0.2};
  fan_mode mode = fan_mode::stat;
};
struct geometry {
  double length = 1.5;
  valve_geometry valve{};
};
template <class T = double>
struct nested {
  static constexpr easy::component_info info{"nested", ""};
  static constexpr easy::input<"u", "any"> u{};
  static constexpr easy::output<"y", "any"> y{};
  static constexpr easy::port_list ports{u, y};
  struct params {
    geometry shape{};
    T gain = 2;
  };
  static constexpr easy::parameter_table<2> parameter_info{{{"shape", "table"}, {"gain", "-"}}};
  explicit nested(const params& p = {}) : p_(p) {}
  const params& parameters() const { return p_; }
  template <class Ctx>
  void outputs(Ctx& c) const {
    c[y] = p_.gain * c[u];
  }
  params p_;
};

}  // namespace listing_test

namespace {

using listing_test::explained;
using two = easy::model<easy::instance<"ex", explained>, easy::instance<"lag", easy::first_order_lag>,
                        easy::external<"u", "ft">, easy::connect<"u", "ex.u">, easy::connect<"ex.y", "lag.fin">>;

TEST(ParameterListing, ListsEveryInstanceWithMeaningsWhereGiven) {
  easy::system<two> sys;
  sys.set_parameter("lag.gain", 2);
  sys.set_parameter("lag.tc", 0.125);
  std::ostringstream os;
  easy::write_parameter_listing(os, sys);
  // explained gives parameter_meaning: a meaning column; first_order_lag does not: none.
  EXPECT_EQ(os.str(),
            "ex: explained (EX)\n"
            "  parameter  value              unit   meaning\n"
            "  area       2.5                ft^2   cushion area\n"
            "  stages     3                  -      fan stages\n"
            "  mode       2                  code   fan model: 1 static, 2 dynamic\n"
            "  gains      [0.5, 0.25]        -      feedback gains\n"
            "  pressures  [14.7, 15, 15.5]   psia   relief pressures\n"
            "  fan        table of 4 values  table  fan curve\n"
            "  segments   2 entries          table  trunk segments\n"
            "  t_on       0.1                s      switch-on time\n"
            "\n"
            "lag: first_order_lag (LA)\n"
            "  parameter  value  unit\n"
            "  gain       2      out/in\n"
            "  tc         0.125  s\n");
}

TEST(ParameterListing, OneComponentTruncatedListsAndNoMeanings) {
  explained<double>::params p;
  p.pressures = {1, 2, 3, 4, 5};
  p.area = 1.0 / 3.0;  // the shortest text that reads back exactly
  std::ostringstream os;
  easy::write_parameter_listing(os, explained<double>(p), "", {.max_values = 2, .meanings = false});
  EXPECT_EQ(os.str(),
            "explained (EX)\n"
            "  parameter  value                   unit\n"
            "  area       0.3333333333333333      ft^2\n"
            "  stages     3                       -\n"
            "  mode       2                       code\n"
            "  gains      [0.5, 0.25]             -\n"
            "  pressures  [1, 2, ... (5 values)]  psia\n"
            "  fan        table of 4 values       table\n"
            "  segments   2 entries               table\n"
            "  t_on       0.1                     s\n");
  EXPECT_EQ(std::stod("0.3333333333333333"), 1.0 / 3.0);
}

TEST(ParameterListing, PlainStructsAsBracedFieldValues) {
  std::ostringstream os;
  easy::write_parameter_listing(os, listing_test::nested<double>(), "n");
  EXPECT_EQ(os.str(),
            "n: nested\n"
            "  parameter  value                        unit\n"
            "  shape      {1.5, {0.5, [0.1, 0.2], 1}}  table\n"
            "  gain       2                            -\n");
}

TEST(ParameterListing, ListsTheValuesOfADualScalarSystem) {
  // The model rebound to the dual number (as trim and the stiff Jacobian use it) lists the
  // same values: the value part of each dual parameter.
  easy::system<two> sys;
  sys.set_parameter("ex.area", 4);
  std::ostringstream plain, dual;
  easy::write_parameter_listing(plain, sys);
  easy::write_parameter_listing(dual, sys.rebind<easy::dual<2>>());
  EXPECT_EQ(plain.str(), dual.str());
  EXPECT_NE(plain.str().find("  area       4 "), std::string::npos);
}

}  // namespace
