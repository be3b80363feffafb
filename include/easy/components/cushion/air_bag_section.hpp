#pragma once
/// EASY ICFSB, ICLSB: free and loaded shapes of one inelastic air-bag element's cross-section
/// (seed Vol. II §3.7.4, §3.7.6), by the membrane model and the damped Newton solver of the
/// trunk's ICFS/ICLS (trunk_section.hpp), which this header reuses.
///
///   easy::trunk_section s{.length = 3.0, .outer_y = 0.5, .outer_z = 0.0,
///                         .inner_y = -0.5, .inner_z = 0.0, .name = "bag"};
///   auto free   = easy::air_bag_free_shape(s);             // ICFSB: H, no ground
///   auto loaded = easy::air_bag_loaded_shape(s, 1.0, 0.2); // ICLSB: Z0 = 1 ft, MUT = 0.2
///
/// Geometry and coordinates are those of trunk_section.hpp (element plane, y outboard, z down,
/// ft, origin on the hard structure; membrane of length l from the outer attachment A to the
/// inner attachment B, inner_y < outer_y). The bag's air (gauge p) is inside; BOTH spans face
/// the atmosphere (seed §3.3.4: "there is no cushion pressure"), so with no ground friction
/// the two spans have the same tension and radius: the trunk model at lambda = p_c/p_t = 0
/// (acls_modeling.md §5: R_o = R_i = T/p).
///
/// Free shape (ICFSB): the circular arc of length l through A and B (trunk_section.hpp's
/// lambda = 0 solution, exact); it does not depend on the pressure, so the free height H is a
/// constant of the element.
///
/// Loaded shape (ICLSB), ground at depth Z0 < H below the hard structure (the seed's Z0, "the
/// vertical distance between aircraft hard structure and bottom of the air bag"), with a flat
/// footprint of width b on the ground, and MUT, "the bag-runway interface friction": our reading
/// is the friction the footprint uses, the ratio of the lateral ground force on the bag
/// (outboard +) to the normal ground force, F_y = MUT·p·b per ft of element, |MUT| <= mu (the
/// runway's friction coefficient; the footprint slides when |MUT| would exceed it). The massless
/// membrane in the footprint carries the friction as a change of tension along it:
/// T_i − T_o = MUT·p·b (T_o at the outer span's end of the footprint, T_i at the inner's), and
/// each free span is an arc of radius T/p, so
///     R_i = R_o + MUT·b,    i.e.  k_i = m·k_o,  m = 1/(1 + MUT·b·k_o)                eq. B1
/// with the trunk's loaded-shape equations (trunk_section.hpp) at that m:
///     C(s_o, k_o) = Z0 − z_A,   C(s_i, m k_o) = Z0 − z_B,
///     S(s_o, k_o) + S(s_i, m k_o) + b = y_A − y_B,   s_o + s_i + b = l.
/// The footprint shifts laterally against the hard structure as MUT changes: that shift is the
/// bag's lateral compliance, which the tables (air_bag_element_tables.hpp) store and AB uses.
/// Solution: the MUT = 0 shape by the trunk's continuation in depth from the free shape (b = 0
/// at Z0 = H, so b is continuous through touchdown), then the trunk's continuation in MUT
/// (detail::trunk::continuation, steps <= 0.05) with the trunk's damped-Newton step rule on the
/// residuals with eq. B1 substituted (k_i a function of the unknowns; the analytic Jacobian by
/// the chain rule), to the trunk's tolerance 1e-13 l. (A fixed-m solve, the trunk's own Newton
/// with m iterated outside, fails: m along the family has a turning point for baggy bags whose
/// spans sweep near pi.)
///
/// Limit: as the bag is squashed its spans sweep further round (a baggy bag's free spans already
/// sweep past pi/2); as the sweep approaches pi the antisymmetric (lateral) mode of the Newton
/// matrix scales with its sine, the bag's lateral stiffness vanishes and beyond it the
/// symmetric shape bifurcates: the continuation in MUT then stops with trunk_shape_error. Keep
/// the tabulated depths where the frictionless sweep is below about 2.9 rad (tested range).
///
/// Loads on the hard structure per ft of element (tested against the shape's own tension and
/// angles): vertical p·b (up), lateral MUT·p·b.
///
/// Validation: the section as in trunk_section.hpp, reported as "air_bag_section (ICB)"
/// (easy::parameter_error naming the section, the parameter, the value and the rule); Z0 finite
/// and below the lower attachment; MUT finite with |MUT| <= 1. A shape that cannot be solved
/// throws easy::trunk_shape_error (lambda reported as 0, the height Z0).
///
/// Assumptions: those of trunk_section.hpp (inextensible, no bending stiffness, plane strain, no
/// membrane weight, quasi-static shape, flat ground); Coulomb friction carried uniformly along
/// the footprint (only the total MUT·p·b enters the shape); the seed's flowcharts (Tables 51,
/// 53) and Volume I Section VII are lost: eq. B1 is our derivation.

