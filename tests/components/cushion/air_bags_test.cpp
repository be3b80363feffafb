// AB (easy::air_bags): ground loads against hand sums of the ICB look-ups, the friction law
// (|MUT| <= mu, the slip rate), the volume rate of eq. B2, the static equilibrium by trim on
// the dual scalar (pressures held: a sealed bag has a family of equilibria), parameter rules.
#include "easy/components/cushion/air_bags.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "air_bag_model.hpp"
#include "easy/analysis/trim.hpp"

namespace {

using air_bag_test::bag_params;
using air_bag_test::configure;
using air_bag_test::drop_system;

// Level, 0.25 ft into the bags: every element at Z0 = 0.696 - 0.25 below its hard structure.
drop_system::state_type state_at(drop_system& sys, double penetration, double p, double dl = 0, double dr = 0) {
  const double H = sys.component<"ab">().ic_tables()[0].free_height();
  sys.set_initial("rb.z", -(1.0 + H - penetration));
  sys.set_initial("ab.p_left", p);
  sys.set_initial("ab.p_right", p);
  sys.set_initial("ab.d_left", dl);
  sys.set_initial("ab.d_right", dr);
  return sys.initial_state();
}

TEST(AirBags, LoadsAreThePressureOnTheFootprints) {
  drop_system sys;
  configure(sys, bag_params());
  const auto x = state_at(sys, 0.25, 120.0);
  auto v = [&](const char* n) { return sys.value(n, x, 0.0); };
  const auto& t = sys.component<"ab">().ic_tables()[0];
  const double z0 = t.free_height() - 0.25;
  const auto s = t.at(z0, t.free_anchor());
  EXPECT_NEAR(s.friction_ratio, 0.0, 1e-12);  // symmetric bag, no displacement
  // Six elements of 2 ft: lift = 120 * 6 * 2 * b; fz = -lift level; no pitch or roll moment.
  EXPECT_NEAR(v("ab.a_fp"), 12 * s.footprint, 1e-12);
  EXPECT_NEAR(v("ab.lift"), 120 * 12 * s.footprint, 1e-9);
  EXPECT_NEAR(v("ab.fz"), -v("ab.lift"), 1e-9);
  EXPECT_NEAR(v("ab.my"), 0.0, 1e-9);
  EXPECT_NEAR(v("ab.mx"), 0.0, 1e-9);
  EXPECT_NEAR(v("ab.fy"), 0.0, 1e-9);
  EXPECT_NEAR(v("ab.vl"), 0.5 + 6 * s.area, 1e-12);
  EXPECT_NEAR(v("ab.mon_b1"), s.footprint, 1e-12);
  EXPECT_NEAR(v("ab.mon_f2"), 120 * 2 * s.footprint, 1e-9);
  // Volume rate at sink w: dZ0/dt = -w, dV/dt = -w sum(w_j dA/dZ0) ~ -w * 6 b (eq. B2 to the
  // table's derivative error: 3 %).
  auto x2 = x;
  x2[sys.state_index("rb.w")] = 2.0;
  EXPECT_NEAR(sys.value("ab.vl_rate", x2, 0.0), -2.0 * 6 * s.footprint, 0.03 * 12 * s.footprint);
}

// The friction law: displacing the right bag's footprint outboard loads it with a friction
// ratio that grows with the displacement and never exceeds mu; the slip rate follows
// dd/dt = -v_s r / sqrt(1 - r^2) - v_out; the lateral force is sum(MUT p b w) along +y
// (right bag, outboard) and the heave force is unchanged in sign.
TEST(AirBags, FrictionLimitsTheLateralForce) {
  drop_system sys;
  const double mu = 0.3;
  configure(sys, bag_params(0.0, mu));
  double prev = 0;
  for (double d : {0.005, 0.02, 0.05, 0.1, 0.3, 1.0}) {
    const auto x = state_at(sys, 0.25, 120.0, 0.0, d);
    const double mut = sys.value("ab.mut_right", x, 0.0);
    EXPECT_LE(std::abs(mut), mu + 1e-12) << d;
    EXPECT_GE(std::abs(mut), prev - 1e-12) << d;  // monotone in the displacement
    prev = std::abs(mut);
    EXPECT_NEAR(sys.value("ab.mut_left", x, 0.0), 0.0, 1e-12);
    const double r = std::clamp(mut / mu, -(1 - 1e-6), 1 - 1e-6);
    EXPECT_NEAR(sys.value("ab.dr_rate", x, 0.0), -0.01 * r / std::sqrt(1 - r * r), 1e-12);
    // The right bag's friction ratio times its vertical load (three elements at one depth,
    // the monitored middle one's load mon_f2 each) is the lateral force.
    const double lift_right = 3 * sys.value("ab.mon_f2", x, 0.0);
    EXPECT_NEAR(sys.value("ab.fy", x, 0.0), mut * lift_right, 1e-9 * lift_right);
  }
  EXPECT_GT(prev, 0.99 * mu);  // far enough out the footprint slides: |MUT| -> mu
  // A footprint held outboard by the ground (MUT > 0: the ground pushes the bag outboard) pulls
  // the hard structure outboard, fy > 0 for the right bag; its slip rate is inboard (restoring).
  const auto x = state_at(sys, 0.25, 120.0, 0.0, 0.05);
  EXPECT_GT(sys.value("ab.mut_right", x, 0.0), 0.0);
  EXPECT_GT(sys.value("ab.fy", x, 0.0), 0.0);
  EXPECT_LT(sys.value("ab.dr_rate", x, 0.0), 0.0);
}

// A lateral velocity (an external input): the hard structure moving right drags the
// stuck footprints left relative to it: dd/dt = -v_out at MUT = 0 (right bag: v_out = v,
// left bag: v_out = -v).
TEST(AirBags, LateralVelocityShearsTheBag) {
  using shear_model =
      easy::model<easy::instance<"ab", easy::air_bags>, easy::external<"h">, easy::external<"zd">,
                  easy::external<"pit">, easy::external<"pitd">, easy::external<"v">,
                  easy::connect<"h", "ab.h">, easy::connect<"zd", "ab.zd">, easy::connect<"pit", "ab.pit">,
                  easy::connect<"pitd", "ab.pitd">, easy::connect<"v", "ab.v">>;
  easy::system<shear_model> sys;
  sys.set_params<"ab">(bag_params());
  const double H = sys.component<"ab">().ic_tables()[0].free_height();
  sys.set_input("h", 1.0 + H - 0.25);  // 0.25 ft into the bags, level
  sys.set_input("zd", 0.0);
  sys.set_input("pit", 0.0);
  sys.set_input("pitd", 0.0);
  sys.set_input("v", 1.5);
  sys.set_initial("ab.p_left", 120.0);
  sys.set_initial("ab.p_right", 120.0);
  const auto x = sys.initial_state();
  EXPECT_NEAR(sys.value("ab.dr_rate", x, 0.0), -1.5, 1e-12);
  EXPECT_NEAR(sys.value("ab.dl_rate", x, 0.0), 1.5, 1e-12);
}

// Static equilibrium by trim (dual scalar): with the bag pressures held at 100 psfg (a sealed
// bag has an equilibrium at every pressure) the body settles where lift = weight.
TEST(AirBags, TrimFindsTheStaticEquilibrium) {
  drop_system sys;
  configure(sys, bag_params());
  state_at(sys, 0.2, 100.0);
  for (const char* s : {"rb.q", "rb.pit", "ab.p_left", "ab.p_right"}) sys.freeze(s);
  easy::trim_spec spec;
  spec.unsteady("rb.z").hold("rb.w", 0.0);
  const auto r = easy::trim(sys, spec, {.tolerance = 1e-10});
  ASSERT_TRUE(r.converged) << r.report();
  r.apply(sys);
  const auto x0 = sys.initial_state();
  EXPECT_NEAR(sys.value("ab.lift", x0, 0.0), air_bag_test::weight, 1e-6 * air_bag_test::weight);
  EXPECT_NEAR(sys.value("ab.a_fp", x0, 0.0) * 100.0, air_bag_test::weight, 1e-6 * air_bag_test::weight);
  EXPECT_NEAR(sys.value("ab.d_right", x0, 0.0), 0.0, 1e-9);
}

template <class F>
std::string rule_of(F&& f) {
  try {
    f();
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.component(), "air_bags (AB)");
    return e.parameter() + " = " + e.value() + ": " + e.rule();
  }
  return "no error";
}

