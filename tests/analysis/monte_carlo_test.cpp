// easy::monte_carlo: reproducibility across thread counts and alone, statistics against
// analytic distributions, truncation, correlation, failures recorded, the plots.
#include "easy/analysis/monte_carlo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <tuple>
#include <type_traits>
#include <string>
#include <vector>

#include "monte_carlo_test_model.hpp"

namespace {

using namespace monte_carlo_test;

TEST(MonteCarlo, ResultsTableIsBitwiseIdenticalOnOneTwoAndThreeThreads) {
  const auto proto = prototype();
  const auto one = easy::monte_carlo(proto, mixed_spec(48, 1), run_step{});
  const auto two = easy::monte_carlo(proto, mixed_spec(48, 2), run_step{});
  const auto three = easy::monte_carlo(proto, mixed_spec(48, 3), run_step{});
  ASSERT_EQ(one.runs.size(), 48u);
  EXPECT_EQ(one.csv(), two.csv());
  EXPECT_EQ(one.csv(), three.csv());
  // The campaign is not trivial: some runs failed each way, some warned, some succeeded.
  std::size_t ok = 0, param = 0, sim = 0, warned = 0;
  for (const auto& r : one.runs) {
    ok += r.ok();
    param += r.status == easy::run_status::parameter_error;
    sim += r.status == easy::run_status::simulation_error;
    warned += r.warnings > 0;
  }
  EXPECT_GT(ok, 5u);
  EXPECT_GT(param, 0u);
  EXPECT_GT(sim, 0u);
  EXPECT_GT(warned, 0u);
  // The kept histories are identical too (those of runs that succeeded).
  for (std::size_t i : {3u, 10u}) {
    ASSERT_EQ(one.runs[i].history.has_value(), three.runs[i].history.has_value());
    if (one.runs[i].history) {
      EXPECT_EQ(one.runs[i].history->column("lag.fo"), three.runs[i].history->column("lag.fo"));
    }
  }
  for (const auto& r : one.runs) EXPECT_EQ(r.history.has_value(), (r.index == 3 || r.index == 10) && r.ok());
}

TEST(MonteCarlo, OneRunAloneReproducesItsRecordExactly) {
  const auto proto = prototype();
  const auto spec = mixed_spec(40, 2);
  const auto all = easy::monte_carlo(proto, spec, run_step{});
  for (std::size_t i : {0u, 3u, 17u, 39u}) {
    const auto alone = easy::monte_carlo_single(proto, spec, i, run_step{});
    const auto& r = all.runs[i];
    EXPECT_EQ(alone.index, i);
    EXPECT_EQ(alone.seed, easy::monte_carlo_run_seed(spec.seed, i));
    EXPECT_EQ(alone.seed, r.seed);
    EXPECT_EQ(alone.status, r.status);
    EXPECT_EQ(alone.message, r.message);
    EXPECT_EQ(alone.warnings, r.warnings);
    // Bitwise: compare the bytes, NaN included.
    ASSERT_EQ(alone.values.size(), r.values.size());
    ASSERT_EQ(alone.outputs.size(), r.outputs.size());
    EXPECT_EQ(0, std::memcmp(alone.values.data(), r.values.data(), r.values.size() * sizeof(double)));
    EXPECT_EQ(0, std::memcmp(alone.outputs.data(), r.outputs.data(), r.outputs.size() * sizeof(double)));
  }
  // A different base seed gives different draws; the same base seed in a longer campaign gives
  // the same first runs (run i depends on (seed, i) only).
  auto other = spec;
  other.seed += 1;
  EXPECT_NE(easy::monte_carlo_single(proto, other, 0, run_step{}).values, all.runs[0].values);
  auto longer = spec;
  longer.runs = 45;
  EXPECT_EQ(easy::monte_carlo_single(proto, longer, 17, run_step{}).values, all.runs[17].values);
}

TEST(MonteCarlo, LinearModelOutputMatchesItsAnalyticDistribution) {
  // y(1 s) = gain (1 - e^-2) with gain ~ N(2, 0.5): y ~ N(2 c, 0.5 c), c = 1 - e^-2 (rk4's error
  // at dt = 0.01 s is below 1e-9, far inside the statistical tolerances).
  const std::size_t n = 400;
  const auto result = easy::monte_carlo(
      prototype(),
      {.dispersions = {easy::dispersion::normal("lag.gain", 2.0, 0.5)}, .seed = 7, .runs = n,
       .outputs = {"y_end", "noise_end", "free_normal"}, .threads = 2, .progress = {}},
      run_step{});
  ASSERT_EQ(result.failures(), 0u);
  const double mu = 2 * step_factor, sigma = 0.5 * step_factor;
  const auto s = result.summary("y_end");
  ASSERT_EQ(s.count, n);
  const double rn = std::sqrt(static_cast<double>(n));
  // 4 standard errors: the mean's sigma / sqrt(n); the sample sd's about sigma / sqrt(2 (n - 1));
  // the median's sqrt(pi / 2) sigma / sqrt(n). Each bound fails by chance with probability
  // 6e-5 for a random seed; the seed is fixed, so the test is deterministic.
  EXPECT_NEAR(s.mean, mu, 4 * sigma / rn);
  EXPECT_NEAR(s.sd, sigma, 4 * sigma / std::sqrt(2.0 * (n - 1)));
  EXPECT_NEAR(s.percentile(50), mu, 4 * 1.2533 * sigma / rn);
  // The extremes are real runs' values, attributed to the right runs.
  const auto y = result.column("y_end");
  EXPECT_EQ(y[s.min_run], s.min);
  EXPECT_EQ(y[s.max_run], s.max);
  EXPECT_EQ(s.percentile(0), s.min);
  EXPECT_EQ(s.percentile(100), s.max);
  // The input parameter itself, and the run function's free normal draws.
  EXPECT_NEAR(result.summary("lag.gain").mean, 2.0, 4 * 0.5 / rn);
  const auto z = result.summary("free_normal");
  EXPECT_NEAR(z.mean, 0.0, 4 / rn);
  EXPECT_NEAR(z.sd, 1.0, 4 / std::sqrt(2.0 * (n - 1)));
  // The table shows the same numbers the summary used.
  EXPECT_NE(result.summary_text().find("y_end"), std::string::npos);
}

TEST(MonteCarlo, PercentilesFollowHyndmanFanDefinitionSeven) {
  easy::monte_carlo_result r;
  r.outputs = {"v"};
  for (double v : {5.0, 1.0, 4.0, 2.0, 3.0}) {
    easy::run_record rec;
    rec.index = r.runs.size();
    rec.outputs = {v};
    r.runs.push_back(rec);
  }
  r.runs[2].status = easy::run_status::simulation_error;  // 4.0 is left out
  const auto s = r.summary("v");
  EXPECT_EQ(s.count, 4u);  // 1, 2, 3, 5
  EXPECT_DOUBLE_EQ(s.percentile(50), 2.5);
  EXPECT_DOUBLE_EQ(s.percentile(10), 1.3);  // h = 3 * 0.1 = 0.3: 1 + 0.3 (2 - 1)
  EXPECT_DOUBLE_EQ(s.percentile(90), 4.4);  // h = 2.7: 3 + 0.7 (5 - 3)
  EXPECT_EQ(s.max_run, 0u);
  EXPECT_EQ(s.min_run, 1u);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(((1 - 2.75) * (1 - 2.75) + (2 - 2.75) * (2 - 2.75) +
                                    (3 - 2.75) * (3 - 2.75) + (5 - 2.75) * (5 - 2.75)) / 3));
}

