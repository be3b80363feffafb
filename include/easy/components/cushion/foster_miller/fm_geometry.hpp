#pragma once
/// EASY HYCURV, TRUNK, SEGMNT, SHAPE1, SHAPE2 and CDVCHP, the Foster-Miller trunk geometry
/// (seed Vol. II §3.8.9, §3.8.19, §3.8.14, §3.8.15, §3.8.16, §3.8.1). The seed: side segments
/// are "a simple two-dimensional membrane", end segments "a frozen model", the side membrane
/// height is "a polynomial function of pressure ratio". The FMA reports (NASA CR-2550,
/// CR-2917) are not available; this is our derivation (docs/cushion.md, "Foster-Miller trunk"):
///
/// TRUNK: every segment's cross-section is a circle of radius R whose centre lies at depth c
/// below the attachment plane (−R < c < R), the part below the plane being the trunk; the
/// ground at local height h (below the plane) cuts the segment of penetration δ = c + R − h:
///   A_0(c) = πR² − R² acos(c/R) + c·sqrt(R² − c²)      chord at the plane a = 2 sqrt(R² − c²)
///   b = 2 sqrt(2Rδ − δ²),  A = A_0 − (R² acos(1 − δ/R) − (R − δ) sqrt(2Rδ − δ²))   eq. T1
///   ∂A/∂h = b,   ∂A/∂c = a − b,   inboard part A/2, cushion edge b/2 (symmetric section)
/// End segments (fore and aft) are frozen: c fixed (the circle of detail/section_point.hpp,
/// which eq. T1 reproduces exactly). Side segments follow HYCURV: their free height
///   H(λ) = Σ h_k λ^k  (λ = p_c/p_t clamped to [0, 1]),   c = H(λ) − R              eq. H1
/// i.e. the side membrane's lower arc keeps its radius and moves down as the pressure ratio
/// changes (a user fit of the measured or Digges-computed H(λ), e.g. trunk_element_tables'
/// free height, replaces the membrane solution of TK).
///
/// SEGMNT: a racetrack planform (two straight sides and semicircular ends, the shape of the
/// FMA prototype cushions and of the XC-8A trunk) split into side and end segments
/// (racetrack_periphery, detail/periphery.hpp): side type 0, end type 1.
/// SHAPE2 (the TK volume bookkeeping, trunk_inelastic.hpp):
///   V_t = V_t0 + Σ w_j A_j,   V_c = V_c0 + A_ref·h_cc − Σ w_j A_j/2,
///   A_c = the reference polygon offset inboard by b_j/2 (eq. P1 of detail/periphery.hpp)
/// with the rates ∂V/∂h_j·dh_j/dt; SHAPE1 is SHAPE2 level and clear of the ground.
/// CDVCHP: the volume change with the pressure ratio at fixed pose, through the side heights:
///   ∂V_t/∂λ = Σ_side w_j (a_j − b_j) H'(λ),   ∂V_c/∂λ = −½ Σ_side w_j (a_j − b_j) H'(λ)  eq. D1
/// (the seed's DVCHP is the cushion one); the component's STEQU carries both into the pressure
/// equations (TK drops this term: its sections are tabulated, FM's side height is explicit).

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "easy/components/cushion/detail/periphery.hpp"
#include "easy/components/cushion/foster_miller/fm_fan.hpp"
#include "easy/components/cushion/foster_miller/fm_ground.hpp"
#include "easy/components/environment/terrain.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/scalar.hpp"

