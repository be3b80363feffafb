// Jacobians of a 12-state six-degree-of-freedom rigid-body model: exact (forward-mode AD with
// easy::dual, and Eigen's AutoDiffScalar with fixed- and dynamic-size derivative vectors)
// against finite differences, each as a multiple of one right-hand-side evaluation; and the
// 60-state chamber chain of stiff_bench, dense against coloured (the wiring's sparsity pattern,
// Curtis-Powell-Reid colours) against forward differences. Figures:
// docs/benchmarks.md, section "Jacobians". jacobian_bench.cmake builds the same program a second
// time for x86-64-v3 (AVX2, FMA) as jacobian_bench_x86_64_v3.
//
// The model is a self-contained benchmark component, not a validated aircraft: a rigid body in
// body axes (Euler's equations with a product of inertia Ixz, Euler-angle kinematics,
// navigation through the full direction-cosine matrix) with nonlinear forces of the usual kind
// (exponential atmosphere, dynamic pressure, angle of attack and sideslip, a cubic lift curve
// with parabolic drag polar, rate damping scaled by 1/V, thrust lapse with density).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <unsupported/Eigen/AutoDiff>

#include "easy/analysis/jacobian.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/model.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/system.hpp"
#include "stiff_chain.hpp"

namespace {

template <class T = double>
class rigid_body_bench {
 public:
  static constexpr easy::component_info info{"rigid_body_bench", ""};

  static constexpr easy::input<"de", "rad"> de{};
  static constexpr easy::input<"da", "rad"> da{};
  static constexpr easy::input<"dr", "rad"> dr{};
  static constexpr easy::input<"thr", "-"> thr{};
  static constexpr easy::output<"alpha", "rad", easy::no_feedthrough> alpha{};
  static constexpr easy::output<"vt", "ft/s", easy::no_feedthrough> vt{};
  static constexpr easy::state<"u", "ft/s"> u{};
  static constexpr easy::state<"v", "ft/s"> v{};
  static constexpr easy::state<"w", "ft/s"> w{};
  static constexpr easy::state<"p", "rad/s"> p{};
  static constexpr easy::state<"q", "rad/s"> q{};
  static constexpr easy::state<"r", "rad/s"> r{};
  static constexpr easy::state<"phi", "rad"> phi{};
  static constexpr easy::state<"theta", "rad"> theta{};
  static constexpr easy::state<"psi", "rad"> psi{};
  static constexpr easy::state<"xn", "ft"> xn{};
  static constexpr easy::state<"ye", "ft"> ye{};
  static constexpr easy::state<"h", "ft"> h{};
  static constexpr easy::port_list ports{de, da, dr, thr, alpha, vt,  u,  v,  w,
                                         p,  q,  r,  phi, theta, psi, xn, ye, h};

  struct params {
    T mass = 100;                                     ///< slug
    T ixx = 1000, iyy = 3000, izz = 3500, ixz = 100;  ///< slug·ft²
    T s = 50, b = 20, cbar = 2.5;                     ///< ft², ft, ft
    T rho0 = 0.0023769, h_scale = 30000;              ///< slug/ft³, ft
    T thrust_max = 2000, lapse = 0.7;                 ///< lb, -
    T cl0 = 0.2, cla = 5.0, cl3 = 3.0, cd0 = 0.02, kd = 0.05;
    T cyb = -0.6, cydr = 0.15;
    T clb = -0.08, clp = -0.45, clr = 0.1, clda = 0.15;
    T cm0 = 0.02, cma = -0.8, cmq = -12, cmde = -1.2;
    T cnb = 0.1, cnr = -0.15, cnp = -0.03, cndr = -0.07;
  };
  static constexpr easy::parameter_table<31> parameter_info{
      {{"mass", "slug"},      {"ixx", "slug*ft^2"}, {"iyy", "slug*ft^2"}, {"izz", "slug*ft^2"},
       {"ixz", "slug*ft^2"},  {"s", "ft^2"},        {"b", "ft"},          {"cbar", "ft"},
       {"rho0", "slug/ft^3"}, {"h_scale", "ft"},    {"thrust_max", "lb"}, {"lapse", "-"},
       {"cl0", "-"},          {"cla", "1/rad"},     {"cl3", "1/rad^3"},   {"cd0", "-"},
       {"kd", "-"},           {"cyb", "1/rad"},     {"cydr", "1/rad"},    {"clb", "1/rad"},
       {"clp", "-"},          {"clr", "-"},         {"clda", "1/rad"},    {"cm0", "-"},
       {"cma", "1/rad"},      {"cmq", "-"},         {"cmde", "1/rad"},    {"cnb", "1/rad"},
       {"cnr", "-"},          {"cnp", "-"},         {"cndr", "1/rad"}}};

