// The Riccati solver: closed-form solutions (scalar, scalar with a cross term, double
// integrator), the Lyapunov solver against the Kronecker-product solution, a cross term against
// the equivalent problem without one, a badly scaled larger problem, and every refusal named.
#include "easy/analysis/riccati.hpp"
#include "care_extern.hpp"  // one shared solve_care (tests/support)

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using Eigen::MatrixXd;

MatrixXd scalar(double v) { return MatrixXd::Constant(1, 1, v); }

// The message of the riccati_error that `f` throws (empty if none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const easy::riccati_error& e) {
    return e.what();
  }
  return "";
}

// d(x)/dt = a·x + b·u, cost q·x² + r·u²: 2aX − b²X²/r + q = 0, the positive root
// X = r·(a + √(a² + b²q/r))/b², K = b·X/r, closed loop a − b·K = −√(a² + b²q/r).
TEST(Riccati, ScalarClosedForm) {
  for (const double a : {-2.0, 0.0, 0.7}) {
    const double b = 1.5, q = 3.0, r = 0.4;
    const auto s = easy::solve_care(scalar(a), scalar(b), scalar(q), scalar(r));
    const double root = std::sqrt(a * a + b * b * q / r);
    const double X = r * (a + root) / (b * b);
    // Tolerance: a few ulps of the data (all of order 1).
    EXPECT_NEAR(s.X(0, 0), X, 1e-13 * X) << "a = " << a;
    EXPECT_NEAR(s.K(0, 0), b * X / r, 1e-13 * X);
    EXPECT_NEAR(s.closed_loop_eigenvalues[0].real(), -root, 1e-13 * root);
    EXPECT_EQ(s.closed_loop_eigenvalues[0].imag(), 0.0);
    EXPECT_LT(s.relative_residual, 1e-15);
  }
}

// With the cross term n: b²X²/r + 2(bn/r − a)X + n²/r − q = 0, so with a' = a − bn/r and
// q' = q − n²/r, X = r·(a' + √(a'² + b²q'/r))/b² and K = (bX + n)/r.
TEST(Riccati, ScalarWithCrossTerm) {
  const double a = 0.3, b = 2.0, q = 5.0, r = 0.5, n = 1.2;
  const auto s = easy::solve_care(scalar(a), scalar(b), scalar(q), scalar(r), scalar(n));
  const double ap = a - b * n / r, qp = q - n * n / r;
  const double X = r * (ap + std::sqrt(ap * ap + b * b * qp / r)) / (b * b);
  EXPECT_NEAR(s.X(0, 0), X, 1e-13 * X);
  EXPECT_NEAR(s.K(0, 0), (b * X + n) / r, 1e-13 * X);
  EXPECT_NEAR(s.closed_loop_eigenvalues[0].real(), a - b * (b * X + n) / r, 1e-13);
}

// x'' = u, Q = diag(q1, q2), R = r: X12 = √(q1·r), X22 = √(r·(q2 + 2·X12)), X11 = X12·X22/r;
// K = [√(q1/r), X22/r]; the closed loop s² + k2·s + k1 = 0.
TEST(Riccati, DoubleIntegratorClosedForm) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const double q1 = 4, q2 = 0.5, r = 0.25;
  const auto s = easy::solve_care(A, B, Eigen::Vector2d(q1, q2).asDiagonal().toDenseMatrix(),
                                  scalar(r));
  const double x12 = std::sqrt(q1 * r), x22 = std::sqrt(r * (q2 + 2 * x12)), x11 = x12 * x22 / r;
  EXPECT_NEAR(s.X(0, 0), x11, 1e-13 * x11);
  EXPECT_NEAR(s.X(0, 1), x12, 1e-13 * x11);
  EXPECT_NEAR(s.X(1, 0), x12, 1e-13 * x11);
  EXPECT_NEAR(s.X(1, 1), x22, 1e-13 * x11);
  const double k1 = std::sqrt(q1 / r), k2 = x22 / r;
  EXPECT_NEAR(s.K(0, 0), k1, 1e-13 * k1);
  EXPECT_NEAR(s.K(0, 1), k2, 1e-13 * k1);
  // Eigenvalues of s² + k2·s + k1 (complex here: k2² < 4·k1).
  ASSERT_LT(k2 * k2, 4 * k1);
  const double re = -k2 / 2, im = std::sqrt(k1 - k2 * k2 / 4);
  for (Eigen::Index i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.closed_loop_eigenvalues[i].real(), re, 1e-12);
    EXPECT_NEAR(std::abs(s.closed_loop_eigenvalues[i].imag()), im, 1e-12);
  }
}

