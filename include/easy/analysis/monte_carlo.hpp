#pragma once
/// easy::monte_carlo: a dispersion campaign on any system, on all cores (docs/monte_carlo.md).
///
///   easy::monte_carlo_spec spec{
///       .dispersions = {easy::dispersion::normal("lag.gain", 2.0, 0.1),
///                       easy::dispersion::uniform("lag.tc", 0.5, 1.5)},
///       .seed = 2026, .runs = 1000, .outputs = {"y_end", "y_peak"}, .keep_histories = {0, 1}};
///   auto result = easy::monte_carlo(sys, spec, [](auto& sys, easy::monte_carlo_run& run) {
///     auto r = easy::simulate(sys, {.t1 = 5, .record = {"lag.fo"}});
///     if (run.wants_history()) run.keep(r.history);
///     const auto& y = r.history.column("lag.fo");
///     return std::vector<double>{y.back(), *std::max_element(y.begin(), y.end())};
///   });
///   result.write_csv("campaign.csv");
///   std::cout << result.summary_text();
///
/// Each run starts from a fresh copy of the prototype system, its dispersed parameters set by
/// name (sys.set_parameter), then calls the run function, which simulates (or trims, or
/// anything) and returns the scalars named in spec.outputs.
///
/// Reproducibility. Run i draws from its own counter-based stream, seeded with
/// monte_carlo_run_seed(spec.seed, i) (a SplitMix64 hash of the base seed and i; nothing is
/// shared between runs), and always starts from the prototype. So its draws and results do not
/// depend on the number of threads or MPI ranks, on which worker ran it, or on the other runs:
/// easy::monte_carlo_single(prototype, spec, i, fn) reruns it alone, bit for bit.
/// Within run i, dispersion k uses the standard normal deviate k of the stream (draws 2k and
/// 2k + 1); a `seed` dispersion uses word 2^40 + k; run.normal(j) and run.uniform(j), free for
/// the run function, use deviates 2^41 + j and words 2^43 + j, so adding a dispersion changes
/// none of the others' draws.
///
/// Correlation. Every dispersion except `seed` is a transform of one standard normal deviate:
/// normal: mu + sd z; uniform: lo + (hi - lo) Phi(z); truncated normal: by inversion of its
/// distribution function at Phi(z). spec.correlations give the correlation coefficients of those
/// deviates (a Gaussian copula, through the Cholesky factor of their correlation matrix, which
/// must be positive definite): two normal parameters have exactly that correlation; a uniform
/// or truncated one has a rank correlation close to it (for uniforms, Pearson's is
/// (6/pi) asin(rho/2)).
///
/// Failures. A run whose draw a component rejects (parameter_error), or whose simulation fails
/// (simulation_error, fatal_error, any std::exception), is recorded with its index, seed, the
/// kind of error and its message; its outputs are NaN; the campaign goes on. A name that does not
/// exist (a typo in a dispersion) is found before any run and throws name_error.
///
/// Threads. spec.threads workers (0: std::thread::hardware_concurrency()), each with its own
/// copy of the system, take run indices one at a time from an atomic counter (runs differ in
/// length). Warnings go to each run's own log and are counted in its record. Progress goes to
/// spec.progress (default: one line on stderr; empty: none). MPI: easy/analysis/monte_carlo_mpi.hpp.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "easy/analysis/plot.hpp"
#include "easy/analysis/time_history.hpp"
#include "easy/components/blocks/detail/random_stream.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/warnings.hpp"
#include "easy/detail/monte_carlo_draws.hpp"

namespace easy {

enum class distribution {
  normal,            ///< mean, sd
  uniform,           ///< on [low, high]
  truncated_normal,  ///< mean, sd, truncated to [low, high]
  seed,              ///< an integer uniform on [0, 2^32): a new noise stream per run (RA's seed)
};

/// One dispersed parameter, "instance.parameter", in the parameter's own unit.
struct dispersion {
  std::string parameter{};
  distribution kind = distribution::normal;
  double mean = 0, sd = 0;    ///< normal and truncated normal
  double low = 0, high = 0;   ///< uniform and truncated normal

