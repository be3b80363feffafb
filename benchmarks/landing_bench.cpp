// The Jindivik ACLS landing (examples/jindivik_acls_landing, its model and set-up headers): the
// default calm landing from the trimmed approach at 200 ft to the stop (about 77 s simulated) by
// easy::bdf (rtol = atol = 1e-6, max step 0.05 s, the flare/touchdown/stop events), and the unit
// costs that account for its CPU time:
//   BM_LandingRhs        one right-hand side at a slide-out state (double)
//   BM_LandingJacobian   one exact state Jacobian there (dual numbers, coloured by the wiring)
//   BM_LandingLu         one LU factorisation of I - c·J (the Newton matrix bdf refactors)
//   BM_Landing/0         the landing as the example records it (45 signals every 0.01 s)
//   BM_Landing/1         the same run recording one signal every 1 s (the recording's share)
// Counters of BM_Landing: realtime_x = simulated seconds per CPU second (std::clock, one
// thread), steps, rhs, jacobians, factorizations, restarts. The trims are outside the timing.
// Run: ./build/benchmarks/landing_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <ctime>

#include "landing_setup.hpp"

namespace {

struct prepared {
  landing::landing_data data;
  landing::run_options opt;
  landing::landing_system sys;
  jindivik::flight_point fp;
};

const prepared& trimmed() {
  static const prepared p = [] {
    prepared q{landing::read_data(JINDIVIK_DATA, JINDIVIK_ACLS_DATA), {}, {}, {}};
    q.opt = q.data.run;
    landing::configure(q.sys, q.data, q.opt);
    q.fp = landing::trim_approach(q.sys, q.data, q.opt);
    return q;
  }();
  return p;
}

// A slide-out state: the default landing's state at t = 30 s, 8 s after touchdown (on the
// cushion at about 150 ft/s), from one run made once.
const landing::landing_system::state_type& slide_out_state() {
  static const auto x = [] {
    auto p = trimmed();
    p.opt.t_max = 30;
    return landing::run_landing(p.sys, p.data, p.opt, p.fp, 1.0).sim.final_state;
  }();
  return x;
}

void BM_LandingRhs(benchmark::State& st) {
  const auto& sys = trimmed().sys;
  auto x = slide_out_state();
  landing::landing_system::state_type dx;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    sys(x, dx, 30.0);
    benchmark::DoNotOptimize(dx);
  }
}
BENCHMARK(BM_LandingRhs);

void BM_LandingJacobian(benchmark::State& st) {
  const auto& sys = trimmed().sys;
  easy::jacobian_evaluator<landing::landing_model> jac(sys);
  const auto& x = slide_out_state();
  easy::jacobian_evaluator<landing::landing_model>::state_matrix a;
  for (auto _ : st) {
    jac.coloured_state_jacobian(x, 30.0, a);
    benchmark::DoNotOptimize(a.data());
  }
  st.counters["states"] = static_cast<double>(landing::landing_system::n_states);
}
BENCHMARK(BM_LandingJacobian);

void BM_LandingLu(benchmark::State& st) {
  const auto& sys = trimmed().sys;
  easy::jacobian_evaluator<landing::landing_model> jac(sys);
  using matrix = easy::jacobian_evaluator<landing::landing_model>::state_matrix;
  matrix a;
  jac.coloured_state_jacobian(slide_out_state(), 30.0, a);
  const matrix m = matrix::Identity() - 1e-3 * a;  // c = h·(BDF coefficient), a typical 1 ms step
  Eigen::PartialPivLU<matrix> lu(static_cast<Eigen::Index>(landing::landing_system::n_states));
  for (auto _ : st) {
    lu.compute(m);
    benchmark::DoNotOptimize(lu.matrixLU().data());
  }
}
BENCHMARK(BM_LandingLu);

void BM_Landing(benchmark::State& st) {
  const bool full_recording = st.range(0) == 0;
  double simulated = 0, cpu = 0;
  easy::simulation_result<landing::landing_system::state_type> last;
  for (auto _ : st) {
    st.PauseTiming();
    auto p = trimmed();
    st.ResumeTiming();
    const std::clock_t c0 = std::clock();
    auto run = full_recording ? landing::run_landing(p.sys, p.data, p.opt, p.fp, 0.01)
                              : landing::run_landing(p.sys, p.data, p.opt, p.fp, 1.0);
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    simulated += run.sim.final_time;
    benchmark::DoNotOptimize(run.sim.final_state);
    last = std::move(run.sim);
  }
  st.counters["realtime_x"] = simulated / cpu;
  st.counters["simulated_s"] = last.final_time;
  st.counters["steps"] = static_cast<double>(last.steps);
  st.counters["rejected"] = static_cast<double>(last.rejected_steps);
  st.counters["rhs"] = static_cast<double>(last.rhs_evaluations);
  st.counters["jacobians"] = static_cast<double>(last.jacobian_evaluations);
  st.counters["factorizations"] = static_cast<double>(last.factorizations);
  st.counters["restarts"] = static_cast<double>(last.restarts);
}
BENCHMARK(BM_Landing)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
