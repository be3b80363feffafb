#pragma once
/// easy::dual<N>: a forward-mode automatic-differentiation scalar with N derivative directions
/// held in fixed-size storage (no allocation, trivially copyable).
///
///   easy::dual<2> x(3.0, 0);           // x = 3, dx = (1, 0): the first direction
///   easy::dual<2> y(4.0, 1);           // y = 4, dy = (0, 1)
///   auto r = sqrt(x * x + y * y);      // r = 5, dr = (3/5, 4/5)
///
/// A dual carries a value and the N partial derivatives of that value with respect to the N
/// seeded directions; every arithmetic operation and elementary function applies the chain rule.
/// Evaluating a fused system on `dual<N>` therefore gives N columns of its Jacobian exactly (to
/// rounding), in one pass (easy/analysis/jacobian.hpp).
///
/// Speed: most intermediate values in a model have no derivative at all (parameters, constants,
/// `T(1)`). A dual records that ("passive") and skips the derivative arithmetic of operations
/// between passive operands, and halves it when one operand is passive, so a parameter times a
/// variable costs N multiplications, not 2N plus N additions. The derivatives of a passive dual
/// are zero (they are stored as zeros), so reading them is always correct.
///
/// Branches: comparisons (<, ==, ...) compare values only. `easy::min`, `max`, `clamp` and `abs`
/// (easy/core/scalar.hpp) keep the derivative of the branch taken; at a kink the one-sided
/// derivative of that branch results. Functions with no derivative (floor, ceil, round, trunc)
/// return a passive dual. A function evaluated where its derivative is infinite (sqrt at 0,
/// asin at ±1) gives non-finite derivatives, as the mathematics says; the value stays correct.
///
/// Eigen: `Eigen::NumTraits<easy::dual<N>>` is provided, and `dual<N>` mixes with `double` in
/// Eigen expressions (ScalarBinaryOpTraits), so fixed-size `Eigen::Matrix<dual<N>, 3, 3>`
/// products work inside components. Avoid Eigen's LLT/LDLT decompositions inside a right-hand
/// side on any AD scalar (drake issue #17037: derivatives can be dropped); solve small systems
/// explicitly (Cramer's rule, or a hand-written elimination) instead.

#include <Eigen/Core>
#include <cmath>
#include <utility>

// Forced inlining of the small operations: without it g++ leaves operator* out of line in a
// long right-hand side, and the call overhead dominates the derivative arithmetic.
// EASY_DUAL_NO_FORCED_INLINE (defined before the first include, the same in every translation
// unit of a program) leaves the choice to the compiler: a faster compile of a large model where
// the Jacobian is a small part of the run. Measured on the Jindivik ACLS landing (-O2, three
// paired compiles): median 102.7 -> 63.3 s of CPU; its Jacobian 63 -> 97 us, the landing about
// 5 % slower (docs/build_time.md).
#if (defined(__GNUC__) || defined(__clang__)) && !defined(EASY_DUAL_NO_FORCED_INLINE)
#define EASY_DUAL_INLINE [[gnu::always_inline]] inline
#define EASY_DUAL_LAMBDA_INLINE __attribute__((always_inline))
#else
#define EASY_DUAL_INLINE inline
#define EASY_DUAL_LAMBDA_INLINE
#endif

namespace easy {

template <int N>
class dual {
  static_assert(N >= 1, "easy::dual<N>: N, the number of derivative directions, must be >= 1");

 public:
  static constexpr int directions = N;

  /// Zero, passive.
  constexpr dual() noexcept { zero(); }
  /// A constant (passive: all derivatives zero). Implicit, so `T(1)` and `2.0 * x` work.
  constexpr dual(double value) noexcept : v_(value) {
    zero();
  }  // NOLINT(google-explicit-constructor)
  /// An independent variable: value `value`, derivative 1 in direction `k`, 0 elsewhere.
  constexpr dual(double value, int k) noexcept : v_(value), active_(true) {
    zero();
    d_[k] = 1;
  }