TEST(MonteCarlo, NormalQuantileInvertsTheDistributionFunction) {
  // Lower half: relative to p, from 1e-300. The bound is what rounding x to double allows:
  // d(ln Phi)/dx is about |x| in the tail, so one ulp of x (|x| eps) moves Phi(x) by x^2 eps
  // relative; 4 x^2 eps, and at least 4 eps.
  for (double p = 1e-300; p < 0.5; p *= 3.7) {
    const double x = easy::detail::normal_quantile(p);
    const double eps = std::numeric_limits<double>::epsilon();
    EXPECT_NEAR(easy::detail::normal_cdf(x) / p, 1.0, 4 * std::max(1.0, x * x) * eps) << p;
  }
  for (double p = 0.5; p < 1 - 1e-12; p = 1 - (1 - p) / 3.1) {
    const double x = easy::detail::normal_quantile(p);
    EXPECT_NEAR(easy::detail::normal_cdf(x), p, 2e-16 * 4) << p;
  }
  EXPECT_NEAR(easy::detail::normal_quantile(0.975), 1.959963984540054, 1e-14);  // tables
}

double phi(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * easy::pi); }

TEST(MonteCarlo, TruncatedNormalStaysInItsBoundsWithTheAnalyticMean) {
  const std::size_t n = 400;
  // One interval around the mean, one far in the upper tail (drawn by symmetry).
  const double lo1 = -0.5, hi1 = 2.0, lo2 = 3.0, hi2 = 4.0;
  const auto result = easy::monte_carlo(
      prototype(),
      {.dispersions = {easy::dispersion::truncated_normal("lag.gain", 0.0, 1.0, lo1, hi1),
                       easy::dispersion::truncated_normal("trouble.threshold", 0.0, 1.0, lo2, hi2)},
       .seed = 99, .runs = n, .outputs = {"a", "b"}, .threads = 1, .progress = {}},
      report_draws{{"lag.gain", "trouble.threshold"}});
  for (const auto& [name, lo, hi] : {std::tuple{"a", lo1, hi1}, std::tuple{"b", lo2, hi2}}) {
    const auto s = result.summary(name);
    ASSERT_EQ(s.count, n);
    EXPECT_GE(s.min, lo);
    EXPECT_LE(s.max, hi);
    // Johnson, Kotz & Balakrishnan, Continuous Univariate Distributions 1, §10.1: mean and
    // variance of the standard normal truncated to [a, b], Z = Phi(b) - Phi(a).
    const double z = easy::detail::normal_cdf(hi) - easy::detail::normal_cdf(lo);
    const double mean = (phi(lo) - phi(hi)) / z;
    const double var = 1 + (lo * phi(lo) - hi * phi(hi)) / z - mean * mean;
    EXPECT_NEAR(s.mean, mean, 4 * std::sqrt(var / n)) << name;
    EXPECT_NEAR(s.sd, std::sqrt(var), 0.15 * std::sqrt(var)) << name;  // loose: not normal
  }
}