  explicit rigid_body_bench(const params& prm = {}) : p_(prm) {
    easy::require(info, easy::value_of(prm.mass) > 0, "mass", prm.mass, "must be positive");
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    using std::atan2;
    using std::sqrt;
    c[alpha] = atan2(c[w], c[u]);
    c[vt] = sqrt(c[u] * c[u] + c[v] * c[v] + c[w] * c[w]);
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    using std::asin;
    using std::cos;
    using std::exp;
    using std::log;
    using std::sin;
    using std::sqrt;
    using std::tan;
    const T& U = c[u];
    const T& V = c[v];
    const T& W = c[w];
    const T& P = c[p];
    const T& Q = c[q];
    const T& R = c[r];
    const T vt2 = U * U + V * V + W * W;
    const T speed = sqrt(vt2);
    const T a = c[alpha];
    const T beta = asin(V / speed);
    const T sigma = exp(-c[h] / p_.h_scale);  // density ratio
    const T qbar_s = 0.5 * p_.rho0 * sigma * vt2 * p_.s;
    const T half_v = 0.5 / speed;

    const T cl = p_.cl0 + p_.cla * a - p_.cl3 * a * a * a;
    const T cd = p_.cd0 + p_.kd * cl * cl;
    const T cy = p_.cyb * beta + p_.cydr * c[dr];
    const T cll = p_.clb * beta + (p_.clp * P + p_.clr * R) * p_.b * half_v + p_.clda * c[da];
    const T cm = p_.cm0 + p_.cma * a + p_.cmq * Q * p_.cbar * half_v + p_.cmde * c[de];
    const T cn = p_.cnb * beta + (p_.cnr * R + p_.cnp * P) * p_.b * half_v + p_.cndr * c[dr];

    const T ca = cos(a), sa = sin(a);
    const T fx = qbar_s * (cl * sa - cd * ca) + c[thr] * p_.thrust_max * exp(p_.lapse * log(sigma));
    const T fy = qbar_s * cy;
    const T fz = -qbar_s * (cl * ca + cd * sa);
    const T ml = qbar_s * p_.b * cll, mm = qbar_s * p_.cbar * cm, mn = qbar_s * p_.b * cn;

    const T sph = sin(c[phi]), cph = cos(c[phi]);
    const T sth = sin(c[theta]), cth = cos(c[theta]);
    const T sps = sin(c[psi]), cps = cos(c[psi]);
    constexpr double g = 32.174;
    c.derivative(u) = R * V - Q * W - g * sth + fx / p_.mass;
    c.derivative(v) = P * W - R * U + g * cth * sph + fy / p_.mass;
    c.derivative(w) = Q * U - P * V + g * cth * cph + fz / p_.mass;

    // Euler's equations for a body with a plane of symmetry (product of inertia Ixz only):
    //   Ixx·dp/dt − Ixz·dr/dt = hx,   Izz·dr/dt − Ixz·dp/dt = hz, solved for dp/dt and dr/dt.
    const T gam = p_.ixx * p_.izz - p_.ixz * p_.ixz;
    const T hx = ml + p_.ixz * P * Q - (p_.izz - p_.iyy) * Q * R;
    const T hz = mn - p_.ixz * Q * R - (p_.iyy - p_.ixx) * P * Q;
    c.derivative(p) = (p_.izz * hx + p_.ixz * hz) / gam;
    c.derivative(q) = (mm - (p_.ixx - p_.izz) * P * R - p_.ixz * (P * P - R * R)) / p_.iyy;
    c.derivative(r) = (p_.ixz * hx + p_.ixx * hz) / gam;

    const T qs_rc = Q * sph + R * cph;
    c.derivative(phi) = P + tan(c[theta]) * qs_rc;
    c.derivative(theta) = Q * cph - R * sph;
    c.derivative(psi) = qs_rc / cth;

    c.derivative(xn) =
        U * cth * cps + V * (sph * sth * cps - cph * sps) + W * (cph * sth * cps + sph * sps);
    c.derivative(ye) =
        U * cth * sps + V * (sph * sth * sps + cph * cps) + W * (cph * sth * sps - sph * cps);
    c.derivative(h) = U * sth - V * sph * cth - W * cph * cth;
  }