  [[nodiscard]] constexpr double value() const noexcept { return v_; }
  /// The derivative in direction k (0 <= k < N).
  [[nodiscard]] constexpr double derivative(int k) const noexcept { return d_[k]; }
  /// True when some derivative may be nonzero; false guarantees all are zero.
  [[nodiscard]] constexpr bool active() const noexcept { return active_; }
  [[nodiscard]] constexpr const double* derivatives() const noexcept { return d_; }

  /// Makes this dual the constant `value` (in place; no temporary).
  constexpr void reset(double value) noexcept {
    v_ = value;
    active_ = false;
    zero();
  }
  /// Makes this dual the independent variable `value` in direction k (in place).
  constexpr void reset(double value, int k) noexcept {
    v_ = value;
    active_ = true;
    zero();
    d_[k] = 1;
  }
  /// Sets derivative k directly (makes the dual active).
  constexpr void set_derivative(int k, double dk) noexcept {
    d_[k] = dk;
    active_ = true;
  }

  // ---- the chain rule, in two primitives every operation below uses ----------------------

  /// f(a) with f'(a) = da:  value fv, derivatives da·a'.
  [[nodiscard]] EASY_DUAL_INLINE static constexpr dual chain(double fv, const dual& a,
                                                             double da) noexcept {
    dual r(fv, uninitialized{});
    r.active_ = a.active_;
    if (a.active_) {
      each([&](int i) EASY_DUAL_LAMBDA_INLINE { r.d_[i] = da * a.d_[i]; });
    } else {
      r.zero();
    }
    return r;
  }
  /// f(a, b) with partials da, db:  value fv, derivatives da·a' + db·b'.
  [[nodiscard]] EASY_DUAL_INLINE static constexpr dual chain(double fv, const dual& a, double da,
                                                             const dual& b, double db) noexcept {
    dual r(fv, uninitialized{});
    r.active_ = a.active_ || b.active_;
    if (a.active_ && b.active_) {
      each([&](int i) EASY_DUAL_LAMBDA_INLINE { r.d_[i] = da * a.d_[i] + db * b.d_[i]; });
    } else if (a.active_) {
      each([&](int i) EASY_DUAL_LAMBDA_INLINE { r.d_[i] = da * a.d_[i]; });
    } else if (b.active_) {
      each([&](int i) EASY_DUAL_LAMBDA_INLINE { r.d_[i] = db * b.d_[i]; });
    } else {
      r.zero();
    }
    return r;
  }

  // ---- arithmetic ------------------------------------------------------------------------

  EASY_DUAL_INLINE friend constexpr dual operator+(const dual& a) noexcept { return a; }
  EASY_DUAL_INLINE friend constexpr dual operator-(const dual& a) noexcept {
    return chain(-a.v_, a, -1.0);
  }

  EASY_DUAL_INLINE friend constexpr dual operator+(const dual& a, const dual& b) noexcept {
    if (!b.active_) return a + b.v_;
    if (!a.active_) return b + a.v_;
    dual r(a.v_ + b.v_, uninitialized{});
    r.active_ = true;
    each([&](int i) EASY_DUAL_LAMBDA_INLINE { r.d_[i] = a.d_[i] + b.d_[i]; });
    return r;
  }
  EASY_DUAL_INLINE friend constexpr dual operator+(const dual& a, double b) noexcept {
    dual r(a);
    r.v_ += b;
    return r;
  }
  EASY_DUAL_INLINE friend constexpr dual operator+(double a, const dual& b) noexcept {
    return b + a;
  }

  EASY_DUAL_INLINE friend constexpr dual operator-(const dual& a, const dual& b) noexcept {
    return chain(a.v_ - b.v_, a, 1.0, b, -1.0);
  }
  EASY_DUAL_INLINE friend constexpr dual operator-(const dual& a, double b) noexcept {
    dual r(a);
    r.v_ -= b;
    return r;
  }
  EASY_DUAL_INLINE friend constexpr dual operator-(double a, const dual& b) noexcept {
    return chain(a - b.v_, b, -1.0);
  }

  EASY_DUAL_INLINE friend constexpr dual operator*(const dual& a, const dual& b) noexcept {
    return chain(a.v_ * b.v_, a, b.v_, b, a.v_);
  }
  EASY_DUAL_INLINE friend constexpr dual operator*(const dual& a, double b) noexcept {
    return chain(a.v_ * b, a, b);
  }
  EASY_DUAL_INLINE friend constexpr dual operator*(double a, const dual& b) noexcept {
    return chain(a * b.v_, b, a);
  }

