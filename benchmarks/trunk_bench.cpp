// The ACLS drop test's model (examples/acls_drop_test: TT on TK, 16 elements with IC membrane
// sides and frozen ends, PERF bands, a fan line; 6 states). Measures one right-hand-side
// evaluation (counter ns_per_element: the cost per trunk element) and the 30 s drop at 6 ft/s
// (rtol 1e-6, atol 1e-8, recording 5 signals every 0.01 s) as a real-time factor (simulated
// seconds per second, counter realtime_x), by rosenbrock4 (argument 0) and bdf (1, the example's
// method) on the shipped data set (fan 95 lb/min free delivery: the frozen ends rest on the
// ground, every mode of the linear model about the trim is damped and the vehicle settles), and
// by bdf on the same vehicle with the data set's former fan of 100 lb/min (argument 2): there the
// static equilibrium is linearly unstable (a heave-pressure mode at 8.7 ± 49.0i /s, the frozen
// ends just clear of the ground) and the drop ends in a limit cycle of ~7.8 Hz, ±0.0002 ft that
// the integrator resolves to the end (docs/cushion.md). Counters beside the speed: the
// achieved error against a rosenbrock4 run at rtol 1e-10, atol 1e-12 (height over the first 3 s
// and over 30 s, peak lift), the least damped mode of easy::linearize about the equilibrium,
// and the height and lift swing left over the last 5 s.
// Run: ./build/benchmarks/trunk_bench --benchmark_repetitions=5 (the references take ~10 s once)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "drop_test_model.hpp"
#include "easy/analysis/linearize.hpp"
#include "easy/analysis/simulate.hpp"

#include <Eigen/Eigenvalues>

