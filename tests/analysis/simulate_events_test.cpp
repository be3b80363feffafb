// State events in easy::simulate: located on the dense output of every integrator, recorded
// before/after, reported; handlers that change a parameter or jump the state; terminal events;
// the chattering guard.
#include "easy/analysis/simulate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_components.hpp"

namespace {

// A body of mass m falling under a force thrust.k * weight, where weight = -m g (external).
using falling = easy::model<easy::instance<"body", easy_test::mass>, easy::instance<"thrust", easy_test::gain>,
                            easy::external<"weight", "lb">, easy::connect<"weight", "thrust.u">,
                            easy::connect<"thrust.y", "body.f">>;

constexpr double g = 32.174;   // ft/s^2
constexpr double h0 = 100.0;   // ft
const double t_ground = std::sqrt(2 * h0 / g);  // exact time to fall h0 from rest

easy::system<falling> make_falling(double m = 2.0) {
  easy::system<falling> sys;
  sys.set_params<"body">({.m = m});
  sys.set_input("weight", -m * g);
  sys.set_initial("body.x", h0);
  return sys;
}

constexpr easy::integrator all_methods[] = {easy::integrator::rk4, easy::integrator::dopri5,
                                            easy::integrator::rosenbrock4};

std::size_t rows_at(const easy::time_history& h, double t) {
  std::size_t n = 0;
  for (double ti : h.time()) n += ti == t;
  return n;
}

// The motion is a quadratic in t, which every integrator and dense output here reproduces to
// rounding, so the located time is within event_tol (1e-10 s) of sqrt(2 h / g) plus rounding.
TEST(SimulateEvents, FallingBodyReachesTheGroundAtSqrt2hOverG) {
  for (auto method : all_methods) {
    auto sys = make_falling();
    const auto run = easy::simulate<easy::with_stiff>(
        sys, {.t1 = 5, .method = method, .dt = 0.01, .print_interval = 0.1,
              .events = {{.signal = "body.x", .direction = easy::crossing::falling, .terminal = true}}});
    SCOPED_TRACE(static_cast<int>(method));
    ASSERT_EQ(run.events.size(), 1u);
    const auto& e = run.events[0];
    EXPECT_EQ(e.kind, easy::event_kind::state);
    EXPECT_EQ(e.name, "body.x");
    EXPECT_EQ(e.direction, easy::crossing::falling);
    EXPECT_NEAR(e.time, t_ground, 2e-10);
    EXPECT_TRUE(run.stopped_by_event);
    EXPECT_EQ(run.final_time, e.time);
    EXPECT_NEAR(run.final_state[0], 0.0, 1e-8);           // x at the event
    EXPECT_NEAR(run.final_state[1], -g * t_ground, 1e-8);  // v at the event
    EXPECT_EQ(rows_at(run.history, e.time), 2u);             // before and after
    EXPECT_EQ(run.history.time().back(), e.time);
  }
}

// An event on an output (not a state), with a level: position_out crossing 36 ft.
TEST(SimulateEvents, OutputCrossingALevel) {
  auto sys = make_falling();
  const auto run = easy::simulate<easy::with_stiff>(
      sys, {.t1 = 3, .method = easy::integrator::dopri5,
            .events = {{.signal = "body.position_out", .direction = easy::crossing::either, .level = 36.0,
                        .name = "half-way"}}});
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_EQ(run.events[0].name, "half-way");
  EXPECT_NEAR(run.events[0].time, std::sqrt(2 * (h0 - 36.0) / g), 2e-10);
  EXPECT_FALSE(run.stopped_by_event);
  EXPECT_EQ(run.final_time, 3.0);  // not terminal: the run goes on to t1
}

// A rising-only event never fires on a falling body.
TEST(SimulateEvents, DirectionFilters) {
  auto sys = make_falling();
  const auto run = easy::simulate<easy::with_stiff>(
      sys, {.t1 = 3, .events = {{.signal = "body.x", .direction = easy::crossing::rising}}});
  EXPECT_TRUE(run.events.empty());
  EXPECT_NEAR(run.final_state[0], h0 - 0.5 * g * 9, 1e-6);
}

// The handler reverses the thrust at the ground (a parameter change): the body decelerates at
// g, stops and climbs back through x = 0 at 3 t_ground (symmetric parabola), a rising event.
TEST(SimulateEvents, HandlerChangesAParameter) {
  for (auto method : all_methods) {
    SCOPED_TRACE(static_cast<int>(method));
    auto sys = make_falling();
    int calls = 0;
    const auto run = easy::simulate<easy::with_stiff>(
        sys, {.t1 = 10, .method = method, .dt = 0.01, .rtol = 1e-10, .atol = 1e-10,
              .events = {{.signal = "body.x", .direction = easy::crossing::either}}},
        [&](const easy::event_record& e, auto& s, auto&) {
          ++calls;
          if (e.direction == easy::crossing::falling) s.set_parameter("thrust.k", -1.0);
          return e.direction == easy::crossing::rising ? easy::event_action::stop : easy::event_action::proceed;
        });
    ASSERT_EQ(run.events.size(), 2u);
    EXPECT_EQ(calls, 2);
    EXPECT_NEAR(run.events[0].time, t_ground, 1e-9);
    EXPECT_EQ(run.events[1].direction, easy::crossing::rising);
    EXPECT_NEAR(run.events[1].time, 3 * t_ground, 1e-8);
    EXPECT_TRUE(run.stopped_by_event);
    // Half-way between the events the body is at its lowest: -h0.
    EXPECT_NEAR(run.history.value_at(2 * t_ground, "body.x"), -h0, 0.5);  // linear interpolation of prints
    EXPECT_EQ(sys.parameter("thrust.k"), -1.0);
  }
}

// The handler jumps the state: a bounce with restitution e reverses and scales the velocity.
// After the first impact at t_ground with speed v, the next one is 2 e v / g later.
TEST(SimulateEvents, HandlerJumpsTheState) {
  auto sys = make_falling();
  const std::size_t v_index = sys.state_index("body.v");
  const double e = 0.8;
  const auto run = easy::simulate<easy::with_stiff>(
      sys, {.t1 = 8, .method = easy::integrator::rosenbrock4, .print_interval = 0.01,
            .events = {{.signal = "body.x", .direction = easy::crossing::falling}}},
      [&](const easy::event_record&, auto&, auto& x) { x[static_cast<Eigen::Index>(v_index)] *= -e; });
  ASSERT_EQ(run.events.size(), 2u);
  const double v_impact = g * t_ground;
  EXPECT_NEAR(run.events[1].time - run.events[0].time, 2 * e * v_impact / g, 1e-8);
  // The after-row of the first event holds the reversed velocity.
  const auto& times = run.history.time();
  std::size_t after = 0;
  for (std::size_t r = 1; r < times.size(); ++r)
    if (times[r] == run.events[0].time && times[r - 1] == times[r]) after = r;
  ASSERT_GT(after, 0u);
  EXPECT_NEAR(run.history.column("body.v")[after - 1], -v_impact, 1e-7);
  EXPECT_NEAR(run.history.column("body.v")[after], e * v_impact, 1e-7);
}

// A body put back just above the ground at rest falls onto it again after sqrt(2e-9/g) =
// 7.9e-6 s: with event_tol = 1e-6 s every event is within 10 event_tol of the last, and the
// chattering guard stops the run after max_events of them.
TEST(SimulateEvents, ChatteringGuardStopsTheRun) {
  auto sys = make_falling();
  try {
    (void)easy::simulate<easy::with_stiff>(
        sys, {.t1 = 10, .method = easy::integrator::dopri5,
              .events = {{.signal = "body.x", .direction = easy::crossing::falling}}, .event_tol = 1e-6,
              .max_events = 20},
        [](const easy::event_record&, auto&, auto& x) {
          x[0] = 1e-9;
          x[1] = 0;
        });
    FAIL() << "the chattering went unnoticed";
  } catch (const easy::simulation_error& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("chattering"), std::string::npos) << what;
    EXPECT_NE(what.find("body.x"), std::string::npos) << what;
  }
}

