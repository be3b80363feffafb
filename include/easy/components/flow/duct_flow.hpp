#pragma once
/// EASY FNFLOW, compressible flow through a constant-area section with a loss factor K (seed
/// Vol. II §3.3.1): flow and flow function from upstream and downstream pressure, temperature,
/// effective area and K (> 0); negative flow when the pressure difference reverses.
///
///   auto f = easy::duct_flow(p1, p2, t, area, k);   // f.w [lb/min], f.fn, f.choked, f.mach
///
/// Model (the seed tabulates a "Chester Smith function" FN vs pressure ratio; its table is lost,
/// so the function is derived here). The section is fed from a plenum at total pressure P_u and
/// temperature T and discharges into a plenum at static pressure P_d, its dynamic head lost (a
/// lumped element always dumps into a volume). K counts velocity heads referred to the section
/// area, in the incompressible limit  P_u − P_d = K·rho·V²/2:  one for the dump and K − 1 for
/// the losses inside the section. The compressible flow is
///   1. isentropic acceleration from the plenum to the section inlet, Mach M1
///      (Shapiro, The Dynamics and Thermodynamics of Compressible Fluid Flow, vol. 1, ch. 4):
///        p1/P_u = (1 + (g−1)/2·M1²)^(−g/(g−1))
///        W = A·P_u·sqrt(g·g_c/(R·T))·M1·(1 + (g−1)/2·M1²)^(−(g+1)/(2(g−1)))
///   2. an adiabatic constant-area loss of K − 1 velocity heads, modelled as Fanno flow with
///      4fL/D = K − 1 (Shapiro ch. 6; Saad, Compressible Fluid Flow, ch. 5):
///        F(M2) = F(M1) − (K − 1),  F(M) = (1−M²)/(g·M²) + (g+1)/(2g)·ln((g+1)M²/(2+(g−1)M²))
///        p2/p1 = [ (1/M)·sqrt((g+1)/(2+(g−1)M²)) ]_{M2} / [ same ]_{M1}
///   3. exit static pressure p2 = P_d while M2 < 1; the flow chokes when M2 reaches 1
///      (F(M1) = K − 1), and below that pressure ratio it stays at the choked value.
/// With K = 1 this is exactly the isentropic orifice (choking at the critical ratio
/// (2/(g+1))^(g/(g−1)) = 0.5283 for g = 1.4); for small pressure differences it tends to the
/// incompressible W = A·sqrt(2·rho·dP/K) (Crane TP-410, eq. 3-4). For 0 < K < 1 (a recovery
/// element) the flow is that of the orifice of area A/sqrt(K), its incompressible limit.
///
/// Through zero pressure difference the exact function has an infinite slope (W ∝ sqrt(dP)),
/// which stalls Newton-type steady-state solvers. The flow is therefore multiplied by
///   s = sqrt(|dP| / sqrt(dP² + d²)),   d = smoothing·max(P_u, P_d)
/// which is 1 to within 0.5·(d/dP)² for |dP| >> d and makes W linear in dP near zero:
/// continuous with a continuous, positive slope, odd in dP, monotone. With the default
/// smoothing 1e-4 the flow is within 0.25 % of the exact function for |dP| > 10·d
/// (0.015 psi at 14.7 psia).
///
/// fn is the seed's flow function FN = W·sqrt(T)/(A·P_u) [(lb/min)·sqrt(R)/(in²·psia)], signed
/// like W. Units: pressures psia, T deg R, area in², W lb/min; R ft·lbf/(lb·R).
/// For reverse flow the same temperature T is used (the seed's FNFLOW takes one temperature).
///
/// The Mach numbers are found by safeguarded Newton iteration on plain doubles; one Newton
/// step in T on the converged solution then carries exact first derivatives with respect to
/// every input through an AD scalar (implicit-function theorem).

#include <cmath>
#include <string>

#include "easy/components/properties/humid_air.hpp"
#include "easy/components/properties/warn.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T>
struct duct_flow_result {
  T w{};            ///< flow, lb/min (negative from the downstream to the upstream port)
  T fn{};           ///< flow function W·sqrt(T)/(A·P_u), signed like w
  T mach{};         ///< Mach number at the section inlet, M1
  bool choked = false;
};

