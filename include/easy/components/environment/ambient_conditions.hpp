#pragma once
/// EASY FL, ambient and ram conditions from altitude and Mach number for seven day types (seed
/// Vol. II §4.8; the seed's day 6 "MIL-STD-201A" is a misprint for MIL-STD-210A), plus a day of
/// the user's own temperature profile.
///
///   day 1  1 % hot day: MIL-HDBK-310 1 % high-temperature profile   built in (substitute for the
///          seed's MIL-STD-210B operational 1 % hot day)
///   day 2  MIL-STD-210A hot day                                     built in
///   day 3  MIL-STD-210A tropical day                                built in
///   day 4  U.S. Standard Atmosphere, 1976 (default)                 built in
///   day 5  MIL-STD-210A polar day                                   built in
///   day 6  MIL-STD-210A cold day                                    built in
///   day 7  1 % cold day: MIL-HDBK-310 1 % low-temperature profile   built in (substitute for the
///          seed's MIL-STD-210B operational 1 % cold day)
///   day 8  user profile (easy's extension, not a seed code): temperature against pressure
///          altitude, `profile_altitude` [ft] and `profile_temperature` [deg R], treated as the
///          210A days are (e.g. the MIL-STD-210B tables, for a user who holds them)
/// `day_name()` names the day actually used; the range warning names it too.
///
/// Standard day: U.S. Standard Atmosphere 1976, -5 km to 84.852 km geopotential
/// (easy/components/environment/detail/us_standard_atmosphere_1976.hpp).
/// Days 2, 3, 5, 6 and 8: a temperature profile against pressure altitude H_p, with the standard
/// pressure at H_p (SAE ARP210 defines the day types as temperature versus pressure altitude;
/// MIL-STD-210A's atmospheres are used that way, e.g. by PDAS: standard pressure, tabulated
/// temperature). The MIL-STD-210A tables run from 0 to 100,000 ft (easy/components/environment/
/// detail/mil_std_210a.hpp); the temperature is interpolated linearly, the first segment is
/// extrapolated below the table and the last value is held above it.
/// Days 1 and 7: the MIL-STD-210B (15 December 1973) 1 % upper-air tables were not available to
/// this implementation (searched: 210B itself, its background report AFCRL-TR-74-0052, SAE
/// ARP210, public code). Their successor, MIL-HDBK-310 (23 June 1997), gives consistent profiles
/// of temperature and density with the 1 % high or low temperature at a stated altitude
/// (`extreme_at_km` = 5 (default), 10, 20 or 30 km; easy/components/environment/detail/
/// mil_hdbk_310.hpp states the source). Whether they equal 210B's days is not known: they are a
/// substitute, named as such. A profile is against geometric altitude Z (0 to 80 km, every 2 km)
/// with its own density, so it has its own pressure: p_i = ρ_i·R·T_i at the table points, ln p
/// and T interpolated linearly in Z (the first segment extrapolated below 0, the last above
/// 80 km, where T is held), ρ = p/(R·T).
///
/// Altitude input `alt` [ft], by `altitude`:
///   geometric (default)     geometric height Z above sea level; H = r0·Z / (r0 + Z),
///                           r0 = 6 356 766 m, and H is taken as the pressure altitude (exact on
///                           the standard day; on other days this is the era convention that
///                           ignores the changed thickness of a warm or cold air column)
///   pressure_altitude       the input is H_p itself (= geopotential altitude on the standard day)
///   geometric_hydrostatic   geometric Z with the hydrostatic equation of the day: the true
///                           geopotential H = r0·Z / (r0 + Z) of a pressure level is
///                           H(H_p) = ∫₀^H_p T_day / T_std dH_p' (d ln P = −g0 dH / (R T));
///                           tabulated at construction every 50 ft of H_p (Simpson's rule) and
///                           inverted by interpolation and one Newton step. Assumes the standard
///                           sea-level pressure at Z = 0 (H_p = 0)
/// Days 1 and 7 are tabulated against Z with their own pressures: both geometric kinds read the
/// table at Z itself; a pressure altitude H_p is the height Z where the day's pressure equals the
/// standard pressure at H_p (ln p inverted in the table).
///
/// Ram conditions, 100 % recovery (isentropic stagnation), γ = `gamma`:
///   TRAM = TAMB·(1 + (γ − 1)/2·M²),   PRAM = PAMB·(1 + (γ − 1)/2·M²)^(γ/(γ − 1))
/// (the isentropic total pressure at any Mach number; behind a normal shock, M > 1, a pitot
/// probe would read less). Also: density ρ = P / (R·T) and speed of sound a = sqrt(γ·R·T), with
/// R = R*/M0 = 287.0531 J/(kg·K) = 1716.56 ft·lbf/(slug·deg R).
///
/// Warnings ("altitude_range"): a pressure altitude outside the day's table range (standard day:
/// -5 km to 84.852 km geopotential; other days: 2000 ft below the first table point to the last;
/// days 1 and 7: a geometric height outside -2000 ft to 80 km).
///
/// ports   in: alt [ft], mach [-] (default 0)
///         out: pamb [psia], tamb [deg R], pram [psia], tram [deg R], rho [slug/ft^3],
///              asound [ft/s]
/// params  day [code 1-8], altitude [code 0-2], gamma [-] (> 1), extreme_at_km [km: 5, 10, 20,
///         30] (days 1 and 7), profile_altitude [ft] and profile_temperature [deg R] (day 8 only)

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "easy/components/environment/detail/mil_hdbk_310.hpp"
#include "easy/components/environment/detail/mil_std_210a.hpp"
#include "easy/components/environment/detail/us_standard_atmosphere_1976.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

