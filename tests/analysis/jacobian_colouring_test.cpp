// The state Jacobian's structural pattern from the wiring, its Curtis-Powell-Reid colouring and
// the coloured AD evaluation (easy/analysis/jacobian.hpp), on a model whose pattern is known by
// hand: lag chains wired through a feedthrough gain, a state wired directly, an output with
// feedthrough, and an independent branch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "easy/analysis/jacobian.hpp"
#include "easy/components/blocks/first_order_lag.hpp"
#include "easy/components/sources/signal_source.hpp"
#include "easy/core/fixed_string.hpp"
#include "stiff_models.hpp"
#include "test_components.hpp"

// Outside the anonymous namespace: a system holding it is a type of the headers
// (-Wsubobject-linkage).
namespace colouring_test {

// 20 coupled cells in one component (so a full 20 x 20 pattern, 20 colours):
//   dx_k/dt = -x_k + a x_(k-1) x_(k+1)   (indices modulo 20)
template <class T = double>
struct ring_cells {
  static constexpr std::size_t n = 20;
  static constexpr easy::component_info info{"ring_cells", ""};
  template <std::size_t K>
  static constexpr easy::state<easy::indexed_name<"x", K>, "-"> x{};
  static constexpr auto ports = []<std::size_t... K>(std::index_sequence<K...>) {
    return easy::port_list{x<K>...};
  }(std::make_index_sequence<n>{});
  struct params {
    T a = 0.3;
  };
  static constexpr easy::parameter_table<1> parameter_info{{{"a", "-"}}};
  explicit ring_cells(const params& p = {}) : p_(p) {}
  const params& parameters() const { return p_; }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((c.derivative(x<K>) = -c[x<K>] + p_.a * c[x<(K + n - 1) % n>] * c[x<(K + 1) % n>]), ...);
    }(std::make_index_sequence<n>{});
  }
  params p_;
};
}  // namespace colouring_test

