// ELAS, ELWR (easy::trunk_elastic_tables, easy::write_trunk_elastic_tables): look-ups between
// the breakpoints against direct SIDEFS/SIDELS and ENDFS/ENDLS solves; the free rule and the
// daylight gap; derivatives on the dual scalar against central differences; the printout;
// bad inputs.
#include "easy/components/cushion/trunk_elastic_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "easy/core/dual.hpp"
#include "elastic_test_support.hpp"

namespace {

using easy::trunk_elastic_kind;
using easy::trunk_elastic_type;

trunk_elastic_type side() {
  return {.kind = trunk_elastic_kind::side,
          .section = {.length = 4.0, .outer_y = 0.0, .outer_z = 0.0, .inner_y = -1.5,
                      .inner_z = 0.3, .name = "side"},
          .pressure = {200, 300, 400, 500, 600},
          .compression = easy::detail::trunk::even_grid(0.0, 0.8, 9)};
}
trunk_elastic_type bow() {
  auto t = side();
  t.kind = trunk_elastic_kind::end;
  t.section.name = "bow";
  return t;
}

const easy::trunk_elastic_tables& tables() {
  static const easy::trunk_elastic_tables ic({side(), bow()});
  return ic;
}

// Between the breakpoints (cell centres in p_t and u) against direct solves: the degree-3
// interpolation error on this coarse grid (100 psf, u step 0.1): sides within 5e-3 ft and
// ft^2 (0.1 % of the 4 ft membrane); the ends' footprint, which starts steeply at touchdown,
// measured 8.7e-3 ft at u = 0.05 (tolerance 1.5e-2), their tension 1.1 lb/ft (tolerance
// 3e-3 p_t l_0 = 3 lb/ft at 250 psf).
TEST(TrunkElasticTables, LookupsMatchDirectSolves) {
  const auto& ic = tables();
  for (double p : {250.0, 450.0}) {
    const auto fs = easy::trunk_side_free_shape(side().section, side().meridian, p, 0.6);
    EXPECT_NEAR(ic[0].free_height(p), fs.shape.free_height, 5e-4) << p;
    for (double u : {0.05, 0.35, 0.75}) {
      const double H = fs.shape.free_height;
      const double h = H - u * (H - 0.3);
      const auto s = easy::trunk_side_loaded_shape(side().section, side().meridian, p, 0.6, h);
      const auto v = ic[0].at(h, p);
      EXPECT_TRUE(v.contact);
      EXPECT_NEAR(v.footprint, s.shape.footprint, 5e-3) << p << " " << u;
      EXPECT_NEAR(v.area, s.shape.area, 5e-3) << p << " " << u;
      EXPECT_NEAR(v.cushion_edge_y, s.shape.cushion_edge_y, 5e-3) << p << " " << u;
      EXPECT_NEAR(ic[0].tension(h, p), s.tension, 2e-3 * s.tension) << p << " " << u;
    }
    const easy::trunk_end_section e{bow().section, 3.0, bow().meridian, bow().hoop};
    const auto fe = easy::trunk_end_free_shape(e, p);
    EXPECT_NEAR(ic[1].free_height(p), fe.free_height, 5e-4) << p;
    for (double u : {0.05, 0.35, 0.75}) {
      const double h = fe.free_height - u * (fe.free_height - 0.3);
      const auto g = easy::trunk_end_loaded_shape(e, p, h);
      const auto v = ic[1].at(h, p);
      EXPECT_NEAR(v.footprint, g.footprint, 1.5e-2) << p << " " << u;
      EXPECT_NEAR(v.area, g.area, 5e-3) << p << " " << u;
      EXPECT_NEAR(ic[1].tension(h, p), g.meridian_tension, 3e-3 * p * 4.0);
    }
  }
}

// Above the free height: no footprint, the free area, the daylight gap h - H.
TEST(TrunkElasticTables, FreeAboveTouchdown) {
  const auto& t = tables()[0];
  const double p = 350, H = t.free_height(p);
  const auto v = t.at(H + 0.25, p);
  EXPECT_FALSE(v.contact);
  EXPECT_EQ(v.footprint, 0.0);
  EXPECT_NEAR(v.daylight_gap, 0.25, 1e-12);
  EXPECT_NEAR(v.area, t.at(H, p).area, 1e-12);
  // The stretching shows: the free height grows with the trunk pressure (by 0.0114 ft from
  // 200 to 600 psf for this baggy side section, direct SIDEFS solves).
  EXPECT_GT(t.free_height(600.0), t.free_height(200.0) + 0.008);
}

// The dual look-up's partial derivatives equal central differences of the double look-up
// (step 1e-5 ft and 1e-3 psf: truncation ~1e-9 of these smooth cubics; tolerance 1e-6).
TEST(TrunkElasticTables, DualDerivativesAreTheTables) {
  using d2 = easy::dual<2>;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& t = tables()[k];
    const double p = 420, h = t.free_height(p) - 0.4;
    const auto v = t.at(d2(h, 0), d2(p, 1));
    const double dh = 1e-5, dp = 1e-3;
    const double a_h = (t.at(h + dh, p).area - t.at(h - dh, p).area) / (2 * dh);
    const double a_p = (t.at(h, p + dp).area - t.at(h, p - dp).area) / (2 * dp);
    EXPECT_NEAR(v.area.derivative(0), a_h, 1e-6);
    EXPECT_NEAR(v.area.derivative(1), a_p, 1e-6);
    EXPECT_GT(v.area.derivative(0), 0);  // a lower ground (h up) gives a fuller section
    EXPECT_GT(v.area.derivative(1), 0);  // pressure stretches it
  }
}