namespace detail::fanno {

// Plain-double and T-generic pieces of the isentropic/Fanno relations, b = (g − 1)/2. Every
// intermediate is a named U so that expression-template AD scalars stay concrete.
template <class U>
U real_pow(const U& x, const U& y) {
  using std::exp;
  using std::log;
  const U lx = log(x);
  return U(exp(U(y * lx)));
}
template <class U>
U mass_flow_function(const U& m, const U& g) {
  const U base = 1 + (g - 1) / 2 * m * m;
  const U expo = -(g + 1) / (2 * (g - 1));
  return U(m * real_pow(base, expo));
}
template <class U>
U isentropic_pressure_ratio(const U& m, const U& g) {
  const U base = 1 + (g - 1) / 2 * m * m;
  const U expo = -g / (g - 1);
  return real_pow(base, expo);
}
template <class U>
U fanno_p_ratio(const U& m, const U& g) {  // p/p*
  using std::sqrt;
  const U q = (g + 1) / (2 + (g - 1) * m * m);
  return U(sqrt(q) / m);
}
template <class U>
U fanno_f(const U& m, const U& g) {  // 4fL*/D
  using std::log;
  const U m2 = m * m;
  const U arg = (g + 1) * m2 / (2 + (g - 1) * m2);
  const U la = log(arg);
  return U((1 - m2) / (g * m2) + (g + 1) / (2 * g) * la);
}
inline double fanno_f_prime(double m, double g) {
  const double b = (g - 1) / 2;
  return -2 * (1 - m * m) / (g * m * m * m * (1 + b * m * m));
}

/// Solves F(M) = target for subsonic M in [lo, hi] (F decreasing), safeguarded Newton on
/// sqrt(F(M)) − sqrt(target): F has a double zero at M = 1, its square root a simple one, so
/// Newton converges quadratically near choking as well as at small M (F ~ 1/(g·M²)).
inline double solve_fanno(double target, double g, double lo, double hi) {
  const double st = std::sqrt(std::fmax(target, 0.0));
  double m = target > 1 ? 1 / std::sqrt(g * (target + 1)) : 1 - st / std::sqrt(2 * (g + 1) / g) ;
  if (!(m > lo && m < hi)) m = 0.5 * (lo + hi);
  for (int it = 0; it < 60; ++it) {
    const double f = fanno_f(m, g);
    const double sf = std::sqrt(std::fmax(f, 0.0));
    const double res = sf - st;
    if (res > 0) lo = m; else hi = m;
    const double fp = sf > 0 ? fanno_f_prime(m, g) / (2 * sf) : 0.0;
    double next = fp != 0 ? m - res / fp : 0.5 * (lo + hi);
    // Converged: tested before the bracket safeguard, since at the root (res zero or of either
    // sign at rounding level) m is itself an end of the bracket and the step would be replaced
    // by a bisection, which then halves its way back (up to 50 more iterations).
    if (fp != 0 && std::fabs(next - m) <= 4e-16 * m) return next;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - m) <= 4e-16 * m || hi - lo <= 4e-16 * hi) return next;
    m = next;
  }
  return m;
}

/// h(M1) = p2/P_u for section-inlet Mach M1 (subsonic, unchoked), and M2.
struct state {
  double m1, m2, h;
};
inline state pressure_ratio(double m1, double kf, double g) {
  const double m2 = kf > 0 ? solve_fanno(fanno_f(m1, g) - kf, g, m1, 1.0) : m1;
  const double h = isentropic_pressure_ratio(m1, g) * fanno_p_ratio(m2, g) / fanno_p_ratio(m1, g);
  return {m1, m2, h};
}
inline double dlnh_dm1(const state& s, double kf, double g) {
  const double b = (g - 1) / 2;
  auto dlnpi = [&](double m) { return -g * m / (1 + b * m * m); };
  auto dlnphi = [&](double m) { return -(1 + 2 * b * m * m) / (m * (1 + b * m * m)); };
  double d = dlnpi(s.m1) - dlnphi(s.m1);
  if (kf > 0) d += dlnphi(s.m2) * fanno_f_prime(s.m1, g) / fanno_f_prime(s.m2, g);
  else d += dlnphi(s.m1);
  return d;
}

}  // namespace detail::fanno