// Aᵀ·X + X·A + C = 0 against the Kronecker-product solve (I⊗Aᵀ + Aᵀ⊗I)·vec X = −vec C.
TEST(Riccati, LyapunovAgainstKroneckerSolution) {
  const int n = 6;
  std::srand(7);
  const MatrixXd A = MatrixXd::Random(n, n) - 3 * MatrixXd::Identity(n, n);
  const MatrixXd F = MatrixXd::Random(n, n);
  const MatrixXd C = F * F.transpose();
  const MatrixXd X = easy::solve_lyapunov(A, C);
  MatrixXd L = MatrixXd::Zero(n * n, n * n);
  const MatrixXd I = MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      L.block(i * n, j * n, n, n) += I(i, j) * A.transpose();
      L.block(i * n, j * n, n, n) += A.transpose()(i, j) * I;
    }
  const Eigen::VectorXd vec_c = Eigen::Map<const Eigen::VectorXd>(C.data(), n * n);
  const Eigen::VectorXd vec_x = L.fullPivLu().solve(-vec_c);
  const MatrixXd Xk = Eigen::Map<const MatrixXd>(vec_x.data(), n, n);
  // Tolerance: both are backward stable; A is well conditioned (shifted by −3).
  EXPECT_LT((X - Xk).norm(), 1e-12 * Xk.norm());
  EXPECT_LT((A.transpose() * X + X * A + C).norm(), 1e-13 * C.norm() * 10);
  EXPECT_THROW(easy::solve_lyapunov(MatrixXd::Zero(2, 2), MatrixXd::Identity(2, 2)),
               easy::riccati_error);
}

// A cross term N is the problem without one for Ã = A − B·R⁻¹·Nᵀ and Q̃ = Q − N·R⁻¹·Nᵀ: the
// same X, and K = K̃ + R⁻¹·Nᵀ.
TEST(Riccati, CrossTermIsTheTransformedProblem) {
  const int n = 5, m = 2;
  std::srand(11);
  const MatrixXd A = MatrixXd::Random(n, n), B = MatrixXd::Random(n, m);
  const MatrixXd F = MatrixXd::Random(n + m, n + m);
  const MatrixXd W = F * F.transpose() + 0.1 * MatrixXd::Identity(n + m, n + m);  // ≻ 0
  const MatrixXd Q = W.topLeftCorner(n, n), N = W.topRightCorner(n, m), R = W.bottomRightCorner(m, m);
  const auto s = easy::solve_care(A, B, Q, R, N);
  const MatrixXd Rinv = R.inverse();
  const auto t = easy::solve_care(MatrixXd(A - B * Rinv * N.transpose()), B,
                                  MatrixXd(Q - N * Rinv * N.transpose()), R);
  // Tolerance: both residuals are at rounding level; X is of order 1..10.
  EXPECT_LT((s.X - t.X).norm(), 1e-11 * t.X.norm());
  EXPECT_LT((s.K - (t.K + Rinv * N.transpose())).norm(), 1e-11 * s.K.norm());
  EXPECT_LT(s.relative_residual, 1e-14);
  for (Eigen::Index i = 0; i < n; ++i) EXPECT_LT(s.closed_loop_eigenvalues[i].real(), 0);
}

// An unstable, badly scaled problem (entries over ten decades, as with ft, deg and lb·ft in
// one model): the residual is still at rounding level, the closed loop stable, X ⪰ 0.
TEST(Riccati, BadlyScaledProblem) {
  const int n = 10, m = 3;
  std::srand(3);
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = std::pow(10.0, i - 5);
  const MatrixXd S = d.asDiagonal();
  const MatrixXd A = S * (MatrixXd::Random(n, n) + MatrixXd::Identity(n, n)) * S.inverse();
  const MatrixXd B = S * MatrixXd::Random(n, m);
  const MatrixXd Q = S.inverse() * S.inverse(), R = MatrixXd::Identity(m, m);
  const auto s = easy::solve_care(A, B, Q, R);
  EXPECT_LT(s.relative_residual, 1e-12);
  for (Eigen::Index i = 0; i < n; ++i) EXPECT_LT(s.closed_loop_eigenvalues[i].real(), 0);
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<MatrixXd>(s.X).eigenvalues().minCoeff(),
            -1e-9 * s.X.norm());
}