  static dispersion normal(std::string p, double mean, double sd) {
    return {std::move(p), distribution::normal, mean, sd, 0, 0};
  }
  static dispersion uniform(std::string p, double low, double high) {
    return {std::move(p), distribution::uniform, 0, 0, low, high};
  }
  static dispersion truncated_normal(std::string p, double mean, double sd, double low, double high) {
    return {std::move(p), distribution::truncated_normal, mean, sd, low, high};
  }
  static dispersion seed(std::string p) { return {std::move(p), distribution::seed, 0, 0, 0, 0}; }
};

/// The correlation coefficient of the deviates behind two dispersed parameters.
struct correlation {
  std::string first{}, second{};
  double rho = 0;
};

/// How far a campaign has got.
struct monte_carlo_progress {
  std::size_t done = 0, failed = 0, total = 0;
  double elapsed = 0;    ///< s since the start
  double rate = 0;       ///< runs per second so far
  double remaining = 0;  ///< s, estimated from the rate
};

/// The default progress sink: one line on stderr, rewritten in place.
inline void terminal_progress(const monte_carlo_progress& p) {
  std::fprintf(stderr, "\rmonte_carlo: %zu/%zu runs (%zu failed), %.1f runs/s, %.0f s left   %s",
               p.done, p.total, p.failed, p.rate, p.remaining, p.done == p.total ? "\n" : "");
  std::fflush(stderr);
}

/// Where a campaign reports its progress: nothing (default-constructed, `{}`), a function
/// pointer (or a lambda without captures), or a named callable that outlives the campaign. It
/// keeps a pointer to the callable, never a copy, and never allocates (no std::function: the
/// house rule keeps it out of easy's headers).
class progress_sink {
 public:
  using function = void (*)(const monte_carlo_progress&);

  progress_sink() = default;
  progress_sink(std::nullptr_t) {}
  /// A function pointer, or anything that converts to one (a lambda without captures).
  template <class F>
    requires std::is_convertible_v<F, function>
  progress_sink(F&& f) : function_(static_cast<function>(f)) {}  // NOLINT: implicit by design
  /// A named callable (a lambda with captures, an object with operator()); it must outlive the
  /// campaign.
  template <class F>
    requires(!std::is_convertible_v<F&, function> && std::is_invocable_v<F&, const monte_carlo_progress&>)
  progress_sink(F& f)  // NOLINT: implicit by design
      : object_(static_cast<void*>(std::addressof(f))),
        thunk_([](void* o, const monte_carlo_progress& p) { (*static_cast<F*>(o))(p); }) {}
  /// A temporary callable with state would dangle: name it first.
  template <class F>
    requires(!std::is_convertible_v<F, function> && !std::is_lvalue_reference_v<F> &&
             std::is_invocable_v<F&, const monte_carlo_progress&>)
  progress_sink(F&&) {
    static_assert(sizeof(F) == 0,
                  "easy::progress_sink keeps a reference to its callable: store the lambda in a named "
                  "variable that outlives the campaign, then pass that variable");
  }

  explicit operator bool() const { return function_ != nullptr || thunk_ != nullptr; }
  void operator()(const monte_carlo_progress& p) const {
    if (function_) function_(p);
    else if (thunk_) thunk_(object_, p);
  }

