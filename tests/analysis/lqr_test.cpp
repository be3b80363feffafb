// easy::lqr on the 12-state linearization of the six-degree-of-freedom rigid body (SG) driven by
// specific forces and moments: the Riccati residual, the closed-loop eigenvalues, X as the
// closed loop's cost (an independent Kronecker-product Lyapunov solve), states and inputs
// chosen by name, integral action, and an uncontrollable choice named.
#include "easy/analysis/lqr.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "easy/analysis/linearize.hpp"
#include "easy/components/aircraft/rigid_body_6dof.hpp"
#include "easy/core/model.hpp"
#include "easy/core/system.hpp"
#include "care_extern.hpp"  // one shared solve_care (tests/support)

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

using body_model =
    easy::model<easy::instance<"body", easy::rigid_body_6dof>, easy::external<"udot", "ft/s^2">,
                easy::external<"vdot", "ft/s^2">, easy::external<"wdot", "ft/s^2">,
                easy::external<"tx", "ft*lb">, easy::external<"ty", "ft*lb">,
                easy::external<"tz", "ft*lb">, easy::connect<"udot", "body.udot">,
                easy::connect<"vdot", "body.vdot">, easy::connect<"wdot", "body.wdot">,
                easy::connect<"tx", "body.tx">, easy::connect<"ty", "body.ty">,
                easy::connect<"tz", "body.tz">>;

// Straight flight at 300 ft/s, 4 deg angle of attack and pitch attitude, wings banked 10 deg and
// turning at 2 deg/s in yaw (so the linearization couples every axis); the applied specific
// forces balance gravity along the body axes, the moments are zero.
easy::linear_model rigid_body_linearization() {
  easy::system<body_model> sys;
  sys.set_params<"body">({.xxi = 800, .yyi = 3000, .zzi = 3500, .xzi = 100, .xyi = 0, .yzi = 0});
  const double th = 4 * easy::pi / 180, g = 32.17405;
  sys.set_initial("body.u", 300 * std::cos(th));
  sys.set_initial("body.w", 300 * std::sin(th));
  sys.set_initial("body.pit", 4.0);
  sys.set_initial("body.rol", 10.0);
  sys.set_initial("body.r", 2.0);
  sys.set_initial("body.z", -5000.0);
  sys.set_input("udot", g * std::sin(th));
  sys.set_input("wdot", -g * std::cos(th));
  return easy::linearize(sys, {});
}

// Bryson's rule: 1/(largest acceptable value)², in each variable's unit.
MatrixXd bryson(const VectorXd& largest) { return largest.cwiseAbs2().cwiseInverse().asDiagonal(); }

TEST(Lqr, TwelveStateRigidBody) {
  const auto lin = rigid_body_linearization();
  ASSERT_EQ(lin.n_states(), 12u);
  ASSERT_EQ(lin.n_inputs(), 6u);
  VectorXd qx(12), ru(6);
  qx << 10, 10, 10, 5, 5, 5, 2, 2, 2, 50, 50, 50;  // ft/s; deg/s; deg; ft
  ru << 3, 3, 3, 2000, 2000, 2000;                   // ft/s^2; ft·lb
  const MatrixXd Q = bryson(qx), R = bryson(ru);
  const auto d = easy::lqr(lin, {.Q = Q, .R = R});
  const MatrixXd &A = lin.A, &B = lin.B, &X = d.care.X, &K = d.K;

  // The residual, recomputed here. Tolerance: the weights span eight decades (Q 1/50² .. 1/2²,
  // R 1/2000² .. 1/3²) and X spans more, so the terms that cancel are far larger than the
  // residual's norm; measured 4.8e-11 (g++ 12, x86-64), so 1e-10 leaves a factor 2.
  const MatrixXd res = A.transpose() * X + X * A - X * B * R.inverse() * B.transpose() * X + Q;
  const double scale = 2 * (X * A).norm() + (X * B * R.inverse() * B.transpose() * X).norm() + Q.norm();
  std::printf("12-state rigid body: relative residual %.3g (solver: %.3g after %d Newton steps)\n",
              res.norm() / scale, d.care.relative_residual, d.care.refinement_steps);
  EXPECT_LT(res.norm() / scale, 1e-10);
  EXPECT_NEAR(d.care.relative_residual, res.norm() / scale, 1e-13);
  EXPECT_LT((K - R.inverse() * B.transpose() * X).norm(), 1e-10 * K.norm());

  // Closed-loop eigenvalues: those of A − B·K computed here, all in the left half plane.
  const Eigen::EigenSolver<MatrixXd> es(MatrixXd(A - B * K), false);
  VectorXd mine = es.eigenvalues().real(), theirs = d.care.closed_loop_eigenvalues.real();
  std::sort(mine.begin(), mine.end());
  std::sort(theirs.begin(), theirs.end());
  EXPECT_LT((mine - theirs).norm(), 1e-9 * mine.norm());
  EXPECT_LT(mine.maxCoeff(), 0.0);

  // X is the cost of the closed loop from each initial state: (A−BK)ᵀP + P(A−BK) + Q + KᵀRK = 0
  // has the solution P = X. Solved here by the Kronecker product (144 unknowns), independently
  // of the Schur method.
  const MatrixXd Acl = A - B * K, C = Q + K.transpose() * R * K;
  const int n = 12;
  MatrixXd L = MatrixXd::Zero(n * n, n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) L.block(i * n, j * n, n, n) += Acl.transpose();
      L.block(i * n, j * n, n, n) += Acl(j, i) * MatrixXd::Identity(n, n);
    }
  const VectorXd vec_p =
      L.fullPivLu().solve(-Eigen::Map<const VectorXd>(C.data(), n * n));
  const MatrixXd P = Eigen::Map<const MatrixXd>(vec_p.data(), n, n);
  // Tolerance: the Kronecker solve's error is cond(L)·eps ~ 1e-10 relative here.
  EXPECT_LT((P - X).norm(), 1e-8 * X.norm());
}