TEST(Riccati, UnstabilisableModeIsNamed) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0.5, 0, 0, -1;
  B << 0, 1;
  const std::string e = error_of([&] { easy::solve_care(A, B, MatrixXd::Identity(2, 2), scalar(1)); });
  EXPECT_NE(e.find("easy::solve_care: (A, B) is not stabilisable: the mode at lambda = 0.5 is "
                   "uncontrollable"),
            std::string::npos)
      << e;
  // A stable uncontrollable mode is fine.
  A(0, 0) = -0.5;
  EXPECT_NO_THROW(easy::solve_care(A, B, MatrixXd::Identity(2, 2), scalar(1)));
}

TEST(Riccati, UndetectableModes) {
  // The unstable mode 0.5 is not weighted: an error by default; allowed on request, when the
  // controller mirrors it to −0.5 (the minimum-energy stabilisation: X = 2·a·r/b² on it).
  MatrixXd A(2, 2);
  A << 0.5, 0, 0, -1;
  const MatrixXd B = MatrixXd::Identity(2, 2), Q = Eigen::Vector2d(0, 1).asDiagonal();
  const std::string e = error_of([&] { easy::solve_care(A, B, Q, MatrixXd::Identity(2, 2)); });
  EXPECT_NE(e.find("(Q, A) is not detectable: the unstable mode at lambda = 0.5 is not weighted by Q"),
            std::string::npos)
      << e;
  easy::care_options o;
  o.require_detectable = false;
  const auto s = easy::solve_care(A, B, Q, MatrixXd::Identity(2, 2), o);
  EXPECT_NEAR(s.X(0, 0), 1.0, 1e-14);
  EXPECT_NEAR(s.closed_loop_eigenvalues.real().maxCoeff(), -0.5, 1e-14);
  // An undamped oscillator that Q does not see: the Hamiltonian has eigenvalues ±j, no
  // stabilising solution, whatever the option.
  MatrixXd W(2, 2);
  W << 0, 1, -1, 0;
  const std::string f = error_of([&] { easy::solve_care(W, B, MatrixXd::Zero(2, 2), MatrixXd::Identity(2, 2), o); });
  EXPECT_NE(f.find("mode on the imaginary axis"), std::string::npos) << f;
  EXPECT_NE(f.find("no stabilising solution exists"), std::string::npos) << f;
}

TEST(Riccati, BadDataAreNamed) {
  const MatrixXd A = MatrixXd::Identity(2, 2), B = MatrixXd::Identity(2, 2), I = A;
  auto has = [](const std::string& e, const std::string& what) {
    return e.find(what) != std::string::npos;
  };
  EXPECT_TRUE(has(error_of([&] { easy::solve_care(A, B, I, MatrixXd::Zero(2, 2)); }),
                  "R must be positive definite"));
  MatrixXd Qa = I;
  Qa(0, 1) = 0.5;
  EXPECT_TRUE(has(error_of([&] { easy::solve_care(A, B, Qa, I); }), "Q must be symmetric"));
  EXPECT_TRUE(has(error_of([&] { easy::solve_care(A, B, MatrixXd::Identity(3, 3), I); }),
                  "Q must be 2 x 2 (it is 3 x 3)"));
  EXPECT_TRUE(has(error_of([&] { easy::solve_care(A, B, I, I, MatrixXd::Identity(3, 2)); }),
                  "N must be 2 x 2 or empty"));
  MatrixXd An = A;
  An(1, 1) = NAN;
  EXPECT_TRUE(has(error_of([&] { easy::solve_care(An, B, I, I); }), "A has non-finite entries"));
  EXPECT_TRUE(has(error_of([&] { easy::solve_care(A, B, MatrixXd(-I), I); }),
                  "the weight [Q N; N' R] must be positive semidefinite"));
  // N too large for Q and R: [Q N; N' R] indefinite.
  EXPECT_TRUE(has(error_of([&] { easy::solve_care(A, B, I, I, MatrixXd(2 * I)); }),
                  "must be positive semidefinite"));
}

}  // namespace