 private:
  function function_ = nullptr;
  void* object_ = nullptr;
  void (*thunk_)(void*, const monte_carlo_progress&) = nullptr;
};

struct monte_carlo_spec {
  std::vector<dispersion> dispersions{};
  std::vector<correlation> correlations{};
  std::uint64_t seed = 1;                  ///< the base seed
  std::size_t runs = 100;
  std::vector<std::string> outputs{};      ///< names of the scalars the run function returns
  std::vector<std::size_t> keep_histories{};  ///< runs whose run.wants_history() is true
  unsigned threads = 0;                    ///< 0: std::thread::hardware_concurrency()
  progress_sink progress = terminal_progress;  ///< `{}`: none
  double progress_interval = 0.5;          ///< s between progress reports (and one at the end)
};

enum class run_status { ok, parameter_error, simulation_error, fatal_error, error };

inline const char* to_string(run_status s) {
  switch (s) {
    case run_status::ok: return "ok";
    case run_status::parameter_error: return "parameter_error";
    case run_status::simulation_error: return "simulation_error";
    case run_status::fatal_error: return "fatal_error";
    case run_status::error: return "error";
  }
  return "error";
}

/// What one run drew, produced and kept.
struct run_record {
  std::size_t index = 0;
  std::uint64_t seed = 0;              ///< monte_carlo_run_seed(spec.seed, index)
  run_status status = run_status::ok;
  std::string message{};               ///< the error's what(); empty when ok
  std::vector<double> values{};        ///< the dispersed parameters' values, in spec order
  std::vector<double> outputs{};       ///< the run function's scalars (NaN when failed)
  std::size_t warnings = 0;            ///< warnings the run's components reported
  std::optional<time_history> history{};  ///< kept when the run was in spec.keep_histories

  [[nodiscard]] bool ok() const { return status == run_status::ok; }
};

/// The run function's view of its run: index, seed, draws, extra random numbers, history.
class monte_carlo_run {
 public:
  monte_carlo_run(run_record& rec, const std::vector<dispersion>& d, bool wants_history)
      : rec_(rec), dispersions_(d), stream_(rec.seed), wants_history_(wants_history) {}
  [[nodiscard]] std::size_t index() const { return rec_.index; }
  [[nodiscard]] std::uint64_t seed() const { return rec_.seed; }
  /// The value drawn for a dispersed parameter.
  [[nodiscard]] double value(std::string_view parameter) const {
    for (std::size_t k = 0; k < dispersions_.size(); ++k)
      if (dispersions_[k].parameter == parameter) return rec_.values[k];
    throw name_error("easy::monte_carlo_run::value: '" + std::string(parameter) +
                     "' is not a dispersed parameter");
  }
  /// Free draws for the run function: standard normal number j, uniform on [0, 1) number j.
  [[nodiscard]] double normal(std::uint64_t j) const { return stream_.normal((1ULL << 41) + j); }
  [[nodiscard]] double uniform(std::uint64_t j) const { return stream_.uniform((1ULL << 43) + j); }
  [[nodiscard]] bool wants_history() const { return wants_history_; }
  /// Keeps a history with the run's record (only when wants_history()).
  void keep(time_history h) {
    if (wants_history_) rec_.history = std::move(h);
  }

 private:
  run_record& rec_;
  const std::vector<dispersion>& dispersions_;
  detail::random_stream stream_;
  bool wants_history_;
};

/// Summary statistics of one column over the runs where it is finite. sd: the sample standard
/// deviation (n - 1 denominator). percentile(p): Hyndman & Fan's definition 7 (the default of R
/// and NumPy): with the values sorted, x_(1) <= ... <= x_(n), h = (n - 1) p / 100 + 1 and
/// Q(p) = x_(floor h) + (h - floor h)(x_(floor h + 1) - x_(floor h)).
struct column_summary {
  std::string name{};
  std::size_t count = 0;   ///< runs with a finite value
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  std::size_t min_run = 0, max_run = 0;  ///< the run that produced the extreme (the first on ties)
  std::vector<double> sorted{};

  [[nodiscard]] double percentile(double p) const {
    if (sorted.empty() || !(p >= 0 && p <= 100))
      return std::numeric_limits<double>::quiet_NaN();
    const double h = (static_cast<double>(sorted.size()) - 1) * p / 100;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    if (lo + 1 >= sorted.size()) return sorted.back();
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
  }
};

namespace detail {
inline std::string csv_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
inline std::string csv_quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += (ch == '\n' || ch == '\r') ? ' ' : ch;
  }
  return out + "\"";
}
}  // namespace detail

struct monte_carlo_result {
  std::vector<std::string> parameters{};  ///< the dispersed parameters, in spec order
  std::vector<std::string> outputs{};     ///< the run function's scalars
  std::uint64_t seed = 0;                 ///< the base seed
  std::vector<run_record> runs{};         ///< by index