// Prints after a non-terminal event continue on the same grid.
TEST(SimulateEvents, PrintsContinueAfterAnEvent) {
  auto sys = make_falling();
  const auto run = easy::simulate<easy::with_stiff>(
      sys, {.t1 = 3, .print_interval = 0.5, .events = {{.signal = "body.x"}}});
  // t = 0, 0.5, ..., 3 (7 rows) and two rows at the event.
  ASSERT_EQ(run.history.rows(), 9u);
  EXPECT_EQ(run.history.time().back(), 3.0);
  EXPECT_NEAR(run.history.final("body.x"), h0 - 0.5 * g * 9, 1e-6);
}

// A latch: its discrete state turns on in `update` (after an accepted step) once its input, an
// output of another component, falls below `below`; its state counts the time since.
template <class T = double>
struct latch {
  static constexpr easy::component_info info{"latch", ""};
  static constexpr easy::input<"u", "ft"> u{};
  static constexpr easy::state<"on_time", "s"> on_time{};
  static constexpr easy::output<"on", "0/1", easy::no_feedthrough> on{};
  static constexpr easy::port_list ports{u, on_time, on};
  struct params {
    T below = 0;
  };
  static constexpr easy::parameter_table<1> parameter_info{{{"below", "ft"}}};
  explicit latch(const params& p = {}) : p_(p) {}
  const params& parameters() const { return p_; }
  template <class Ctx>
  void outputs(Ctx& c) const {
    c[on] = T(on_ ? 1.0 : 0.0);
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(on_time) = T(on_ ? 1.0 : 0.0);
  }
  template <class Ctx>
  bool update(Ctx& c) {
    if (on_ || !(easy::value_of(c[u]) < easy::value_of(p_.below))) return false;
    on_ = true;
    return true;
  }
  params p_;
  bool on_ = false;
};

