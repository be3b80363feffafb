#pragma once
/// EASY PERF: orifice areas of a trunk element's lubrication holes for flow to the cushion and
/// to the atmosphere (seed Vol. II §3.3.3).
///
///   easy::trunk_perforation holes{.s_begin = 1.9, .s_end = 2.4, .open_area = 0.01,
///                                 .name = "side holes"};
///   easy::check_perforation(holes, section.length);
///   auto v = table.at(h, lambda);                           // trunk_element_tables.hpp
///   auto a = easy::trunk_perforation_areas(holes, v.footprint_s_begin, v.footprint_s_end,
///                                          element_width);
///   // a.to_cushion, a.to_atmosphere [ft^2]; a.arrangement, one of the 13 below
///
/// The seed: "Thirteen combinations of perforation arrangements are treated and are functions
/// of free or loaded trunk shape and perforations being on the flattened or free parts of the
/// trunk". Its equations (Volume I) and flowchart (Table 69) are lost; this is our reading.
///
/// Holes: a perforated band on the membrane from arc length s_begin to s_end (measured from the
/// outer attachment A along the membrane, as the footprint's ends are in trunk_section.hpp),
/// with `open_area` ft^2 of holes per ft of element width spread evenly over the band
/// (s_begin = s_end: one row of holes). The footprint is the flattened part [f_1, f_2] =
/// [footprint_s_begin, footprint_s_end] (free trunk: f_1 = f_2 = the lowest point). Where a
/// hole vents:
///   - on the outer free span (s < f_1): to the atmosphere;
///   - on the inner free span (s > f_2): to the cushion;
///   - in the footprint: into the air film between the flattened trunk and the ground, which
///     leaks out at both ends of the footprint. With the film's resistance proportional to the
///     path length (a thin film of uniform gap), the two branches from a hole at
///     xi = (s - f_1)/(f_2 - f_1) have conductances in the ratio 1/xi : 1/(1 - xi), so the
///     fraction xi reaches the cushion and 1 - xi the atmosphere. `footprint_factor` (0..1)
///     scales the area of holes in the footprint: 1 (default) lets them discharge freely into
///     the film; less models the film's throttling; 0 holes sealed by the ground.
/// With density q = open_area/(s_end - s_begin) and width w:
///     A_atm     = q w [ |P ∩ outer span| + phi ∫_{P ∩ F} (1 - xi) ds ]
///     A_cushion = q w [ |P ∩ inner span| + phi ∫_{P ∩ F} xi ds ],
///     ∫_a^c xi ds = (c - a)(a + c - 2 f_1) / (2 (f_2 - f_1))   on the overlap [a, c] of P and F,
/// one expression, continuous (Lipschitz) in f_1, f_2 for a band, so it serves the AD scalar
/// and the stiff integrator; with phi = 1 the two areas add up to the band's whole area.
///
/// The 13 arrangements are the 13 possible relations of two intervals (J. F. Allen,
/// "Maintaining knowledge about temporal intervals", Comm. ACM 26(11), 1983) between the band
/// P = [s_begin, s_end] and the footprint F = [f_1, f_2]; `arrangement` reports which one holds
/// (ends within `tolerance`, default 1e-9 ft, count as equal). The free trunk is the case of a
/// point footprint, where only 1, 2, 9, 12, 13 (and 7 for a single row at the lowest point)
/// can occur. The areas above do not depend on the classification.
///
/// Units: lengths ft, areas ft^2 (open_area ft^2 per ft of element width).
/// Validation (check_perforation, easy::parameter_error "trunk_perforation (PERF)" naming the
/// band): finite numbers; 0 <= s_begin <= s_end <= l; open_area >= 0; footprint_factor in
/// [0, 1]. trunk_perforation_areas itself never throws (run time).

#include <cmath>
#include <string>
#include <utility>

#include "easy/core/errors.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

/// A perforated band of one trunk element type.
struct trunk_perforation {
  double s_begin = 0;           ///< arc length from the outer attachment A to the band's start [ft]
  double s_end = 0;             ///< to its end [ft], >= s_begin (equal: one row of holes)
  double open_area = 0;         ///< hole area per unit element width [ft^2/ft]
  double footprint_factor = 1;  ///< effective fraction of a hole's area in the footprint [-]
  std::string name{};           ///< the band's name, used in messages
};

/// The 13 relations of the band P to the footprint F (Allen's interval relations).
enum class perforation_arrangement : int {
  before = 1,          ///<  1: P ends on the outer span, short of F (all to atmosphere)
  meets = 2,           ///<  2: P ends at F's outer end
  overlaps = 3,        ///<  3: P begins outboard of F and ends inside it
  starts = 4,          ///<  4: P begins at F's outer end and ends inside it
  during = 5,          ///<  5: P lies inside F
  finishes = 6,        ///<  6: P begins inside F and ends at its inner end
  equals = 7,          ///<  7: P is F
  finished_by = 8,     ///<  8: P begins outboard of F and ends at its inner end
  contains = 9,        ///<  9: P covers F and both free spans next to it (a free trunk's
                       ///<     band across the lowest point)
  started_by = 10,     ///< 10: P begins at F's outer end and ends on the inner span
  overlapped_by = 11,  ///< 11: P begins inside F and ends on the inner span
  met_by = 12,         ///< 12: P begins at F's inner end
  after = 13,          ///< 13: P begins on the inner span, past F (all to the cushion)
};

