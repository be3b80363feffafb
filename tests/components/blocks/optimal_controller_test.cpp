// OC: the optimal controller in closed loop. Control use: a double integrator regulated about
// its operating point follows the linear closed loop exp((A − BK)t) that the design's
// eigenvalues give. Trim use: with an integrator on the held state, the closed loop of a
// nonlinear plant comes to rest at its trim (closed form) from a wrong guess of the trim input.
// Parameter rules; the design-to-parameters sizes; an AD scalar.
#include "easy/components/blocks/optimal_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/AutoDiff>

#include "easy/analysis/linearize.hpp"
#include "easy/analysis/lqr.hpp"
#include "easy/analysis/simulate.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"
#include "care_extern.hpp"  // one shared solve_care (tests/support)
#include "test_components.hpp"

namespace {

using Eigen::MatrixXd;

template <class T>
using oc_2_1 = easy::optimal_controller<T, 2, 1>;
template <class T>
using oc_2_1_1 = easy::optimal_controller<T, 2, 1, 1>;

/// A mass on a hardening spring, hanging under gravity (x up):
///   d(x)/dt = v,  m·d(v)/dt = f − k·x − k3·x³ − c·v − m·g.
/// Its trim at x: f = k·x + k3·x³ + m·g.
template <class T = double>
struct hanging_spring {
  static constexpr easy::component_info info{"hanging_spring", ""};
  static constexpr easy::input<"f", "lb"> f{};
  static constexpr easy::state<"x", "ft"> x{};
  static constexpr easy::state<"v", "ft/s"> v{};
  static constexpr easy::port_list ports{f, x, v};
  struct params {
    T m = 2, k = 3, k3 = 0.5, c = 0.4, g = 32.17405;
  };
  static constexpr easy::parameter_table<5> parameter_info{
      {{"m", "slug"}, {"k", "lb/ft"}, {"k3", "lb/ft^3"}, {"c", "lb*s/ft"}, {"g", "ft/s^2"}}};
  explicit hanging_spring(const params& p = {}) : p_(p) {}
  const params& parameters() const { return p_; }
  template <class Ctx>
  void derivatives(Ctx& ctx) const {
    const T xv = ctx[x];
    ctx.derivative(x) = ctx[v];
    ctx.derivative(v) = (ctx[f] - p_.k * xv - p_.k3 * xv * xv * xv - p_.c * ctx[v]) / p_.m - p_.g;
  }
  params p_;
};

using mass_plant = easy::model<easy::instance<"plant", easy_test::mass>, easy::external<"f", "lb">,
                               easy::connect<"f", "plant.f">>;
using mass_loop = easy::model<easy::instance<"plant", easy_test::mass>, easy::instance<"oc", oc_2_1>,
                              easy::connect<"plant.x", "oc.x1">, easy::connect<"plant.v", "oc.x2">,
                              easy::connect<"oc.u1", "plant.f">>;
using spring_plant = easy::model<easy::instance<"plant", hanging_spring>, easy::external<"f", "lb">,
                                 easy::connect<"f", "plant.f">>;
using spring_loop =
    easy::model<easy::instance<"plant", hanging_spring>, easy::instance<"oc", oc_2_1_1>,
                easy::connect<"plant.x", "oc.x1">, easy::connect<"plant.v", "oc.x2">,
                easy::connect<"oc.u1", "plant.f">>;

// Control: x'' = f/m regulated about x = 1.5 ft. The nonlinear simulation of the closed loop
// must follow Δx(t) = V·exp(Λt)·V⁻¹·Δx(0), Λ the design's closed-loop eigenvalues.
TEST(OptimalController, RegulatesAsTheClosedLoopEigenvaluesSay) {
  easy::system<mass_plant> plant;
  plant.set_params<"plant">({.m = 2});
  plant.set_initial("plant.x", 1.5);
  const auto lin = easy::linearize(plant, {.inputs = {"f"}});
  const auto design = easy::lqr(lin, {.states = {"plant.x", "plant.v"},
                                      .Q = Eigen::Vector2d(4, 0.5).asDiagonal().toDenseMatrix(),
                                      .R = MatrixXd::Constant(1, 1, 0.25)});
  easy::system<mass_loop> loop;
  loop.set_params<"plant">({.m = 2});
  loop.set_params<"oc">(easy::optimal_controller_params<2, 1>(design));
  const Eigen::Vector2d dx0(1.0, -0.5);  // ft, ft/s from the operating point
  loop.set_initial("plant.x", 1.5 + dx0[0]);
  loop.set_initial("plant.v", dx0[1]);
  const auto run = easy::simulate(loop, {.t1 = 8, .rtol = 1e-11, .atol = 1e-12,
                                         .print_interval = 0.1});

  const Eigen::EigenSolver<MatrixXd> es(MatrixXd(design.A - design.B * design.K));
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::VectorXcd c = V.partialPivLu().solve(dx0.cast<std::complex<double>>());
  // The design's eigenvalues are those of this A − BK (the same pair, any order).
  for (Eigen::Index i = 0; i < 2; ++i)
    EXPECT_NEAR(std::abs(design.care.closed_loop_eigenvalues[0] - es.eigenvalues()[i]) *
                    std::abs(design.care.closed_loop_eigenvalues[1] - es.eigenvalues()[i]),
                0.0, 1e-20);
  double worst = 0;
  for (std::size_t r = 0; r < run.history.rows(); ++r) {
    const double t = run.history.time()[r];
    Eigen::VectorXcd e(2);
    for (Eigen::Index i = 0; i < 2; ++i) e[i] = std::exp(es.eigenvalues()[i] * t) * c[i];
    const Eigen::Vector2d expected = (V * e).real();
    worst = std::max(worst, std::abs(run.history.column("plant.x")[r] - 1.5 - expected[0]));
    worst = std::max(worst, std::abs(run.history.column("plant.v")[r] - expected[1]));
  }
  // Tolerance: the plant is linear, so only the integration error remains (rtol 1e-11 on
  // values of order 1, accumulated over ~100 steps).
  EXPECT_LT(worst, 1e-8);
  // The output is u = −K·Δx (u_trim = 0 for this plant).
  const double u_end = run.history.final("oc.u1");
  EXPECT_NEAR(u_end, -(design.K(0, 0) * (run.history.final("plant.x") - 1.5) +
                       design.K(0, 1) * run.history.final("plant.v")),
              1e-12);
  EXPECT_LT(std::abs(run.history.final("plant.x") - 1.5), 1e-2);  // 8 s > 4 time constants
}

// Trim: the hanging spring held at x = 1 ft. The design point is a guess with f = 0 (the true
// trim force is k + k3 + m·g); the integrator of Δx makes the loop settle where x = 1 exactly,
// and the controller's output is then the trim force.
TEST(OptimalController, IntegralActionFindsTheTrim) {
  const hanging_spring<>::params sp{};
  easy::system<spring_plant> plant;
  plant.set_initial("plant.x", 1.0);  // the design point: x = 1, v = 0, f = 0 (not a trim)
  const auto lin = easy::linearize(plant, {.inputs = {"f"}});
  const auto design = easy::lqr(lin, {.states = {"plant.x", "plant.v"},
                                      .integrate = {"plant.x"},
                                      .Q = Eigen::Vector3d(1, 1, 4).asDiagonal().toDenseMatrix(),
                                      .R = MatrixXd::Constant(1, 1, 0.01)});
  EXPECT_EQ(design.u_trim[0], 0.0);
  easy::system<spring_loop> loop;
  loop.set_params<"oc">(easy::optimal_controller_params<2, 1, 1>(design));
  loop.set_initial("plant.x", -0.5);
  double slowest = 0;
  for (const auto& l : design.care.closed_loop_eigenvalues)
    slowest = std::max(slowest, 1 / std::abs(l.real()));
  // 40 of the slowest time constants: the linear estimate of what remains is e^-40 ~ 4e-18 of
  // the initial error (the loop is nonlinear only in the spring, and becomes linear near rest).
  const auto run = easy::simulate(loop, {.t1 = 40 * slowest, .rtol = 1e-10, .atol = 1e-12});
  const double trim_force = sp.k * 1.0 + sp.k3 * 1.0 + sp.m * sp.g;
  // Tolerances: the integration tolerance (1e-10 relative on a force of ~68 lb).
  EXPECT_NEAR(run.history.final("plant.x"), 1.0, 1e-8);
  EXPECT_NEAR(run.history.final("plant.v"), 0.0, 1e-8);
  EXPECT_NEAR(run.history.final("oc.u1"), trim_force, 1e-6 * trim_force);
  // The integrator holds what the guessed u_trim lacked: −K_z·z = the trim force.
  EXPECT_NEAR(-design.K(0, 2) * run.history.final("oc.z1"), trim_force, 1e-6 * trim_force);
}

TEST(OptimalController, RejectsBadParameters) {
  using oc = easy::optimal_controller<double, 2, 1, 1>;
  auto names = [](oc::params p, const std::string& parameter) {
    try {
      oc c(p);
      ADD_FAILURE() << "no error for " << parameter;
    } catch (const easy::parameter_error& e) {
      EXPECT_NE(std::string(e.what()).find(parameter), std::string::npos) << e.what();
    }
  };
  oc::params p{};
  p.gain[0][2] = NAN;
  names(p, "gain[0][2]");
  p = {};
  p.x_trim[1] = INFINITY;
  names(p, "x_trim[1]");
  p = {};
  p.u_trim[0] = NAN;
  names(p, "u_trim[0]");
  p = {};
  p.integrated[0] = 2;
  names(p, "integrated[0]");
  using oc2 = easy::optimal_controller<double, 2, 1, 2>;
  oc2::params q{};
  q.integrated = {1, 1};
  EXPECT_THROW(oc2{q}, easy::parameter_error);
  EXPECT_NO_THROW(oc{});

  // A design of 2 states and 1 input does not fit a controller of 3 measured inputs.
  easy::lqr_design d;
  d.state_names = {"a", "b"};
  d.input_names = {"u"};
  EXPECT_THROW((easy::optimal_controller_params<3, 1>(d)), easy::parameter_error);
  EXPECT_THROW((easy::optimal_controller_params<2, 1, 1>(d)), easy::parameter_error);
}

TEST(OptimalController, BuildsOnAnAutodiffScalar) {
  using ad = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  easy::system<spring_loop> loop;
  oc_2_1_1<double>::params p{};
  p.gain = {{{2.0, 3.0, 5.0}}};
  p.x_trim = {1.0, 0.0};
  p.u_trim = {7.0};
  p.integrated = {0};
  loop.set_params<"oc">(p);
  loop.set_initial("plant.x", 3.0);
  loop.set_initial("oc.z1", 0.5);
  const auto sys = loop.rebind<ad>();
  const auto snap = sys.evaluate(decltype(sys)::state_type(loop.initial_state().cast<ad>()), 0.0);
  // u = 7 − 2·(3 − 1) − 3·0 − 5·0.5 = 0.5; d(z1)/dt = 3 − 1 = 2.
  EXPECT_NEAR(easy::value_of(snap[sys.signal("oc.u1")]), 0.5, 1e-15);
  EXPECT_NEAR(easy::value_of(snap[sys.signal("d(oc.z1)")]), 2.0, 1e-15);
}

}  // namespace
