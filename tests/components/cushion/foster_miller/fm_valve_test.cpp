// VALVE: shut below the cracking pressure, the curtain area π d x in the linear range, capped
// by the seat port, the lift limit; dual derivative = d(area)/dp in the linear range.
#include "easy/components/cushion/foster_miller/fm_valve.hpp"

#include <gtest/gtest.h>

#include "easy/core/dual.hpp"

namespace {

namespace fm = easy::foster_miller;

TEST(FosterMillerValve, AreaFollowsThePoppet) {
  const fm::relief_valve v{.diameter = 0.5, .crack_pressure = 100, .spring_rate = 2000, .max_lift = 0.2};
  const double port = easy::pi * 0.25 / 4;  // ft²
  EXPECT_EQ(fm::valve_area(v, 90.0), 0.0);
  // Linear range: x = (p − p_c)·port/k, A = π d x.
  const double p = 150, x = (p - 100) * port / 2000;
  EXPECT_NEAR(fm::valve_lift(v, p), x, 1e-15);
  EXPECT_NEAR(fm::valve_area(v, p), 144 * easy::pi * 0.5 * x, 1e-12);
  const auto d = fm::valve_area(v, easy::dual<1>(p, 0));
  EXPECT_NEAR(d.derivative(0), 144 * easy::pi * 0.5 * port / 2000, 1e-12);
  // Curtain area reaches the port area at x = d/4 = 0.125 ft < max_lift: capped.
  EXPECT_NEAR(fm::valve_area(v, 1e5), 144 * port, 1e-12);
  // A lift stop below d/4 caps the curtain instead.
  const fm::relief_valve s{.diameter = 0.5, .crack_pressure = 100, .spring_rate = 2000, .max_lift = 0.05};
  EXPECT_NEAR(fm::valve_area(s, 1e5), 144 * easy::pi * 0.5 * 0.05, 1e-12);
  EXPECT_EQ(fm::valve_area(fm::relief_valve{}, 1e5), 0.0);  // diameter 0: no valve
}

TEST(FosterMillerValve, RejectsBadDimensions) {
  const easy::component_info who{"foster_miller_trunk", "FM"};
  EXPECT_THROW(fm::check_relief_valve(who, {.diameter = -1}), easy::parameter_error);
  EXPECT_THROW(fm::check_relief_valve(who, {.diameter = 0.5, .spring_rate = 0}), easy::parameter_error);
  EXPECT_THROW(fm::check_relief_valve(who, {.diameter = 0.5, .max_lift = 0}), easy::parameter_error);
  EXPECT_NO_THROW(fm::check_relief_valve(who, {.diameter = 0.5}));
}

}  // namespace
