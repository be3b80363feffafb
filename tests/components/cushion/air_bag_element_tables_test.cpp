// ICB (easy::air_bag_element_table): the stored arrays against direct ICLSB solves (at the
// grid points and at cell centres), the virtual-work identity dA/dZ0 = b, the inverse friction
// arrays, the out-of-range rule, the dual scalar, and every bad grid.
#include "easy/components/cushion/air_bag_element_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "easy/core/dual.hpp"

namespace {

using easy::air_bag_element_table;
using easy::air_bag_element_type;

air_bag_element_type skew() {
  return {.section = {.length = 3.0, .outer_y = 0.6, .outer_z = 0.2, .inner_y = -0.4,
                      .inner_z = 0.0, .name = "skew"},
          .depth_points = 12, .max_compression = 0.3, .friction_points = 9, .max_friction = 0.4};
}

const air_bag_element_table& table() {
  static const air_bag_element_table t(skew());
  return t;
}

double anchor_of(const easy::air_bag_shape& r) { return r.outer_edge_y + r.footprint_s_begin; }

// At the breakpoints the tables reproduce ICLSB (the same solves, to rounding).
TEST(AirBagElementTable, GridPointsAreTheDirectSolves) {
  const auto& t = table();
  const auto s = skew().section;
  for (std::size_t i = 0; i + 1 < t.depths().size(); i += 3)
    for (std::size_t k = 0; k < t.frictions().size(); k += 2) {
      const double z0 = t.depths()[i] * s.length, mut = t.frictions()[k];
      const auto d = easy::air_bag_loaded_shape(s, z0, mut);
      const auto v = t.at_friction(z0, mut);
      EXPECT_NEAR(v.footprint, d.footprint, 1e-11);
      EXPECT_NEAR(v.area, d.area, 1e-11);
      EXPECT_NEAR(v.footprint_center, d.footprint_center_y, 1e-11);
      EXPECT_NEAR(v.footprint_s_end, d.footprint_s_end, 1e-11);
    }
}

// At cell centres against direct solves (measured on this grid: 12 depths, 9 frictions). In
// the upper half of the rows (compression below 0.15) b, the centre and the anchor are within
// 5e-4 ft (measured 3.1e-4) and the area within 2e-4 ft^2; the deeper cells at positive MUT,
// where the skew bag's inner span sweeps towards pi and the shape changes fastest with MUT
// (air_bag_section.hpp, "Limit"), reach 8.2e-3 ft in b and 5.1e-3 ft in the anchor: bounds
// 1e-2 ft and 1e-3 ft^2 there. A finer MUT grid reduces them (memory and IC time only).
TEST(AirBagElementTable, CellCentresMatchDirectSolves) {
  const auto& t = table();
  const auto s = skew().section;
  const auto& z = t.depths();
  const auto& m = t.frictions();
  for (std::size_t i = 0; i + 2 < z.size(); ++i) {
    const bool upper = i >= 5;
    const double tl = upper ? 5e-4 : 1e-2, ta = upper ? 2e-4 : 1e-3;
    for (std::size_t k = 0; k + 1 < m.size(); ++k) {
      const double z0 = 0.5 * (z[i] + z[i + 1]) * s.length, mut = 0.5 * (m[k] + m[k + 1]);
      const auto d = easy::air_bag_loaded_shape(s, z0, mut);
      const auto v = t.at_friction(z0, mut);
      EXPECT_NEAR(v.footprint, d.footprint, tl) << i << " " << k;
      EXPECT_NEAR(v.area, d.area, ta) << i << " " << k;
      EXPECT_NEAR(v.footprint_center, d.footprint_center_y, tl) << i << " " << k;
      EXPECT_NEAR(v.anchor, anchor_of(d), tl) << i << " " << k;
    }
  }
}

// Virtual work, eq. B2: dA = b dZ0 - MUT b dg. On direct solves by central differences in
// (Z0, MUT) and the chain rule to (Z0, g): 1e-6 (the differences' truncation at step 1e-4).
// On the tables (the look-up's own partials, a cubic's derivative): within 3 % of b, the
// measured worst being 2 % in the deepest cells.
TEST(AirBagElementTable, VirtualWorkOfTheFootprint) {
  const auto& t = table();
  const auto s = skew().section;
  const auto& z = t.depths();
  const double e = 1e-4;
  for (std::size_t i = 1; i + 3 < z.size(); i += 2) {
    const double z0 = 0.5 * (z[i] + z[i + 1]) * s.length;
    for (double mut : {-0.3, 0.0, 0.25}) {
      const auto c = easy::air_bag_loaded_shape(s, z0, mut);
      const auto zp = easy::air_bag_loaded_shape(s, z0 + e, mut);
      const auto zm = easy::air_bag_loaded_shape(s, z0 - e, mut);
      const auto mp = easy::air_bag_loaded_shape(s, z0, mut + e);
      const auto mm = easy::air_bag_loaded_shape(s, z0, mut - e);
      const double az = (zp.area - zm.area) / (2 * e), am = (mp.area - mm.area) / (2 * e);
      const double gz = (anchor_of(zp) - anchor_of(zm)) / (2 * e);
      const double gm = (anchor_of(mp) - anchor_of(mm)) / (2 * e);
      EXPECT_GT(gm, 0);  // the anchor moves outboard with MUT
      EXPECT_NEAR(az - am * gz / gm, c.footprint, 1e-6) << z0 << " " << mut;
      EXPECT_NEAR(am / gm, -mut * c.footprint, 1e-6);
      const auto v = t.at(z0, anchor_of(c));
      EXPECT_NEAR(v.friction_ratio, mut, 5e-3);
      EXPECT_NEAR(v.area_rate, v.footprint, 0.03 * v.footprint) << z0 << " " << mut;
      EXPECT_NEAR(v.area_rate_anchor, -v.friction_ratio * v.footprint, 0.03 * v.footprint);
    }
  }
}

TEST(AirBagElementTable, OutOfRangeRule) {
  const auto& t = table();
  const auto f = easy::air_bag_free_shape(skew().section);
  const auto v = t.at_friction(f.free_height + 0.2, 0.3);
  EXPECT_FALSE(v.contact);
  EXPECT_DOUBLE_EQ(v.footprint, 0.0);
  EXPECT_NEAR(v.area, f.area, 1e-14);
  EXPECT_LT(v.compression, 0.0);
  const auto deep = t.at_friction(t.min_height() - 0.05, 0.0);
  const auto held = t.at_friction(t.min_height(), 0.0);
  EXPECT_DOUBLE_EQ(deep.footprint, held.footprint);
  EXPECT_DOUBLE_EQ(deep.area_rate, 0.0);
  EXPECT_GT(deep.compression, 0.3);
}

// On the dual scalar the look-up's derivative in Z0 is the central difference of its values
// (1e-6: the difference's truncation error at step 1e-5 ft on a cubic).
TEST(AirBagElementTable, DualScalar) {
  const auto& t = table();
  using D = easy::dual<2>;
  const double z0 = 0.5 * (t.min_height() + t.free_height()), yf = 0.12;
  const auto v = t.at(D(z0, 0), D(yf, 1));
  const double e = 1e-5;
  EXPECT_NEAR(v.footprint.derivative(0),
              (t.at(z0 + e, yf).footprint - t.at(z0 - e, yf).footprint) / (2 * e), 1e-6);
  EXPECT_NEAR(v.friction_ratio.derivative(1),
              (t.at(z0, yf + e).friction_ratio - t.at(z0, yf - e).friction_ratio) / (2 * e), 1e-4);
  EXPECT_DOUBLE_EQ(v.area.value(), t.at(z0, yf).area);
}

TEST(AirBagElementTable, RejectsBadGrids) {
  auto expect_bad = [](air_bag_element_type ty, const char* parameter) {
    try {
      air_bag_element_table t(ty);
      FAIL() << parameter;
    } catch (const easy::parameter_error& e) {
      EXPECT_EQ(e.component(), "air_bag_element_table (ICB)");
      EXPECT_EQ(e.instance(), "skew");
      EXPECT_EQ(e.parameter(), parameter);
    }
  };
  auto a = skew(); a.depth_points = 3; expect_bad(a, "depth_points");
  a = skew(); a.max_compression = 1.0; expect_bad(a, "max_compression");
  a = skew(); a.friction_points = 6; expect_bad(a, "friction_points");
  a = skew(); a.max_friction = 0; expect_bad(a, "max_friction");
  a = skew(); a.section.length = 0.5;
  try { air_bag_element_table t(a); FAIL(); } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.component(), "air_bag_section (ICB)");
    EXPECT_EQ(e.parameter(), "length");
  }
}

}  // namespace
