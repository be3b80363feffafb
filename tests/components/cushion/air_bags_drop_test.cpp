// AB drops on the 2-DOF body: a sealed bag is a conservative gas spring (kinetic + potential +
// polytropic energy, eq. C2 of detail/chamber.hpp, returns through a drop and rebound, to the
// ICB tables' interpolation error of eq. B2); with perforations open the energy never rises
// and the bounce is damped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "air_bag_model.hpp"
#include "easy/analysis/simulate.hpp"

namespace {

using air_bag_test::drop_system;
namespace dc = easy::detail::cushion;

constexpr double p_amb_psf = 14.696 * 144;

double energy(const easy::time_history& h, std::size_t i) {
  const double w = h.at(i, "rb.w"), hh = h.at(i, "rb.h");
  const double el = dc::polytropic_energy(p_amb_psf + h.at(i, "ab.p_left"), h.at(i, "ab.vl"), p_amb_psf, 1.4);
  const double er = dc::polytropic_energy(p_amb_psf + h.at(i, "ab.p_right"), h.at(i, "ab.vr"), p_amb_psf, 1.4);
  return 0.5 * air_bag_test::mass * w * w + air_bag_test::weight * hh + el + er;
}

// Released with the bag bottoms 0.1 ft clear of the ground, sinking at 3 ft/s, bags at 80 psfg.
// 0.4 s: the fall, the impact, the rebound flight and the second impact.
easy::time_history drop(double holes, double rtol) {
  drop_system sys;
  air_bag_test::configure(sys, air_bag_test::bag_params(holes));
  const double H = sys.component<"ab">().ic_tables()[0].free_height();
  sys.set_initial("rb.z", -(1.0 + H + 0.1));
  sys.set_initial("rb.w", 3.0);
  sys.set_initial("ab.p_left", 80);
  sys.set_initial("ab.p_right", 80);
  for (const char* s : {"rb.q", "rb.pit"}) sys.freeze(s);
  const auto run = easy::simulate(sys, {.t1 = 0.4, .rtol = rtol, .atol = rtol, .print_interval = 0.002,
                                        .record = {"rb.w", "rb.h", "ab.p_left", "ab.p_right", "ab.vl", "ab.vr",
                                                   "ab.a_fp", "ab.lift", "ab.mon_h1", "ab.d_left"}});
  return run.history;
}

TEST(AirBagsDrop, SealedBagIsAConservativeSpring) {
  const auto h = drop(0.0, 1e-9);
  const double e0 = energy(h, 0);
  double drift = 0, zmin = 1e9, lift_max = 0;
  for (std::size_t i = 0; i < h.rows(); ++i) {
    drift = std::max(drift, std::abs(energy(h, i) - e0));
    zmin = std::min(zmin, h.at(i, "ab.mon_h1"));
    lift_max = std::max(lift_max, h.at(i, "ab.lift"));
    // Symmetric: no lateral displacement, but for the rounding of the look-ups' MUT ~ 1e-15
    // integrated through the stiff slip law (measured 1.4e-12 ft).
    EXPECT_NEAR(h.at(i, "ab.d_left"), 0.0, 1e-9);
  }
  const double exchanged = 0.5 * air_bag_test::mass * 9.0 + air_bag_test::weight * 0.1;
  std::printf("drift %.3e ft*lb of %.1f exchanged; deepest Z0 %.4f ft; peak lift %.1f lb (%.2f g)\n", drift,
              exchanged, zmin, lift_max, lift_max / air_bag_test::weight);
  EXPECT_GT(lift_max, 1.5 * air_bag_test::weight);  // it did hit and rebound
  // Energy returns to 1e-5 of the exchanged energy (measured 1.2e-4 ft*lb, 8e-7): the force
  // p b and the volume rate from the tables' dA/dZ0 agree by eq. B2 to the tables'
  // interpolation error, small at MUT = 0 where this bag works; integration error at rtol 1e-9
  // is below that.
  EXPECT_LT(drift, 1e-5 * exchanged);
}

TEST(AirBagsDrop, PerforationsDissipate) {
  const auto h = drop(0.0015, 1e-7);
  double rise = 0;
  const double deepest = easy::air_bag_element_table(air_bag_test::bag_params().ic[0]).min_height();
  for (std::size_t i = 1; i < h.rows(); ++i) {
    rise = std::max(rise, energy(h, i) - energy(h, i - 1));
    EXPECT_GT(h.at(i, "ab.mon_h1"), deepest);  // within the tables (not bottomed)
  }
  const double exchanged = 0.5 * air_bag_test::mass * 9.0 + air_bag_test::weight * 0.1;
  const double lost = energy(h, 0) - energy(h, h.rows() - 1);
  std::printf("largest rise %.3e ft*lb per step; lost %.1f of %.1f ft*lb\n", rise, lost, exchanged);
  // Never rises (measured largest step-to-step rise 2e-11 ft*lb: integration noise; bound 1e-6
  // of the exchanged energy), and loses energy overall (measured 40.8 ft*lb in 0.4 s: the
  // impact's work and the bags' stored gas both vent).
  EXPECT_LT(rise, 1e-6 * exchanged);
  EXPECT_GT(lost, 0.1 * exchanged);
}

}  // namespace