/// The areas of one band on one element.
template <class T>
struct perforation_areas {
  T to_cushion{};     ///< effective hole area venting to the cushion [ft^2]
  T to_atmosphere{};  ///< effective hole area venting to the atmosphere [ft^2]
  T in_footprint{};   ///< hole area (before footprint_factor) inside the footprint [ft^2]
  perforation_arrangement arrangement = perforation_arrangement::before;
};

/// Throws easy::parameter_error unless the band is valid on a membrane of length `length` ft.
inline void check_perforation(const trunk_perforation& p, double length) {
  static const component_info info{"trunk_perforation", "PERF", "easy"};
  auto fail = [&](const char* parameter, double value, const std::string& rule) {
    throw parameter_error(info.label(), p.name, parameter, detail::format_number(value), rule);
  };
  for (auto [name, v] : {std::pair{"s_begin", p.s_begin}, std::pair{"s_end", p.s_end},
                         std::pair{"open_area", p.open_area},
                         std::pair{"footprint_factor", p.footprint_factor}})
    if (!std::isfinite(v)) fail(name, v, "must be a finite number");
  if (!(p.s_begin >= 0))
    fail("s_begin", p.s_begin, "the band must start on the membrane (s_begin >= 0)");
  if (!(p.s_end >= p.s_begin))
    fail("s_end", p.s_end,
         "the band must not end before it begins (s_begin = " + detail::format_number(p.s_begin) +
             " ft)");
  if (!(p.s_end <= length))
    fail("s_end", p.s_end,
         "the band must end on the membrane, whose length is " + detail::format_number(length) +
             " ft");
  if (!(p.open_area >= 0)) fail("open_area", p.open_area, "the hole area must not be negative");
  if (!(p.footprint_factor >= 0 && p.footprint_factor <= 1))
    fail("footprint_factor", p.footprint_factor, "the footprint factor must lie in [0, 1]");
}

/// Which of the 13 arrangements holds for band [p1, p2] and footprint [f1, f2] (values only).
inline perforation_arrangement classify_perforation(double p1, double p2, double f1, double f2,
                                                    double tolerance = 1e-9) {
  using a = perforation_arrangement;
  auto eq = [&](double x, double y) { return std::abs(x - y) <= tolerance; };
  if (eq(p1, f1) && eq(p2, f2)) return a::equals;
  if (eq(p2, f1) && p1 < f1) return a::meets;
  if (eq(p1, f2) && p2 > f2) return a::met_by;
  if (p2 < f1) return a::before;
  if (p1 > f2) return a::after;
  if (eq(p1, f1)) return p2 < f2 ? a::starts : a::started_by;
  if (eq(p2, f2)) return p1 > f1 ? a::finishes : a::finished_by;
  if (p1 < f1) return p2 < f2 ? a::overlaps : a::contains;
  return p2 < f2 ? a::during : a::overlapped_by;  // f1 < p1
}

/// PERF: the hole areas of band `p` on an element of width `width` ft whose footprint runs
/// from arc length `footprint_begin` to `footprint_end` ft (free: both the lowest point).
template <class T>
perforation_areas<T> trunk_perforation_areas(const trunk_perforation& p, const T& footprint_begin,
                                             const T& footprint_end, double width) {
  perforation_areas<T> r;
  const T& f1 = footprint_begin;
  const T f2 = easy::max(footprint_end, f1);
  const double p1 = p.s_begin, p2 = p.s_end;
  r.arrangement = classify_perforation(p1, p2, value_of(f1), value_of(f2));
  const double phi = p.footprint_factor;
  const double total = p.open_area * width;
  if (p2 > p1) {
    const double q = total / (p2 - p1);
    const T outer = easy::max(T(easy::min(f1, p2) - p1), 0.0);
    const T inner = easy::max(T(p2 - easy::max(f2, p1)), 0.0);
    const T a = easy::max(f1, p1), c = easy::min(f2, p2);
    T fp(0.0), xi_int(0.0);
    if (value_of(c) > value_of(a)) {  // then f2 > f1
      fp = T(c - a);
      xi_int = T(fp * (a + c - 2.0 * f1) / (2.0 * (f2 - f1)));
    }
    r.in_footprint = T(q * fp);
    r.to_atmosphere = T(q * (outer + phi * (fp - xi_int)));
    r.to_cushion = T(q * (inner + phi * xi_int));
    return r;
  }
  // One row at s = p1.
  if (p1 < value_of(f1)) {
    r.to_atmosphere = T(total);
  } else if (p1 > value_of(f2)) {
    r.to_cushion = T(total);
  } else if (value_of(f2) > value_of(f1)) {
    const T xi = T((p1 - f1) / (f2 - f1));
    r.in_footprint = T(total);
    r.to_cushion = T(phi * total * xi);
    r.to_atmosphere = T(phi * total * (1.0 - xi));
  } else {  // a row exactly at a free trunk's lowest point: half each way
    r.to_cushion = r.to_atmosphere = T(0.5 * total);
  }
  return r;
}

}  // namespace easy
