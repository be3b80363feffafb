#pragma once
/// EASY PERFB: orifice areas of an air-bag element's perforations for flow to the atmosphere
/// (seed Vol. II §3.3.4: "same as that of the subroutine PERF except the perforation
/// arrangements which are limited to six and there is no cushion pressure").
///
///   easy::trunk_perforation holes{.s_begin = 0.8, .s_end = 1.2, .open_area = 0.002,
///                                 .footprint_factor = 0.3, .name = "vents"};
///   easy::check_perforation(holes, section.length);               // trunk_perforation.hpp
///   auto v = table.at(z0, g);                                     // air_bag_element_tables.hpp
///   auto a = easy::air_bag_perforation_areas(holes, v.footprint_s_begin, v.footprint_s_end,
///                                            element_width);
///   // a.to_atmosphere [ft^2]; a.arrangement, one of the six below
///
/// The band is the trunk's (trunk_perforation.hpp: holes from arc length s_begin to s_end
/// measured from the outer attachment, open_area ft^2 per ft of element width spread evenly,
/// footprint_factor the effective fraction of a hole's area where the ground covers it) and the
/// footprint is the flattened part F = [f_1, f_2] of the membrane. The bag has no cushion: a hole
/// on either free span vents to the atmosphere, and a hole in the footprint vents into the film
/// under it, which leaks to the atmosphere at both ends, so every hole vents to the atmosphere
/// and only the footprint's throttling (footprint_factor = phi) distinguishes them:
///     A_atm = q·w·( |P outside F| + phi·|P ∩ F| ),   q = open_area/(s_end − s_begin),
/// (one row, s_begin = s_end: w·open_area, times phi when the row lies in F), continuous in
/// f_1, f_2, so it serves the AD scalar and the stiff integrator.
///
/// The six arrangements (our reading; the seed's flowchart, Table 70, is lost): the trunk's 13
/// interval relations of band P and footprint F collapse, once both sides of the footprint vent
/// to the same place, to what the parts of P outboard of F (length o), in F (f) and inboard of F
/// (i) are:
///   1 free bag: no footprint (every hole on a free span)
///   2 P off the footprint (f = 0: on a free span, or touching F's end)
///   3 P within the footprint (o = i = 0)
///   4 P across the footprint's outer end (o > 0, f > 0, i = 0)
///   5 P across its inner end (o = 0, f > 0, i > 0)
///   6 P across the whole footprint onto both spans (o > 0, f > 0, i > 0)
/// (lengths within `tolerance`, default 1e-9 ft, of zero count as zero; a row counts as a band of
/// zero length at its position). The area does not depend on the classification.
/// Units: ft, ft^2. Validation: check_perforation (trunk_perforation.hpp); this function never
/// throws (run time).

#include <cmath>

#include "easy/components/cushion/trunk_perforation.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

/// The six arrangements of a band against an air bag's footprint (PERFB).
enum class air_bag_perforation_arrangement : int {
  free_bag = 1,          ///< no footprint
  off_footprint = 2,     ///< the band lies on a free span
  within_footprint = 3,  ///< the band lies in the footprint
  across_outer_end = 4,  ///< from the outer span into the footprint
  across_inner_end = 5,  ///< from the footprint onto the inner span
  across_footprint = 6,  ///< over the whole footprint onto both spans
};

/// The areas of one band on one air-bag element.
template <class T>
struct air_bag_perforation_areas_t {
  T to_atmosphere{};  ///< effective hole area venting to the atmosphere [ft^2]
  T in_footprint{};   ///< hole area (before footprint_factor) inside the footprint [ft^2]
  air_bag_perforation_arrangement arrangement = air_bag_perforation_arrangement::free_bag;
};

/// Which arrangement holds for band [p1, p2] and footprint [f1, f2] (values only).
inline air_bag_perforation_arrangement classify_air_bag_perforation(double p1, double p2, double f1,
                                                                    double f2,
                                                                    double tolerance = 1e-9) {
  using a = air_bag_perforation_arrangement;
  if (!(f2 - f1 > tolerance)) return a::free_bag;
  const double o = std::fmin(p2, f1) - p1, i = p2 - std::fmax(p1, f2);
  const bool in_f = std::fmin(p2, f2) - std::fmax(p1, f1) > tolerance ||
                    (p2 - p1 <= tolerance && p1 > f1 + tolerance && p1 < f2 - tolerance);
  if (!in_f) return a::off_footprint;
  const bool outer = o > tolerance, inner = i > tolerance;
  if (outer && inner) return a::across_footprint;
  if (outer) return a::across_outer_end;
  if (inner) return a::across_inner_end;
  return a::within_footprint;
}

/// PERFB: the hole areas of band `p` on an air-bag element of width `width` ft whose footprint
/// runs from arc length `footprint_begin` to `footprint_end` ft (free: both the lowest point).
template <class T>
air_bag_perforation_areas_t<T> air_bag_perforation_areas(const trunk_perforation& p,
                                                         const T& footprint_begin,
                                                         const T& footprint_end, double width) {
  air_bag_perforation_areas_t<T> r;
  const T& f1 = footprint_begin;
  const T f2 = easy::max(footprint_end, f1);
  const double p1 = p.s_begin, p2 = p.s_end;
  r.arrangement = classify_air_bag_perforation(p1, p2, value_of(f1), value_of(f2));
  const double phi = p.footprint_factor;
  const double total = p.open_area * width;
  if (p2 > p1) {
    const double q = total / (p2 - p1);
    const T fp = easy::max(T(easy::min(f2, p2) - easy::max(f1, p1)), 0.0);
    r.in_footprint = T(q * fp);
    r.to_atmosphere = T(q * ((p2 - p1) - (1.0 - phi) * fp));
    return r;
  }
  const bool covered = p1 > value_of(f1) && p1 < value_of(f2);
  r.in_footprint = T(covered ? total : 0.0);
  r.to_atmosphere = T(covered ? phi * total : total);
  return r;
}

}  // namespace easy