/// FL day types, numbered as in the seed.
enum class day_type : int {
  mil_hdbk_310_hot = 1,  ///< substitute for the seed's MIL-STD-210B 1 % hot day
  mil_std_210a_hot = 2,
  mil_std_210a_tropical = 3,
  standard = 4,
  mil_std_210a_polar = 5,
  mil_std_210a_cold = 6,
  mil_hdbk_310_cold = 7,  ///< substitute for the seed's MIL-STD-210B 1 % cold day
  user_profile = 8,       ///< the user's temperature against pressure altitude (not a seed code)
};

/// What the FL altitude input means.
enum class altitude_kind : int {
  geometric = 0,              ///< geometric height, converted to geopotential (era convention)
  pressure_altitude = 1,      ///< pressure altitude (standard-day geopotential altitude)
  geometric_hydrostatic = 2,  ///< geometric height, hydrostatic on the day's profile
};

namespace detail::fl {
inline constexpr double m_per_ft = 0.3048;
inline constexpr double pa_per_psi = 6894.757293168361;  // 0.45359237·9.80665 / 0.0254²
inline constexpr double r_per_k = 1.8;
inline constexpr double r_air_ft = us1976::r_air / (m_per_ft * m_per_ft) / r_per_k;  // ft²/(s²·R)
inline constexpr double below_table_ft = 2000.0;
inline constexpr double grid_step_ft = 50.0;
inline constexpr double grid_top_ft = 160000.0;
}  // namespace detail::fl

template <class T = double>
class ambient_conditions {
 public:
  static constexpr component_info info{"ambient_conditions", "FL", "easy"};

  static constexpr input<"alt", "ft"> alt{};
  static constexpr input<"mach", "-", defaults_to(0.0)> mach{};
  static constexpr output<"pamb", "psia", feedthrough<"alt">> pamb{};
  static constexpr output<"tamb", "deg R", feedthrough<"alt">> tamb{};
  static constexpr output<"pram", "psia"> pram{};
  static constexpr output<"tram", "deg R"> tram{};
  static constexpr output<"rho", "slug/ft^3", feedthrough<"alt">> rho{};
  static constexpr output<"asound", "ft/s", feedthrough<"alt">> asound{};
  static constexpr port_list ports{alt, mach, pamb, tamb, pram, tram, rho, asound};

