// The landing summary (examples/jindivik_acls_landing/landing_summary.hpp) on synthetic
// recordings whose answers are known in closed form: a descent at 3 ft/s to touchdown at 20 s
// (3 ft), a slide-out decelerating at 10 ft/s² to the stop, a load-factor bump to 2.5 g. Each
// case changes one thing (a bounce, a stop in the air, no touchdown, a failed run, a limit, a
// bottoming signal) and checks the outcome, the exit code and the lists of reasons.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "landing_summary.hpp"

namespace {

constexpr double g0 = easy::detail::standard_gravity_ft_s2;
constexpr double t_td = 20, decel = 10, v0 = 200, stop_speed = 1.7;
const double t_stop = t_td + (v0 - stop_speed) / decel;  // 39.83 s

double height(double t) { return std::max(3.0, 63 - 3 * t); }
double speed(double t) { return t < t_td ? v0 : std::max(0.0, v0 - decel * (t - t_td)); }
double station(double t) {
  if (t < t_td) return v0 * t;
  return v0 * t_td + v0 * (t - t_td) - 0.5 * decel * (t - t_td) * (t - t_td);
}
double load_factor(double t) { return 1 + 1.5 * std::max(0.0, 1 - std::abs(t - 20.5) / 0.5); }  // 2.5 g at 20.5 s

struct recording {
  easy::time_history h;
  std::vector<easy::event_record> events;
};

/// The synthetic landing to t_end (t_stop: the run's terminal stop event), with `bump(t)` [ft] added to the height after touchdown and
/// `roll` [deg] throughout and `approach_roll` [deg] more before the flare (15 s); tk.f_bottom recorded when
/// `bottom` > 0 (its peak [lb]).
recording landing(double t_end, double bump = 0, double roll = 0, double bottom = 0, double approach_roll = 0) {
  std::vector<std::string> names{"rb.h", "pos.fo", "rb.xd", "rb.zd", "va.vt", "rb.pit", "rb.rol", "ol.wdot", "tk.pt",
                                 "tk.pc"};
  if (bottom > 0) names.emplace_back("tk.f_bottom");
  recording r{easy::time_history(names, std::vector<std::string>(names.size(), "-")), {}};
  for (int k = 0; k * 0.01 <= t_end + 1e-9; ++k) {
    const double t = k * 0.01;
    const double up = t > t_td ? bump * std::sin(3.14159265358979 * std::min(1.0, (t - t_td) / 2)) : 0;
    std::vector<double> row{height(t) + up, station(t), speed(t), t < t_td ? 3.0 : 0.0, speed(t) + 20, 3 - 0.1 * t,
                            roll + (t < 15 ? approach_roll : 0), -load_factor(t) * g0, 100 + 200 * (load_factor(t) - 1) / 1.5,
                            50};
    if (bottom > 0) row.push_back(bottom * std::max(0.0, 1 - std::abs(t - 20.5)));
    r.h.append(t, row);
  }
  r.events.push_back({.name = "flare", .time = 15});
  if (t_end >= t_td) r.events.push_back({.name = "touchdown", .time = t_td});
  if (t_end >= t_stop) r.events.push_back({.name = "stop", .time = t_stop});
  return r;
}

const landing::landing_limits wide{.trunk_pressure = 1000, .load_factor = 5, .pitch_min = -10, .pitch_max = 10,
                                   .roll = 10};

TEST(LandingSummary, LandingWithinLimitsExitsZero) {
  const auto r = landing(t_stop);
  const auto s = landing::summarize(r.h, r.events, wide, false, NAN);
  EXPECT_TRUE(s.failures.empty());
  EXPECT_TRUE(s.exceedances.empty());
  EXPECT_EQ(landing::landing_outcome(s), landing::outcome::landed);
  EXPECT_EQ(static_cast<int>(landing::landing_outcome(s)), 0);
  EXPECT_DOUBLE_EQ(s.t_touchdown, t_td);
  EXPECT_NEAR(s.touchdown_height, 3, 1e-9);
  EXPECT_NEAR(s.max_height_after_touchdown, 3, 1e-9);
  EXPECT_NEAR(s.peak_load_factor, 2.5, 1e-9);
  EXPECT_NEAR(s.peak_trunk_pressure, 300, 1e-9);
  // the recording ends at the stop (a terminal event) on a row of the parabola
  const double t_end = r.h.time().back();
  EXPECT_NEAR(t_end, t_stop, 1e-9);
  EXPECT_NEAR(s.slide_out_distance, station(t_end) - station(t_td), 1e-9);
  EXPECT_NEAR(s.stopping_distance, station(t_end) - station(4.33), 1e-9);  // last row above 50 ft: t = 4.33 s
  EXPECT_EQ(s.bottoming, 0);  // not recorded
  EXPECT_FALSE(s.stopped_in_air);
  const std::string text = landing::summary_text(s, false, 3000, 1500);
  EXPECT_NE(text.find("limits              none exceeded"), std::string::npos) << text;
  EXPECT_NE(text.find("(exit code 0)"), std::string::npos) << text;
}

TEST(LandingSummary, ALimitExceededExitsTwo) {
  auto limits = wide;
  limits.load_factor = 2;
  limits.pitch_min = 0;  // the pitch falls to 3 - 0.1·39.83 = -0.98 deg
  const auto r = landing(t_stop, 0, 12);
  const auto s = landing::summarize(r.h, r.events, limits, false, NAN);
  EXPECT_TRUE(s.failures.empty());
  ASSERT_EQ(s.exceedances.size(), 3u);
  EXPECT_EQ(s.exceedances[0], "load factor 2.50 > 2 g");
  EXPECT_EQ(s.exceedances[1], "pitch attitude -0.98 .. 3.00 deg outside [0, 10] deg");
  EXPECT_EQ(s.exceedances[2], "roll attitude 12.00 > 10 deg (from the flare on)");
  EXPECT_NEAR(s.roll_past_limit, 2, 1e-12);
  EXPECT_EQ(static_cast<int>(landing::landing_outcome(s)), 2);
}

TEST(LandingSummary, TheRollLimitHoldsFromTheFlareOn) {
  // 15 deg of bank in the approach (before the flare at 15 s), 4 deg after: within the 10 deg limit
  const auto r = landing(t_stop, 0, 4, 0, 11);
  const auto s = landing::summarize(r.h, r.events, wide, false, NAN);
  EXPECT_TRUE(s.exceedances.empty());
  EXPECT_DOUBLE_EQ(s.roll_max, 15);
  EXPECT_DOUBLE_EQ(s.roll_landing, 4);
  EXPECT_EQ(static_cast<int>(landing::landing_outcome(s)), 0);
  const auto text = landing::summary_text(s, false, 3197, 1500);
  EXPECT_NE(text.find("|roll| <= 15.00 deg (from the flare on 4.00 deg)"), std::string::npos) << text;
  // without a flare event it holds from touchdown; without any event, over the whole run
  auto no_flare = r;
  no_flare.events.erase(no_flare.events.begin());
  EXPECT_DOUBLE_EQ(landing::summarize(no_flare.h, no_flare.events, wide, false, NAN).roll_landing, 4);
  const auto u = landing::summarize(r.h, {}, wide, false, NAN);
  EXPECT_DOUBLE_EQ(u.roll_landing, 15);
  EXPECT_NEAR(u.roll_past_limit, 5, 1e-12);
}

TEST(LandingSummary, ABounceBeyondFiveFeetIsAnUpset) {
  const auto small = landing(t_stop, 4.0), big = landing(t_stop, 7.0);
  const auto a = landing::summarize(small.h, small.events, wide, false, NAN);
  const auto b = landing::summarize(big.h, big.events, wide, false, NAN);
  EXPECT_NEAR(a.max_height_after_touchdown, 7, 1e-3);
  EXPECT_TRUE(a.failures.empty()) << a.failures.front();
  EXPECT_NEAR(b.max_height_after_touchdown, 10, 1e-3);
  ASSERT_EQ(b.failures.size(), 1u);
  EXPECT_EQ(b.failures[0].rfind("upset: the c.g. rose to 10.00 ft after touchdown at 3.00 ft", 0), 0u) << b.failures[0];
  EXPECT_EQ(static_cast<int>(landing::landing_outcome(b)), 3);
}

TEST(LandingSummary, AStopInTheAirIsNoLanding) {
  auto r = landing(t_stop, 8.0);
  r.events.back().time = 21;  // the stop while the bump holds the c.g. ~8 ft up
  const auto s = landing::summarize(r.h, r.events, wide, false, NAN);
  EXPECT_TRUE(s.stopped_in_air);
  EXPECT_NE(std::find_if(s.failures.begin(), s.failures.end(),
                         [](const std::string& f) { return f.rfind("stopped in the air", 0) == 0; }),
            s.failures.end());
  EXPECT_EQ(landing::landing_outcome(s), landing::outcome::no_landing);
}

TEST(LandingSummary, NoTouchdownPrintsNoneAndExitsThree) {
  const auto r = landing(10);
  const auto s = landing::summarize(r.h, r.events, wide, false, NAN);
  EXPECT_EQ(s.failures, (std::vector<std::string>{"no touchdown", "no stop within t_max"}));
  EXPECT_TRUE(s.exceedances.empty());  // no NAN compared into a limit
  EXPECT_EQ(static_cast<int>(landing::landing_outcome(s)), 3);
  const std::string text = landing::summary_text(s, true, 3000, 1500);
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  EXPECT_NE(text.find("touchdown at        none"), std::string::npos) << text;
  EXPECT_NE(text.find("hook engaged at     none"), std::string::npos) << text;
  EXPECT_NE(text.find("NO LANDING          no touchdown"), std::string::npos) << text;
}

TEST(LandingSummary, AFailedRunKeepsWhatItRecorded) {
  const auto r = landing(25);
  const auto s = landing::summarize(r.h, r.events, wide, false, NAN, "easy::simulate: no progress");
  ASSERT_EQ(s.failures.size(), 2u);
  EXPECT_EQ(s.failures[0], "the run failed (recorded to t = 25.00 s): easy::simulate: no progress");
  EXPECT_EQ(s.failures[1], "no stop within t_max");
  EXPECT_DOUBLE_EQ(s.t_touchdown, t_td);  // what happened before the failure is summarized
  EXPECT_NEAR(s.peak_load_factor, 2.5, 1e-9);
  const auto none = landing::summarize(easy::time_history{}, {}, wide, false, NAN, "failed at once");
  EXPECT_EQ(none.failures.front(), "the run failed: failed at once");
  EXPECT_EQ(landing::summary_text(none, false, 3000, 1500).find("nan"), std::string::npos);
}

TEST(LandingSummary, BottomingIsThePeakOfTheTrunksBottomingLoad) {
  const auto r = landing(t_stop, 0, 0, 1234);
  const auto s = landing::summarize(r.h, r.events, wide, false, NAN);
  EXPECT_NEAR(s.bottoming, 1234, 1e-9);
  // a bottoming is a limit exceeded (exit code 2), listed with its load
  ASSERT_EQ(s.exceedances.size(), 1u);
  EXPECT_NE(s.exceedances.front().find("bottomed"), std::string::npos);
  EXPECT_NE(s.exceedances.front().find("1234 lb"), std::string::npos);
  EXPECT_TRUE(s.failures.empty());
}

}  // namespace