  [[nodiscard]] std::size_t failures() const {
    return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [](const run_record& r) { return !r.ok(); }));
  }

  /// A column by name: a dispersed parameter or an output, one value per run (NaN if failed).
  [[nodiscard]] std::vector<double> column(std::string_view name) const {
    std::vector<double> out;
    out.reserve(runs.size());
    for (std::size_t k = 0; k < outputs.size(); ++k)
      if (outputs[k] == name) {
        for (const auto& r : runs) out.push_back(r.ok() ? r.outputs[k] : std::numeric_limits<double>::quiet_NaN());
        return out;
      }
    for (std::size_t k = 0; k < parameters.size(); ++k)
      if (parameters[k] == name) {
        for (const auto& r : runs) out.push_back(r.values[k]);
        return out;
      }
    throw name_error("easy::monte_carlo_result: no column named '" + std::string(name) + "'");
  }

  /// Statistics of a column (over the runs where it is finite; a parameter over all runs).
  [[nodiscard]] column_summary summary(std::string_view name) const {
    const auto col = column(name);
    column_summary s;
    s.name = std::string(name);
    double sum = 0;
    for (std::size_t i = 0; i < col.size(); ++i) {
      const double v = col[i];
      if (!std::isfinite(v)) continue;
      if (s.count == 0 || v < s.min) { s.min = v; s.min_run = runs[i].index; }
      if (s.count == 0 || v > s.max) { s.max = v; s.max_run = runs[i].index; }
      ++s.count;
      sum += v;
      s.sorted.push_back(v);
    }
    if (s.count == 0) return s;
    s.mean = sum / static_cast<double>(s.count);
    double ss = 0;
    for (double v : s.sorted) ss += (v - s.mean) * (v - s.mean);
    s.sd = s.count > 1 ? std::sqrt(ss / static_cast<double>(s.count - 1)) : 0.0;
    std::sort(s.sorted.begin(), s.sorted.end());
    return s;
  }

  /// The results table: run, seed, status, the parameters, the outputs, warnings, message.
  /// Doubles with 17 significant digits: the same campaign gives the same bytes.
  void write_csv(std::ostream& out) const {
    out << "run,seed,status";
    for (const auto& p : parameters) out << ',' << p;
    for (const auto& o : outputs) out << ',' << o;
    out << ",warnings,message\n";
    for (const auto& r : runs) {
      out << r.index << ',' << r.seed << ',' << to_string(r.status);
      for (double v : r.values) out << ',' << detail::csv_number(v);
      for (double v : r.outputs) out << ',' << detail::csv_number(v);
      out << ',' << r.warnings << ',' << detail::csv_quoted(r.message) << '\n';
    }
  }
  void write_csv(const std::string& path) const {
    std::ofstream out(path);
    if (!out) throw simulation_error("easy::monte_carlo_result::write_csv: cannot open '" + path + "'");
    write_csv(out);
    if (!out) throw simulation_error("easy::monte_carlo_result::write_csv: failed writing '" + path + "'");
  }
  [[nodiscard]] std::string csv() const {
    std::ostringstream s;
    write_csv(s);
    return s.str();
  }

  /// A table of the statistics of every output and parameter, and the failed runs.
  [[nodiscard]] std::string summary_text() const {
    std::string out;
    char buf[512];
    std::snprintf(buf, sizeof buf, "%zu runs, base seed %llu, %zu failed\n", runs.size(),
                  static_cast<unsigned long long>(seed), failures());
    out += buf;
    std::snprintf(buf, sizeof buf, "%-24s %6s %12s %12s %12s %12s %12s %12s %12s %12s  %s\n",
                  "quantity", "n", "mean", "sd", "min", "p1", "p5", "p50", "p95", "p99",
                  "max (run of min, run of max)");
    out += buf;
    auto line = [&](const std::string& name) {
      const auto s = summary(name);
      std::snprintf(buf, sizeof buf,
                    "%-24s %6zu %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g  %.6g (%zu, %zu)\n",
                    name.c_str(), s.count, s.mean, s.sd, s.min, s.percentile(1), s.percentile(5),
                    s.percentile(50), s.percentile(95), s.percentile(99), s.max, s.min_run, s.max_run);
      out += buf;
    };
    for (const auto& o : outputs) line(o);
    for (const auto& p : parameters) line(p);
    for (const auto& r : runs)
      if (!r.ok()) {
        std::snprintf(buf, sizeof buf, "run %zu (seed %llu) %s: ", r.index,
                      static_cast<unsigned long long>(r.seed), to_string(r.status));
        out += buf + r.message + "\n";
      }
    return out;
  }
};

