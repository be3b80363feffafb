// PERFB (easy::air_bag_perforation_areas): each of the six arrangements against a hand-computed
// area, continuity through the arrangement changes, the dual scalar.
#include "easy/components/cushion/air_bag_perforation.hpp"

#include <gtest/gtest.h>

#include "easy/core/dual.hpp"

namespace {

using A = easy::air_bag_perforation_arrangement;

// A band from 1.0 to 2.0 ft with 0.01 ft^2 per ft (q = 0.01 ft^2 per ft of arc per ft of
// width), footprint factor 0.3, on an element 2 ft wide: 0.02 ft^2 of holes in all.
easy::trunk_perforation band() {
  return {.s_begin = 1.0, .s_end = 2.0, .open_area = 0.01, .footprint_factor = 0.3, .name = "b"};
}

struct hand {
  double f1, f2;
  A arrangement;
  double to_atmosphere, in_footprint;
};

// By hand: A_atm = q w (|P| - (1 - phi)|P ∩ F|) = 0.02 (1 - 0.7 f) with f = |P ∩ F| in ft.
TEST(AirBagPerforation, SixArrangementsByHand) {
  const hand cases[] = {
      {1.5, 1.5, A::free_bag, 0.02, 0.0},                         // free: all holes open
      {2.2, 2.8, A::off_footprint, 0.02, 0.0},                    // F inboard of P
      {0.1, 1.0, A::off_footprint, 0.02, 0.0},                    // F touches P's start
      {0.5, 2.5, A::within_footprint, 0.02 * (1 - 0.7), 0.02},    // P inside F: f = 1
      {1.0, 2.0, A::within_footprint, 0.02 * 0.3, 0.02},          // P = F
      {1.6, 2.4, A::across_outer_end, 0.02 * (1 - 0.7 * 0.4), 0.008},  // f = 0.4
      {0.7, 1.25, A::across_inner_end, 0.02 * (1 - 0.7 * 0.25), 0.005}, // f = 0.25
      {1.2, 1.8, A::across_footprint, 0.02 * (1 - 0.7 * 0.6), 0.012},  // f = 0.6
  };
  for (const auto& c : cases) {
    const auto a = easy::air_bag_perforation_areas(band(), c.f1, c.f2, 2.0);
    EXPECT_EQ(a.arrangement, c.arrangement) << c.f1 << " " << c.f2;
    EXPECT_NEAR(a.to_atmosphere, c.to_atmosphere, 1e-15) << c.f1 << " " << c.f2;
    EXPECT_NEAR(a.in_footprint, c.in_footprint, 1e-15) << c.f1 << " " << c.f2;
  }
}

// A single row: all open off the footprint, phi of it under the footprint.
TEST(AirBagPerforation, SingleRow) {
  const easy::trunk_perforation row{.s_begin = 1.0, .s_end = 1.0, .open_area = 0.01,
                                    .footprint_factor = 0.3, .name = "row"};
  auto a = easy::air_bag_perforation_areas(row, 0.5, 1.5, 2.0);
  EXPECT_EQ(a.arrangement, A::within_footprint);
  EXPECT_NEAR(a.to_atmosphere, 0.006, 1e-15);
  a = easy::air_bag_perforation_areas(row, 1.2, 1.5, 2.0);
  EXPECT_EQ(a.arrangement, A::off_footprint);
  EXPECT_NEAR(a.to_atmosphere, 0.02, 1e-15);
}

// The area is continuous as the footprint grows across the band's ends (arrangements 3 -> 5
// -> 3: F inside P, across its end, then covering it), and on the dual scalar its derivative is -q w (1 - phi) per ft of overlap.
TEST(AirBagPerforation, ContinuousAndDifferentiable) {
  // F = [1.9 - half, 1.9 + half] grows from inside P across its inner end, then its outer end;
  // the overlap changes by at most 2 mm per 1 mm step, so the area by at most 0.02 0.7 2e-3.
  double prev = easy::air_bag_perforation_areas(band(), 1.85, 1.95, 2.0).to_atmosphere;
  for (double half = 0.05; half < 1.2; half += 1e-3) {
    const double a = easy::air_bag_perforation_areas(band(), 1.9 - half, 1.9 + half, 2.0).to_atmosphere;
    EXPECT_NEAR(a, prev, 0.02 * 0.7 * 2e-3 + 1e-15);
    prev = a;
  }
  using D = easy::dual<1>;
  const auto d = easy::air_bag_perforation_areas(band(), D(1.6, 0), D(2.4), 2.0);
  EXPECT_NEAR(d.to_atmosphere.derivative(0), 0.02 * 0.7, 1e-15);  // F shrinking raises the area
}

}  // namespace