TEST(MonteCarlo, CorrelatedPairHasTheRequestedCorrelation) {
  const std::size_t n = 400;
  const double rho = 0.8;
  const auto result = easy::monte_carlo(
      prototype(),
      {.dispersions = {easy::dispersion::normal("lag.gain", 0.0, 1.0),
                       easy::dispersion::normal("lag.tc", 5.0, 2.0),
                       easy::dispersion::uniform("trouble.threshold", 0.0, 1.0),
                       easy::dispersion::uniform("trouble.nan_after", 0.0, 1.0)},
       .correlations = {{"lag.gain", "lag.tc", rho}, {"trouble.threshold", "trouble.nan_after", rho}},
       .seed = 5, .runs = n, .outputs = {"g", "tc", "u1", "u2"}, .threads = 2, .progress = {}},
      report_draws{{"lag.gain", "lag.tc", "trouble.threshold", "trouble.nan_after"}});
  auto corr = [&](const char* a, const char* b) {
    const auto x = result.column(a), y = result.column(b);
    const auto sx = result.summary(a), sy = result.summary(b);
    double c = 0;
    for (std::size_t i = 0; i < n; ++i) c += (x[i] - sx.mean) * (y[i] - sy.mean);
    return c / static_cast<double>(n - 1) / (sx.sd * sy.sd);
  };
  // The sample correlation's standard error is about (1 - rho^2) / sqrt(n) = 0.018: 4 of them.
  const double tol = 4 * (1 - rho * rho) / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(corr("g", "tc"), rho, tol);
  EXPECT_NEAR(result.summary("tc").sd, 2.0, 4 * 2.0 / std::sqrt(2.0 * (n - 1)));
  // Uniforms through the Gaussian copula: Pearson's correlation (6 / pi) asin(rho / 2).
  EXPECT_NEAR(corr("u1", "u2"), 6 / easy::pi * std::asin(rho / 2), tol);
  EXPECT_GE(result.summary("u1").min, 0.0);
  EXPECT_LE(result.summary("u1").max, 1.0);
  EXPECT_NEAR(corr("g", "u1"), 0.0, 4 / std::sqrt(static_cast<double>(n)));  // independent pairs
}