TEST(Lqr, ChoosesStatesAndInputsByName) {
  const auto lin = rigid_body_linearization();
  const std::vector<std::string> states{"body.u", "body.w", "body.q", "body.pit"};
  const std::vector<std::string> inputs{"udot", "wdot", "ty"};
  VectorXd qx(4), ru(3);
  qx << 10, 10, 5, 2;
  ru << 3, 3, 2000;
  const auto d = easy::lqr(lin, {.states = states, .inputs = inputs, .Q = bryson(qx), .R = bryson(ru)});
  ASSERT_EQ(d.K.rows(), 3);
  ASSERT_EQ(d.K.cols(), 4);
  EXPECT_EQ(d.state_names, states);
  EXPECT_EQ(d.input_names, inputs);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto si = static_cast<Eigen::Index>(lin.state_index(states[i]));
    EXPECT_EQ(d.x_trim[static_cast<Eigen::Index>(i)], lin.x0[si]);
    for (std::size_t j = 0; j < 4; ++j)
      EXPECT_EQ(d.A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)),
                lin.A(si, static_cast<Eigen::Index>(lin.state_index(states[j]))));
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_EQ(d.B(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)),
                lin.B(si, static_cast<Eigen::Index>(lin.input_index(inputs[j]))));
  }
  EXPECT_EQ(d.u_trim[0], lin.u0[static_cast<Eigen::Index>(lin.input_index("udot"))]);
  EXPECT_LT(d.care.closed_loop_eigenvalues.real().maxCoeff(), 0.0);
  EXPECT_THROW(easy::lqr(lin, {.states = {"body.nose"}, .Q = bryson(qx), .R = bryson(ru)}),
               easy::name_error);
}

TEST(Lqr, IntegralActionAugmentsTheModel) {
  const auto lin = rigid_body_linearization();
  VectorXd qx(6), ru(3);
  qx << 10, 10, 5, 2, 20, 20;  // the integrals of u and w in ft
  ru << 3, 3, 2000;
  const auto d = easy::lqr(lin, {.states = {"body.u", "body.w", "body.q", "body.pit"},
                                 .inputs = {"udot", "wdot", "ty"},
                                 .integrate = {"body.w", "body.u"},
                                 .Q = bryson(qx),
                                 .R = bryson(ru)});
  ASSERT_EQ(d.A.rows(), 6);
  EXPECT_EQ(d.integrated, (std::vector<std::size_t>{1, 0}));
  // Rows of the integrators: d(z1)/dt = Δw, d(z2)/dt = Δu.
  MatrixXd E = MatrixXd::Zero(2, 6);
  E(0, 1) = 1;
  E(1, 0) = 1;
  EXPECT_EQ(d.A.bottomRows(2), E);
  EXPECT_TRUE(d.B.bottomRows(2).isZero());
  EXPECT_EQ(d.K.cols(), 6);
  EXPECT_LT(d.care.closed_loop_eigenvalues.real().maxCoeff(), 0.0);
  EXPECT_THROW(easy::lqr(lin, {.states = {"body.u"}, .inputs = {"udot"}, .integrate = {"body.w"},
                               .Q = MatrixXd::Identity(2, 2), .R = MatrixXd::Identity(1, 1)}),
               easy::name_error);
}

TEST(Lqr, UncontrollableChoiceIsNamed) {
  // A pitching moment cannot roll the body (Ixy = Iyz = 0): roll rate and roll angle are two
  // integrators (lambda = 0) that ty does not reach.
  const auto lin = rigid_body_linearization();
  try {
    easy::lqr(lin, {.states = {"body.p", "body.rol"}, .inputs = {"ty"},
                    .Q = MatrixXd::Identity(2, 2), .R = MatrixXd::Identity(1, 1)});
    FAIL() << "expected a riccati_error";
  } catch (const easy::riccati_error& e) {
    EXPECT_NE(std::string(e.what()).find("(A, B) is not stabilisable: the mode at lambda = 0 is "
                                         "uncontrollable"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