using falling_latch = easy::model<easy::instance<"body", easy_test::mass>, easy::instance<"thrust", easy_test::gain>,
                                  easy::instance<"latch", latch>, easy::external<"weight", "lb">,
                                  easy::connect<"weight", "thrust.u">, easy::connect<"thrust.y", "body.f">,
                                  easy::connect<"body.position_out", "latch.u">>;

// The driver hands the discrete updates the model evaluation it made for the event functions at
// the step's end (an event on an output). The updates must see the same outputs as when they
// evaluate the model themselves (no event functions): the runs agree bit for bit, and the latch
// turns on at the first step end past the time the body falls through 36 ft (the latch state
// then counts t1 minus that step end, within one step of t1 - sqrt(2 (h0 - 36) / g)).
TEST(SimulateEvents, DiscreteUpdatesReuseTheEventEvaluation) {
  for (auto method : {easy::integrator::rk4, easy::integrator::dopri5}) {
    SCOPED_TRACE(static_cast<int>(method));
    auto run_with = [&](std::vector<easy::state_event> events) {
      easy::system<falling_latch> sys;
      sys.set_params<"body">({.m = 2.0});
      sys.set_params<"latch">({.below = 36.0});
      sys.set_input("weight", -2.0 * g);
      sys.set_initial("body.x", h0);
      return easy::simulate(sys, {.t1 = 3, .method = method, .dt = 0.01, .max_dt = 0.05, .print_interval = 0.1,
                                  .events = std::move(events)});
    };
    // acceleration is -g throughout: an output event that is evaluated at every step, never fires
    const auto with_event = run_with({{.signal = "body.acceleration", .level = 0.0}});
    const auto without = run_with({});
    EXPECT_TRUE(with_event.events.empty());
    EXPECT_EQ(with_event.steps, without.steps);
    EXPECT_EQ(with_event.restarts, without.restarts);
    for (Eigen::Index i = 0; i < without.final_state.size(); ++i)
      EXPECT_EQ(with_event.final_state[i], without.final_state[i]) << i;
    const double t_latch = 3 - without.history.final("latch.on_time");
    EXPECT_GE(t_latch, std::sqrt(2 * (h0 - 36.0) / g));
    EXPECT_LE(t_latch, std::sqrt(2 * (h0 - 36.0) / g) + 0.05);  // within one step (max_dt, rk4's dt)
  }
}

TEST(SimulateEvents, RejectsBadEventOptions) {
  auto sys = make_falling();
  EXPECT_THROW((void)easy::simulate<easy::with_stiff>(sys, {.events = {{.signal = "body.nothing"}}}), easy::name_error);
  EXPECT_THROW((void)easy::simulate<easy::with_stiff>(sys, {.events = {{.signal = "body.x"}}, .event_tol = 0}), easy::simulation_error);
  EXPECT_THROW((void)easy::simulate<easy::with_stiff>(sys, {.events = {{.signal = "body.x", .level = NAN}}}), easy::simulation_error);
}

}  // namespace
