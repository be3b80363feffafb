// jacobian_evaluator's AD evaluation on easy::dual is compiled twice, for AVX2 and for the build's
// target, and the copy is chosen at load time (easy/detail/target_clones.hpp). Both must compute
// the same IEEE operations in the same order: here the evaluator's Jacobian (the AVX2 copy on a
// CPU that has it) equals, bit for bit, the one from the same AD scalar through
// system::evaluate, which is not cloned and runs the build's target code. A contracted
// multiply-add or a reassociation in either copy would change the last bits.
// tools/run-tests.sh builds the suite with EASY_NO_TARGET_CLONES (compile time); this file is
// the one that tests the clones, so it lifts the option before any easy header.
#undef EASY_NO_TARGET_CLONES

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <bit>
#include <cmath>
#include <cstdint>

#include "easy/analysis/jacobian.hpp"
#include "easy/core/dual.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"

namespace jacobian_clones_test {

// A cart with a pendulum and a flexible mast, nonlinear in every state (arbitrary, chosen to
// use every kind of dual operation: products, quotients, sums of active operands, and
// transcendental functions):
//   dx = v,  dv = (f − c·v·|v| + m·l·sin(th)·w²) / (M + m·sin²(th))
//   dth = w, dw = −g/l·sin(th) − cos(th)·dv/l − k·w / sqrt(1 + w²)
//   dq = r,  dr = −exp(−q²)·q − atan2(r, 1 + v²) + pow(1 + th², 1.5)·0.01
template <class T = double>
class cart {
 public:
  static constexpr easy::component_info info{"cart", ""};
  static constexpr easy::input<"f", "N"> f{};
  static constexpr easy::state<"x", "m"> x{};
  static constexpr easy::state<"v", "m/s"> v{};
  static constexpr easy::state<"th", "rad"> th{};
  static constexpr easy::state<"w", "rad/s"> w{};
  static constexpr easy::state<"q", "m"> q{};
  static constexpr easy::state<"r", "m/s"> r{};
  static constexpr easy::port_list ports{f, x, v, th, w, q, r};
  struct params {
    T big_m = 2, m = 0.3, l = 0.8, c = 0.1, k = 0.05;
  };
  static constexpr easy::parameter_table<5> parameter_info{
      {{"big_m", "kg"}, {"m", "kg"}, {"l", "m"}, {"c", "kg/m"}, {"k", "1/s"}}};
  explicit cart(const params& p = {}) : p_(p) {}
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    using std::atan2;
    using std::cos;
    using std::exp;
    using std::pow;
    using std::sin;
    using std::sqrt;
    const T& V = c[v];
    const T& W = c[w];
    const T s = sin(c[th]), co = cos(c[th]);
    const T dv = (c[f] - p_.c * V * easy::abs(V) + p_.m * p_.l * s * W * W) /
                 (p_.big_m + p_.m * s * s);
    c.derivative(x) = V;
    c.derivative(v) = dv;
    c.derivative(th) = W;
    c.derivative(w) = -9.81 / p_.l * s - co * dv / p_.l - p_.k * W / sqrt(1.0 + W * W);
    c.derivative(q) = c[r];
    c.derivative(r) = -exp(-c[q] * c[q]) * c[q] - atan2(c[r], 1.0 + V * V) +
                      pow(1.0 + c[th] * c[th], 1.5) * 0.01;
  }

 private:
  params p_;
};

using model = easy::model<easy::instance<"cart", cart>, easy::external<"f", "N">,
                          easy::connect<"f", "cart.f">>;
using sys_t = easy::system<model>;

std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }

template <int K>
void expect_same_bits_as_uncloned() {
  sys_t sys;
  sys.set_input("f", 1.5);
  sys_t::state_type x0;
  x0 << 0.2, -0.7, 0.4, 1.3, -0.25, 0.6;

  easy::jacobian_evaluator<model, easy::dual<K>> jac(sys);
  typename easy::jacobian_evaluator<model, easy::dual<K>>::state_matrix A;
  sys_t::state_type f;
  jac.state_jacobian(x0, 0.0, A, f);

  // The same AD scalar through system::evaluate (not cloned), K columns per pass.
  const auto ad = sys.rebind<easy::dual<K>>();
  for (int first = 0; first < 6; first += K) {
    Eigen::Matrix<easy::dual<K>, 6, 1> x, dx;
    Eigen::Matrix<easy::dual<K>, 1, 1> u;
    Eigen::Matrix<easy::dual<K>, 0, 1> y;
    for (int k = 0; k < 6; ++k)
      x[k] = (k >= first && k < first + K) ? easy::dual<K>(x0[k], k - first)
                                           : easy::dual<K>(x0[k]);
    u[0] = easy::dual<K>(sys.inputs()[0]);
    ad.evaluate(x, u, dx, y, 0.0);
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(bits(f[i]), bits(dx[i].value())) << "f[" << i << "]";
      for (int d = 0; d < K && first + d < 6; ++d)
        EXPECT_EQ(bits(A(i, first + d)), bits(dx[i].derivative(d)))
            << "A(" << i << ", " << first + d << ") with " << K << " directions";
    }
  }
}

TEST(JacobianClones, AvxCopyMatchesTheUnclonedEvaluationBitForBit) {
  ::testing::Test::RecordProperty("clones", EASY_AD_CLONES);
#if defined(__x86_64__) && defined(__GNUC__)
  ::testing::Test::RecordProperty("avx2", __builtin_cpu_supports("avx2") ? 1 : 0);
#endif
  if (!EASY_AD_CLONES) GTEST_SKIP() << "no AVX2 clones in this build (target_clones.hpp)";
  expect_same_bits_as_uncloned<6>();  // one pass; 6 directions: one ymm and one xmm register
  expect_same_bits_as_uncloned<4>();  // two passes, the second with 2 of 4 directions seeded
  expect_same_bits_as_uncloned<8>();  // one pass, two unused directions
}

}  // namespace jacobian_clones_test