namespace {

acls_drop::system make_trimmed(double fan_free_flow = 0) {
  acls_drop::system sys;
  auto data = easy::read_json_file(ACLS_DROP_DATA);
  if (fan_free_flow > 0) data["parameters"]["fan_free_flow"]["value"] = fan_free_flow;
  acls_drop::load(sys, data);
  const auto r = acls_drop::trim_static(sys);
  r.require_converged();
  r.apply(sys);
  return sys;
}

const acls_drop::system& trimmed() {
  static const acls_drop::system sys = make_trimmed();
  return sys;
}

// The same vehicle with the former, self-excited operating point (argument 2 of the drop).
const acls_drop::system& trimmed_unstable() {
  static const acls_drop::system sys = make_trimmed(100.0);
  return sys;
}

void BM_TrunkRhs(benchmark::State& st) {
  const auto& sys = trimmed();
  auto x = sys.initial_state();
  x[sys.state_index("rb.z")] -= 0.1;  // some elements in contact, some free
  acls_drop::system::state_type dx;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    sys(x, dx, 0.0);
    benchmark::DoNotOptimize(dx);
  }
  const double elements = static_cast<double>(sys.params<"tk">().elements.size());
  st.counters["ns_per_element"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * elements, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrunkRhs);

// The drop at 6 ft/s from 0.1 ft above the equilibrium of `eq`.
acls_drop::system dropped(const acls_drop::system& eq) {
  auto sys = eq;
  auto x0 = sys.initial_state();
  const double h_eq = sys.value("rb.h", x0, 0.0);
  x0[sys.state_index("rb.z")] = -(h_eq + 0.1);
  x0[sys.state_index("rb.w")] = 6.0;
  sys.set_initial_state(x0);
  return sys;
}

easy::time_history drop_history(acls_drop::system sys, easy::integrator method, double rtol, double atol) {
  return easy::simulate<easy::with_stiff>(
             sys, {.t1 = 30.0, .method = method, .rtol = rtol, .atol = atol, .print_interval = 0.01,
                   .record = {"rb.h", "tk.lift", "tk.pt", "tk.pc", "tk.a_fp"}})
      .history;
}

// The accuracy reference of each vehicle: rosenbrock4 at rtol 1e-10, atol 1e-12 (computed once).
const easy::time_history& reference(bool unstable) {
  if (unstable) {
    static const easy::time_history ref =
        drop_history(dropped(trimmed_unstable()), easy::integrator::rosenbrock4, 1e-10, 1e-12);
    return ref;
  }
  static const easy::time_history ref = drop_history(dropped(trimmed()), easy::integrator::rosenbrock4, 1e-10, 1e-12);
  return ref;
}

void BM_DropTest30s(benchmark::State& st) {
  const bool unstable = st.range(0) == 2;
  auto sys = dropped(unstable ? trimmed_unstable() : trimmed());
  const auto method = st.range(0) == 0 ? easy::integrator::rosenbrock4 : easy::integrator::bdf;
  std::size_t steps = 0, jacobians = 0;
  easy::time_history h;
  for (auto _ : st) {
    const auto run = easy::simulate<easy::with_stiff>(
        sys, {.t1 = 30.0, .method = method, .rtol = 1e-6, .atol = 1e-8,
              .print_interval = 0.01, .record = {"rb.h", "tk.lift", "tk.pt", "tk.pc", "tk.a_fp"}});
    steps = run.steps;
    jacobians = run.jacobian_evaluations;
    benchmark::DoNotOptimize(run.final_state);
    h = run.history;
  }
  st.counters["realtime_x"] = benchmark::Counter(30.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["steps"] = static_cast<double>(steps);
  st.counters["jacobians"] = static_cast<double>(jacobians);
  // Achieved error against the reference, outside the timing: the largest height difference
  // over the impact (t <= 3 s) and over the whole run [ft], and the peak lift's relative error.
  const auto& ref = reference(unstable);
  double e3 = 0, e30 = 0, peak = 0, peak_ref = 0, h_lo = 1e300, h_hi = -1e300, l_lo = 1e300, l_hi = -1e300;
  for (std::size_t i = 0; i < h.rows() && i < ref.rows(); ++i) {
    if (h.time()[i] >= 25.0) {  // what is left of the motion over the last 5 s
      h_lo = std::min(h_lo, h.at(i, "rb.h"));
      h_hi = std::max(h_hi, h.at(i, "rb.h"));
      l_lo = std::min(l_lo, h.at(i, "tk.lift"));
      l_hi = std::max(l_hi, h.at(i, "tk.lift"));
    }
    const double e = std::abs(h.at(i, "rb.h") - ref.at(i, "rb.h"));
    if (h.time()[i] <= 3.0) e3 = std::max(e3, e);
    e30 = std::max(e30, e);
    peak = std::max(peak, h.at(i, "tk.lift"));
    peak_ref = std::max(peak_ref, ref.at(i, "tk.lift"));
  }
  st.counters["err_h_3s_ft"] = e3;
  st.counters["err_h_30s_ft"] = e30;
  st.counters["err_peak_lift_rel"] = std::abs(peak - peak_ref) / peak_ref;
  // The least damped mode of the linear model about the trimmed equilibrium (easy::linearize):
  // a positive real part means the equilibrium is unstable and the drop ends in a limit cycle.
  const auto& eq = unstable ? trimmed_unstable() : trimmed();
  const auto lin = easy::linearize(eq, eq.initial_state(), eq.inputs(), {.outputs = {"rb.z"}});
  const Eigen::EigenSolver<Eigen::MatrixXd> modes(lin.A);
  std::complex<double> least = modes.eigenvalues()[0];
  for (Eigen::Index k = 1; k < modes.eigenvalues().size(); ++k)
    if (modes.eigenvalues()[k].real() > least.real()) least = modes.eigenvalues()[k];
  st.counters["least_damped_re_per_s"] = least.real();
  st.counters["least_damped_im_rad_s"] = std::abs(least.imag());
  st.counters["h_swing_25_30s_ft"] = h_hi - h_lo;
  st.counters["lift_swing_25_30s_lb"] = l_hi - l_lo;
}
// Argument 0: rosenbrock4; 1: bdf; 2: bdf, fan 100 lb/min (the former data set: unstable equilibrium).
BENCHMARK(BM_DropTest30s)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