namespace {

using ring_model = easy::model<easy::instance<"ring", colouring_test::ring_cells>>;

// u -> a -> g (gain, feedthrough) -> b -> c -> m.f (mass); m.acceleration (feedthrough from f)
// -> e; u -> d. States in declaration order: a.fo, b.fo, c.fo, d.fo, m.x, m.v, e.fo.
using sparse_model =
    easy::model<easy::instance<"u", easy::signal_source>, easy::instance<"a", easy::first_order_lag>,
                easy::instance<"g", easy_test::gain>, easy::instance<"b", easy::first_order_lag>,
                easy::instance<"c", easy::first_order_lag>, easy::instance<"d", easy::first_order_lag>,
                easy::instance<"m", easy_test::mass>, easy::instance<"e", easy::first_order_lag>,
                easy::connect<"u.y", "a.fin">, easy::connect<"a.fo", "g.u">, easy::connect<"g.y", "b.fin">,
                easy::connect<"b.fo", "c.fin">, easy::connect<"c.fo", "m.f">,
                easy::connect<"m.acceleration", "e.fin">, easy::connect<"u.y", "d.fin">>;

TEST(JacobianColouring, PatternFromTheWiring) {
  using sys_t = easy::system<sparse_model>;
  sys_t sys;
  auto s = [&](const char* n) { return sys.state_index(n); };
  const auto rows = easy::detail::state_jacobian_pattern<sparse_model>();
  ASSERT_EQ(rows.size(), sys_t::n_states);
  auto row = [&](const char* n) {
    const auto& r = rows[s(n)];
    return std::set<std::size_t>(r.begin(), r.end());
  };
  using set = std::set<std::size_t>;
  EXPECT_EQ(row("a.fo"), (set{s("a.fo")}));                        // driven by a source only
  EXPECT_EQ(row("b.fo"), (set{s("a.fo"), s("b.fo")}));             // through the gain's feedthrough
  EXPECT_EQ(row("c.fo"), (set{s("b.fo"), s("c.fo")}));             // a state wired directly
  EXPECT_EQ(row("d.fo"), (set{s("d.fo")}));
  EXPECT_EQ(row("m.x"), (set{s("c.fo"), s("m.x"), s("m.v")}));     // conservative: all of m's states
  EXPECT_EQ(row("e.fo"), (set{s("c.fo"), s("m.x"), s("m.v"), s("e.fo")}));  // via acceleration
}

easy::system<sparse_model> make_sparse_system() {
  easy::system<sparse_model> sys;
  sys.set_params<"u">({easy::time_function::sine(1.0, 1.0, 0.0, 1.0)});
  sys.set_params<"a">({.gain = 2, .tc = 0.1});
  sys.set_params<"g">({.k = -3});
  sys.set_params<"m">({.m = 4});
  return sys;
}

// The exact Jacobian's nonzeros lie inside the pattern, and the coloured evaluation reproduces
// the dense one exactly (the same derivative arithmetic, directions shared by columns that
// share no row) in fewer directions.
TEST(JacobianColouring, ColouredEqualsDense) {
  const auto sys = make_sparse_system();
  easy::jacobian_evaluator<sparse_model> jac(sys);
  easy::jacobian_evaluator<sparse_model>::state_vector x;
  x << 0.3, -0.2, 0.7, 1.1, 0.4, -0.5, 0.9;
  easy::jacobian_evaluator<sparse_model>::state_matrix dense, coloured;
  jac.state_jacobian(x, 0.4, dense);
  coloured.setConstant(NAN);
  jac.coloured_state_jacobian(x, 0.4, coloured);
  EXPECT_EQ(coloured, dense);
  // Row e.fo holds 4 columns (c, m.x, m.v, e), so at least 4 colours; greedy CPR in column order
  // finds 4 (a, c, d: 0; b, m.x: 1; m.v: 2; e: 3), against 7 states.
  EXPECT_EQ(jac.colours(), 4);
  for (std::size_t i = 0; i < 7; ++i)
    for (std::size_t j = 0; j < 7; ++j) {
      const auto& r = jac.pattern()[i];
      const bool in = std::find(r.begin(), r.end(), j) != r.end();
      if (!in) {
        EXPECT_EQ(dense(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), 0.0) << i << "," << j;
      }
    }
}

// A nonlinear model with a full pattern (Robertson, one component): as many colours as states,
// and still the dense result.
TEST(JacobianColouring, FullPatternNeedsOneColourPerState) {
  auto sys = easy_test::make_robertson();
  easy::jacobian_evaluator<easy_test::robertson_model> jac(sys);
  easy::jacobian_evaluator<easy_test::robertson_model>::state_vector x(0.7, 2e-5, 0.3);
  easy::jacobian_evaluator<easy_test::robertson_model>::state_matrix dense, coloured;
  jac.state_jacobian(x, 0.0, dense);
  jac.coloured_state_jacobian(x, 0.0, coloured);
  EXPECT_EQ(coloured, dense);
  EXPECT_EQ(jac.colours(), 3);
}

// Colours evaluated in chunks narrower than the colour count: the sparse model's 4 colours in
// passes of 3 directions (colours 0-2, then 3) give the dense Jacobian exactly.
TEST(JacobianColouring, ColoursInChunksNarrowerThanTheColourCount) {
  const auto sys = make_sparse_system();
  easy::jacobian_evaluator<sparse_model> jac(sys);
  easy::jacobian_evaluator<sparse_model, easy::dual<3>> narrow(sys);
  easy::jacobian_evaluator<sparse_model>::state_vector x;
  x << 0.3, -0.2, 0.7, 1.1, 0.4, -0.5, 0.9;
  easy::jacobian_evaluator<sparse_model>::state_matrix dense, coloured;
  jac.state_jacobian(x, 0.4, dense);
  coloured.setConstant(NAN);
  narrow.coloured_state_jacobian(x, 0.4, coloured);
  EXPECT_EQ(narrow.colours(), 4);
  EXPECT_EQ(narrow.passes(), 2u);
  EXPECT_EQ(coloured, dense);
}


// The default dual width is capped at 16 directions (wider duals are slower per direction,
// docs/benchmarks.md "Jacobians"): 20 colours take two passes of 16, and the result equals a
// single pass of dual<20> and four passes of dual<6> exactly, and the analytic partials.
TEST(JacobianColouring, MoreColoursThanTheDefaultWidth) {
  using capped = easy::jacobian_evaluator<ring_model>;
  static_assert(capped::directions == 16);
  static_assert(easy::jacobian_evaluator<sparse_model>::directions == 7);  // n_states below the cap
  const easy::system<ring_model> sys;
  capped jac(sys);
  easy::jacobian_evaluator<ring_model, easy::dual<20>> wide(sys);
  easy::jacobian_evaluator<ring_model, easy::dual<6>> narrow(sys);
  capped::state_vector x;
  for (Eigen::Index k = 0; k < 20; ++k) x[k] = 0.1 * static_cast<double>(k + 1) - 1.0;
  capped::state_matrix dense, coloured, one_pass, four_passes;
  jac.state_jacobian(x, 0.0, dense);
  EXPECT_EQ(jac.passes(), 2u);
  jac.coloured_state_jacobian(x, 0.0, coloured);
  EXPECT_EQ(jac.colours(), 20);
  EXPECT_EQ(jac.passes(), 4u);
  wide.coloured_state_jacobian(x, 0.0, one_pass);
  EXPECT_EQ(wide.passes(), 1u);
  narrow.coloured_state_jacobian(x, 0.0, four_passes);
  EXPECT_EQ(narrow.passes(), 4u);
  EXPECT_EQ(coloured, dense);
  EXPECT_EQ(one_pass, dense);
  EXPECT_EQ(four_passes, dense);
  const double a = 0.3;
  for (Eigen::Index k = 0; k < 20; ++k) {
    const Eigen::Index prev = (k + 19) % 20, next = (k + 1) % 20;
    EXPECT_EQ(dense(k, k), -1.0);
    EXPECT_DOUBLE_EQ(dense(k, prev), a * x[next]) << k;  // one product: exact up to rounding
    EXPECT_DOUBLE_EQ(dense(k, next), a * x[prev]) << k;
    EXPECT_EQ(dense.row(k).cwiseAbs().sum(), std::abs(dense(k, k)) + std::abs(dense(k, prev)) +
                                                 std::abs(dense(k, next)));  // nothing else
  }
}

TEST(JacobianColouring, CurtisPowellReidOnABandMatrix) {
  // A tridiagonal pattern of 10 columns needs 3 colours: j, j + 3, j + 6, ... share one.
  std::vector<std::vector<std::size_t>> rows(10);
  for (std::size_t i = 0; i < 10; ++i)
    for (std::size_t j = (i == 0 ? 0 : i - 1); j <= std::min<std::size_t>(i + 1, 9); ++j) rows[i].push_back(j);
  int n = 0;
  const auto c = easy::detail::colour_columns(rows, 10, n);
  EXPECT_EQ(n, 3);
  for (std::size_t j = 0; j < 10; ++j) EXPECT_EQ(c[j], static_cast<int>(j % 3)) << j;
}

}  // namespace
