// RA: the white-noise intensity, measured through the stationary variance of first-order lags
// it drives (analytic value for held samples), the sample variance Q/DT, adaptive steps that end
// on the sample grid, independence of two instances, parameter rules, AD rebind.
#include "easy/components/blocks/white_noise.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "easy/analysis/simulate.hpp"
#include "easy/components/blocks/first_order_lag.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"

namespace {

// Two independent noises; each drives a lag of its own time constant.
using noise_lags = easy::model<easy::instance<"n1", easy::white_noise>,
                               easy::instance<"n2", easy::white_noise>,
                               easy::instance<"lag1", easy::first_order_lag>,
                               easy::instance<"lag2", easy::first_order_lag>,
                               easy::connect<"n1.ra", "lag1.fin">,
                               easy::connect<"n2.ra", "lag2.fin">>;

double mean_square(const std::vector<double>& x, std::size_t skip) {
  double s = 0;
  for (std::size_t k = skip; k < x.size(); ++k) s += x[k] * x[k];
  return s / static_cast<double>(x.size() - skip);
}

// A lag ẋ = (w − x)/τ driven by white noise of two-sided intensity Q has var x = Q/(2τ). Driven
// by samples of variance σ² = Q/DT held over each step, the exact step map is
// x ← a·x + (1 − a)·w, a = e^(−DT/τ), so var x = σ²(1 − a)/(1 + a) = Q·tanh(DT/(2τ))/DT
// (0.99% below Q/(2τ) for DT/τ = 0.05, 0.0033% for DT/τ = 0.01). rk4 reproduces the step map
// to (DT/τ)⁵/120 relative. The estimate from n samples of the AR(1) sequence x has relative
// standard error sqrt(2(1 + a²)/(n(1 − a²))) (about 1.0% for τ = 0.2 s, 2.2% for τ = 1 s over
// 4000 s); the bound is 5 of them. A wrong normalisation (σ² = 2Q/DT, Q/(2·DT), π·Q/DT, or
// 2·DT as the seed words it) misses by a factor of 2 or more.
TEST(WhiteNoise, IntensityMeasuredThroughFirstOrderLags) {
  const double q = 2.5, dt = 0.01, tau1 = 0.2, tau2 = 1.0, t1 = 4000.0;
  easy::system<noise_lags> sys;
  sys.set_params<"n1">({.seed = 101, .intensity = q, .dt = dt});
  sys.set_params<"n2">({.seed = 202, .intensity = q, .dt = dt});
  sys.set_params<"lag1">({.gain = 1, .tc = tau1});
  sys.set_params<"lag2">({.gain = 1, .tc = tau2});
  const auto run = easy::simulate(sys, {.t1 = t1, .method = easy::integrator::rk4, .dt = dt,
                                        .print_interval = dt,
                                        .record = {"lag1.fo", "lag2.fo", "n1.ra"}});
  EXPECT_EQ(sys.warnings().total(), 0u);
  const std::size_t skip = 2000;  // 20 s: 20 time constants of the slower lag
  for (const auto& [name, tau] : {std::pair{"lag1.fo", tau1}, std::pair{"lag2.fo", tau2}}) {
    const auto& x = run.history.column(name);
    const double n = static_cast<double>(x.size() - skip);
    const double a = std::exp(-dt / tau);
    const double expected = q * std::tanh(dt / (2 * tau)) / dt;
    const double rel_se = std::sqrt(2 * (1 + a * a) / (n * (1 - a * a)));
    EXPECT_NEAR(mean_square(x, skip) / expected, 1.0, 5 * rel_se) << name;
    EXPECT_NEAR(expected * 2 * tau / q, 1.0, 0.011);  // the continuous limit Q/(2τ)
  }
  // The held samples themselves: variance Q/DT (independent samples, standard error sqrt(2/n)).
  const auto& w = run.history.column("n1.ra");
  const double n = static_cast<double>(w.size());
  EXPECT_NEAR(mean_square(w, 0) / (q / dt), 1.0, 5 * std::sqrt(2 / n));
}

// The adaptive methods end their steps on the sample grid (system::next_sample_time): a lag
// driven by the held samples follows the exact step map x <- a x + (1 - a) w, a = e^(-DT/tau),
// from grid time to grid time, with no "hold_grid" warning, for dopri5 and the stiff bdf alike
// (the prints, one per DT, come from the dense output: they do not end steps). Without the grid
// stops a step crossed samples and the held value switched up to a step late (in a turbulent
// landing about 12 rejected trials per sample). Measured at rtol 1e-10: worst departure from
// the map 1.6e-11 (dopri5) and 2.0e-9 (bdf); without the grid stops 4.3e-7 and 5.8e-7 and 19
// warnings. Allowed: 2e-8.
TEST(WhiteNoise, AdaptiveStepsEndOnTheSampleGrid) {
  const double q = 1, dt = 0.05, tau = 0.2, t1 = 10;
  for (auto method : {easy::integrator::dopri5, easy::integrator::bdf}) {
    easy::system<noise_lags> sys;
    sys.set_params<"n1">({.seed = 7, .intensity = q, .dt = dt});
    sys.set_params<"n2">({.seed = 8, .intensity = q, .dt = 1e4});
    sys.set_params<"lag1">({.gain = 1, .tc = tau});
    sys.set_params<"lag2">({.gain = 1, .tc = 1});
    const auto run = easy::simulate<easy::with_stiff>(
        sys, {.t1 = t1, .method = method, .rtol = 1e-10, .atol = 1e-12, .print_interval = dt,
              .record = {"lag1.fo", "n1.ra"}});
    const std::string name = method == easy::integrator::bdf ? "bdf" : "dopri5";
    EXPECT_EQ(sys.warnings().total(), 0u) << name;
    const auto& t = run.history.time();
    const auto& x = run.history.column("lag1.fo");
    const auto& w = run.history.column("n1.ra");  // the row at a grid time holds the new sample
    ASSERT_EQ(t.size(), 201u) << name;
    const double a = std::exp(-dt / tau);
    double worst = 0;
    std::size_t jumps = 0;
    for (std::size_t r = 0; r + 1 < t.size(); ++r) {
      EXPECT_NEAR(t[r], dt * static_cast<double>(r), 1e-12);
      worst = std::max(worst, std::abs(x[r + 1] - (a * x[r] + (1 - a) * w[r])));
      if (w[r + 1] != w[r]) ++jumps;
    }
    EXPECT_LT(worst, 2e-8) << name << ": " << worst;
    EXPECT_EQ(jumps, 200u) << name;  // a new sample at every grid time
  }
}

TEST(WhiteNoise, TwoInstancesAreIndependentAndReproducible) {
  auto run = [] {
    easy::system<noise_lags> sys;
    sys.set_params<"n1">({.seed = 1, .dt = 0.01});
    sys.set_params<"n2">({.seed = 2, .dt = 0.01});
    return easy::simulate(sys, {.t1 = 500.0, .method = easy::integrator::rk4, .dt = 0.01,
                                .print_interval = 0.01, .record = {"n1.ra", "n2.ra"}});
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a.history.column("n1.ra"), b.history.column("n1.ra"));
  const auto& x = a.history.column("n1.ra");
  const auto& y = a.history.column("n2.ra");
  const double n = static_cast<double>(x.size());
  double xy = 0, xx = 0, yy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    xy += x[k] * y[k];
    xx += x[k] * x[k];
    yy += y[k] * y[k];
  }
  EXPECT_NEAR(xy / std::sqrt(xx * yy), 0.0, 5 / std::sqrt(n));  // correlation coefficient
}

TEST(WhiteNoise, RejectsBadParameters) {
  auto rejects = [](const easy::white_noise<>::params& p, const std::string& name) {
    try {
      easy::white_noise<> ra(p);
      ADD_FAILURE() << name << " was accepted";
    } catch (const easy::parameter_error& e) {
      EXPECT_EQ(e.parameter(), name) << e.what();
    }
  };
  rejects({.intensity = -1}, "intensity");
  rejects({.intensity = std::nan("")}, "intensity");
  rejects({.dt = 0}, "dt");
  rejects({.dt = std::nan("")}, "dt");
}

TEST(WhiteNoise, RebindsToAnAutoDiffScalar) {
  easy::system<noise_lags> sys;
  sys.set_params<"n1">({.seed = 3, .intensity = 4, .dt = 0.01});
  using ad = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  auto adsys = sys.rebind<ad>();
  const auto x0 = adsys.initial_state();
  EXPECT_DOUBLE_EQ(easy::value_of(adsys.value("n1.ra", x0, 0.0)),
                   easy::value_of(sys.value("n1.ra", sys.initial_state(), 0.0)));
  EXPECT_DOUBLE_EQ(sys.component<"n1">().sample_sigma(), std::sqrt(4 / 0.01));
}

}  // namespace
