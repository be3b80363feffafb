#pragma once
/// EASY FT, the Jindivik ACLS tip/hub-driven axial turbofan (seed Vol. II §4.2.4; the seed
/// prints its Fortran, VERSION 2, 16 Sept 1977, M. Wahi, as Table 42). Drive (bleed) air at
/// P1, T1 drives a turbine on the fan; the fan draws ambient air (P2, T2) and delivers the
/// mixed flow W3 at T3 to the cushion/trunk at P3. P1 is a state (the turbine inlet volume).
///
///   PRAT  = max(1, P1/P3)
///   WCOR  = WC(PRAT)                                  corrected turbine flow [lb/s]
///   WICAL = 60·WCOR·1.55·P1/sqrt(T1)                  turbine flow [lb/min]
///   dP1/dt = A·T1·(W1 − WICAL) / (8640·FC·VOL)        [psia/s]
///   PSF   = (P3 − P2)·144                             cushion/trunk gauge pressure [psfg]
///   W3    = max(WICAL, 60·TOT(PSF, P1))               total flow to the trunk [lb/min]
///   W2    = W3 − WICAL                                entrained fan (ambient) air [lb/min]
///   T3    = max(400, (0.81·T1·WICAL + W2·T2) / W3)    fan exit temperature [deg R]
///
/// Reconstruction of the OCR-damaged listing, line by line:
///  - "WCOR = TBLU1(PRAT, WC(IX), WC(IX+4), 1., -NO)" with "IX = WC(2)": a linear (degree 1.)
///    lookup in the packed table WC (count in WC(2), breakpoints then values); "-NO" is the
///    negated count "-N". Here WC is an easy::table1d (its own range policy and warning).
///  - "WICAL = 60 * WCOR * 1.55 * P1 / SORT(T1)": SORT is SQRT. 1.55 = sqrt(518.67)/14.696
///    (= 1.5497) turns the corrected flow W·sqrt(theta)/delta [lb/s] into W [lb/s] with
///    delta = P1/14.696 and theta = T1/518.67; 60 converts to lb/min. Kept as printed (1.55).
///  - "P1DOT = A*T1*(W1-WICAL)/(8840.*FC*VOL)": the capacitance law of a volume,
///    dP/dt = R·T·(W_in − W_out)/(60·144·V); "8840." is an OCR misreading of 8640. = 60·144,
///    and A is the gas-constant factor (A = R = 53.35 ft·lbf/(lb·R) for the isothermal law of
///    DU; the parameter `gas_factor` lets a user take gamma·R for adiabatic filling). With
///    8840 the fan's drive pressure would respond 2.3 % slower than its volume implies. FC >= 1
///    slows P1 down further, as the seed's FC does ("frequency control"). "IF (IP1.NE.0)" is
///    the Integrator Control, handled by easy's freeze().
///  - P3 is documented as "PSIG" in the call list, but PRAT = P1/P3 is the drive-to-trunk
///    pressure ratio of the WC table and PSF = (P3 − P2)·144 is the trunk gauge pressure, both
///    of which need P3 absolute: P3 is psia (erratum in the call list).
///  - "N1 = TOT(3)+4, N2 = TOT(2)+TOT(3)+4, N3 = TOT(2), N4 = TOT(3)" are the offsets of the
///    packed 2-D table TOT (counts in TOT(2), TOT(3); the P1 breakpoints from TOT(4), the PSF
///    breakpoints from TOT(N1), the values from TOT(N2)); "TBLU2(PSF, P1, ..., 1., 1., ...)" is
///    a bilinear lookup. Here TOT is an easy::table2d of total flow [lb/s], x = PSF [psfg],
///    y = P1 [psia].
///  - "N5 = 60*TBLU2(...)", "N3 = AMAX1(WICAL, N3)", "N2 = N3 - WICAL": flows held in
///    N-variables would be INTEGER in Fortran (implicit typing), truncating lb/min; the OCR
///    mixed up W and N. Read as W3 = 60·TBLU2(...) (the total flow, the port-3 output),
///    W3 = AMAX1(WICAL, W3) (the fan delivers at least its drive air), W2 = W3 − WICAL (the
///    entrained ambient air, port 2).
///  - "T3 = .81*T1 + N2*T2/N3": read literally it is hotter than both streams (e.g. 0.81·900 +
///    0.8·520 = 1145 R), so it is the flow-weighted mixing of the turbine exhaust at 0.81·T1
///    with the fan air at T2: T3 = (0.81·T1·WICAL + W2·T2)/W3, the parentheses and "*WICAL"
///    lost. 0.81 is the turbine's exit-to-inlet temperature ratio (parameter, default 0.81).
///    Energy note: an adiabatic turbofan would give (T1·WICAL + W2·T2)/W3 since the turbine
///    work heats the fan air; the seed's 0.81 is kept as its empirical choice.
///  - "T3 = AMAX1(400., T3)": kept.
///
/// ports   in:  w1 [lb/min] drive air inflow, t1 [deg R] drive air temperature, t2 [deg R]
///              ambient temperature, p2 [psia] ambient pressure, p3 [psia] fan exit pressure
///         out: w3 [lb/min] total flow to the trunk, t3 [deg R], wt [lb/min] turbine (drive)
///              flow WICAL, w2 [lb/min] entrained ambient flow
///         state: p1 [psia] drive air pressure
/// params  wc (table1d: P1/P3 -> corrected turbine flow, lb/s), tot (table2d: trunk gauge
///         pressure [psfg] x drive pressure [psia] -> total flow, lb/s), volume [ft³] (> 0),
///         fc [1] (>= 1), gas_factor A [ft·lbf/(lb·R)] (> 0), turbine_temperature_ratio [1]
///         (> 0), t3_min [deg R]

