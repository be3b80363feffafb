// A model of more instances than one piece (easy::detail::piece_size): its components are
// constructed and its right-hand side is evaluated in out-of-line pieces (easy/core/system.hpp).
// The values must be the closed form's wherever an instance and its sources fall, on double and
// on the dual numbers of the Jacobian, and a copy must hold its own components.
#include "easy/core/system.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <string>
#include <utility>

#include "easy/analysis/jacobian.hpp"
#include "easy/components/blocks/first_order_lag.hpp"
#include "test_components.hpp"

namespace {

// 36 gains in a cascade and a first-order lag on each: 72 instances, pieces of 32, 32 and 8.
constexpr std::size_t stages = 36;

template <std::size_t K, easy::fixed_string Port>
inline constexpr auto gain_port = easy::detail::concat<easy::indexed_name<"g", K>, ".", Port>();
template <std::size_t K>
inline constexpr auto lag_input = easy::detail::concat<easy::indexed_name<"lag", K>, ".fin">();

template <class Stages, class Links>
struct cascade;
template <std::size_t... K, std::size_t... L>
struct cascade<std::index_sequence<K...>, std::index_sequence<L...>> {
  // The gains are listed consumer-first (gK reads gK+1, the last one the external u): the output
  // schedule runs g35 ... g0, against the declaration order, and its pieces are not the
  // derivative pieces (the lags are instances 36 ... 71).
  using type = easy::model<easy::instance<easy::indexed_name<"g", K>, easy_test::gain>...,
                           easy::instance<easy::indexed_name<"lag", K>, easy::first_order_lag>...,
                           easy::external<"u">, easy::connect<"u", gain_port<stages - 1, "u">>,
                           easy::connect<gain_port<L + 1, "y">, gain_port<L, "u">>...,
                           easy::connect<gain_port<K, "y">, lag_input<K>>...>;
};

struct cascade_model : cascade<std::make_index_sequence<stages>,
                               std::make_index_sequence<stages - 1>>::type {};
using sys_t = easy::system<cascade_model>;
static_assert(sys_t::n_instances == 2 * stages && sys_t::n_instances > 2 * easy::detail::piece_size,
              "the model must span more than two pieces");

std::string name(const char* prefix, std::size_t k, const char* port) {
  return prefix + std::to_string(k) + "." + port;
}
double gain_of(std::size_t k) { return 1.0 + 0.01 * static_cast<double>(k + 1); }
double tc_of(std::size_t k) { return 0.5 + 0.01 * static_cast<double>(k); }

sys_t make_system() {
  sys_t sys;
  for (std::size_t k = 0; k < stages; ++k) {
    sys.set_parameter(name("g", k, "k"), gain_of(k));
    sys.set_parameter(name("lag", k, "tc"), tc_of(k));
    sys.set_initial(name("lag", k, "fo"), 0.1 * static_cast<double>(k));
  }
  sys.set_input("u", 2.0);
  return sys;
}

// y_K = k_K (k_K+1 (... (k_35 u))), in the order the cascade computes it.
std::array<double, stages> cascade_outputs(double u) {
  std::array<double, stages> y{};
  double v = u;
  for (std::size_t k = stages; k-- > 0;) y[k] = v = gain_of(k) * v;
  return y;
}

TEST(LargeModel, EvaluatesEveryPieceInTheWiringsOrder) {
  const sys_t sys = make_system();
  const auto snap = sys.evaluate(sys.initial_state(), 0.0);
  const auto y = cascade_outputs(2.0);
  for (std::size_t k = 0; k < stages; ++k) {
    SCOPED_TRACE(k);
    EXPECT_DOUBLE_EQ(snap[sys.signal(name("g", k, "y"))], y[k]);
    const double fo = 0.1 * static_cast<double>(k);
    EXPECT_DOUBLE_EQ(snap.dxdt[sys.signal(name("lag", k, "fo")).index], (y[k] - fo) / tc_of(k));
  }
  // odeint's form of the right-hand side agrees with the snapshot.
  sys_t::state_type dx;
  sys(sys.initial_state(), dx, 0.0);
  EXPECT_EQ(dx, snap.dxdt);
}

TEST(LargeModel, ConstructsEveryPieceWithItsDefaultsAndCopiesHoldTheirOwn) {
  const sys_t fresh;
  for (std::size_t k = 0; k < stages; ++k) {
    EXPECT_EQ(fresh.parameter(name("g", k, "k")), 1.0);
    EXPECT_EQ(fresh.parameter(name("lag", k, "tc")), 1.0);
    EXPECT_EQ(fresh.parameter(name("lag", k, "gain")), 1.0);
  }
  const sys_t sys = make_system();
  sys_t copy = sys;
  copy.set_parameter("lag34.tc", 4.0);  // instance 70: the last piece
  copy.set_parameter("g0.k", 3.0);      // instance 0: the first piece
  EXPECT_EQ(sys.parameter("lag34.tc"), tc_of(34));
  EXPECT_EQ(sys.parameter("g0.k"), gain_of(0));
  const auto y = cascade_outputs(2.0);
  const auto a = copy.evaluate(copy.initial_state(), 0.0);
  EXPECT_DOUBLE_EQ(a.dxdt[sys.signal("lag34.fo").index], (y[34] - 0.1 * 34.0) / 4.0);
  EXPECT_DOUBLE_EQ(a[sys.signal("g0.y")], 3.0 * y[1]);
  const auto b = sys.evaluate(sys.initial_state(), 0.0);
  EXPECT_DOUBLE_EQ(b[sys.signal("g0.y")], y[0]);
}

// A = diag(-1/tc_K); B, the column of u: d y_K / du / tc_K, the product of the gains K ... 35.
TEST(LargeModel, TheJacobianOfThePiecesIsTheClosedForms) {
  const sys_t sys = make_system();
  easy::jacobian_evaluator<cascade_model> jac(sys);
  using jac_t = easy::jacobian_evaluator<cascade_model>;
  jac_t::state_matrix A;
  jac.state_jacobian(sys.initial_state(), 0.0, A);
  jac_t::input_matrix B;
  jac.input_jacobian(sys.initial_state(), sys.inputs(), 0.0, B);
  const auto slope = cascade_outputs(1.0);
  for (std::size_t k = 0; k < stages; ++k) {
    SCOPED_TRACE(k);
    const auto i = static_cast<Eigen::Index>(sys.signal(name("lag", k, "fo")).index);
    for (Eigen::Index j = 0; j < A.cols(); ++j)
      EXPECT_DOUBLE_EQ(A(i, j), j == i ? -1.0 / tc_of(k) : 0.0);
    EXPECT_DOUBLE_EQ(B(i, 0), slope[k] / tc_of(k));
  }
}

}  // namespace