namespace easy::foster_miller {

/// eq. H1, HYCURV: the side trunk's free height H [ft] below the attachment plane and dH/dλ.
template <class T>
struct side_height {
  T height, slope;
};
template <class C, class T>
side_height<T> hycurv(const C& c, const T& lambda) {
  const T l = clamp(lambda, T(0), T(1));
  const bool inside = value_of(lambda) > 0 && value_of(lambda) < 1;
  return {polynomial(c, l), inside ? polynomial_slope(c, l) : T(0)};
}

/// eq. T1, TRUNK: one segment's cross-section at local height h [ft] (attachment plane over
/// the ground), circle radius r [ft], centre depth c [ft].
template <class T>
struct section {
  T area{};          ///< A [ft²]
  T footprint{};     ///< b [ft]
  T chord{};         ///< a, the chord at the attachment plane [ft]
  T free_height{};   ///< c + R [ft]
  T daylight_gap{};  ///< max(h − c − R, 0) [ft]
};
template <class T>
section<T> trunk_section(double r, const T& c, const T& h) {
  using std::acos;
  using std::sqrt;
  section<T> s;
  s.chord = 2 * sqrt(T(r * r - c * c));
  s.area = pi * r * r - r * r * acos(T(c / r)) + c * s.chord / 2;
  s.free_height = c + r;
  const T delta = s.free_height - h;
  if (value_of(delta) <= 0) {
    s.daylight_gap = -delta;
    return s;
  }
  const T root = sqrt(T(2 * r * delta - delta * delta));
  s.footprint = 2 * root;
  s.area -= r * r * acos(T(1 - delta / r)) - (r - delta) * root;
  return s;
}

/// The section model's data: side and end circles, HYCURV, and the fixed volumes.
struct trunk_shape {
  /// HYCURV h_0..h_5: H(λ) = Σ h_k λ^k [ft] (a fixed array: no allocation in the defaults)
  std::array<double, 6> side_height{1.1, 0, 0, 0, 0, 0};
  double side_radius = 0.8;              ///< R of the side segments [ft]
  double end_radius = 0.8;               ///< R of the end segments [ft]
  double end_center_depth = 0.3;         ///< c of the frozen end segments [ft]
};

/// SEGMNT input: the racetrack planform.
struct planform {
  double x0 = 0;           ///< plan centre, body x [ft]
  double side_length = 6;  ///< straight length of each side [ft] (> 0)
  double half_width = 3;   ///< r, radius of the ends = half the cushion width [ft] (> 0)
  double attach_z = 1.0;   ///< depth of the attachment plane below the c.g. [ft]
  int side_segments = 3;   ///< segments per side (>= 1)
  int end_segments = 4;    ///< chords per semicircular end (>= 2)
};

/// SEGMNT: the segments around the periphery, nose, right side, tail, left side (type 0 side,
/// type 1 end).
inline std::vector<trunk_element> segmnt(const planform& p) {
  return racetrack_periphery(p.x0, p.side_length, p.half_width, p.attach_z, p.side_segments, p.end_segments, 0, 1);
}

inline void check_planform(const component_info& who, const planform& p) {
  for (const auto& [nm, v] : {std::pair{"planform.x0", p.x0}, std::pair{"planform.attach_z", p.attach_z}})
    require(who, std::isfinite(v), nm, v, "must be a finite number");
  require(who, std::isfinite(p.side_length) && p.side_length > 0, "planform.side_length", p.side_length,
          "the straight side length must be a positive number of feet");
  require(who, std::isfinite(p.half_width) && p.half_width > 0, "planform.half_width", p.half_width,
          "the cushion half-width must be positive");
  require(who, p.side_segments >= 1 && p.side_segments <= 200, "planform.side_segments", p.side_segments,
          "each side needs 1 to 200 segments");
  require(who, p.end_segments >= 2 && p.end_segments <= 200, "planform.end_segments", p.end_segments,
          "each end needs 2 to 200 segments");
}

inline void check_trunk_shape(const component_info& who, const trunk_shape& s) {
  for (std::size_t k = 0; k < s.side_height.size(); ++k)
    require(who, std::isfinite(s.side_height[k]), "shape.side_height[" + std::to_string(k) + "]",
            s.side_height[k], "the HYCURV coefficients must be finite");
  require(who, std::isfinite(s.side_radius) && s.side_radius > 0, "shape.side_radius", s.side_radius,
          "the side circle's radius must be positive");
  require(who, std::isfinite(s.end_radius) && s.end_radius > 0, "shape.end_radius", s.end_radius,
          "the end circle's radius must be positive");
  require(who, std::isfinite(s.end_center_depth) && std::fabs(s.end_center_depth) < s.end_radius,
          "shape.end_center_depth", s.end_center_depth,
          "the end circle must cross the attachment plane: |c| < R");
  // H(λ) − R must stay inside (−R, R) over λ in [0, 1].
  for (int k = 0; k <= 20; ++k) {
    const double hk = polynomial(s.side_height, k / 20.0);
    require(who, hk > 0 && hk < 2 * s.side_radius, "shape.side_height", hk,
            "HYCURV must give a side free height in (0, 2 R) for every pressure ratio in [0, 1] "
            "(this is H at lambda = " + std::to_string(k / 20.0) + ")");
  }
}

/// The volume, area and rate totals of one SHAPE2 evaluation.
template <class T>
struct shape_totals {
  T vt{}, vc{};                    ///< trunk and cushion volumes [ft³]
  T vt_rate{}, vc_rate{};          ///< their rates at fixed λ [ft³/s]
  T dvt_dlambda{}, dvc_dlambda{};  ///< eq. D1, CDVCHP [ft³]
  T a_fp{}, a_c{};                 ///< footprint and cushion ground areas [ft²]
  T ac_x{}, ac_y{};                ///< cushion area centroid, body axes [ft]
  T gap_area{};                    ///< Σ w_j h_d,j, daylight area under the free segments [ft²]
  T ceiling_h{};                   ///< h_cc, the ceiling's height over the ground [ft]
};

/// One segment as SHAPE2 sees it, handed to the visitor (FORCE, FLOW).
template <class T>
struct segment_view {
  std::size_t index;
  const trunk_element& element;
  clearance<T> local;
  section<T> s;
};

/// SHAPE2: the trunk and cushion at pose v and pressure ratio λ; `visit(segment_view)` is
/// called for each segment. `ring` the periphery, `ceiling_z` the cushion ceiling's depth
/// below the c.g., `vc0`, `vt0` the volumes outside the model [ft³].
template <class T, class Visit>
shape_totals<T> shape2(const detail::cushion::periphery& ring, const trunk_shape& shape, double ceiling_z,
                       double vc0, double vt0, const terrain_profile<double>& ground,
                       const vehicle_pose<T>& v, const T& lambda, Visit&& visit) {
  shape_totals<T> r;
  r.vt = T(vt0);
  const auto hs = hycurv(shape.side_height, lambda);
  const T c_side = hs.height - shape.side_radius;
  detail::cushion::periphery::offset_area<T> cushion(ring);
  T vin = 0, vin_rate = 0;
  for (std::size_t j = 0; j < ring.size(); ++j) {
    const auto& e = ring[j];
    const bool side = e.type == 0;
    const auto lh = clrnce(v, T(e.x), T(e.y), T(e.attach_z), ground);
    const auto s = side ? trunk_section(shape.side_radius, c_side, lh.h)
                        : trunk_section(shape.end_radius, T(shape.end_center_depth), lh.h);
    const double w = e.width;
    r.vt += w * s.area;
    r.vt_rate += w * s.footprint * lh.hdot;  // ∂A/∂h = b
    vin += 0.5 * w * s.area;
    vin_rate += 0.5 * w * s.footprint * lh.hdot;
    if (side) {  // eq. D1
      const T d = w * (s.chord - s.footprint) * hs.slope;
      r.dvt_dlambda += d;
      r.dvc_dlambda -= 0.5 * d;
    }
    r.a_fp += w * s.footprint;
    r.gap_area += w * s.daylight_gap;
    cushion.add(j, T(0.5 * s.footprint));
    visit(segment_view<T>{j, e, lh, s});
  }
  cushion.finish(r.a_c, r.ac_x, r.ac_y);
  const auto ceil = clrnce(v, T(ring.reference_centroid_x()), T(ring.reference_centroid_y()), T(ceiling_z), ground);
  r.ceiling_h = ceil.h;
  r.vc = vc0 + ring.reference_area() * ceil.h - vin;
  r.vc_rate = ring.reference_area() * ceil.hdot - vin_rate;
  return r;
}

/// SHAPE1: SHAPE2 level (θ = φ = 0), clear of the flat ground (no footprint), c.g. at height h:
/// the initial estimate of the trunk volume, cushion plan area and volume.
inline shape_totals<double> shape1(const detail::cushion::periphery& ring, const trunk_shape& shape,
                                   double ceiling_z, double vc0, double vt0, double lambda, double h) {
  const terrain_profile<double> flat{};
  const vehicle_pose<double> v{h, 0, 0, 0, 0, 0, 0, 0};
  return shape2(ring, shape, ceiling_z, vc0, vt0, flat, v, lambda, [](const auto&) {});
}

/// CDVCHP: eq. D1, the cushion volume change per unit pressure ratio [ft³] at pose v and λ.
template <class T>
T cdvchp(const detail::cushion::periphery& ring, const trunk_shape& shape, const terrain_profile<double>& ground,
         const vehicle_pose<T>& v, const T& lambda) {
  return shape2(ring, shape, 0.0, 0.0, 0.0, ground, v, lambda, [](const auto&) {}).dvc_dlambda;
}

}  // namespace easy::foster_miller