TEST(AirBags, RejectsBadParameters) {
  using params = easy::air_bags<>::params;
  auto bad = [](auto edit) {
    params p = bag_params();
    edit(p);
    return rule_of([&] { easy::air_bags<> a(p); });
  };
  EXPECT_NE(bad([](params& p) { p.polytropic_n = 2.0; }).find("polytropic_n = 2: the polytropic exponent"), std::string::npos);
  EXPECT_NE(bad([](params& p) { p.cd_perf = -0.1; }).find("cd_perf = -0.1"), std::string::npos);
  EXPECT_NE(bad([](params& p) { p.friction = 0.8; }).find("friction = 0.8: the friction coefficient must lie in [0, max_friction]"),
            std::string::npos);
  EXPECT_NE(bad([](params& p) { p.slip_speed = 0; }).find("slip_speed"), std::string::npos);
  EXPECT_NE(bad([](params& p) { p.bags[1].outboard = 0; }).find("bags[1].outboard = 0"), std::string::npos);
  EXPECT_NE(bad([](params& p) { p.bags[0].elements.clear(); }).find("bags[0].elements"), std::string::npos);
  EXPECT_NE(bad([](params& p) { p.bags[0].elements[1].width = -1; }).find("bags[0].elements[1].width = -1"), std::string::npos);
  EXPECT_NE(bad([](params& p) { p.bags[1].elements[0].type = 3; }).find("bags[1].elements[0].type = 3"), std::string::npos);
  EXPECT_NE(bad([](params& p) { p.bags[0].extra_volume = -1; }).find("extra_volume"), std::string::npos);
  EXPECT_NE(bad([](params& p) { p.monitor = {7}; }).find("monitor[0] = 7"), std::string::npos);
  EXPECT_NE(bad([](params& p) { p.ic.clear(); }).find("ic = 0"), std::string::npos);
  // A perforation band past the membrane's end: PERF's own rule, naming the band.
  params p = bag_params(0.01);
  p.bags[0].holes[0].s_end = 3.0;
  try {
    easy::air_bags<> a(p);
    FAIL();
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.instance(), "vents");
    EXPECT_EQ(e.parameter(), "s_end");
  }
}

}  // namespace