  // Values are computed exactly as in double (a / b, not a · (1/b)), so that the value part of
  // an AD evaluation equals the plain evaluation bit for bit.
  EASY_DUAL_INLINE friend constexpr dual operator/(const dual& a, const dual& b) noexcept {
    const double inv = 1.0 / b.v_;
    const double q = a.v_ / b.v_;
    return chain(q, a, inv, b, -q * inv);
  }
  EASY_DUAL_INLINE friend constexpr dual operator/(const dual& a, double b) noexcept {
    return chain(a.v_ / b, a, 1.0 / b);
  }
  EASY_DUAL_INLINE friend constexpr dual operator/(double a, const dual& b) noexcept {
    const double q = a / b.v_;
    return chain(q, b, -q / b.v_);
  }

  constexpr dual& operator+=(const dual& b) noexcept { return *this = *this + b; }
  constexpr dual& operator-=(const dual& b) noexcept { return *this = *this - b; }
  constexpr dual& operator*=(const dual& b) noexcept { return *this = *this * b; }
  constexpr dual& operator/=(const dual& b) noexcept { return *this = *this / b; }
  constexpr dual& operator+=(double b) noexcept {
    v_ += b;
    return *this;
  }
  constexpr dual& operator-=(double b) noexcept {
    v_ -= b;
    return *this;
  }
  constexpr dual& operator*=(double b) noexcept { return *this = *this * b; }
  constexpr dual& operator/=(double b) noexcept { return *this = *this / b; }

  // ---- comparisons: on values only ---------------------------------------------------------

  friend constexpr bool operator==(const dual& a, const dual& b) noexcept { return a.v_ == b.v_; }
  friend constexpr bool operator==(const dual& a, double b) noexcept { return a.v_ == b; }
  friend constexpr bool operator<(const dual& a, const dual& b) noexcept { return a.v_ < b.v_; }
  friend constexpr bool operator<(const dual& a, double b) noexcept { return a.v_ < b; }
  friend constexpr bool operator<(double a, const dual& b) noexcept { return a < b.v_; }
  friend constexpr bool operator>(const dual& a, const dual& b) noexcept { return a.v_ > b.v_; }
  friend constexpr bool operator>(const dual& a, double b) noexcept { return a.v_ > b; }
  friend constexpr bool operator>(double a, const dual& b) noexcept { return a > b.v_; }
  friend constexpr bool operator<=(const dual& a, const dual& b) noexcept { return a.v_ <= b.v_; }
  friend constexpr bool operator<=(const dual& a, double b) noexcept { return a.v_ <= b; }
  friend constexpr bool operator<=(double a, const dual& b) noexcept { return a <= b.v_; }
  friend constexpr bool operator>=(const dual& a, const dual& b) noexcept { return a.v_ >= b.v_; }
  friend constexpr bool operator>=(const dual& a, double b) noexcept { return a.v_ >= b; }
  friend constexpr bool operator>=(double a, const dual& b) noexcept { return a >= b.v_; }

  // ---- elementary functions (found by ADL: `using std::sin; sin(x)`) ----------------------