  struct params {
    day_type day = day_type::standard;                 ///< DAY, 1-7 (seed numbering), 8 user
    altitude_kind altitude = altitude_kind::geometric;  ///< meaning of the altitude input
    T gamma = 1.4;                                      ///< ratio of specific heats [-], > 1
    int extreme_at_km = 5;  ///< days 1, 7: altitude of the 1 % extreme [km], 5, 10, 20 or 30
    std::vector<double> profile_altitude{};     ///< day 8: pressure altitude [ft], increasing
    std::vector<double> profile_temperature{};  ///< day 8: temperature [deg R], > 0
  };
  static constexpr parameter_table<6> parameter_info{{{"day", "code"},
                                                      {"altitude", "code"},
                                                      {"gamma", "-"},
                                                      {"extreme_at_km", "km"},
                                                      {"profile_altitude", "table"},
                                                      {"profile_temperature", "table"}}};

  explicit ambient_conditions(const params& p = {}) : p_(p) {
    namespace m310 = detail::mil_hdbk_310;
    const int d = static_cast<int>(p.day);
    require(info, d >= 1 && d <= 8, "day", d,
            "the day type must be 1 to 8 (1 1 % hot (MIL-HDBK-310), 2 210A hot, 3 tropical, "
            "4 standard, 5 polar, 6 cold, 7 1 % cold (MIL-HDBK-310), 8 user profile)");
    const int k = static_cast<int>(p.altitude);
    require(info, k >= 0 && k <= 2, "altitude", k,
            "the altitude kind must be 0 (geometric), 1 (pressure altitude) or 2 (geometric, "
            "hydrostatic)");
    require_finite(info, "gamma", p.gamma);
    require(info, value_of(p.gamma) > 1, "gamma", p.gamma,
            "the ratio of specific heats must be greater than 1");
    const auto* e = std::find(m310::extreme_km.begin(), m310::extreme_km.end(), p.extreme_at_km);
    require(info, e != m310::extreme_km.end(), "extreme_at_km", p.extreme_at_km,
            "the altitude of the 1 % extreme must be 5, 10, 20 or 30 km (the MIL-HDBK-310 "
            "profiles built in for days 1 and 7)");
    if (p.day == day_type::mil_hdbk_310_hot || p.day == day_type::mil_hdbk_310_cold) {
      const auto i = static_cast<std::size_t>(e - m310::extreme_km.begin());
      profile_310_ = p.day == day_type::mil_hdbk_310_hot ? &m310::hot[i] : &m310::cold[i];
      for (std::size_t j = 0; j < m310::n_points; ++j)
        ln_p_310_[j] = std::log(profile_310_->rho_kg_m3[j] * detail::us1976::r_air *
                                profile_310_->t_k[j]);
    }
    if (p.day == day_type::user_profile) {
      require(info, p.profile_altitude.size() >= 2, "profile_altitude", p.profile_altitude.size(),
              "day 8 (user profile) needs a temperature profile: give at least two pressure "
              "altitudes [ft] with profile_temperature [deg R]");
      require(info, p.profile_temperature.size() == p.profile_altitude.size(),
              "profile_temperature", p.profile_temperature.size(),
              "profile_temperature must have one temperature per profile_altitude point");
      for (std::size_t i = 0; i < p.profile_altitude.size(); ++i) {
        require(info, std::isfinite(p.profile_altitude[i]), "profile_altitude",
                p.profile_altitude[i], "every profile altitude must be a finite number");
        require(info, i == 0 || p.profile_altitude[i] > p.profile_altitude[i - 1],
                "profile_altitude", p.profile_altitude[i],
                "the profile altitudes must be strictly increasing");
        require(info, std::isfinite(p.profile_temperature[i]) && p.profile_temperature[i] > 0,
                "profile_temperature", p.profile_temperature[i],
                "every profile temperature must be a positive number of deg R");
      }
      for (double h : p.profile_altitude) h_kft_.push_back(h / 1000.0);
      t_r_ = p.profile_temperature;
    } else {
      require(info, p.profile_altitude.empty() && p.profile_temperature.empty(),
              "profile_altitude", p.profile_altitude.size(),
              "a temperature profile is used only by day 8 (user profile; e.g. the MIL-STD-210B "
              "tables); days 1 and 7 are MIL-HDBK-310's built-in 1 % profiles; leave it empty");
      const auto* table = builtin_table(p.day);
      if (table != nullptr) {
        h_kft_.assign(detail::mil_std_210a::altitude_kft.begin(),
                      detail::mil_std_210a::altitude_kft.end());
        t_r_.assign(table->begin(), table->end());
      }
    }
    if (p.altitude == altitude_kind::geometric_hydrostatic && !t_r_.empty()) build_hydrostatic();
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  /// The day in use, by the name of its source (days 1 and 7 say what they stand in for).
  [[nodiscard]] std::string day_name() const {
    switch (p_.day) {
      case day_type::mil_hdbk_310_hot:
      case day_type::mil_hdbk_310_cold:
        return std::string("1 % ") + (p_.day == day_type::mil_hdbk_310_hot ? "hot" : "cold") +
               " day: MIL-HDBK-310 (1997) profile with the 1 % " +
               (p_.day == day_type::mil_hdbk_310_hot ? "high" : "low") + " temperature at " +
               std::to_string(p_.extreme_at_km) +
               " km (substitute for the MIL-STD-210B 1 % day, whose tables are not built in)";
      case day_type::mil_std_210a_hot: return "MIL-STD-210A hot day";
      case day_type::mil_std_210a_tropical: return "MIL-STD-210A tropical day";
      case day_type::mil_std_210a_polar: return "MIL-STD-210A polar day";
      case day_type::mil_std_210a_cold: return "MIL-STD-210A cold day";
      case day_type::user_profile: return "user temperature profile (day 8)";
      default: return "U.S. Standard Atmosphere, 1976";
    }
  }

  /// Days 1 and 7: geometric height [ft] for the altitude input [ft], by the altitude kind (a
  /// pressure altitude goes to the height where the day's pressure is the standard one).
  template <class A>
  [[nodiscard]] A profile_310_height_ft(const A& alt_ft) const {
    namespace fl = detail::fl;
    namespace m310 = detail::mil_hdbk_310;
    using std::log;
    if (p_.altitude != altitude_kind::pressure_altitude) return alt_ft;
    const A ln_p = log(detail::us1976::at(A(alt_ft * fl::m_per_ft)).pressure);
    const double v = value_of(ln_p);
    std::size_t i = 0;  // ln p falls with height: the segment with ln_p[i] >= v > ln_p[i + 1]
    while (i + 2 < m310::n_points && v < ln_p_310_[i + 1]) ++i;
    const A x = double(i) + (ln_p - ln_p_310_[i]) / (ln_p_310_[i + 1] - ln_p_310_[i]);
    return x * (1000.0 * m310::dz_km / fl::m_per_ft);
  }

  /// Pressure altitude [ft] for the altitude input [ft], by the altitude kind (all days but 1 and
  /// 7, whose tables are against geometric height: see profile_310_height_ft).
  template <class A>
  [[nodiscard]] A pressure_altitude_ft(const A& alt_ft) const {
    namespace fl = detail::fl;
    if (p_.altitude == altitude_kind::pressure_altitude) return alt_ft;
    const A h_ft = detail::us1976::geopotential_of_geometric(A(alt_ft * fl::m_per_ft)) / fl::m_per_ft;
    if (p_.altitude == altitude_kind::geometric || hg_ft_.empty()) return h_ft;
    // Invert the tabulated true geopotential H(H_p): linear interpolation in the grid, then one
    // Newton step on H(H_p) − H = 0 with H(H_p) from the grid point below and Simpson's rule,
    // dH/dH_p = T_day/T_std. The step leaves an error of order (interpolation error)², and gives
    // the derivative dH_p/dH = T_std/T_day at the point (what an AD scalar sees).
    const double v = value_of(h_ft);
    const auto it = std::upper_bound(hg_ft_.begin(), hg_ft_.end(), v);
    std::size_t i = static_cast<std::size_t>(it - hg_ft_.begin());
    i = std::clamp<std::size_t>(i, 1, hg_ft_.size() - 1) - 1;
    const double a = grid_bottom_ft() + fl::grid_step_ft * static_cast<double>(i);
    const A hp0 = a + (h_ft - hg_ft_[i]) * (fl::grid_step_ft / (hg_ft_[i + 1] - hg_ft_[i]));
    const A h_at_hp0 =
        hg_ft_[i] + (hp0 - a) / 6.0 *
                        (thickness_ratio(A(a)) + 4.0 * thickness_ratio(A(0.5 * (a + hp0))) +
                         thickness_ratio(hp0));
    return hp0 + (h_ft - h_at_hp0) / thickness_ratio(hp0);
  }

  /// T_day / T_std at pressure altitude h [ft]: dH/dH_p, the thickening of the air column.
  template <class A>
  [[nodiscard]] A thickness_ratio(const A& hp_ft) const {
    namespace fl = detail::fl;
    return profile_temperature_r(hp_ft) /
           (detail::us1976::temperature(A(hp_ft * fl::m_per_ft)) * fl::r_per_k);
  }

  /// Day temperature [deg R] at pressure altitude h [ft] (non-standard days).
  template <class A>
  [[nodiscard]] A profile_temperature_r(const A& h_ft) const {
    const A x = h_ft / 1000.0;
    const double v = value_of(x);
    const std::size_t n = h_kft_.size();
    if (v >= h_kft_[n - 1]) return A(t_r_[n - 1]);
    std::size_t i = 0;
    while (i + 2 < n && v >= h_kft_[i + 1]) ++i;
    return t_r_[i] + (x - h_kft_[i]) * ((t_r_[i + 1] - t_r_[i]) / (h_kft_[i + 1] - h_kft_[i]));
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    namespace fl = detail::fl;
    namespace us = detail::us1976;
    using std::exp;
    using std::log;
    using std::sqrt;
    T p_psia, t_r;
    if (profile_310_ != nullptr) {
      const T z_ft = profile_310_height_ft(T(c[alt]));
      const T z_m = z_ft * fl::m_per_ft;
      p_psia = exp(profile_310_value(ln_p_310_, z_m, false)) / fl::pa_per_psi;
      t_r = profile_310_value(profile_310_->t_k, z_m, true) * fl::r_per_k;
      check_range(c, value_of(z_ft), "geometric height ");
    } else {
      const T hp_ft = pressure_altitude_ft(T(c[alt]));
      const auto std_day = us::at(T(hp_ft * fl::m_per_ft));
      p_psia = std_day.pressure / fl::pa_per_psi;
      t_r = t_r_.empty() ? T(std_day.temperature * fl::r_per_k) : profile_temperature_r(hp_ft);
      check_range(c, value_of(hp_ft), "pressure altitude ");
    }
    const T& g = p_.gamma;
    const T m = c[mach];
    const T f = 1.0 + 0.5 * (g - 1.0) * m * m;
    c[pamb] = p_psia;
    c[tamb] = t_r;
    c[tram] = t_r * f;
    c[pram] = p_psia * exp(g / (g - 1.0) * log(f));  // f^(γ/(γ−1)), T exponent
    c[rho] = p_psia * 144.0 / (fl::r_air_ft * t_r);
    c[asound] = sqrt(g * fl::r_air_ft * t_r);
  }

 private:
  static const std::array<double, detail::mil_std_210a::n_points>* builtin_table(day_type d) {
    namespace m = detail::mil_std_210a;
    switch (d) {
      case day_type::mil_std_210a_hot: return &m::hot_r;
      case day_type::mil_std_210a_tropical: return &m::tropical_r;
      case day_type::mil_std_210a_polar: return &m::polar_r;
      case day_type::mil_std_210a_cold: return &m::cold_r;
      default: return nullptr;
    }
  }

  [[nodiscard]] double grid_bottom_ft() const { return grid_bottom_ft_; }

  // A MIL-HDBK-310 column at geometric height z [m]: linear in z between the 2 km points, the
  // end segments extrapolated (`hold_top`: the last value held above 80 km instead).
  template <class A>
  [[nodiscard]] static A profile_310_value(
      const std::array<double, detail::mil_hdbk_310::n_points>& col, const A& z_m, bool hold_top) {
    namespace m310 = detail::mil_hdbk_310;
    const A x = z_m / (1000.0 * m310::dz_km);
    const double v = value_of(x);
    constexpr std::size_t last = m310::n_points - 1;
    if (hold_top && v >= double(last)) return A(col[last]);
    const auto i = static_cast<std::size_t>(std::clamp(std::floor(v), 0.0, double(last - 1)));
    return col[i] + (x - double(i)) * (col[i + 1] - col[i]);
  }

  // H(H_p) = ∫ T_day/T_std dH_p from H_p = 0, every 50 ft (Simpson's rule on each step).
  void build_hydrostatic() {
    namespace fl = detail::fl;
    // A multiple of the step at or below both sea level and 2000 ft under the profile, so that
    // H_p = 0 is a grid point.
    grid_bottom_ft_ = std::min(
        0.0, fl::grid_step_ft *
                 std::floor((1000.0 * h_kft_.front() - fl::below_table_ft) / fl::grid_step_ft));
    const double lo = grid_bottom_ft_;
    const auto n = static_cast<std::size_t>(std::ceil((fl::grid_top_ft - lo) / fl::grid_step_ft)) + 1;
    auto ratio = [&](double hp_ft) { return thickness_ratio(hp_ft); };
    hg_ft_.assign(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) {
      const double a = lo + fl::grid_step_ft * static_cast<double>(i - 1);
      const double b = a + fl::grid_step_ft;
      hg_ft_[i] = hg_ft_[i - 1] +
                  fl::grid_step_ft / 6.0 * (ratio(a) + 4.0 * ratio(0.5 * (a + b)) + ratio(b));
    }
    // H = 0 at H_p = 0 (standard sea-level pressure at sea level).
    const double at_zero = hg_ft_[static_cast<std::size_t>(std::lround(-lo / fl::grid_step_ft))];
    for (double& h : hg_ft_) h -= at_zero;
  }

  template <class Ctx>
  void check_range(Ctx& c, double h_ft, const char* what) const {
    namespace fl = detail::fl;
    double lo, hi;
    if (profile_310_ != nullptr) {
      lo = -fl::below_table_ft;
      hi = 1000.0 * detail::mil_hdbk_310::dz_km * double(detail::mil_hdbk_310::n_points - 1) /
           fl::m_per_ft;
    } else if (t_r_.empty()) {
      lo = detail::us1976::h_min / fl::m_per_ft;
      hi = detail::us1976::h_max / fl::m_per_ft;
    } else {
      lo = 1000.0 * h_kft_.front() - fl::below_table_ft;
      hi = 1000.0 * h_kft_.back();
    }
    if (h_ft < lo || h_ft > hi) {
      c.warn("altitude_range", [&] {
        return std::string(what) + detail::format_number(h_ft) + " ft is outside the range " +
               detail::format_number(lo) + " to " + detail::format_number(hi) + " ft of the " +
               day_name() + "; the profile is extrapolated";
      });
    }
  }

  params p_;
  std::vector<double> h_kft_;  // non-standard days: profile altitudes [kft]
  std::vector<double> t_r_;    // non-standard days: profile temperatures [deg R]
  std::vector<double> hg_ft_;  // hydrostatic option: true geopotential on the H_p grid [ft]
  double grid_bottom_ft_ = 0;  // hydrostatic option: H_p of the first grid point [ft]
  const detail::mil_hdbk_310::profile* profile_310_ = nullptr;  // days 1, 7: the profile
  std::array<double, detail::mil_hdbk_310::n_points> ln_p_310_{};  // days 1, 7: ln(p [Pa])
};

}  // namespace easy