namespace detail {

inline void no_warning_sink(void*, const warning&) {}
inline void counting_warning_sink(void* user, const warning& w) {
  *static_cast<std::size_t*>(user) += w.repeats == 0 ? 1 : w.repeats;
}

/// The campaign's fixed part: the validated spec, the Cholesky factor of the correlations, the
/// prototype and the run function. run(i) is a pure function of (prototype, spec, i).
template <class System, class Fn>
class monte_carlo_engine {
 public:
  monte_carlo_engine(const System& prototype, const monte_carlo_spec& spec, Fn& fn)
      : proto_(prototype), spec_(spec), fn_(fn) {
    const std::size_t n = spec.dispersions.size();
    auto bad = [](const std::string& what) { throw std::invalid_argument("easy::monte_carlo: " + what); };
    for (std::size_t k = 0; k < n; ++k) {
      const auto& d = spec.dispersions[k];
      (void)prototype.parameter(d.parameter);  // name_error if there is no such parameter
      for (std::size_t j = 0; j < k; ++j)
        if (spec.dispersions[j].parameter == d.parameter) bad("'" + d.parameter + "' is dispersed twice");
      const bool sd_ok = std::isfinite(d.sd) && d.sd > 0;
      const bool range_ok = std::isfinite(d.low) && std::isfinite(d.high) && d.low < d.high;
      switch (d.kind) {
        case distribution::normal:
          if (!std::isfinite(d.mean) || !(std::isfinite(d.sd) && d.sd >= 0))
            bad("'" + d.parameter + "': a normal dispersion needs a finite mean and sd >= 0");
          break;
        case distribution::uniform:
          if (!range_ok) bad("'" + d.parameter + "': a uniform dispersion needs finite low < high");
          break;
        case distribution::truncated_normal:
          if (!std::isfinite(d.mean) || !sd_ok || !(d.low < d.high) || std::isnan(d.low) || std::isnan(d.high))
            bad("'" + d.parameter + "': a truncated normal needs a finite mean, sd > 0 and low < high");
          if (normal_cdf((d.high - d.mean) / d.sd) - normal_cdf((d.low - d.mean) / d.sd) < 1e-12)
            bad("'" + d.parameter + "': the truncation interval holds almost none of the distribution");
          break;
        case distribution::seed: break;
      }
    }
    Eigen::MatrixXd c = Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    auto find = [&](const std::string& name) {
      for (std::size_t k = 0; k < n; ++k)
        if (spec.dispersions[k].parameter == name) {
          if (spec.dispersions[k].kind == distribution::seed)
            bad("'" + name + "' is a seed dispersion; it cannot be correlated");
          return static_cast<Eigen::Index>(k);
        }
      bad("the correlation names '" + name + "', which is not a dispersed parameter");
      return Eigen::Index{0};
    };
    for (const auto& r : spec.correlations) {
      const auto a = find(r.first), b = find(r.second);
      if (a == b || !(r.rho > -1 && r.rho < 1))
        bad("the correlation of '" + r.first + "' and '" + r.second + "' must join two parameters with -1 < rho < 1");
      c(a, b) = c(b, a) = r.rho;
    }
    correlated_ = !spec.correlations.empty();
    if (correlated_) {
      Eigen::LLT<Eigen::MatrixXd> llt(c);
      if (llt.info() != Eigen::Success) bad("the correlation matrix is not positive definite");
      chol_ = llt.matrixL();
    }
    for (std::size_t i : spec.keep_histories)
      if (i >= spec.runs) bad("keep_histories names run " + std::to_string(i) + " of " + std::to_string(spec.runs));
  }

  [[nodiscard]] const monte_carlo_spec& spec() const { return spec_; }

