#pragma once
/// EASY FLOW, FORCE and STEQU, the Foster-Miller flows, loads and state derivatives (seed Vol.
/// II §3.8.5, §3.8.8, §3.8.18). Our derivation (the FMA report is not available), on the
/// cushion family's shared machinery (docs/cushion.md):
///
/// FLOW: every orifice by FNFLOW (detail/orifice.hpp, compressible, smooth through zero Δp):
///   W_jet = Cd_jet·A_jet·q(P_t, P_c),   W_leak = Cd_gap·144·(Σ w h_d + h_f·perimeter)·q(P_c, P_a),
///   W_perf = Cd_fp·A_holes·q(P_t, P_a), W_relief = Cd_rv·A_valve(p_t)·q(P_t, P_a)      eq. W1
///   (q the flow per in² of effective area [lb/min/in²]; areas in², the gap in ft² × 144).
/// FORCE: each segment's footprint carries p_t·b·w minus the trunk damping c_A·b·w·dh/dt
///   (damping proportional to the flattened area, the seed's "trunk damping against flattened
///   area" in its simplest form), with runway friction −μ p_t b w u/sqrt(u² + u_s²) at the
///   ground point; the cushion p_c·A_c at the centroid of its ground area; summed into
///   body-axis forces and moments about the c.g. (detail/periphery.hpp body_loads).
/// STEQU: the two polytropic chambers (eq. C1 of detail/chamber.hpp) with the volumes'
///   dependence on λ = p_c/p_t (CDVCHP, fm_geometry.hpp eq. D1):
///     (V_i/n)·dp_i/dt + P_i·(V̇_i,h + D_i·dλ/dt) = R·T·W_i,  dλ/dt = (ṗ_c − λ ṗ_t)/p_t   eq. S1
///   a 2×2 linear system in (ṗ_t, ṗ_c), solved by Cramer's rule; with D_t = D_c = 0 it is
///   eq. C1 for each chamber.

#include <cmath>

#include "easy/components/cushion/detail/chamber.hpp"
#include "easy/components/cushion/detail/orifice.hpp"
#include "easy/components/cushion/detail/periphery.hpp"
#include "easy/core/scalar.hpp"

namespace easy::foster_miller {

/// eq. W1, FLOW: the flows [lb/min].
template <class T>
struct flows {
  T w_jet{}, w_leak{}, w_perf{}, w_relief{};
};
/// Pressures absolute [psia], temperature [deg R]; the effective areas Cd·A [in²] of the jets,
/// the footprint holes and the valve, and of the leak gap [ft²].
template <class T>
flows<T> flow(const T& pt_abs, const T& pc_abs, const T& pa_abs, const T& temp, const T& jet_in2,
              const T& gap_ft2, const T& holes_in2, const T& valve_in2) {
  namespace dc = detail::cushion;
  const T gamma = T(1.4);
  const T q_tc = dc::flow_per_area(pt_abs, pc_abs, temp, gamma);
  const T q_ca = dc::flow_per_area(pc_abs, pa_abs, temp, gamma);
  const T q_ta = dc::flow_per_area(pt_abs, pa_abs, temp, gamma);
  return {T(jet_in2 * q_tc), T(dc::psf_per_psi * gap_ft2 * q_ca), T(holes_in2 * q_ta), T(valve_in2 * q_ta)};
}

/// FORCE, one segment: footprint b [ft], width w [ft], trunk gauge pressure [psf], local height
/// rate [ft/s], damping per ft² of footprint [lb·s/ft³], friction μ and its fade u/sqrt(u²+u_s²),
/// plan point (x, y) and the attachment depth z [ft], local height hh [ft]. Returns the
/// pressure part p_t·b·w of the vertical reaction [lb] (the "lift", as TK reports it).
template <class T>
T force(detail::cushion::body_loads<T>& loads, const detail::cushion::attitude<T>& a, const T& b, double w,
        const T& pt, const T& hdot, const T& damping, const T& mu, const T& fade, double x, double y,
        double z, const T& hh) {
  const T fa = w * b;
  if (!(value_of(fa) > 0)) return T(0);
  const T f = pt * fa - damping * fa * hdot;
  loads.add_vertical(a, f, T(x), T(y));
  if (value_of(mu) > 0)
    loads.add_along_runway(a, T(-mu * pt * fa * fade), T(x - hh * a.st), T(y + hh * a.sp * a.ct),
                           T(z + hh * a.cp * a.ct));
  return pt * fa;
}

/// FORCE, the cushion: p_c·A_c at the centroid (x, y) of its ground area.
template <class T>
void force_cushion(detail::cushion::body_loads<T>& loads, const detail::cushion::attitude<T>& a, const T& pc,
                   const T& area, const T& x, const T& y) {
  loads.add_vertical(a, T(pc * area), x, y);
}

/// eq. S1, STEQU: the chamber pressure rates [psf/s].
template <class T>
struct pressure_rates {
  T pt, pc;
};
/// n polytropic exponent; P absolute [psf]; p_t gauge [psf] (λ = p_c/p_t); volumes [ft³], their
/// rates at fixed λ [ft³/s], D = ∂V/∂λ [ft³]; net mass inflows [lb/s]; temperature [deg R].
template <class T>
pressure_rates<T> stequ(const T& n, const T& pt_abs, const T& pc_abs, const T& pt, const T& lambda, const T& vt,
                        const T& vc, const T& vt_rate, const T& vc_rate, const T& dvt, const T& dvc, const T& wt,
                        const T& wc, const T& temp, double gas_constant) {
  const T rt = gas_constant * temp * wt - pt_abs * vt_rate;
  const T rc = gas_constant * temp * wc - pc_abs * vc_rate;
  if (!(value_of(pt) > 1e-6) || (value_of(dvt) == 0 && value_of(dvc) == 0))
    return {T(n * rt / vt), T(n * rc / vc)};
  const T a11 = vt / n - pt_abs * dvt * lambda / pt, a12 = pt_abs * dvt / pt;
  const T a21 = -pc_abs * dvc * lambda / pt, a22 = vc / n + pc_abs * dvc / pt;
  const T det = a11 * a22 - a12 * a21;
  return {T((rt * a22 - a12 * rc) / det), T((a11 * rc - a21 * rt) / det)};
}

}  // namespace easy::foster_miller