TEST(TrunkElasticTables, PrintsThePropertyArrays) {
  std::ostringstream os;
  easy::write_trunk_elastic_tables(os, tables());
  const std::string s = os.str();
  EXPECT_NE(s.find("\"side\" (side, SIDEFS/SIDELS"), std::string::npos) << s;
  EXPECT_NE(s.find("\"bow\" (end, ENDFS/ENDLS"), std::string::npos);
  EXPECT_NE(s.find("tension [lb/ft]"), std::string::npos);
  std::ostringstream h;
  h.precision(5);
  h << tables()[0].free_height(200.0);
  EXPECT_NE(s.find(h.str()), std::string::npos) << h.str();
}

TEST(TrunkElasticTables, RejectsBadInputs) {
  using elastic_test::expect_parameter_error;
  auto a = side();
  a.pressure = {100, 200, 300};
  expect_parameter_error([&] { easy::trunk_elastic_table t(a); }, "pressure", "side", "ELAS");
  a = side();
  a.pressure = {0, 200, 300, 400};
  expect_parameter_error([&] { easy::trunk_elastic_table t(a); }, "pressure[0]", "side", "ELAS");
  a = side();
  a.compression = {0, 0.2, 0.4, 1.0};
  expect_parameter_error([&] { easy::trunk_elastic_table t(a); }, "compression[3]", "side",
                         "ELAS");
  a = side();
  a.compression = {0.1, 0.2, 0.4, 0.5};
  expect_parameter_error([&] { easy::trunk_elastic_table t(a); }, "compression[0]", "side",
                         "ELAS");
  a = side();
  a.design_lambda = 1.2;
  expect_parameter_error([&] { easy::trunk_elastic_table t(a); }, "design_lambda", "side", "ELAS");
  expect_parameter_error([&] { easy::trunk_elastic_tables t({side(), side()}); }, "section.name",
                         "side", "ELAS");
  expect_parameter_error([&] { easy::trunk_elastic_tables t({}); }, "types", "", "ELAS");
  a = side();
  a.meridian = {{0.0, 0.1}, {0.0, -5.0}};
  EXPECT_THROW(easy::trunk_elastic_table t(a), easy::parameter_error);  // SIDEFS's rule
}

}  // namespace