#include <cmath>
#include <utility>

#include "easy/components/properties/humid_air.hpp"
#include "easy/components/tables/grid_table.hpp"
#include "easy/components/tables/table_range.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class turbofan {
 public:
  static constexpr component_info info{"turbofan", "FT", "easy"};

  static constexpr input<"w1", "lb/min"> w1{};
  static constexpr input<"t1", "degR"> t1{};
  static constexpr input<"t2", "degR"> t2{};
  static constexpr input<"p2", "psia"> p2{};
  static constexpr input<"p3", "psia"> p3{};
  static constexpr output<"wt", "lb/min", feedthrough<"t1", "p3">> wt{};
  static constexpr output<"w3", "lb/min", feedthrough<"t1", "p2", "p3">> w3{};
  static constexpr output<"w2", "lb/min", feedthrough<"t1", "p2", "p3">> w2{};
  static constexpr output<"t3", "degR", feedthrough<"t1", "t2", "p2", "p3">> t3{};
  static constexpr state<"p1", "psia"> p1{};
  static constexpr port_list ports{w1, t1, t2, p2, p3, wt, w3, w2, t3, p1};

  struct params {
    table1d wc{{1.0, 4.0}, {0.0, 0.3}};                ///< WC: P1/P3 -> corrected flow [lb/s]
    table2d tot{{0.0, 200.0}, {14.7, 60.0}, {0.0, 2.0, 0.0, 1.0}};  ///< TOT: psfg x psia -> lb/s
    T volume = 0.1;                                   ///< VOL [ft³]
    T fc = 1;                                         ///< FC, frequency control (>= 1)
    T gas_factor = T(gas_constant_dry_air);           ///< A [ft·lbf/(lb·R)]
    T turbine_temperature_ratio = 0.81;               ///< turbine exit/inlet temperature
    T t3_min = 400;                                   ///< lower limit of T3 [deg R]
  };
  static constexpr parameter_table<7> parameter_info{
      {{"wc", "table"}, {"tot", "table"}, {"volume", "ft^3"}, {"fc", "1"},
       {"gas_factor", "ft*lbf/(lb*R)"}, {"turbine_temperature_ratio", "1"}, {"t3_min", "degR"}}};

  explicit turbofan(const params& p = {}) : p_(p) {
    require_finite(info, "volume", p.volume);
    require(info, p.volume > 0, "volume", p.volume, "the turbine inlet volume VOL must be positive");
    require_finite(info, "fc", p.fc);
    require(info, p.fc >= 1, "fc", p.fc, "the frequency control FC must be at least 1");
    require_finite(info, "gas_factor", p.gas_factor);
    require(info, p.gas_factor > 0, "gas_factor", p.gas_factor, "the gas-constant factor A must be positive");
    require_finite(info, "turbine_temperature_ratio", p.turbine_temperature_ratio);
    require(info, p.turbine_temperature_ratio > 0, "turbine_temperature_ratio",
            p.turbine_temperature_ratio, "the turbine temperature ratio must be positive");
    require_finite(info, "t3_min", p.t3_min);
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  /// WICAL, the turbine flow [lb/min] at drive pressure p1v.
  template <class Ctx>
  T turbine_flow(const Ctx& c, const T& p1v) const {
    using std::sqrt;
    const T prat = easy::max(T(1), T(p1v / c[p3]));
    const T wcor = p_.wc(prat, warn_on_range(c, "wc_range", "FT turbine-flow table WC"));
    return T(60.0 * wcor * 1.55 * p1v / sqrt(T(c[t1])));
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const T wical = turbine_flow(c, T(c[p1]));
    c[wt] = wical;
    const T psf = (c[p3] - c[p2]) * 144.0;
    const T tot = p_.tot(psf, T(c[p1]), warn_on_range(c, "tot_range", "FT total-flow table TOT"));
    const T w3v = easy::max(wical, T(60.0 * tot));
    const T w2v = w3v - wical;
    c[w3] = w3v;
    c[w2] = w2v;
    // With no flow at all the exit holds ambient air.
    const T mix = value_of(w3v) > 1e-12
                      ? T((p_.turbine_temperature_ratio * c[t1] * wical + w2v * c[t2]) / w3v)
                      : T(c[t2]);
    c[t3] = easy::max(p_.t3_min, mix);
  }
  template <class Ctx>
  void derivatives(Ctx& c) const {
    c.derivative(p1) = p_.gas_factor * c[t1] * (c[w1] - c[wt]) / (8640.0 * p_.fc * p_.volume);
  }

 private:
  params p_;
};

}  // namespace easy