  /// The dispersed values of run i (its record's seed set).
  void draw(run_record& rec) const {
    const std::size_t n = spec_.dispersions.size();
    const random_stream s(rec.seed);
    Eigen::VectorXd w(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) w[static_cast<Eigen::Index>(k)] = s.normal(k);
    if (correlated_) w = chol_ * w;
    rec.values.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& d = spec_.dispersions[k];
      const double z = w[static_cast<Eigen::Index>(k)];
      double v = 0;
      switch (d.kind) {
        case distribution::normal: v = d.mean + d.sd * z; break;
        case distribution::uniform: v = std::min(d.high, d.low + (d.high - d.low) * normal_cdf(z)); break;
        case distribution::truncated_normal: v = truncated_normal_from(z, d.mean, d.sd, d.low, d.high); break;
        case distribution::seed: v = static_cast<double>(s.word((1ULL << 40) + k) >> 32); break;
      }
      rec.values[k] = v;
    }
  }

  /// Run i, on the worker's system (reset to the prototype first).
  run_record run(std::size_t i, System& sys) const {
    run_record rec;
    rec.index = i;
    rec.seed = monte_carlo_run_seed(spec_.seed, i);
    rec.outputs.assign(spec_.outputs.size(), std::numeric_limits<double>::quiet_NaN());
    draw(rec);
    sys = proto_;
    sys.use_own_warning_log();
    sys.set_warning_sink(&counting_warning_sink, &rec.warnings);
    const bool keep = std::find(spec_.keep_histories.begin(), spec_.keep_histories.end(), i) !=
                      spec_.keep_histories.end();
    auto fail = [&](run_status s, const char* what) {
      rec.status = s;
      rec.message = what;
      rec.outputs.assign(spec_.outputs.size(), std::numeric_limits<double>::quiet_NaN());
    };
    try {
      for (std::size_t k = 0; k < rec.values.size(); ++k)
        sys.set_parameter(spec_.dispersions[k].parameter, rec.values[k]);
      monte_carlo_run ctx(rec, spec_.dispersions, keep);
      const auto out = fn_(sys, ctx);
      if (out.size() != spec_.outputs.size())
        throw std::length_error("easy::monte_carlo: the run function returned " + std::to_string(out.size()) +
                                " values; spec.outputs names " + std::to_string(spec_.outputs.size()));
      for (std::size_t k = 0; k < out.size(); ++k) rec.outputs[k] = static_cast<double>(out[k]);
    } catch (const parameter_error& e) {
      fail(run_status::parameter_error, e.what());
    } catch (const simulation_error& e) {
      fail(run_status::simulation_error, e.what());
    } catch (const fatal_error& e) {
      fail(run_status::fatal_error, e.what());
    } catch (const std::exception& e) {
      fail(run_status::error, e.what());
    }
    sys.warnings().flush();
    sys.set_warning_sink(&no_warning_sink);
    return rec;
  }

  /// Runs the indices that next() hands out (std::nullopt: none left) on `threads` workers;
  /// store(record) is called under a lock as each run finishes.
  template <class Next, class Store>
  void run_parallel(unsigned threads, Next&& next, Store&& store) const {
    std::mutex lock;
    std::exception_ptr failure;
    auto worker = [&] {
      try {
        System sys = proto_;
        while (const auto i = next()) {
          run_record rec = run(*i, sys);
          const std::lock_guard<std::mutex> g(lock);
          store(std::move(rec));
        }
      } catch (...) {  // only the store or a copy can throw here: a bug or no memory
        const std::lock_guard<std::mutex> g(lock);
        if (!failure) failure = std::current_exception();
      }
    };
    if (threads <= 1) {
      worker();
    } else {
      std::vector<std::thread> pool;
      pool.reserve(threads);
      for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
      for (auto& t : pool) t.join();
    }
    if (failure) std::rethrow_exception(failure);
  }

  [[nodiscard]] monte_carlo_result empty_result() const {
    monte_carlo_result r;
    for (const auto& d : spec_.dispersions) r.parameters.push_back(d.parameter);
    r.outputs = spec_.outputs;
    r.seed = spec_.seed;
    return r;
  }

