// easy::bdf (variable-order NDF/BDF, easy/analysis/bdf.hpp): the order of accuracy on a linear
// problem with an analytic solution, no order reduction on stiff forcing, the dense output,
// Robertson's problem and the stiff lag against reference solutions, events and print points
// through easy::simulate, the reuse of Jacobians and factorisations, a restart that keeps the
// step at a held input's samples, per-state tolerances, and a call compiled for bdf alone
// (easy::compile_only).
#include "easy/analysis/bdf.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "easy/analysis/simulate.hpp"
#include "stiff_models.hpp"

namespace {

// Prothero-Robinson: x1' = lambda (x1 - sin t) + cos t, x2' = x1 - x2, x(0) = 0, with the exact
// solution x1 = sin t, x2 = (sin t - cos t + e^-t) / 2 for every lambda. lambda = -1 is not
// stiff; lambda = -1e6 is, with slow forcing: the problem on which one-step methods lose order.
struct prothero_robinson {
  using vec = Eigen::Matrix<double, 2, 1>;
  using mat = Eigen::Matrix<double, 2, 2>;
  double lambda = -1;
  std::size_t jacobian_calls = 0;
  void rhs(const vec& x, vec& dx, double t) const {
    dx[0] = lambda * (x[0] - std::sin(t)) + std::cos(t);
    dx[1] = x[0] - x[1];
  }
  void jacobian(const vec&, double, mat& j) {
    ++jacobian_calls;
    j << lambda, 0, 1, -1;
  }
  static vec exact(double t) { return {std::sin(t), 0.5 * (std::sin(t) - std::cos(t) + std::exp(-t))}; }
};

struct run_result {
  double error = 0;  // max over step ends of |x - exact|
  std::size_t steps = 0;
  easy::bdf_statistics stats{};
};

run_result integrate(prothero_robinson& p, easy::bdf_settings s, double t1) {
  easy::bdf<2> st(s);
  st.initialize(prothero_robinson::vec::Zero(), 0.0);
  run_result r;
  while (st.current_time() < t1) {
    st.do_step(p, t1);
    r.error = std::max(r.error, (st.current_state() - prothero_robinson::exact(st.current_time())).cwiseAbs().maxCoeff());
  }
  r.steps = st.statistics().steps;
  r.stats = st.statistics();
  return r;
}

// Work against precision: with the order capped at q, the global error of a convergent method
// of order q falls like steps^-q. Between rtol 1e-6 and 1e-9 on [0, 10], the observed slope
// log(e1/e2)/log(n2/n1) is compared with q: variable steps and the order climbing from 1 at the
// start blur it; measured 1.01, 2.08, 3.20, 4.58, 5.29 for q = 1..5, allowed q - 0.3 to q + 0.8.
TEST(Bdf, OrderOfAccuracyOnALinearProblem) {
  for (int q : {1, 2, 3, 4, 5}) {
    prothero_robinson p;
    // Order 1 at rtol 1e-5 and 1e-7 (at 1e-9 it would take ~300,000 steps).
    const double coarse_rtol = q == 1 ? 1e-5 : 1e-6, fine_rtol = q == 1 ? 1e-7 : 1e-9;
    const auto coarse = integrate(p, {.rtol = coarse_rtol, .atol = coarse_rtol * 1e-3, .max_order = q}, 10.0);
    const auto fine = integrate(p, {.rtol = fine_rtol, .atol = fine_rtol * 1e-3, .max_order = q}, 10.0);
    const double slope = std::log(coarse.error / fine.error) / std::log(double(fine.steps) / double(coarse.steps));
    EXPECT_GT(slope, q - 0.3) << "order " << q << ": " << coarse.steps << " -> " << fine.steps << " steps, error "
                              << coarse.error << " -> " << fine.error;
    EXPECT_LT(slope, q + 0.8) << "order " << q;
    std::printf("order %d: %zu -> %zu steps, error %.2e -> %.2e, slope %.2f\n", q, coarse.steps, fine.steps,
                coarse.error, fine.error, slope);
    // Tolerance proportionality from order 3 on: the error within 100 times the tolerance (at
    // orders 1 and 2 the global error over ~10^4 steps is far above the local tolerance:
    // measured 1.8e-7 at order 2 and rtol 1e-9).
    if (q >= 3) {
      EXPECT_LT(fine.error, 100 * 1e-9) << "order " << q;
    }
  }
}

// The NDF and the BDF of the same order differ only by kappa: both converge, and the NDF's
// larger error constant margin buys fewer steps (Shampine & Reichelt: about 20 % at orders 1-4).
TEST(Bdf, NdfTakesFewerStepsThanBdf) {
  prothero_robinson p;
  const auto ndf = integrate(p, {.rtol = 1e-8, .atol = 1e-11, .max_order = 2}, 10.0);
  const auto bdf = integrate(p, {.rtol = 1e-8, .atol = 1e-11, .max_order = 2, .formulas = easy::bdf_formulas::bdf}, 10.0);
  // Order 2 over ~2,000 steps: the global error some hundred times rtol (measured 1.0e-6 and
  // 1.2e-6); allowed 300 times.
  EXPECT_LT(ndf.error, 300 * 1e-8);
  EXPECT_LT(bdf.error, 300 * 1e-8);
  std::printf("order 2 at rtol 1e-8: NDF %zu steps, BDF %zu steps\n", ndf.steps, bdf.steps);
  EXPECT_LT(ndf.steps, bdf.steps) << ndf.steps << " against " << bdf.steps;
}

// Stiff forcing (lambda = -1e6): BDF/NDF keep their order (the error is the smooth solution's;
// the stiff component is damped), so tightening rtol 100-fold costs about 100^(1/q) more steps
// at order q ~ 4-5, under 4x (rosenbrock4 on the same kind of problem needs about 10x, its
// steps shrinking like rtol^(1/2)); and the error follows the tolerance.
TEST(Bdf, NoOrderReductionOnStiffForcing) {
  prothero_robinson p{.lambda = -1e6};
  const auto a = integrate(p, {.rtol = 1e-6, .atol = 1e-9}, 10.0);
  const auto b = integrate(p, {.rtol = 1e-8, .atol = 1e-11}, 10.0);
  EXPECT_LT(double(b.steps), 4.0 * double(a.steps)) << a.steps << " -> " << b.steps;
  EXPECT_LT(a.error, 100 * 1e-6);
  EXPECT_LT(b.error, 100 * 1e-8);
  // A constant Jacobian never fails the iteration: one evaluation per start, refreshed by age.
  EXPECT_EQ(b.stats.jacobians_on_failure, 0u);
  EXPECT_LT(b.stats.jacobians * 20, b.steps) << b.stats.jacobians << " Jacobians, " << b.steps << " steps";
}

// The continuous output between step ends: the interpolating polynomial of the differences, of
// the step's order; at the midpoints of every step it agrees with the exact solution to about
// the global error (allowed 10 times the worst step-end error), and at the step ends exactly.
TEST(Bdf, DenseOutput) {
  prothero_robinson p;
  easy::bdf<2> st({.rtol = 1e-8, .atol = 1e-11});
  st.initialize(prothero_robinson::vec::Zero(), 0.0);
  double worst_end = 0, worst_mid = 0;
  prothero_robinson::vec x;
  while (st.current_time() < 5.0) {
    st.do_step(p, 5.0);
    worst_end = std::max(worst_end, (st.current_state() - prothero_robinson::exact(st.current_time())).norm());
    const double tm = 0.5 * (st.previous_time() + st.current_time());
    st.calc_state(tm, x);
    worst_mid = std::max(worst_mid, (x - prothero_robinson::exact(tm)).norm());
    st.calc_state(st.current_time(), x);
    EXPECT_EQ(x, st.current_state());
  }
  EXPECT_LT(worst_mid, 10 * worst_end + 1e-10) << worst_mid << " against " << worst_end;
  EXPECT_EQ(st.current_time(), 5.0);
}

// Robertson's kinetics with the analytic Jacobian, against the Test Set for IVP Solvers
// reference at t = 1e11 (stiff_models.hpp). At rtol 1e-8, atol 1e-14 the relative error is
// allowed 1e-5 (a global error some hundred times the local tolerance over 23 decades of time);
// mass y1 + y2 + y3 = 1 is kept to 1e-12 (every BDF step is a linear combination of past states
// and f, which conserves it).
struct robertson {
  using vec = Eigen::Matrix<double, 3, 1>;
  using mat = Eigen::Matrix<double, 3, 3>;
  void rhs(const vec& y, vec& dy, double) const {
    dy[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    dy[2] = 3e7 * y[1] * y[1];
    dy[1] = -dy[0] - dy[2];
  }
  void jacobian(const vec& y, double, mat& j) const {
    j << -0.04, 1e4 * y[2], 1e4 * y[1],  //
        0.04, -1e4 * y[2] - 6e7 * y[1], -1e4 * y[1],  //
        0, 6e7 * y[1], 0;
  }
};

TEST(Bdf, RobertsonMatchesTheTestSetReference) {
  robertson p;
  easy::bdf<3> st({.rtol = 1e-8, .atol = 1e-14});
  st.initialize(robertson::vec(1, 0, 0), 0.0);
  const double t1 = 1e11;
  while (st.current_time() < t1) st.do_step(p, t1);
  const auto& y = st.current_state();
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(y[k], easy_test::robertson_ref_1e11[k], 1e-5 * easy_test::robertson_ref_1e11[k]) << k;
  EXPECT_NEAR(y.sum(), 1.0, 1e-12);
  const auto& s = st.statistics();
  EXPECT_LT(s.jacobians * 5, s.steps) << s.jacobians << " Jacobians for " << s.steps << " steps";
  EXPECT_LT(s.factorizations * 2, s.steps) << s.factorizations << " factorisations";
  EXPECT_GT(s.steps_at_order[5] + s.steps_at_order[4], s.steps / 2);  // mostly at high order
}

// The same through easy::simulate on the fused model: exact (dual-number) Jacobian and forward
// differences (whose perturbation floor for y2 ~ 1e-13 costs accuracy, as for rosenbrock4:
// allowed 1e-3 relative).
TEST(Bdf, RobertsonThroughSimulate) {
  auto sys = easy_test::make_robertson();
  for (auto jacobian : {easy::jacobian_method::automatic, easy::jacobian_method::finite_difference}) {
    const double tol = jacobian == easy::jacobian_method::automatic ? 1e-5 : 1e-3;
    const auto run = easy::simulate<easy::with_stiff>(
        sys, {.t1 = 1e11, .method = easy::integrator::bdf, .rtol = 1e-8, .atol = 1e-14, .print_interval = 1e9,
              .jacobian = jacobian});
    for (Eigen::Index k = 0; k < 3; ++k)
      EXPECT_NEAR(run.final_state[k], easy_test::robertson_ref_1e11[k], tol * easy_test::robertson_ref_1e11[k]) << k;
    EXPECT_GT(run.jacobian_evaluations, 0u);
    EXPECT_LT(run.jacobian_evaluations * 5, run.steps);
    EXPECT_GE(run.factorizations, run.jacobian_evaluations);
  }
}

// The stiff lag, dp/dt = 1e4 (u - p), dx/dt = p - x, u = 1 + sin t, p(0) = x(0) = 0, solved in
// closed form: p = 1 + A sin t + B cos t + C e^(-a t), a = 1e4, A = a^2 / (a^2 + 1),
// B = -a / (a^2 + 1), C = -1 - B; x follows through 1 / (s + 1).
struct lag_exact {
  static constexpr double a = 1e4, A = a * a / (a * a + 1), B = -a / (a * a + 1), C = -1 - B;
  static double p(double t) { return 1 + A * std::sin(t) + B * std::cos(t) + C * std::exp(-a * t); }
  static double x_particular(double t) {
    return 1 + A * 0.5 * (std::sin(t) - std::cos(t)) + B * 0.5 * (std::sin(t) + std::cos(t)) +
           C * std::exp(-a * t) / (1 - a);
  }
  static double x(double t) { return x_particular(t) - x_particular(0) * std::exp(-t); }
};

// Print points come from the dense output; at rtol 1e-6 (atol 1e-8) and 1e-8 (1e-10) the error
// at 200 print points over [0, 20] is within 30 times rtol in both states (measured in the
// failure message), and the Jacobian of this linear model is evaluated once per start and then
// only by age: far fewer Jacobians than steps.
TEST(Bdf, StiffLagAgainstTheClosedForm) {
  auto sys = easy_test::make_stiff_lag();
  for (double rtol : {1e-6, 1e-8}) {
    const auto run = easy::simulate<easy::with_stiff>(
        sys, {.t1 = 20, .method = easy::integrator::bdf, .rtol = rtol, .atol = rtol * 1e-2, .print_interval = 0.1});
    const auto& h = run.history;
    ASSERT_EQ(h.rows(), 201u);
    double worst = 0;
    for (std::size_t r = 0; r < h.rows(); ++r) {
      const double t = h.time()[r];
      EXPECT_NEAR(t, 0.1 * double(r), 1e-12);
      worst = std::max({worst, std::abs(h.column("pneu.fo")[r] - lag_exact::p(t)),
                        std::abs(h.column("plant.fo")[r] - lag_exact::x(t))});
    }
    EXPECT_LT(worst, 30 * rtol) << "rtol " << rtol << ": " << run.steps << " steps";
    EXPECT_LT(run.jacobian_evaluations * 20, run.steps) << run.jacobian_evaluations << " Jacobians";
    EXPECT_LT(run.factorizations * 3, run.steps) << run.factorizations << " factorisations";
  }
}

// A state event on the slow lag (x rising through 0.5) is located on the dense output to
// event_tol; the closed form's root by bisection is the reference (to 1e-6 s: the event is
// located on the numerical solution, whose error near the root is about 1e-8, over a slope of
// about 0.6 per second).
TEST(Bdf, LocatesAStateEvent) {
  auto sys = easy_test::make_stiff_lag();
  const auto run = easy::simulate<easy::with_stiff>(
      sys, {.t1 = 5, .method = easy::integrator::bdf, .rtol = 1e-8, .atol = 1e-10, .print_interval = 0.5,
            .events = {{.signal = "plant.fo", .direction = easy::crossing::rising, .level = 0.5, .terminal = true}}});
  ASSERT_EQ(run.events.size(), 1u);
  double lo = 0.1, hi = 2;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (lag_exact::x(mid) < 0.5 ? lo : hi) = mid;
  }
  EXPECT_NEAR(run.events[0].time, lo, 1e-6);
  EXPECT_TRUE(run.stopped_by_event);
  EXPECT_NEAR(run.history.final("plant.fo"), 0.5, 1e-8);
}

// A time event (SW's TC1) restarts the stepper at order 1 with a new Jacobian; the run lands on
// TC1 exactly and the slow lag afterwards follows x = 1 + A e^(-s/tau) - (1 + A) e^-s,
// A = tau / (1 - tau), s = t - TC1 (as in simulate_stiff_test).
TEST(Bdf, RestartsAtATimeEvent) {
  const double tc1 = 0.3333, tau = 1e-4;
  auto sys = easy_test::make_switched_lag(tc1, tau);
  const auto run = easy::simulate<easy::with_stiff>(
      sys, {.t1 = tc1 + 1, .method = easy::integrator::bdf, .rtol = 1e-9, .atol = 1e-12, .print_interval = 0.1});
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_EQ(run.events[0].time, tc1);
  EXPECT_EQ(run.restarts, 2u);
  const std::size_t first = easy_test::first_row_at(run.history, tc1);
  ASSERT_LT(first + 1, run.history.rows());
  EXPECT_EQ(run.history.column("pneu.fo")[first], 0.0);
  const double a = tau / (1 - tau);
  EXPECT_NEAR(run.final_state[static_cast<Eigen::Index>(sys.state_index("plant.fo"))], 1 - (1 + a) * std::exp(-1.0),
              1e-7);
}

// A call compiled for bdf alone (easy::compile_only) runs the same driver as with_stiff: the same
// history, events and counters bit for bit, on the switched lag (a time event) with a state
// event; it refuses the other methods before it runs, naming the method asked for and the set
// compiled, and a set of two methods runs both.
TEST(Bdf, CompileOnlyBdfMatchesWithStiffBitForBit) {
  const double tc1 = 0.3333, tau = 1e-4;
  const easy::simulation_options o{
      .t1 = tc1 + 1, .method = easy::integrator::bdf, .rtol = 1e-8, .atol = 1e-10, .print_interval = 0.05,
      .events = {{.signal = "plant.fo", .direction = easy::crossing::rising, .level = 0.3}}};
  auto a_sys = easy_test::make_switched_lag(tc1, tau);
  auto b_sys = easy_test::make_switched_lag(tc1, tau);
  const auto a = easy::simulate<easy::with_stiff>(a_sys, o);
  const auto b = easy::simulate<easy::compile_only<easy::integrator::bdf>>(b_sys, o);
  static_assert(easy::compile_only<easy::integrator::bdf> == easy::compiled_integrators::only_bdf);
  ASSERT_EQ(a.events.size(), 2u);  // TC1 and the crossing
  ASSERT_EQ(b.events.size(), a.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k) EXPECT_EQ(b.events[k].time, a.events[k].time);
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.jacobian_evaluations, a.jacobian_evaluations);
  ASSERT_EQ(b.history.rows(), a.history.rows());
  for (std::size_t r = 0; r < a.history.rows(); ++r) {
    EXPECT_EQ(b.history.time()[r], a.history.time()[r]);
    EXPECT_EQ(b.history.column("plant.fo")[r], a.history.column("plant.fo")[r]) << "row " << r;
    EXPECT_EQ(b.history.column("pneu.fo")[r], a.history.column("pneu.fo")[r]) << "row " << r;
  }
  EXPECT_EQ(b.final_state, a.final_state);