  EASY_DUAL_INLINE friend dual sqrt(const dual& a) noexcept {
    const double s = std::sqrt(a.v_);
    return chain(s, a, 0.5 / s);
  }
  EASY_DUAL_INLINE friend dual cbrt(const dual& a) noexcept {
    const double c = std::cbrt(a.v_);
    return chain(c, a, 1.0 / (3.0 * c * c));
  }
  EASY_DUAL_INLINE friend dual exp(const dual& a) noexcept {
    const double e = std::exp(a.v_);
    return chain(e, a, e);
  }
  EASY_DUAL_INLINE friend dual expm1(const dual& a) noexcept {
    return chain(std::expm1(a.v_), a, std::exp(a.v_));
  }
  EASY_DUAL_INLINE friend dual log(const dual& a) noexcept {
    return chain(std::log(a.v_), a, 1.0 / a.v_);
  }
  EASY_DUAL_INLINE friend dual log10(const dual& a) noexcept {
    return chain(std::log10(a.v_), a, 1.0 / (a.v_ * 2.302585092994045684));
  }
  EASY_DUAL_INLINE friend dual log2(const dual& a) noexcept {
    return chain(std::log2(a.v_), a, 1.0 / (a.v_ * 0.693147180559945309));
  }
  EASY_DUAL_INLINE friend dual log1p(const dual& a) noexcept {
    return chain(std::log1p(a.v_), a, 1.0 / (1.0 + a.v_));
  }
  /// a^p for a constant exponent: derivative p·a^(p−1) (0 at a = 0 for p > 1).
  EASY_DUAL_INLINE friend dual pow(const dual& a, double p) noexcept {
    const double f = std::pow(a.v_, p);
    if (p == 0) return dual(f);
    const double df = p == 1 ? 1.0 : p * std::pow(a.v_, p - 1);
    return chain(f, a, df);
  }
  /// c^b for a constant base: derivative c^b·ln c (c > 0; 0 for c = 0 and b > 0).
  EASY_DUAL_INLINE friend dual pow(double c, const dual& b) noexcept {
    const double f = std::pow(c, b.v_);
    return chain(f, b, c == 0 ? 0.0 : f * std::log(c));
  }
  EASY_DUAL_INLINE friend dual pow(const dual& a, const dual& b) noexcept {
    if (!b.active_) return pow(a, b.v_);
    const double f = std::pow(a.v_, b.v_);
    const double da = b.v_ == 0 ? 0.0 : b.v_ * std::pow(a.v_, b.v_ - 1);
    const double db = a.v_ == 0 ? 0.0 : f * std::log(a.v_);
    return chain(f, a, da, b, db);
  }
  EASY_DUAL_INLINE friend dual sin(const dual& a) noexcept {
    return chain(std::sin(a.v_), a, std::cos(a.v_));
  }
  EASY_DUAL_INLINE friend dual cos(const dual& a) noexcept {
    return chain(std::cos(a.v_), a, -std::sin(a.v_));
  }
  EASY_DUAL_INLINE friend dual tan(const dual& a) noexcept {
    const double t = std::tan(a.v_);
    return chain(t, a, 1.0 + t * t);
  }
  EASY_DUAL_INLINE friend dual asin(const dual& a) noexcept {
    return chain(std::asin(a.v_), a, 1.0 / std::sqrt(1.0 - a.v_ * a.v_));
  }
  EASY_DUAL_INLINE friend dual acos(const dual& a) noexcept {
    return chain(std::acos(a.v_), a, -1.0 / std::sqrt(1.0 - a.v_ * a.v_));
  }
  EASY_DUAL_INLINE friend dual atan(const dual& a) noexcept {
    return chain(std::atan(a.v_), a, 1.0 / (1.0 + a.v_ * a.v_));
  }
  /// atan2(y, x): partials x/(x²+y²) and −y/(x²+y²).
  EASY_DUAL_INLINE friend dual atan2(const dual& y, const dual& x) noexcept {
    const double r2 = x.v_ * x.v_ + y.v_ * y.v_;
    return chain(std::atan2(y.v_, x.v_), y, x.v_ / r2, x, -y.v_ / r2);
  }
  EASY_DUAL_INLINE friend dual atan2(const dual& y, double x) noexcept { return atan2(y, dual(x)); }
  EASY_DUAL_INLINE friend dual atan2(double y, const dual& x) noexcept { return atan2(dual(y), x); }
  EASY_DUAL_INLINE friend dual sinh(const dual& a) noexcept {
    return chain(std::sinh(a.v_), a, std::cosh(a.v_));
  }
  EASY_DUAL_INLINE friend dual cosh(const dual& a) noexcept {
    return chain(std::cosh(a.v_), a, std::sinh(a.v_));
  }
  EASY_DUAL_INLINE friend dual tanh(const dual& a) noexcept {
    const double t = std::tanh(a.v_);
    return chain(t, a, 1.0 - t * t);
  }
  EASY_DUAL_INLINE friend dual hypot(const dual& a, const dual& b) noexcept {
    const double h = std::hypot(a.v_, b.v_);
    return chain(h, a, a.v_ / h, b, b.v_ / h);
  }
  EASY_DUAL_INLINE friend dual erf(const dual& a) noexcept {
    return chain(std::erf(a.v_), a, 1.1283791670955125739 * std::exp(-a.v_ * a.v_));
  }
  /// |a|: the derivative flips sign with a (at a = 0 the derivative of +a is taken).
  EASY_DUAL_INLINE friend dual abs(const dual& a) noexcept { return a.v_ < 0 ? -a : a; }
  EASY_DUAL_INLINE friend dual fabs(const dual& a) noexcept { return abs(a); }
  EASY_DUAL_INLINE friend dual floor(const dual& a) noexcept { return dual(std::floor(a.v_)); }
  EASY_DUAL_INLINE friend dual ceil(const dual& a) noexcept { return dual(std::ceil(a.v_)); }
  EASY_DUAL_INLINE friend dual round(const dual& a) noexcept { return dual(std::round(a.v_)); }
  EASY_DUAL_INLINE friend dual trunc(const dual& a) noexcept { return dual(std::trunc(a.v_)); }
  /// fmod(a, b) = a − n·b with n = trunc(a/b) held constant.
  EASY_DUAL_INLINE friend dual fmod(const dual& a, const dual& b) noexcept {
    const double n = std::trunc(a.v_ / b.v_);
    return chain(std::fmod(a.v_, b.v_), a, 1.0, b, -n);
  }
  EASY_DUAL_INLINE friend dual fmod(const dual& a, double b) noexcept { return fmod(a, dual(b)); }

