// The Jindivik ACLS landing (examples/jindivik_acls_landing): its physics from the assembled
// run, using the example's own model and set-up headers.
//   - energy bookkeeping from touchdown to stop: the change of the body's kinetic + potential
//     energy equals the work of all applied loads, and the trunk's share of that work equals
//     minus (the work done on the trunk and cushion air + the friction work), both integrated
//     from the recorded loads, velocities, pressures and volume rates;
//   - the settled state on the cushion equals the static equilibrium found by easy::trim, and
//     that equilibrium has no growing mode other than the slow runway-speed root (linearize +
//     modal_analysis: the self-excited heave and pitch of docs/landing.md are gone);
//   - a steeper approach touches down faster and loads the airframe more;
//   - a golden summary (calm air: the seed does not enter);
//   - the approach trims at corners of examples/landing_dispersion's dispersion box (weight,
//     approach speed, sink rate, headwind), where the fixed initial guesses do not converge;
//   - bad options are named errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <cstdio>
#include <vector>

#include "easy/analysis/modal.hpp"
#include "landing_setup.hpp"

namespace {

using landing::g0;
constexpr double rad = easy::rad_per_deg;

struct prepared {
  landing::landing_data data;
  landing::run_options opt;
  landing::landing_system sys;
  jindivik::flight_point fp;
};

prepared prepare(double sink_rate, double turbulence, double stop_speed = 0) {
  prepared p{landing::read_data(JINDIVIK_DATA, JINDIVIK_ACLS_DATA), {}, {}, {}};
  p.opt = p.data.run;
  p.opt.sink_rate = sink_rate;
  p.opt.turbulence = turbulence;
  p.opt.approach_height = 60;  // a short final: the run stays short under sanitizers
  if (stop_speed > 0) p.opt.stop_speed = stop_speed;
  landing::configure(p.sys, p.data, p.opt);
  p.fp = landing::trim_approach(p.sys, p.data, p.opt);
  return p;
}

/// The landing in calm air from a 60 ft final to the stop (1.7 ft/s), recorded finely for the
/// energy integrals (easy::bdf: about 0.3 s of CPU at -O1).
struct LandingTest : ::testing::Test {
  static inline prepared* base = nullptr;
  static inline landing::landing_run* run = nullptr;
  static void SetUpTestSuite() {
    base = new prepared(prepare(8.0, 0.0));
    run = new landing::landing_run(landing::run_landing(base->sys, base->data, base->opt, base->fp, 0.002));
  }
  static void TearDownTestSuite() {
    delete run;
    delete base;
  }
};

TEST_F(LandingTest, PhasesHappenInOrder) {
  const auto& s = run->summary;
  ASSERT_TRUE(s.stopped);
  EXPECT_LT(s.t_flare, s.t_touchdown);
  EXPECT_LT(s.t_touchdown, s.t_stop);
  EXPECT_GT(s.slide_out_distance, 0);
  EXPECT_GT(s.stopping_distance, s.slide_out_distance);
}

// From touchdown to stop, with the loads, velocities and rates recorded every 2 ms and
// integrated by the trapezoidal rule.
TEST_F(LandingTest, EnergyBookkeepingFromTouchdownToStop) {
  const auto& h = run->sim.history;
  const auto& t = h.time();
  const double m = base->sys.parameter("ol.mass");
  const double ixx = base->sys.parameter("rb.xxi"), iyy = base->sys.parameter("rb.yyi"),
               izz = base->sys.parameter("rb.zzi"), ixz = base->sys.parameter("rb.xzi");
  const double mu = base->sys.parameter("tk.friction"), us = base->sys.parameter("tk.friction_speed");
  auto col = [&](const char* n) { return &h.column(n); };
  const auto *u = col("rb.u"), *v = col("rb.v"), *w = col("rb.w"), *p = col("rb.p"), *q = col("rb.q"),
             *r = col("rb.r"), *hh = col("rb.h"), *ud = col("ol.udot"), *vd = col("dl.vdot"),
             *wd = col("ol.wdot"), *tx = col("dl.tx"), *ty = col("ol.ty"), *tz = col("dl.tz"),
             *fx = col("tk.fx"), *fy = col("tk.fy"), *fz = col("tk.fz"), *mx = col("tk.mx"),
             *my = col("tk.my"), *mz = col("tk.mz"), *pt = col("tk.pt"), *pc = col("tk.pc"),
             *vtr = col("tk.vt_rate"), *vcr = col("tk.vc_rate"), *lift = col("tk.lift"),
             *ac = col("tk.a_c"), *xd = col("rb.xd");
  auto energy = [&](std::size_t k) {
    const double P = (*p)[k] * rad, Q = (*q)[k] * rad, R = (*r)[k] * rad;
    return 0.5 * m * ((*u)[k] * (*u)[k] + (*v)[k] * (*v)[k] + (*w)[k] * (*w)[k]) +
           0.5 * (ixx * P * P + iyy * Q * Q + izz * R * R - 2 * ixz * P * R) + m * g0 * (*hh)[k];
  };
  auto p_total = [&](std::size_t k) {
    return m * ((*ud)[k] * (*u)[k] + (*vd)[k] * (*v)[k] + (*wd)[k] * (*w)[k]) +
           ((*tx)[k] * (*p)[k] + (*ty)[k] * (*q)[k] + (*tz)[k] * (*r)[k]) * rad;
  };
  auto p_trunk = [&](std::size_t k) {
    return (*fx)[k] * (*u)[k] + (*fy)[k] * (*v)[k] + (*fz)[k] * (*w)[k] +
           ((*mx)[k] * (*p)[k] + (*my)[k] * (*q)[k] + (*mz)[k] * (*r)[k]) * rad;
  };
  auto p_air = [&](std::size_t k) { return -((*pt)[k] * (*vtr)[k] + (*pc)[k] * (*vcr)[k]); };
  auto p_friction = [&](std::size_t k) {
    const double x = (*xd)[k];
    return mu * ((*lift)[k] - (*pc)[k] * (*ac)[k]) * x * x / std::sqrt(x * x + us * us);
  };
  const double t0 = run->summary.t_touchdown, t1 = run->summary.t_stop;
  std::size_t k0 = 0;
  while (t[k0] < t0) ++k0;
  double w_total = 0, w_trunk = 0, w_air = 0, w_friction = 0;
  std::size_t k1 = k0;
  for (std::size_t k = k0 + 1; k < t.size() && t[k] <= t1; ++k) {
    const double dt = t[k] - t[k - 1];
    w_total += 0.5 * dt * (p_total(k) + p_total(k - 1));
    w_trunk += 0.5 * dt * (p_trunk(k) + p_trunk(k - 1));
    w_air += 0.5 * dt * (p_air(k) + p_air(k - 1));
    w_friction += 0.5 * dt * (p_friction(k) + p_friction(k - 1));
    k1 = k;
  }
  const double e0 = energy(k0), e1 = energy(k1), ke0 = 0.5 * m * (*u)[k0] * (*u)[k0];
  std::printf("touchdown -> stop: dE = %.6g ft*lb; work: all loads %.6g, trunk %.6g (air %.6g, friction %.6g), "
              "aerodynamics and thrust %.6g\n",
              e1 - e0, w_total, w_trunk, -w_air, -w_friction, w_total - w_trunk);
  // The body's energy balance: the trapezoidal error of 2 ms samples over loads that change in
  // tens of ms is far below 0.2 % of the touchdown kinetic energy.
  EXPECT_NEAR(e1 - e0, w_total, 2e-3 * ke0);
  // The trunk's work splits into the work on its air (p dV of both chambers) and the friction;
  // 1 % of the trunk's work covers the trapezoidal error and the second-order neglect of the
  // section shape's change with the pressure ratio (docs/cushion.md).
  EXPECT_NEAR(w_trunk, -w_air - w_friction, 1e-2 * std::abs(w_trunk));
  EXPECT_GT(w_friction, 0);  // friction only takes energy out
}

// After the stop, 15 s more at idle: the state settles on the static equilibrium that trim
// finds from it (a slow creep where the footprint friction balances the idle thrust less drag).
TEST_F(LandingTest, SettledStateIsTheStaticEquilibrium) {
  auto sys = base->sys;
  sys.set_initial_state(run->sim.final_state);
  const double t0 = run->sim.final_time;
  const auto settle = easy::simulate<easy::with_stiff>(
      sys, {.t0 = t0, .t1 = t0 + 15, .method = easy::integrator::bdf, .rtol = 1e-8, .atol = 1e-8,
            .print_interval = 0.5, .record = {"rb.h", "rb.pit", "tk.pt", "tk.pc", "rb.xd"}});
  sys.set_initial_state(settle.final_state);
  auto eq = sys;
  easy::trim_spec spec;
  spec.hold("rb.yaw").unsteady("rb.yaw").hold("pos.x").unsteady("pos.x");
  const auto r = easy::trim(eq, spec, {.time = settle.final_time, .tolerance = 1e-7});
  r.require_converged();
  r.apply(eq);
  const auto& xs = settle.final_state;
  const auto& xe = eq.initial_state();
  auto at = [&](const auto& x, const char* n) { return x[static_cast<Eigen::Index>(sys.state_index(n))]; };
  std::printf("settled: z %.5f ft, pit %.5f deg, pt %.4f psfg, pc %.4f psfg, u %.5f ft/s; trim: %.5f, %.5f, %.4f, %.4f, %.5f\n",
              at(xs, "rb.z"), at(xs, "rb.pit"), at(xs, "tk.pt"), at(xs, "tk.pc"), at(xs, "rb.u"), at(xe, "rb.z"),
              at(xe, "rb.pit"), at(xe, "tk.pt"), at(xe, "tk.pc"), at(xe, "rb.u"));
  // The slowest oscillatory mode on the cushion is the pitch mode: at speed (110 ft/s) about
  // -0.39 +/- 19.9j 1/s (time constant 2.6 s), so the touchdown transient has died out during
  // the 47 s slide-out; at the creep it is -0.058 +/- 16.9j (17 s), and what remains of it after
  // the 15 s settle was measured at 0.0009 deg (-O1 and ASan -O0 alike). The pressures and the
  // creep speed settle with time constants under 0.3 s. Tolerances: 1 mm of height, 0.01 deg,
  // 0.05 psf, 0.01 ft/s (the trim itself converges to 1e-7).
  EXPECT_NEAR(at(xs, "rb.z"), at(xe, "rb.z"), 1e-3);
  EXPECT_NEAR(at(xs, "rb.pit"), at(xe, "rb.pit"), 1e-2);
  EXPECT_NEAR(at(xs, "tk.pt"), at(xe, "tk.pt"), 5e-2);
  EXPECT_NEAR(at(xs, "tk.pc"), at(xe, "tk.pc"), 5e-2);
  EXPECT_NEAR(at(xs, "rb.u"), at(xe, "rb.u"), 1e-2);
  // on the cushion: the ground carries the weight less the aerodynamic lift at creep speed
  // (negligible) and the idle thrust's vertical share at the settled pitch (under 1 %)
  EXPECT_NEAR(eq.value("tk.lift", xe, settle.final_time), base->opt.weight, 0.02 * base->opt.weight);
  // The equilibrium's modes: no growing oscillation (with T1's film clearance of 0.002 ft the
  // heave and pitch modes on the cushion grow, docs/landing.md). Real roots of the neutral
  // position/heading states are at rounding level.
  const auto modes = easy::modal_analysis(easy::linearize(eq, xe, eq.inputs(), {.time = settle.final_time}));
  for (const auto& m : modes)
    if (m.oscillatory) {
      std::printf("mode %.4g %+.4gj (zeta %.4f): %s\n", m.eigenvalue.real(), m.eigenvalue.imag(), m.damping_ratio,
                  m.participation.front().state.c_str());
      EXPECT_LT(m.eigenvalue.real(), 0) << m.participation.front().state;
    }
}

// The calm-air summary against tests/examples/jindivik_acls_landing_golden.json (written from
// a reviewed run at -O1). Tolerances: 0.02 s on event times (event_tol is 1e-8 s, but a
// different rounding at -O0/-O3 or under sanitizers can change the adaptive step sequence,
// whose error is of the order of rtol = 1e-6 relative, amplified through the touchdown), and
// 0.5 % on every other quantity (2 ft/0.05 ft/s floors for quantities near zero).
TEST_F(LandingTest, GoldenSummary) {
  const auto& s = run->summary;
  const std::vector<std::pair<const char*, double>> got{
      {"t_flare", s.t_flare},
      {"t_touchdown", s.t_touchdown},
      {"t_stop", s.t_stop},
      {"touchdown_airspeed", s.touchdown_airspeed},
      {"touchdown_sink_rate", s.touchdown_sink_rate},
      {"touchdown_pitch", s.touchdown_pitch},
      {"peak_load_factor", s.peak_load_factor},
      {"peak_trunk_pressure", s.peak_trunk_pressure},
      {"peak_cushion_pressure", s.peak_cushion_pressure},
      {"slide_out_distance", s.slide_out_distance},
      {"stopping_distance", s.stopping_distance}};
  std::printf("{\n");
  for (std::size_t k = 0; k < got.size(); ++k)
    std::printf("  \"%s\": %.6f%s\n", got[k].first, got[k].second, k + 1 < got.size() ? "," : "");
  std::printf("}\n");
  const auto golden = easy::read_json_file(JINDIVIK_ACLS_GOLDEN);
  for (const auto& [name, value] : got) {
    ASSERT_TRUE(golden.contains(name)) << name;
    const double want = golden.at(name).get<double>();
    const bool time = std::string(name).rfind("t_", 0) == 0;
    const double tol = time ? 0.02 : std::max(5e-3 * std::abs(want), std::string(name).find("distance") != std::string::npos ? 2.0 : 0.05);
    EXPECT_NEAR(value, want, tol) << name;
  }
}

TEST(JindivikAclsLanding, SteeperApproachTouchesDownHarder) {
  auto gentle = prepare(5.0, 0.0), steep = prepare(11.0, 0.0);
  gentle.opt.t_max = steep.opt.t_max = 20;  // touchdown (8-17 s) and the first seconds of slide-out
  const auto a = landing::run_landing(gentle.sys, gentle.data, gentle.opt, gentle.fp).summary;
  const auto b = landing::run_landing(steep.sys, steep.data, steep.opt, steep.fp).summary;
  std::printf("sink 5 ft/s: touchdown sink %.3f ft/s, peak nz %.3f g; sink 11 ft/s: %.3f ft/s, %.3f g\n",
              a.touchdown_sink_rate, a.peak_load_factor, b.touchdown_sink_rate, b.peak_load_factor);
  EXPECT_GT(b.touchdown_sink_rate, a.touchdown_sink_rate + 1.0);
  EXPECT_GT(b.peak_load_factor, a.peak_load_factor);
}

// Corners of the box landing_dispersion draws from (weight 2,600-3,600 lb, approach speed
// 190-230 ft/s, sink rate 3-13 ft/s, headwind 0-25 kt): the trim must find the steady approach
// at each (13 of 40 dispersed landings failed there when it trimmed from fixed guesses only).
// The steady state is checked independently of the trim's own residual test: the airspeed of
// the airframe trim is the requested one, the mass is the requested weight, and the closed loop
// holds the glide slope (z rate = sink rate) with every other derivative small.
TEST(JindivikAclsLanding, ApproachTrimsAtTheDispersionCorners) {
  const auto data = landing::read_data(JINDIVIK_DATA, JINDIVIK_ACLS_DATA);
  struct corner {
    double weight, speed, sink, wind;
  };
  for (const corner c : {corner{3600, 190, 13, 0}, corner{2600, 230, 3, 25}, corner{3600, 230, 13, 25},
                         corner{2600, 190, 3, 0}}) {
    auto o = data.run;
    o.weight = c.weight;
    o.approach_speed = c.speed;
    o.sink_rate = c.sink;
    o.wind = c.wind;
    landing::landing_system sys;
    landing::configure(sys, data, o);
    auto direct = sys;
    jindivik::flight_point unused;
    const bool from_guesses = landing::detail::trim_approach_once(direct, data, o, 40, unused).converged;
    jindivik::flight_point fp;
    ASSERT_NO_THROW(fp = landing::trim_approach(sys, data, o)) << landing::detail::approach_text(o);
    std::printf("%s: trimmed (from the fixed guesses alone: %s), pla %.2f deg, pitch %.2f deg\n",
                landing::detail::approach_text(o).c_str(), from_guesses ? "converged" : "did not converge", fp.pla,
                fp.pit);
    // airframe trim in still air: |(u, w)| is the airspeed (tolerance: the trim's 1e-7 scaled)
    EXPECT_NEAR(std::hypot(fp.u, fp.w), c.speed, 1e-4 * c.speed);
    EXPECT_NEAR(sys.parameter("ol.mass") * g0, c.weight, 1e-9 * c.weight);
    // the closed loop's derivatives at the trimmed state: z rate = sink rate (down positive)
    const auto& x = sys.initial_state();
    landing::landing_system::state_type dx = x;
    sys(x, dx, 0.0);
    EXPECT_NEAR(dx[static_cast<Eigen::Index>(sys.state_index("rb.z"))], c.sink, 1e-5 * c.sink);
    EXPECT_NEAR(dx[static_cast<Eigen::Index>(sys.state_index("rb.u"))], 0, 1e-4);  // ft/s² (1e-7 scaled)
    EXPECT_NEAR(dx[static_cast<Eigen::Index>(sys.state_index("rb.w"))], 0, 1e-4);
    EXPECT_NEAR(dx[static_cast<Eigen::Index>(sys.state_index("tk.pt"))], 0, 1e-3);  // psf/s
  }
}

TEST(JindivikAclsLanding, BadOptionsAreNamedErrors) {
  auto o = landing::read_data(JINDIVIK_DATA, JINDIVIK_ACLS_DATA).run;
  auto expect_named = [](landing::run_options bad, const char* name) {
    try {
      landing::validate(bad);
      ADD_FAILURE() << name << " accepted";
    } catch (const easy::data_error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  auto b = o;
  b.sink_rate = -1;
  expect_named(b, "sink_rate");
  b = o;
  b.weight = 10000;
  expect_named(b, "weight");
  b = o;
  b.turbulence = NAN;
  expect_named(b, "turbulence");
  b = o;
  b.seed = 0;
  expect_named(b, "seed");
  b = o;
  b.arrestment = true;
  expect_named(b, "arrestment");
  EXPECT_NO_THROW(landing::validate(o));
}

}  // namespace