TEST(MonteCarlo, FailingRunsAreRecordedAndTheOthersGoOn) {
  const auto proto = prototype();
  const auto result = easy::monte_carlo(proto, mixed_spec(60, 2), run_step{});
  ASSERT_EQ(result.runs.size(), 60u);
  for (const auto& r : result.runs) {
    SCOPED_TRACE(r.index);
    EXPECT_EQ(r.seed, easy::monte_carlo_run_seed(20261217, r.index));
    const double intensity = r.values[2], nan_after = r.values[1];
    if (intensity < 0) {  // the white noise rejects it when it is set
      EXPECT_EQ(r.status, easy::run_status::parameter_error);
      EXPECT_NE(r.message.find("\"noise\""), std::string::npos) << r.message;
      EXPECT_NE(r.message.find("intensity"), std::string::npos) << r.message;
    } else if (nan_after < t_end) {  // the derivative turns NaN inside the run
      EXPECT_EQ(r.status, easy::run_status::simulation_error);
      EXPECT_NE(r.message.find("trouble.x"), std::string::npos) << r.message;
    } else {
      EXPECT_TRUE(r.ok()) << r.message;
      EXPECT_NEAR(r.outputs[0], r.values[0] * step_factor, 1e-8);
      // The troublemaker warned exactly when the lag's output passed its threshold.
      EXPECT_EQ(r.warnings > 0, r.values[0] * step_factor > r.values[4]);
    }
    if (!r.ok()) {
      EXPECT_TRUE(std::isnan(r.outputs[0]));
    }
  }
  EXPECT_GT(result.failures(), 0u);
  EXPECT_LT(result.failures(), 60u);
  // The failed runs are in the summary with their seeds, and in the table.
  EXPECT_NE(result.summary_text().find("parameter_error"), std::string::npos);
  EXPECT_NE(result.csv().find(",simulation_error,"), std::string::npos);
}

TEST(MonteCarlo, SpecErrorsAreFoundBeforeAnyRun) {
  const auto proto = prototype();
  int calls = 0;
  auto fn = [&](sys_t&, easy::monte_carlo_run&) {
    ++calls;
    return std::vector<double>{};
  };
  easy::monte_carlo_spec spec{.dispersions = {easy::dispersion::normal("lag.gian", 1, 1)}, .runs = 3,
                              .progress = {}};
  EXPECT_THROW((void)easy::monte_carlo(proto, spec, fn), easy::name_error);
  spec.dispersions = {easy::dispersion::normal("lag.gain", 1, 1), easy::dispersion::normal("lag.tc", 1, 1),
                      easy::dispersion::normal("trouble.threshold", 1, 1)};
  spec.correlations = {{"lag.gain", "lag.tc", 0.9}, {"lag.tc", "trouble.threshold", 0.9},
                       {"lag.gain", "trouble.threshold", -0.9}};
  EXPECT_THROW((void)easy::monte_carlo(proto, spec, fn), std::invalid_argument);  // not positive definite
  spec.correlations = {};
  spec.dispersions[1] = easy::dispersion::uniform("lag.tc", 2, 1);
  EXPECT_THROW((void)easy::monte_carlo(proto, spec, fn), std::invalid_argument);
  EXPECT_EQ(calls, 0);
  // A run function returning the wrong number of values is a failed run, not a crash.
  spec.dispersions = {};
  spec.outputs = {"a"};
  const auto r = easy::monte_carlo(proto, spec, fn);
  EXPECT_EQ(r.failures(), 3u);
  EXPECT_EQ(r.runs[0].status, easy::run_status::error);
}

TEST(MonteCarlo, ProgressReachesItsSinkAndEndsAtTheTotal) {
  std::vector<easy::monte_carlo_progress> seen;
  auto spec = mixed_spec(20, 2);
  auto record = [&](const easy::monte_carlo_progress& p) { seen.push_back(p); };
  spec.progress = record;  // a named callable: the sink keeps a reference to it
  spec.progress_interval = 0;
  (void)easy::monte_carlo(prototype(), spec, run_step{});
  ASSERT_EQ(seen.size(), 20u);
  EXPECT_EQ(seen.back().done, 20u);
  EXPECT_EQ(seen.back().total, 20u);
  EXPECT_GT(seen.back().failed, 0u);
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k].done, k + 1);
}

namespace {
/// Runs of different lengths: run i simulates 0.5 + 0.25 i seconds of the lag's step response.
struct run_of_length {
  std::vector<double> operator()(monte_carlo_test::sys_t& sys, easy::monte_carlo_run& run) const {
    auto r = easy::simulate(sys, {.t1 = 0.5 + 0.25 * static_cast<double>(run.index()),
                                  .method = easy::integrator::rk4, .dt = 0.01, .print_interval = 0.05,
                                  .record = {"lag.fo"}});
    if (run.wants_history()) run.keep(r.history);
    return {r.history.final("lag.fo")};
  }
};
}  // namespace