 private:
  const System& proto_;
  const monte_carlo_spec& spec_;
  Fn& fn_;
  bool correlated_ = false;
  Eigen::MatrixXd chol_;
};

/// Reports progress at most every spec.progress_interval seconds, and once at the end.
class progress_meter {
 public:
  explicit progress_meter(const monte_carlo_spec& spec)
      : sink_(spec.progress), interval_(spec.progress_interval), start_(clock::now()), last_(start_) {
    p_.total = spec.runs;
  }
  void count(bool failed) {
    ++p_.done;
    if (failed) ++p_.failed;
    if (!sink_) return;
    const auto now = clock::now();
    if (p_.done < p_.total && std::chrono::duration<double>(now - last_).count() < interval_) return;
    last_ = now;
    p_.elapsed = std::chrono::duration<double>(now - start_).count();
    p_.rate = p_.elapsed > 0 ? static_cast<double>(p_.done) / p_.elapsed : 0;
    p_.remaining = p_.rate > 0 ? static_cast<double>(p_.total - p_.done) / p_.rate : 0;
    sink_(p_);
  }

 private:
  using clock = std::chrono::steady_clock;
  progress_sink sink_;
  double interval_;
  clock::time_point start_, last_;
  monte_carlo_progress p_{};
};

inline unsigned thread_count(unsigned requested) {
  if (requested > 0) return requested;
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? n : 1;
}

}  // namespace detail

/// The seed of run i of a campaign with base seed `base` (a SplitMix64 hash of the pair).
constexpr std::uint64_t monte_carlo_run_seed(std::uint64_t base, std::uint64_t i) {
  return detail::monte_carlo_run_seed(base, i);
}

/// Runs the campaign on spec.threads threads; fn(System&, monte_carlo_run&) returns the
/// scalars named in spec.outputs (any container with size() and operator[]).
template <class System, class Fn>
monte_carlo_result monte_carlo(const System& prototype, const monte_carlo_spec& spec, Fn&& fn) {
  const detail::monte_carlo_engine<System, std::remove_reference_t<Fn>> engine(prototype, spec, fn);
  auto result = engine.empty_result();
  result.runs.resize(spec.runs);
  std::atomic<std::size_t> counter{0};
  detail::progress_meter meter(spec);
  engine.run_parallel(
      static_cast<unsigned>(std::min<std::size_t>(detail::thread_count(spec.threads), std::max<std::size_t>(spec.runs, 1))),
      [&]() -> std::optional<std::size_t> {
        const std::size_t i = counter.fetch_add(1);
        if (i >= spec.runs) return std::nullopt;
        return i;
      },
      [&](run_record&& rec) {
        meter.count(!rec.ok());
        const std::size_t i = rec.index;
        result.runs[i] = std::move(rec);
      });
  return result;
}

/// Run i of the campaign alone: the same record the whole campaign produces for it.
template <class System, class Fn>
run_record monte_carlo_single(const System& prototype, const monte_carlo_spec& spec, std::size_t i, Fn&& fn) {
  const detail::monte_carlo_engine<System, std::remove_reference_t<Fn>> engine(prototype, spec, fn);
  if (i >= spec.runs)
    throw std::invalid_argument("easy::monte_carlo_single: run " + std::to_string(i) + " of a campaign of " +
                                std::to_string(spec.runs));
  System sys = prototype;
  return engine.run(i, sys);
}

// ---- plots (PNG through gnuplot, easy/analysis/plot.hpp) ----------------------------------------
// Each takes the plot_options of plot_png for the path, title, size and gnuplot program; the
// series, labels and style are set here (an empty title is filled in).