 private:
  params p_;
};

using six_dof = easy::model<easy::instance<"body", rigid_body_bench>, easy::external<"de", "rad">,
                            easy::external<"da", "rad">, easy::external<"dr", "rad">,
                            easy::external<"thr", "-">, easy::connect<"de", "body.de">,
                            easy::connect<"da", "body.da">, easy::connect<"dr", "body.dr">,
                            easy::connect<"thr", "body.thr">>;
using sys_t = easy::system<six_dof>;

sys_t make_system() {
  sys_t sys;
  sys.set_input("de", -0.02);
  sys.set_input("da", 0.01);
  sys.set_input("dr", -0.005);
  sys.set_input("thr", 0.6);
  return sys;
}

sys_t::state_type operating_point() {
  sys_t::state_type x;
  x << 300, 5, 20, 0.05, 0.02, -0.03, 0.1, 0.06, 0.5, 1000, -200, 2000;
  return x;
}

void BM_rhs(benchmark::State& st) {
  const sys_t sys = make_system();
  sys_t::state_type x = operating_point(), dx;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x.data());
    sys(x, dx, 0.0);
    benchmark::DoNotOptimize(dx.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_rhs);

template <class Scalar>
void BM_state_jacobian_ad(benchmark::State& st) {
  const sys_t sys = make_system();
  easy::jacobian_evaluator<six_dof, Scalar> jac(sys);
  const sys_t::state_type x = operating_point();
  typename easy::jacobian_evaluator<six_dof, Scalar>::state_matrix A;
  for (auto _ : st) {
    jac.state_jacobian(x, 0.0, A);
    benchmark::DoNotOptimize(A.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_state_jacobian_ad<easy::dual<12>>)->Name("BM_state_jacobian/dual");
BENCHMARK(BM_state_jacobian_ad<Eigen::AutoDiffScalar<Eigen::Matrix<double, 12, 1>>>)
    ->Name("BM_state_jacobian/autodiff_fixed");

void BM_state_jacobian_fd(benchmark::State& st) {
  const sys_t sys = make_system();
  const sys_t::state_type x = operating_point();
  const sys_t::input_type u = sys.inputs();
  Eigen::Matrix<double, 12, 12> A;
  const auto scheme =
      st.range(0) == 0 ? easy::difference_scheme::forward : easy::difference_scheme::central;
  for (auto _ : st) {
    easy::finite_difference_state_jacobian(sys, x, u, 0.0, A, {.scheme = scheme});
    benchmark::DoNotOptimize(A.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_state_jacobian_fd)->Arg(0)->Arg(1)->ArgName("central");

// A, B, C, D together: 16 variables (12 states, 4 inputs); dual<12> needs two passes,
// dual<16> one.
template <int K>
void BM_all_jacobians(benchmark::State& st) {
  const sys_t sys = make_system();
  easy::jacobian_evaluator<six_dof, easy::dual<K>> jac(sys);
  const sys_t::state_type x = operating_point();
  const sys_t::input_type u = sys.inputs();
  typename easy::jacobian_evaluator<six_dof, easy::dual<K>>::set_type J;
  for (auto _ : st) {
    jac.jacobians(x, u, 0.0, J);
    benchmark::DoNotOptimize(J.A.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_all_jacobians<12>)->Name("BM_all_jacobians/dual12");
BENCHMARK(BM_all_jacobians<16>)->Name("BM_all_jacobians/dual16");

// Eigen's AutoDiffScalar with a dynamic-size derivative vector (every operation allocates),
// for comparison: the system rebound once, seeded by hand.
void BM_state_jacobian_autodiff_dynamic(benchmark::State& st) {
  using ad = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const sys_t sys = make_system();
  const auto adsys = sys.rebind<ad>();
  const sys_t::state_type x0 = operating_point();
  Eigen::Matrix<ad, 12, 1> x, dx;
  Eigen::Matrix<ad, 4, 1> u;
  Eigen::Matrix<ad, 2, 1> y;
  Eigen::Matrix<double, 12, 12> A;
  for (auto _ : st) {
    for (int k = 0; k < 12; ++k) x[k] = ad(x0[k], 12, k);
    for (int e = 0; e < 4; ++e) u[e] = ad(sys.inputs()[e], Eigen::VectorXd::Zero(12));
    adsys.evaluate(x, u, dx, y, 0.0);
    for (int i = 0; i < 12; ++i)
      for (int k = 0; k < 12; ++k)
        A(i, k) = dx[i].derivatives().size() > 0 ? dx[i].derivatives()[k] : 0.0;
    benchmark::DoNotOptimize(A.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_state_jacobian_autodiff_dynamic);

// ---- the 60-state chamber chain (benchmarks/stiff_chain.hpp): dense, coloured, differences ----
// Its wiring gives a block-tridiagonal pattern (each chamber reads its neighbours' pressures),
// 9 colours (cells k, k + 1, k + 2 conflict, k and k + 3 do not; 3 states each): the coloured
// Jacobian seeds 9 directions where the dense one seeds 60.
using chain_model = bench::chamber_chain_model<20>;
using chain_sys = easy::system<chain_model>;

chain_sys::state_type chain_point() {
  chain_sys::state_type x;
  for (Eigen::Index k = 0; k < x.size(); ++k) x[k] = (k % 3 == 0) ? 100.0 - 4.0 * k : 0.01 * (k % 7);
  return x;
}

void BM_chain_rhs(benchmark::State& st) {
  const chain_sys sys = bench::make_chamber_chain<20>();
  chain_sys::state_type x = chain_point(), dx;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x.data());
    sys(x, dx, 0.3);
    benchmark::DoNotOptimize(dx.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_chain_rhs);

template <class Scalar, bool Coloured>
void BM_chain_jacobian(benchmark::State& st) {
  const chain_sys sys = bench::make_chamber_chain<20>();
  easy::jacobian_evaluator<chain_model, Scalar> jac(sys);
  const chain_sys::state_type x = chain_point();
  typename easy::jacobian_evaluator<chain_model, Scalar>::state_matrix A;
  for (auto _ : st) {
    if constexpr (Coloured) {
      jac.coloured_state_jacobian(x, 0.3, A);
    } else {
      jac.state_jacobian(x, 0.3, A);
    }
    benchmark::DoNotOptimize(A.data());
    benchmark::ClobberMemory();
  }
  st.counters["passes"] = static_cast<double>(jac.passes()) / static_cast<double>(st.iterations());
}
BENCHMARK(BM_chain_jacobian<easy::dual<32>, false>)->Name("BM_chain_jacobian/dense_dual32");
BENCHMARK(BM_chain_jacobian<easy::dual<32>, true>)->Name("BM_chain_jacobian/coloured_dual32");
BENCHMARK(BM_chain_jacobian<easy::dual<16>, false>)->Name("BM_chain_jacobian/dense_dual16");
BENCHMARK(BM_chain_jacobian<easy::dual<16>, true>)->Name("BM_chain_jacobian/coloured_dual16");
BENCHMARK(BM_chain_jacobian<easy::dual<9>, true>)->Name("BM_chain_jacobian/coloured_dual9");
BENCHMARK(BM_chain_jacobian<easy::dual<8>, false>)->Name("BM_chain_jacobian/dense_dual8");
BENCHMARK(BM_chain_jacobian<easy::dual<8>, true>)->Name("BM_chain_jacobian/coloured_dual8");
// The evaluator's default scalar (what simulate's bdf and rosenbrock4, trim and linearize use).
using chain_default = easy::jacobian_evaluator<chain_model>::ad_scalar;
BENCHMARK(BM_chain_jacobian<chain_default, false>)->Name("BM_chain_jacobian/dense_default");
BENCHMARK(BM_chain_jacobian<chain_default, true>)->Name("BM_chain_jacobian/coloured_default");

void BM_chain_jacobian_fd(benchmark::State& st) {
  const chain_sys sys = bench::make_chamber_chain<20>();
  const chain_sys::state_type x = chain_point();
  const chain_sys::input_type u = sys.inputs();
  Eigen::Matrix<double, 60, 60> A;
  for (auto _ : st) {
    easy::finite_difference_state_jacobian(sys, x, u, 0.3, A);
    benchmark::DoNotOptimize(A.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_chain_jacobian_fd)->Name("BM_chain_jacobian/forward_differences");

void check_chain_agreement() {
  const chain_sys sys = bench::make_chamber_chain<20>();
  easy::jacobian_evaluator<chain_model> jac(sys);
  easy::jacobian_evaluator<chain_model, easy::dual<16>> jac16(sys);
  easy::jacobian_evaluator<chain_model>::state_matrix A, C, C16;
  jac.state_jacobian(chain_point(), 0.3, A);
  jac.coloured_state_jacobian(chain_point(), 0.3, C);
  jac16.coloured_state_jacobian(chain_point(), 0.3, C16);
  std::size_t pattern = 0;
  for (const auto& r : jac.pattern()) pattern += r.size();
  std::printf("chain60 state Jacobian: %ld nonzeros, pattern %zu of 3600, %d colours, max |coloured - dense| = %.1e, %.1e\n",
              static_cast<long>((A.array() != 0).count()), pattern, jac.colours(), (C - A).cwiseAbs().maxCoeff(),
              (C16 - A).cwiseAbs().maxCoeff());
}

// Before timing: the exact and the finite-difference Jacobians agree (a benchmark of a wrong
// Jacobian would be worthless).
void check_agreement() {
  const sys_t sys = make_system();
  easy::jacobian_evaluator<six_dof> jac(sys);
  easy::jacobian_evaluator<six_dof>::state_matrix A, F;
  jac.state_jacobian(operating_point(), 0.0, A);
  easy::finite_difference_state_jacobian(sys, operating_point(), sys.inputs(), 0.0, F,
                                         {.scheme = easy::difference_scheme::central});
  const double scale = A.cwiseAbs().maxCoeff();
  std::printf(
      "six-DOF state Jacobian: %ld nonzeros of 144, max |AD - central FD| = %.1e "
      "(max |A| = %.1f)\n",
      static_cast<long>((A.array() != 0).count()), (A - F).cwiseAbs().maxCoeff(), scale);
}

}  // namespace

int main(int argc, char** argv) {
#ifdef EASY_BENCH_X86_64_V3
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
    std::printf("jacobian_bench_x86_64_v3: this CPU lacks AVX2/FMA; nothing measured\n");
    return 0;
  }
  std::printf("built for x86-64-v3 (AVX2, FMA)\n");
#endif
  check_agreement();
  check_chain_agreement();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