TEST(MonteCarlo, EnvelopeSpansTheLongestRunAndLeavesEndedRunsOut) {
  auto spec = easy::monte_carlo_spec{.seed = 3, .runs = 3, .outputs = {"y"}, .keep_histories = {0, 1, 2},
                                     .threads = 1, .progress = {}};
  const auto r = easy::monte_carlo(prototype(), spec, run_of_length{});
  const auto h = easy::envelope_history(r, "lag.fo");
  ASSERT_EQ(h.names(), (std::vector<std::string>{"envelope min", "envelope max", "run 0", "run 1", "run 2"}));
  EXPECT_NEAR(h.time().back(), 1.0, 1e-12);  // the longest run's end
  const double gain = 1, tc = 0.5;  // prototype(): y = gain (1 - exp(-t / tc)) for a unit step
  for (std::size_t k = 0; k < h.rows(); ++k) {
    const double t = h.time()[k];
    const double y = gain * (1 - std::exp(-t / tc));
    // rk4 at 0.01 s on a 0.5 s lag: error ~1e-9; the same step response in every run
    EXPECT_NEAR(h.at(k, "envelope max"), y, 1e-8) << t;
    EXPECT_NEAR(h.at(k, "envelope min"), y, 1e-8) << t;
    EXPECT_EQ(std::isnan(h.at(k, "run 0")), t > 0.5 + 1e-12) << t;
    EXPECT_EQ(std::isnan(h.at(k, "run 1")), t > 0.75 + 1e-12) << t;
    EXPECT_FALSE(std::isnan(h.at(k, "run 2"))) << t;
  }
}

namespace {
std::size_t plain_calls = 0;  // only this test's plain-function sink writes it
void count_plain(const easy::monte_carlo_progress&) { ++plain_calls; }
}  // namespace

TEST(MonteCarlo, ProgressSinkTakesFunctionsAndIsEmptyByDefaultConstruction) {
  EXPECT_FALSE(static_cast<bool>(easy::progress_sink{}));
  EXPECT_FALSE(static_cast<bool>(easy::progress_sink{nullptr}));
  EXPECT_TRUE(static_cast<bool>(easy::monte_carlo_spec{}.progress));  // the terminal line
  auto spec = mixed_spec(12, 1);
  spec.progress = count_plain;
  spec.progress_interval = 0;
  (void)easy::monte_carlo(prototype(), spec, run_step{});
  EXPECT_EQ(plain_calls, 12u);
  // A temporary lambda with captures does not compile (it would dangle): static_assert in
  // progress_sink; a captureless one converts to a function pointer.
  static_assert(std::is_constructible_v<easy::progress_sink, void (*)(const easy::monte_carlo_progress&)>);
  spec.progress = [](const easy::monte_carlo_progress&) {};
  (void)easy::monte_carlo(prototype(), spec, run_step{});
}

#ifdef EASY_TEST_GNUPLOT
TEST(MonteCarlo, PlotsAreWritten) {
  const auto result = easy::monte_carlo(prototype(), mixed_spec(30, 2), run_step{});
  const std::string stem = "monte_carlo_test_";
  easy::histogram_png(result, "y_end", {.path = stem + "hist.png", .gnuplot = EASY_TEST_GNUPLOT}, 10);
  easy::scatter_png(result, "lag.gain", "y_end", {.path = stem + "scatter.png", .gnuplot = EASY_TEST_GNUPLOT});
  easy::envelope_png(result, "lag.fo", {.path = stem + "envelope.png", .gnuplot = EASY_TEST_GNUPLOT});
  for (const char* f : {"hist.png", "scatter.png", "envelope.png"}) {
    std::FILE* file = std::fopen((stem + f).c_str(), "rb");
    ASSERT_NE(file, nullptr) << f;
    unsigned char magic[4] = {};
    EXPECT_EQ(std::fread(magic, 1, 4, file), 4u);
    std::fclose(file);
    EXPECT_EQ(magic[1], 'P');
    EXPECT_EQ(magic[2], 'N');
    EXPECT_EQ(magic[3], 'G');
    std::remove((stem + f).c_str());
  }
}
#endif

}  // namespace