/// A histogram of a column over the runs where it is finite, `bins` equal bins from min to max.
inline void histogram_png(const monte_carlo_result& r, const std::string& name, plot_options o,
                          std::size_t bins = 30) {
  const auto s = r.summary(name);
  if (s.count == 0) throw simulation_error("easy::histogram_png: '" + name + "' has no finite value");
  bins = std::max<std::size_t>(bins, 1);
  const double width = s.max > s.min ? (s.max - s.min) / static_cast<double>(bins) : 1.0;
  std::vector<double> count(bins, 0.0);
  for (double v : s.sorted)
    ++count[std::min(bins - 1, static_cast<std::size_t>((v - s.min) / width))];
  time_history h({"runs"}, {"-"});  // "time" is the bin centre
  for (std::size_t b = 0; b < bins; ++b) h.append(s.min + (static_cast<double>(b) + 0.5) * width, {count[b]});
  if (o.title.empty()) o.title = name + ": " + std::to_string(s.count) + " runs";
  o.series = {"runs"};
  o.panels.clear();
  o.ylabel = "runs per bin";
  o.xlabel = name;
  o.style = "boxes fill solid 0.5";
  plot_png(h, o);
}

/// One column against another, a point per run where both are finite.
inline void scatter_png(const monte_carlo_result& r, const std::string& x, const std::string& y, plot_options o) {
  const auto xs = r.column(x), ys = r.column(y);
  time_history h({y}, {"-"});
  for (std::size_t i = 0; i < xs.size(); ++i)
    if (std::isfinite(xs[i]) && std::isfinite(ys[i])) h.append(xs[i], {ys[i]});
  if (h.empty()) throw simulation_error("easy::scatter_png: no run has both '" + x + "' and '" + y + "'");
  if (o.title.empty()) o.title = y + " against " + x;
  o.series = {y};
  o.panels.clear();
  o.ylabel = y;
  o.xlabel = x;
  o.style = "points pt 7 ps 0.6";
  plot_png(h, o);
}

/// The kept histories of one signal as columns "envelope min", "envelope max", "run <i>"...: the
/// pointwise min and max over the runs, on the longest kept run's print times, the others
/// interpolated linearly; a run that has already ended (runs differ in length when a terminal
/// event stops them) is left out of the envelope there and its column is NaN.
inline time_history envelope_history(const monte_carlo_result& r, const std::string& signal) {
  std::vector<const run_record*> kept;
  for (const auto& run : r.runs)
    if (run.history && run.history->has(signal)) kept.push_back(&run);
  if (kept.empty()) throw simulation_error("easy::envelope: no kept history records '" + signal + "'");
  // Runs may differ in length (a terminal event): the grid is the longest run's print times,
  // and a run that has ended is left out of the envelope there (and not drawn).
  const run_record* longest = kept.front();
  for (const auto* k : kept)
    if (k->history->time().back() - k->history->time().front() >
        longest->history->time().back() - longest->history->time().front())
      longest = k;
  const auto& first = *longest->history;
  const std::string unit = first.units()[first.column_index(signal)];
  std::vector<std::string> names{"envelope min", "envelope max"};
  for (const auto* k : kept) names.push_back("run " + std::to_string(k->index));
  time_history h(names, std::vector<std::string>(names.size(), unit));
  std::vector<double> row(names.size());
  for (double tk : first.time()) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t j = 0; j < kept.size(); ++j) {
      const auto& hj = *kept[j]->history;
      if (tk < hj.time().front() || tk > hj.time().back()) {
        row[j + 2] = std::numeric_limits<double>::quiet_NaN();  // gnuplot: no point
        continue;
      }
      const double v = hj.value_at(tk, signal);
      row[j + 2] = v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    row[0] = lo;
    row[1] = hi;
    h.append(tk, row);
  }
  return h;
}

/// The kept histories of one signal, each run a line, and their envelope (envelope_history).
inline void envelope_png(const monte_carlo_result& r, const std::string& signal, plot_options o) {
  const time_history h = envelope_history(r, signal);
  const std::size_t runs = h.columns() - 2;
  const std::string unit = h.units().front();
  const auto& names = h.names();
  if (o.title.empty()) o.title = signal + ": " + std::to_string(runs) + " runs and their envelope";
  o.series = names;
  o.panels.clear();
  o.ylabel = signal + " [" + unit + "]";
  o.style = "lines lw 1";
  o.series_styles = {"lines lw 3 lc rgb 'black'", "lines lw 3 lc rgb 'black' dt 2"};
  plot_png(h, o);
}

}  // namespace easy