/// FNFLOW: flow from port 1 (p1) to port 2 (p2) through area [in²] with loss factor k (> 0),
/// temperature t [deg R], ratio of specific heats gamma and gas constant r [ft·lbf/(lb·R)].
template <class T, class Warn = ignore_warnings>
duct_flow_result<T> duct_flow(const T& p1, const T& p2, const T& t, const T& area, const T& k,
                              const T& gamma = T(1.4), const T& r = T(gas_constant_dry_air),
                              double smoothing = 1e-4, Warn&& warn = {}) {
  namespace fz = detail::fanno;
  using std::sqrt;
  duct_flow_result<T> out;
  if (!(value_of(k) > 0) || !(value_of(t) > 0) || !(value_of(p1) > 0) || !(value_of(p2) > 0) ||
      !(value_of(gamma) > 1))
    throw fatal_error("easy::duct_flow (FNFLOW): needs K > 0, T > 0, P1 > 0, P2 > 0 and "
                      "gamma > 1 (K = " + detail::format_number(value_of(k)) + ", T = " +
                      detail::format_number(value_of(t)) + " R, P1 = " +
                      detail::format_number(value_of(p1)) + ", P2 = " +
                      detail::format_number(value_of(p2)) + " psia)");
  const bool forward = value_of(p1) >= value_of(p2);
  const T& pu = forward ? p1 : p2;
  const T& pd = forward ? p2 : p1;
  const double sgn = forward ? 1.0 : -1.0;
  const T dp = pu - pd;  // >= 0
  const T delta = smoothing * pu;
  // Effective area and Fanno loss: K < 1 is the orifice of area A/sqrt(K).
  const bool recovery = value_of(k) < 1;
  const T a_eff = recovery ? T(area / sqrt(k)) : area;
  const T kf = recovery ? T(0) : T(k - 1);
  const T kk = recovery ? T(1) : k;
  const T flow_const = 60.0 * a_eff * pu * sqrt(gamma * g_c / (r * t));  // lb/min at M-function 1
  if (value_of(dp) <= 1e-6 * value_of(delta)) {
    // Linear asymptote of the smoothed incompressible flow: W = 60·A·sqrt(2 g_c P/(R T K))·dP/sqrt(d).
    out.w = sgn * 60.0 * a_eff * sqrt(2 * g_c * pu / (r * t * kk)) * dp / sqrt(delta);
    out.fn = out.w * sqrt(t) / (area * pu);
    out.mach = T(0);
    return out;
  }
  const double g = value_of(gamma), kfv = value_of(kf);
  const double rv = value_of(pd) / value_of(pu);
  // Choking Mach at the section inlet.
  const double m1c = kfv > 0 ? fz::solve_fanno(kfv, g, 1e-12, 1.0) : 1.0;
  // At choking M2 = 1 (p/p* = 1 there), so the critical ratio needs no inner solve.
  const double h_crit = fz::isentropic_pressure_ratio(m1c, g) / fz::fanno_p_ratio(m1c, g);
  T m1;
  if (rv <= h_crit) {
    out.choked = true;
    if (kfv > 0) {
      const T f1 = fz::fanno_f(T(m1c), gamma) - kf;
      m1 = T(m1c) - f1 / fz::fanno_f_prime(m1c, g);
    } else {
      m1 = T(1);
    }
  } else {
    // Safeguarded Newton on h(M1) = rv over (0, m1c).
    double lo = 0, hi = m1c;
    double m = std::fmin(std::sqrt(2 * (1 - rv) / (g * value_of(kk))), 0.999 * m1c);
    if (!(m > 0)) m = 0.5 * m1c;
    fz::state s = fz::pressure_ratio(m, kfv, g);
    for (int it = 0; it < 100; ++it) {
      const double f = s.h - rv;
      if (f > 0) lo = m; else hi = m;
      const double fp = s.h * fz::dlnh_dm1(s, kfv, g);
      double next = fp != 0 ? m - f / fp : 0.5 * (lo + hi);
      // As in solve_fanno: a converged Newton step is taken before the bracket safeguard.
      const bool converged = fp != 0 && std::fabs(next - m) <= 1e-14 * m;
      if (!converged && !(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = converged || std::fabs(next - m) <= 1e-14 * m || hi - lo <= 1e-15 * hi;
      m = next;
      s = fz::pressure_ratio(m, kfv, g);
      if (done) break;
    }
    // One Newton step in T on the converged state: exact first derivatives.
    const T rt = pd / pu;
    if (kfv > 0) {
      const double b = (g - 1) / 2;
      const double dlnpi = -g * s.m1 / (1 + b * s.m1 * s.m1);
      auto dlnphi = [&](double mm) { return -(1 + 2 * b * mm * mm) / (mm * (1 + b * mm * mm)); };
      const double j11 = s.h * (dlnpi - dlnphi(s.m1)), j12 = s.h * dlnphi(s.m2);
      const double j21 = -fz::fanno_f_prime(s.m1, g), j22 = fz::fanno_f_prime(s.m2, g);
      const T g1 = fz::isentropic_pressure_ratio(T(s.m1), gamma) * fz::fanno_p_ratio(T(s.m2), gamma) /
                       fz::fanno_p_ratio(T(s.m1), gamma) - rt;
      const T g2 = fz::fanno_f(T(s.m2), gamma) - fz::fanno_f(T(s.m1), gamma) + kf;
      const double det = j11 * j22 - j12 * j21;
      m1 = T(s.m1) - (j22 * g1 - j12 * g2) / det;
    } else {
      const double dpi = s.h * fz::dlnh_dm1(s, 0.0, g);
      m1 = T(s.m1) - (fz::isentropic_pressure_ratio(T(s.m1), gamma) - rt) / dpi;
    }
  }
  const T w_exact = flow_const * fz::mass_flow_function(m1, gamma);
  const T s_factor = sqrt(dp / sqrt(dp * dp + delta * delta));
  out.w = sgn * w_exact * s_factor;
  out.fn = out.w * sqrt(t) / (area * pu);
  out.mach = m1;
  (void)warn;
  return out;
}

/// FNFLOW with the gas properties of humid air at (t, sh) from SHCP.
template <class T, class Warn = ignore_warnings>
duct_flow_result<T> humid_air_duct_flow(const T& p1, const T& p2, const T& t, const T& area,
                                        const T& k, const T& sh, Warn&& warn = {}) {
  return duct_flow(p1, p2, t, area, k, humid_air_gamma(t, sh, warn), humid_air_gas_constant(sh, warn),
                   1e-4, warn);
}

}  // namespace easy
