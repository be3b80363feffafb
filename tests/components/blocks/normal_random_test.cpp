// RN: moments of the stream against the normal distribution (bounds of 5 standard errors),
// reproducibility, independence of streams, the hold on the fixed-step grid, parameter rules,
// AD rebind.
#include "easy/components/blocks/normal_random.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "easy/analysis/simulate.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"

namespace {

// RN has no inputs, so it runs in a one-instance model (the harness needs at least one input).
using rn_model = easy::model<easy::instance<"noise", easy::normal_random>>;
using rn_system = easy::system<rn_model>;

rn_system make_rn(const easy::normal_random<>::params& p) {
  rn_system sys;
  sys.set_params<"noise">(p);
  return sys;
}

easy::simulation_options fixed_step(double t1, double step, double print) {
  return {.t1 = t1, .method = easy::integrator::rk4, .dt = step, .print_interval = print,
          .record = {"noise.rn"}};
}

std::vector<double> run_rn(const easy::normal_random<>::params& p, double t1, double step) {
  auto sys = make_rn(p);
  return easy::simulate(sys, fixed_step(t1, step, p.dt)).history.column("noise.rn");
}

struct moments {
  double mean = 0, var = 0, m4 = 0, within_one = 0;
};
moments standardised_moments(const std::vector<double>& x, double mu, double sigma) {
  moments m;
  const double n = static_cast<double>(x.size());
  for (double v : x) {
    const double z = (v - mu) / sigma;
    m.mean += z / n;
    m.var += z * z / n;
    m.m4 += z * z * z * z / n;
    m.within_one += (std::abs(z) < 1 ? 1.0 : 0.0) / n;
  }
  return m;
}

// N(mu, sigma): with n independent samples the standard error of the mean of z is 1/sqrt(n),
// of the mean of z² is sqrt(2/n), of the mean of z⁴ is sqrt(E z⁸ − (E z⁴)²)/sqrt(n) =
// sqrt(105 − 9)/sqrt(n), and of the fraction inside ±1 sigma is sqrt(p(1 − p)/n),
// p = erf(1/√2) = 0.682689. Each bound is 5 standard errors (a false alarm about 6e-7).
TEST(NormalRandom, MomentsMatchTheNormalDistribution) {
  const double mu = 3.0, sigma = 0.7, dt = 0.01;
  const auto x = run_rn({.seed = 12345, .mean = mu, .sigma = sigma, .dt = dt}, 2000.0, dt);
  ASSERT_EQ(x.size(), 200001u);
  const double n = static_cast<double>(x.size());
  const auto m = standardised_moments(x, mu, sigma);
  EXPECT_NEAR(m.mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(m.var, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m.m4, 3.0, 5.0 * std::sqrt(96.0 / n));
  const double p = 0.682689492137086;
  EXPECT_NEAR(m.within_one, p, 5.0 * std::sqrt(p * (1 - p) / n));
}

// Consecutive samples are uncorrelated (lag-1 correlation within 5/sqrt(n)) and two seeds give
// uncorrelated streams.
TEST(NormalRandom, SamplesAndStreamsAreIndependent) {
  const double dt = 0.01;
  const auto a = run_rn({.seed = 1, .dt = dt}, 1000.0, dt);
  const auto b = run_rn({.seed = 2, .dt = dt}, 1000.0, dt);
  const double n = static_cast<double>(a.size());
  double ab = 0, lag = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ab += a[k] * b[k] / n;
    if (k > 0) lag += a[k] * a[k - 1] / (n - 1);
  }
  EXPECT_NEAR(ab, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(lag, 0.0, 5.0 / std::sqrt(n));
}

TEST(NormalRandom, SameSeedReproducesTheSequenceAcrossInstancesAndReruns) {
  const double dt = 0.02;
  const auto a = run_rn({.seed = 77, .dt = dt}, 10.0, dt);
  const auto b = run_rn({.seed = 77, .dt = dt}, 10.0, dt);
  EXPECT_EQ(a, b);
  // The same system run twice: the second run starts again at sample 0.
  auto sys = make_rn({.seed = 77, .dt = dt});
  const auto o = fixed_step(10.0, dt, dt);
  const auto first = easy::simulate(sys, o).history.column("noise.rn");
  const auto second = easy::simulate(sys, o).history.column("noise.rn");
  EXPECT_EQ(first, a);
  EXPECT_EQ(second, a);
  const auto other = run_rn({.seed = 78, .dt = dt}, 10.0, dt);
  EXPECT_NE(other, a);
}

// With an integration step of DT/4 the output is constant on each [k·DT, (k + 1)·DT) and takes
// the same values as a run whose step equals DT.
TEST(NormalRandom, SampleIsHeldOverEachHoldInterval) {
  const double dt = 0.04;
  const easy::normal_random<>::params p{.seed = 5, .dt = dt};
  auto sys = make_rn(p);
  const auto run = easy::simulate(sys, fixed_step(2.0, dt / 4, dt / 4));
  const auto coarse = run_rn(p, 2.0, dt);
  const auto& t = run.history.time();
  const auto& y = run.history.column("noise.rn");
  for (std::size_t r = 0; r < t.size(); ++r) {
    const auto k = static_cast<std::size_t>(std::floor(t[r] / dt + 1e-9));
    EXPECT_EQ(y[r], coarse[k]) << "t = " << t[r];
  }
  EXPECT_EQ(sys.warnings().total(), 0u);
}

void count_sink(void* user, const easy::warning& w) {
  if (w.repeats == 0 && w.code == "hold_grid") ++*static_cast<int*>(user);
}

// The seed asks for a fixed step that divides DT; easy::simulate ends every step on the hold grid
// instead (next_sample_time): with a step of 0.003 s and DT = 0.01 s each sample is held exactly
// over its interval (the rows every 0.1 s equal a run at the step DT), without a warning (before
// the grid stops this run crossed multiples of DT and warned). A driver of one's own that ignores
// next_sample_time and updates after a step across a multiple of DT (system::update at t = 0.013 s,
// from 0) is reported once as "hold_grid".
TEST(NormalRandom, StepThatDoesNotDivideTheHoldEndsOnTheGrid) {
  const easy::normal_random<>::params p{.seed = 5, .dt = 0.01};
  auto sys = make_rn(p);
  EXPECT_DOUBLE_EQ(sys.next_sample_time(0.0), 0.01);
  EXPECT_DOUBLE_EQ(sys.next_sample_time(0.013), 0.02);
  int reported = 0;
  sys.set_warning_sink(&count_sink, &reported);
  const auto run = easy::simulate(sys, fixed_step(1.0, 0.003, 0.1));
  sys.warnings().flush();
  EXPECT_EQ(reported, 0);
  const auto coarse = run_rn(p, 1.0, p.dt);
  const auto& y = run.history.column("noise.rn");
  ASSERT_EQ(y.size(), 11u);
  ASSERT_EQ(coarse.size(), 101u);
  for (std::size_t k = 0; k < y.size(); ++k) EXPECT_EQ(y[k], coarse[10 * k]) << "row " << k;

  auto own = make_rn(p);
  int own_reported = 0;
  own.set_warning_sink(&count_sink, &own_reported);
  auto x = own.initial_state();
  EXPECT_TRUE(own.update(x, 0.013));
  own.warnings().flush();
  EXPECT_EQ(own_reported, 1);
}

TEST(NormalRandom, RejectsBadParameters) {
  auto rejects = [](const easy::normal_random<>::params& p, const std::string& name) {
    try {
      easy::normal_random<> rn(p);
      ADD_FAILURE() << name << " was accepted";
    } catch (const easy::parameter_error& e) {
      EXPECT_EQ(e.parameter(), name) << e.what();
    }
  };
  rejects({.sigma = -1}, "sigma");
  rejects({.dt = 0}, "dt");
  rejects({.dt = -0.01}, "dt");
  rejects({.mean = std::nan("")}, "mean");
}

TEST(NormalRandom, RebindsToAnAutoDiffScalarKeepingTheStream) {
  auto sys = make_rn({.seed = 9, .mean = 1, .sigma = 2, .dt = 0.01});
  using ad = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  auto adsys = sys.rebind<ad>();
  const auto x0 = adsys.initial_state();
  const double expected = 1 + 2 * sys.component<"noise">().deviate_at(0.0);
  EXPECT_DOUBLE_EQ(easy::value_of(adsys.value("noise.rn", x0, 0.0)), expected);
}

}  // namespace