#include <array>
#include <cmath>
#include <string>

#include "easy/components/cushion/trunk_section.hpp"
#include "easy/core/errors.hpp"

namespace easy {

/// The dimensional shape of an air-bag section from ICFSB (free) or ICLSB (loaded).
struct air_bag_shape {
  bool contact = false;           ///< a footprint on the ground
  double height = 0;              ///< Z0, ground depth below the hard structure [ft] (free: H)
  double free_height = 0;         ///< H, depth of the free bag's lowest point [ft]
  double friction_ratio = 0;      ///< MUT, lateral over normal ground force [-]
  double footprint = 0;           ///< b [ft]
  double area = 0;                ///< cross-section area inside the membrane and chord AB [ft^2]
  double outer_radius = 0;        ///< R_o [ft]; the outer span's tension is p·R_o
  double inner_radius = 0;        ///< R_i = R_o + MUT·b [ft]
  double outer_edge_y = 0;        ///< outer end of the footprint (free: the lowest point) [ft]
  double inner_edge_y = 0;        ///< inner end of the footprint [ft]
  double footprint_center_y = 0;  ///< its centre [ft]
  double footprint_s_begin = 0;   ///< arc length from A to the footprint's outer end [ft]
  double footprint_s_end = 0;     ///< to its inner end [ft]
  double outer_angle = 0;         ///< angle swept by the outer arc [rad]
  double inner_angle = 0;         ///< by the inner arc [rad]
  int iterations = 0;             ///< Newton iterations used
};

namespace detail::air_bag {

inline constexpr component_info section_info{"air_bag_section", "ICB"};

/// The trunk's section checks, reported as the air bag's.
inline void validate(const trunk_section& s) {
  try {
    trunk::validate(s);
  } catch (const parameter_error& e) {
    throw parameter_error(section_info.label(), e.instance(), e.parameter(), e.value(), e.rule());
  }
}

[[noreturn]] inline void fail(const trunk_section& s, const char* parameter, double value,
                              const std::string& rule) {
  throw parameter_error(section_info.label(), s.name, parameter, format_number(value), rule);
}

/// eq. B1: the inner/outer curvature ratio of unknowns x (unit lengths) at friction MUT.
inline double curvature_ratio(const trunk::unknowns& x, double mut) {
  const double b = std::max(0.0, 1 - x[0] - x[1]);
  return 1 / (1 + mut * b * x[2]);
}

/// eq. B1 substituted into the trunk's loaded-shape residuals (trunk::loaded_residual's rows,
/// with k_i = k_o/(1 + MUT b k_o), b = 1 − s_o − s_i) and their Jacobian in (s_o, s_i, k_o):
/// dk_i/ds_o = dk_i/ds_i = MUT k_i^2 (through b), dk_i/dk_o = (k_i/k_o)^2.
inline std::array<double, 3> friction_residual(const trunk::unit_section& u, double h, double mut,
                                               const trunk::unknowns& x,
                                               std::array<std::array<double, 3>, 3>* J) {
  const double m = curvature_ratio(x, mut);
  const double ki = m * x[2];
  const trunk::arc_terms o = trunk::arc(x[0], x[2]);
  const trunk::arc_terms i = trunk::arc(x[1], ki);
  if (J) {
    const double kb = mut * ki * ki;  // dk_i/ds (either span length)
    const double kk = m * m;          // dk_i/dk_o
    (*J)[0] = {o.C_s, 0.0, o.C_k};
    (*J)[1] = {i.C_k * kb, i.C_s + i.C_k * kb, i.C_k * kk};
    (*J)[2] = {o.S_s - 1 + i.S_k * kb, i.S_s - 1 + i.S_k * kb, o.S_k + i.S_k * kk};
  }
  return {o.C - (h - u.za), i.C - (h - u.zb), o.S + i.S - x[0] - x[1] + 1 - (u.ya - u.yb)};
}

/// The trunk's damped Newton step rule (trunk_section.hpp: full step, halved until the largest
/// residual falls by 1e-4 of the step and the unknowns stay admissible) on friction_residual.
inline trunk::newton_result friction_newton(const trunk::unit_section& u, double h, double mut,
                                            trunk::unknowns& x) {
  trunk::newton_result res;
  using mat = std::array<std::array<double, 3>, 3>;
  auto ok_at = [&](const trunk::unknowns& y) {
    const double m = curvature_ratio(y, mut);
    return m > 0 && std::isfinite(m) && trunk::admissible(y, m, true);
  };
  mat J{};
  auto r = friction_residual(u, h, mut, x, &J);
  double norm = trunk::max_abs(r);
  for (int it = 0; it < trunk::max_iterations; ++it) {
    if (norm < trunk::tolerance) {
      res.ok = true;
      return res;
    }
    ++res.iterations;
    std::array<double, 3> d{}, rhs{-r[0], -r[1], -r[2]};
    if (!trunk::solve_small<3>(J, rhs, d)) {
      res.why = "the Newton matrix is singular";
      return res;
    }
    bool accepted = false;
    double step = 1;
    for (int half = 0; half < 50 && !accepted; ++half, step *= 0.5) {
      trunk::unknowns y = x;
      for (int k = 0; k < 3; ++k) y[k] += step * d[k];
      if (!ok_at(y)) continue;
      mat Jy{};
      const auto ry = friction_residual(u, h, mut, y, &Jy);
      const double ny = trunk::max_abs(ry);
      if (ny < (1 - 1e-4 * step) * norm || ny < trunk::tolerance) {
        x = y;
        r = ry;
        J = Jy;
        norm = ny;
        accepted = true;
      }
    }
    if (!accepted) {
      res.why = "the Newton iteration stalled at residual " + format_number(norm) +
                " (in units of the membrane length)";
      return res;
    }
  }
  res.ok = norm < trunk::tolerance;
  if (!res.ok) res.why = "the Newton iteration did not converge (residual " + format_number(norm) + ")";
  return res;
}

/// Continues x at friction mut0 to mut at unit depth h by the trunk's continuation (steps of
/// at most 0.05 in MUT, secant predictor, halving on failure).
inline void continue_friction(const trunk_section& s, const trunk::unit_section& u, double h,
                              double mut0, double mut, trunk::unknowns& x, int& iterations) {
  double stopped = 0;
  std::string why;
  const bool ok = trunk::continuation(
      mut0, mut, 0.05, 1e-9, x, iterations,
      [&](double at, trunk::unknowns& y) { return friction_newton(u, h, at, y); },
      [&](double at, const trunk::unknowns& y) {
        const double m = curvature_ratio(y, at);
        return m > 0 && trunk::admissible(y, m, true);
      },
      stopped, why);
  if (!ok)
    throw trunk_shape_error(s.name, 0.0, h * s.length,
                            "the air bag's continuation in the friction ratio stopped at MUT = " +
                                format_number(stopped) + ": " + why);
}

/// The dimensional air-bag shape from the unknowns at curvature ratio m.
inline air_bag_shape make_shape(const trunk_section& s, const trunk::unit_section& u,
                                const trunk::unknowns& x, double m, bool loaded, double h,
                                double free_h, double mut) {
  const trunk_section_shape t = trunk::make_shape(s, u, 1 - m, x, loaded, h, free_h);
  air_bag_shape r;
  r.contact = t.contact;
  r.height = t.height;
  r.free_height = t.free_height;
  r.friction_ratio = loaded ? mut : 0.0;
  r.footprint = t.footprint;
  r.area = t.area;
  r.outer_radius = t.outer_radius;
  r.inner_radius = t.inner_radius;
  r.outer_edge_y = t.outer_edge_y;
  r.inner_edge_y = t.cushion_edge_y;
  r.footprint_center_y = 0.5 * (t.outer_edge_y + t.cushion_edge_y);
  r.footprint_s_begin = t.footprint_s_begin;
  r.footprint_s_end = t.footprint_s_end;
  r.outer_angle = t.outer_angle;
  r.inner_angle = t.inner_angle;
  return r;
}

/// The free shape's unknowns (the circle through A and B) and its unit depth H.
inline trunk::unknowns free_unknowns(const trunk_section& s, const trunk::unit_section& u,
                                     double& H) {
  const trunk::unknowns x = trunk::circle_shape(u);
  if (!trunk::admissible(x, 1.0, false))
    throw trunk_shape_error(s.name, 0.0, std::nan(""),
                            "the circular arc through the attachments has no lowest point "
                            "between them");
  H = u.za + trunk::arc(x[0], x[2]).C;
  return x;
}

inline void check_height(const trunk_section& s, double height) {
  if (!std::isfinite(height)) fail(s, "height", height, "must be a finite number");
  const double lowest = std::max(s.outer_z, s.inner_z);
  if (!(height > lowest))
    fail(s, "height", height,
         "the ground must lie below the lower attachment, at z = " + format_number(lowest) +
             " ft");
}

inline void check_friction(const trunk_section& s, double mut) {
  if (!(std::isfinite(mut) && std::abs(mut) <= 1))
    fail(s, "friction_ratio", mut, "the friction ratio MUT must lie in [-1, 1]");
}

}  // namespace detail::air_bag

/// ICFSB: the free shape of an air-bag section (no ground; independent of the pressure).
inline air_bag_shape air_bag_free_shape(const trunk_section& s) {
  namespace ab = detail::air_bag;
  ab::validate(s);
  const detail::trunk::unit_section u(s);
  double H = 0;
  const auto x = ab::free_unknowns(s, u, H);
  return ab::make_shape(s, u, x, 1.0, false, H, H, 0.0);
}

/// ICLSB: the loaded shape with the ground `height` (Z0) ft below the hard structure and the
/// footprint using friction ratio `friction_ratio` (MUT). At or below the free height it is the
/// free shape (contact = false, height = H, MUT = 0).
inline air_bag_shape air_bag_loaded_shape(const trunk_section& s, double height,
                                          double friction_ratio = 0.0) {
  namespace ab = detail::air_bag;
  ab::validate(s);
  ab::check_height(s, height);
  ab::check_friction(s, friction_ratio);
  const detail::trunk::unit_section u(s);
  double H = 0;
  auto x = ab::free_unknowns(s, u, H);
  const double h = height / s.length;
  if (h >= H) return ab::make_shape(s, u, x, 1.0, false, H, H, 0.0);
  int iterations = 0;
  detail::trunk::continue_loaded(s, u, 0.0, H, h, x, iterations);
  ab::continue_friction(s, u, h, 0.0, friction_ratio, x, iterations);
  auto r = ab::make_shape(s, u, x, ab::curvature_ratio(x, friction_ratio), true, h, H,
                          friction_ratio);
  r.iterations = iterations;
  return r;
}

}  // namespace easy