  auto message = [&](easy::integrator m) -> std::string {
    try {
      (void)easy::simulate<easy::compile_only<easy::integrator::bdf>>(b_sys, {.t1 = 0.1, .method = m});
    } catch (const easy::simulation_error& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string ros = message(easy::integrator::rosenbrock4);
  EXPECT_NE(ros.find("integrator::rosenbrock4 is not compiled into this call, which compiles integrator::bdf only"),
            std::string::npos)
      << ros;
  EXPECT_NE(ros.find("easy::compile_only<easy::integrator::rosenbrock4>"), std::string::npos) << ros;
  const std::string rk = message(easy::integrator::rk4);
  EXPECT_NE(rk.find("integrator::rk4 is not compiled into this call, which compiles integrator::bdf only"),
            std::string::npos)
      << rk;
  EXPECT_NE(message(easy::integrator::dopri5).find("integrator::dopri5 is not compiled"), std::string::npos);

  // The set of the two stiff methods: rosenbrock4 runs too, and rk4 is refused naming both.
  constexpr auto stiff_pair = easy::compile_only<easy::integrator::bdf, easy::integrator::rosenbrock4>;
  static_assert(easy::compiles(stiff_pair, easy::integrator::rosenbrock4) &&
                !easy::compiles(stiff_pair, easy::integrator::dopri5));
  auto c_sys = easy_test::make_switched_lag(tc1, tau);
  const auto c = easy::simulate<stiff_pair>(c_sys, o);
  EXPECT_EQ(c.final_state, a.final_state);
  try {
    (void)easy::simulate<stiff_pair>(c_sys, {.t1 = 0.1, .method = easy::integrator::rk4});
    FAIL() << "rk4 ran in a call compiled for the stiff methods only";
  } catch (const easy::simulation_error& e) {
    EXPECT_NE(std::string(e.what()).find("which compiles integrator::rosenbrock4, integrator::bdf only"),
              std::string::npos)
        << e.what();
  }
}

// Per-state absolute tolerances: on two identical decays x' = -x from 1 with rtol 1e-12, the
// state with the tight atol is held to it, the one with the loose atol is not.
struct two_decays {
  using vec = Eigen::Matrix<double, 2, 1>;
  using mat = Eigen::Matrix<double, 2, 2>;
  void rhs(const vec& x, vec& dx, double) const { dx = -x; }
  void jacobian(const vec&, double, mat& j) const { j = -mat::Identity(); }
};
TEST(Bdf, PerStateAbsoluteTolerances) {
  two_decays p;
  easy::bdf<2> st({.rtol = 1e-3, .atol_per_state = {1e-10, 1e-1}});
  st.initialize(two_decays::vec(1, 1), 0.0);
  while (st.current_time() < 20) st.do_step(p, 20.0);
  // Both states are the same function; the error test is held by the tight one, so both are
  // accurate; the loose one would alone allow far fewer steps.
  easy::bdf<2> loose({.rtol = 1e-3, .atol_per_state = {1e-1, 1e-1}});
  loose.initialize(two_decays::vec(1, 1), 0.0);
  while (loose.current_time() < 20) loose.do_step(p, 20.0);
  const double exact = std::exp(-20.0);
  EXPECT_LT(std::abs(st.current_state()[0] - exact), 1e-8);
  EXPECT_GT(std::abs(loose.current_state()[0] - exact), 1e-8);
  EXPECT_GT(st.statistics().steps, 2 * loose.statistics().steps);
}

// A held input (the turbulence noise of a landing: white noise held over DT into a gust filter
// that a stiff airframe follows): x1' = u_k - x1 / tau, x2' = lambda (x2 - x1), with u_k held on
// [k DT, (k + 1) DT), DT = 0.05 s, tau = 0.5 s, lambda = -1e4 /s, the steps ending on every
// sample (as easy::simulate ends them, system::next_sample_time). On each hold interval, with
// s = t - k DT, a = u_k tau, b = x1 - a and m = lambda / (lambda + 1 / tau) at its start,
//   x1 = a + b e^(-s / tau),   x2 = a + b m e^(-s / tau) + (x2 - a - b m) e^(lambda s).
// restart_keeping_step (what simulate does after a discrete update) against a full start at
// every sample: both within 20 rtol of the exact solution at every sample (rtol 1e-6), the kept
// restarts with no more steps and fewer Jacobians (the model's Jacobian does not change with u;
// measured: full 9,588 steps and 259 Jacobians, kept 9,074 and 187). Every sample costs steps
// either way: the stiff state's transient after each kink of x1 has to be resolved.
struct held_input_lag {
  using vec = Eigen::Matrix<double, 2, 1>;
  using mat = Eigen::Matrix<double, 2, 2>;
  static constexpr double tau = 0.5, lambda = -1e4;
  double u = 0;
  std::size_t jacobian_calls = 0;
  void rhs(const vec& x, vec& dx, double) const {
    dx[0] = u - x[0] / tau;
    dx[1] = lambda * (x[1] - x[0]);
  }
  void jacobian(const vec&, double, mat& j) {
    ++jacobian_calls;
    j << -1 / tau, 0, -lambda, lambda;
  }
  static double sample(int k) { return std::sin(1.7 * k) + 0.5 * std::cos(5.3 * k); }  // a rough "noise"
  static vec advance(const vec& x, double uk, double s) {
    const double a = uk * tau, b = x[0] - a, m = lambda / (lambda + 1 / tau), e = std::exp(-s / tau);
    return {a + b * e, a + b * m * e + (x[1] - a - b * m) * std::exp(lambda * s)};
  }
};

struct held_run {
  double error = 0;  // max over the samples of |x - exact| (inf-norm)
  easy::bdf_statistics stats{};
};

held_run integrate_held(bool keep_step) {
  constexpr double dt = 0.05, rtol = 1e-6;
  held_input_lag p;
  easy::bdf<2> st({.rtol = rtol, .atol = 1e-9});
  held_input_lag::vec exact(0, 0);
  st.initialize(exact, 0.0);
  held_run r;
  for (int k = 0; k < 200; ++k) {
    p.u = held_input_lag::sample(k);
    if (k > 0) {
      if (keep_step) {
        st.restart_keeping_step(st.current_state(), st.current_time());
      } else {
        st.initialize(st.current_state(), st.current_time());
      }
    }
    const double end = (k + 1) * dt;
    while (st.current_time() < end) st.do_step(p, end);
    exact = held_input_lag::advance(exact, p.u, dt);
    r.error = std::max(r.error, (st.current_state() - exact).cwiseAbs().maxCoeff());
  }
  r.stats = st.statistics();
  EXPECT_EQ(p.jacobian_calls, r.stats.jacobians);
  return r;
}

TEST(Bdf, RestartKeepingTheStepAtHeldSamples) {
  const held_run full = integrate_held(false), kept = integrate_held(true);
  const std::string counts = "full starts: " + std::to_string(full.stats.steps) + " steps, " +
                             std::to_string(full.stats.jacobians) + " Jacobians, error " + std::to_string(full.error) +
                             "; kept steps: " + std::to_string(kept.stats.steps) + " steps, " +
                             std::to_string(kept.stats.jacobians) + " Jacobians, error " + std::to_string(kept.error);
  EXPECT_LT(full.error, 20e-6) << counts;
  EXPECT_LT(kept.error, 20e-6) << counts;
  EXPECT_EQ(kept.stats.restarts_keeping_step, 199u);
  EXPECT_EQ(full.stats.restarts_keeping_step, 0u);
  EXPECT_EQ(kept.stats.jacobians_at_start, 1u) << counts;
  EXPECT_EQ(full.stats.jacobians_at_start, 200u) << counts;
  EXPECT_LE(kept.stats.steps, full.stats.steps) << counts;
  EXPECT_LT(kept.stats.jacobians, full.stats.jacobians) << counts;
  // Before the first step there is no step to keep: a full start.
  easy::bdf<2> fresh({.rtol = 1e-6});
  fresh.restart_keeping_step(held_input_lag::vec(1, 0), 0.0);
  EXPECT_EQ(fresh.statistics().restarts_keeping_step, 0u);
  held_input_lag p;
  fresh.do_step(p, 1.0);
  EXPECT_EQ(fresh.statistics().jacobians_at_start, 1u);
}

TEST(Bdf, RejectsBadTolerancesNamingTheStates) {
  auto sys = easy_test::make_stiff_lag();
  auto message = [&](easy::simulation_options o) -> std::string {
    try {
      (void)easy::simulate<easy::with_stiff>(sys, o);
    } catch (const easy::simulation_error& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string size = message({.t1 = 1, .method = easy::integrator::bdf, .atol_per_state = {1e-8}});
  EXPECT_NE(size.find("atol_per_state has 1 entries for the 2 states"), std::string::npos) << size;
  EXPECT_NE(size.find("'pneu.fo', 'plant.fo'"), std::string::npos) << size;
  const std::string negative = message({.t1 = 1, .method = easy::integrator::bdf, .atol_per_state = {1e-8, -1}});
  EXPECT_NE(negative.find("state 'plant.fo' is -1"), std::string::npos) << negative;
  const std::string other = message({.t1 = 1, .method = easy::integrator::dopri5, .atol_per_state = {1e-8, 1e-8}});
  EXPECT_NE(other.find("used by integrator::bdf"), std::string::npos) << other;
  // The stepper on its own checks too.
  EXPECT_THROW(easy::bdf<2>({.atol_per_state = {1e-8}}), easy::simulation_error);
  EXPECT_THROW(easy::bdf<2>({.rtol = 0}), easy::simulation_error);
  EXPECT_THROW(easy::bdf<2>({.max_order = 6}), easy::simulation_error);
  // And a call compiled without the stiff integrators refuses bdf, naming the fix.
  try {
    (void)easy::simulate(sys, {.t1 = 1, .method = easy::integrator::bdf});
    FAIL() << "bdf ran in a call compiled without it";
  } catch (const easy::simulation_error& e) {
    EXPECT_NE(std::string(e.what()).find("integrator::bdf is not compiled into this call"), std::string::npos);
  }
}

}  // namespace