  friend bool isfinite(const dual& a) noexcept { return std::isfinite(a.v_); }
  friend bool isnan(const dual& a) noexcept { return std::isnan(a.v_); }
  friend bool isinf(const dual& a) noexcept { return std::isinf(a.v_); }

 private:
  struct uninitialized {};
  // f(i) for every direction: unrolled with constant indices up to 16 directions (g++ then
  // keeps small temporaries in registers and packs pairs into SIMD operations; a loop is
  // compiled to memset calls and memory round trips), a plain loop beyond.
  template <class F>
  EASY_DUAL_INLINE static constexpr void each(F&& f) noexcept {
    if constexpr (N <= 16) {
      [&]<int... I>(std::integer_sequence<int, I...>) EASY_DUAL_LAMBDA_INLINE { (f(I), ...); }
      (std::make_integer_sequence<int, N>{});
    } else {
      for (int i = 0; i < N; ++i) f(i);
    }
  }
  // For results: every path of chain() writes all N derivatives; they are zeroed here too
  // (the compiler removes the dead stores), so that no path reads an indeterminate value.
  constexpr dual(double value, uninitialized) noexcept : v_(value) { zero(); }  // NOLINT
  constexpr void zero() noexcept {
    each([&](int i) EASY_DUAL_LAMBDA_INLINE { d_[i] = 0; });
  }

  double v_ = 0;
  bool active_ = false;
  double d_[N];  // zero while !active_ (every constructor and operation keeps this)
};

/// True for easy::dual<N>.
template <class T>
inline constexpr bool is_dual_v = false;
template <int N>
inline constexpr bool is_dual_v<dual<N>> = true;

}  // namespace easy

namespace Eigen {

template <int N>
struct NumTraits<easy::dual<N>> : NumTraits<double> {
  using Real = easy::dual<N>;
  using NonInteger = easy::dual<N>;
  using Nested = easy::dual<N>;
  using Literal = easy::dual<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = N + 1,
    MulCost = 2 * N + 1
  };
  static inline Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
  static inline Real highest() { return Real(NumTraits<double>::highest()); }
  static inline Real lowest() { return Real(NumTraits<double>::lowest()); }
  static inline int digits10() { return NumTraits<double>::digits10(); }
};

template <int N, class BinaryOp>
struct ScalarBinaryOpTraits<easy::dual<N>, double, BinaryOp> {
  using ReturnType = easy::dual<N>;
};
template <int N, class BinaryOp>
struct ScalarBinaryOpTraits<double, easy::dual<N>, BinaryOp> {
  using ReturnType = easy::dual<N>;
};

}  // namespace Eigen
#undef EASY_DUAL_INLINE
#undef EASY_DUAL_LAMBDA_INLINE
