#pragma once
/// EASY STATIC, the Foster-Miller static analysis (seed Vol. II §3.8.17): static equilibrium of
/// the vehicle on its ACLS (c.g. height, pitch and roll; trunk and cushion pressures; the flows;
/// the theoretical fan power) and the load maps in pure heave, pitch and roll. Our derivation
/// (the FMA report is not available), on the FM component's own evaluation
/// (foster_miller_trunk.hpp), in double:
///
///   pressures at a fixed pose (h, θ, φ), at rest: the chamber rates vanish,
///     ṗ_t(p_t, p_c) = 0, ṗ_c(p_t, p_c) = 0 (and dW_fan/dt = 0 for the dynamic fan),
///     i.e. FMFAN(p_t) = W_jet + W_perf + W_relief and W_jet = W_leak;              eq. Q1
///   equilibrium: the pose at which the ground reaction carries the weight W and its moments
///     about the c.g. vanish: lift = W, M_y = 0, M_x = 0 (gravity acts at the c.g.)   eq. Q2
///   load maps: lift and moments of eq. Q1's solution along h (heave), θ (pitch) or φ (roll)
///     with the other two held, the static stiffnesses' source.
/// Both solved by Newton's method with a forward-difference Jacobian (relative step 1e-7) and
/// step halving (eq. Q2 also a trust region of 0.1 ft and 1 deg per step); eq. Q1 converged when every rate is below 1e-9 of its scale (psf/s), eq. Q2
/// when the load residual is below 1e-9 W (lb) and the moments below 1e-9 W·ft.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "easy/components/cushion/foster_miller_trunk.hpp"

namespace easy::foster_miller {

/// The environment of a static analysis.
struct static_conditions {
  double fan_speed = 1;  ///< fan speed ratio [-]
  double t_fan = 518.67; ///< supply temperature [deg R]
  double p_amb = 14.696; ///< ambient pressure [psia]
};

/// One static point.
struct static_point {
  double h = 0, pitch = 0, roll = 0;  ///< pose: c.g. height [ft], pitch, roll [deg]
  double pt = 0, pc = 0, wf = 0;      ///< pressures [psfg], fan flow [lb/min]
  double lift = 0, mx = 0, my = 0;    ///< vertical reaction [lb], moments about the c.g. [ft·lb]
  double w_supply = 0, w_jet = 0, w_leak = 0, w_perf = 0, w_relief = 0;  ///< flows [lb/min]
  double a_fp = 0, a_c = 0, lambda = 0, fan_power = 0;                   ///< [ft²], [-], [hp]
  bool converged = false;
};

namespace detail_static {
template <bool D>
trunk_point<double> at(const basic_foster_miller_trunk<double, D>& fm, double h, double pit, double rol,
                       double pt, double pc, double wf, const static_conditions& sc) {
  const vehicle_pose<double> v{h, 0, pit * rad_per_deg, rol * rad_per_deg, 0, 0, 0, 0};
  return fm.evaluate(v, pt, pc, wf, sc.fan_speed, sc.t_fan, sc.p_amb, "static");
}
}  // namespace detail_static

/// eq. Q1: the pressures (and fan flow) at rest at pose (h [ft], pitch, roll [deg]), Newton
/// from (pt0, pc0) [psfg] (the fan flow starts on FMFAN).
template <bool D>
static_point static_pressures(const basic_foster_miller_trunk<double, D>& fm, double h, double pitch, double roll,
                              const static_conditions& sc = {}, double pt0 = 60, double pc0 = 40) {
  constexpr int n = D ? 3 : 2;
  using vec = Eigen::Matrix<double, n, 1>;
  vec u;
  u[0] = pt0;
  u[1] = pc0;
  if constexpr (D) u[2] = fan_static_flow(fm.parameters().fan_static, pt0, sc.fan_speed);
  auto residual = [&](const vec& x) {
    const auto r = detail_static::at(fm, h, pitch, roll, x[0], x[1], D ? x[n - 1] : 0.0, sc);
    vec out;
    out[0] = r.pt_rate;
    out[1] = r.pc_rate;
    if constexpr (D) out[n - 1] = r.wf_rate;
    return out;
  };
  static_point s{.h = h, .pitch = pitch, .roll = roll};
  vec r = residual(u);
  const double scale = 1 + r.cwiseAbs().maxCoeff();
  for (int it = 0; it < 60 && !s.converged; ++it) {
    Eigen::Matrix<double, n, n> j;
    for (int k = 0; k < n; ++k) {
      vec up = u;
      const double step = 1e-7 * (1 + std::fabs(u[k]));
      up[k] += step;
      j.col(k) = (residual(up) - r) / step;
    }
    const vec du = j.partialPivLu().solve(-r);
    double a = 1;
    vec trial = u, rt = r;
    for (int k = 0; k < 30; ++k, a *= 0.5) {
      const vec cand = u + a * du;
      if (cand[0] <= 0 || cand[1] < 0) continue;  // stay in the model's range
      trial = cand;
      rt = residual(cand);
      if (rt.norm() < r.norm()) break;
    }
    u = trial;
    r = rt;
    s.converged = r.cwiseAbs().maxCoeff() < 1e-9 * scale;
  }
  const auto p = detail_static::at(fm, h, pitch, roll, u[0], u[1], D ? u[n - 1] : 0.0, sc);
  s.pt = u[0];
  s.pc = u[1];
  s.wf = p.w_supply;
  s.lift = p.lift;
  s.mx = p.loads.mx;
  s.my = p.loads.my;
  s.w_supply = p.w_supply;
  s.w_jet = p.flow.w_jet;
  s.w_leak = p.flow.w_leak;
  s.w_perf = p.flow.w_perf;
  s.w_relief = p.flow.w_relief;
  s.a_fp = p.shape.a_fp;
  s.a_c = p.shape.a_c;
  s.lambda = p.lambda;
  s.fan_power = p.fan_power;
  return s;
}

/// eq. Q2: the static equilibrium of a vehicle of weight [lb] whose c.g. is the body origin,
/// Newton from (h0 [ft], pitch0, roll0 [deg]).
template <bool D>
static_point static_equilibrium(const basic_foster_miller_trunk<double, D>& fm, double weight, double h0,
                                const static_conditions& sc = {}, double pitch0 = 0, double roll0 = 0) {
  Eigen::Vector3d q(h0, pitch0, roll0);
  static_point last = static_pressures(fm, h0, pitch0, roll0, sc);
  auto solve = [&](const Eigen::Vector3d& x, const static_point& warm) {
    return static_pressures(fm, x[0], x[1], x[2], sc, warm.pt, warm.pc);
  };
  auto res = [&](const static_point& s) { return Eigen::Vector3d(s.lift - weight, s.my, s.mx); };
  Eigen::Vector3d r = res(last);
  for (int it = 0; it < 40; ++it) {
    if (std::fabs(r[0]) < 1e-9 * weight && std::fabs(r[1]) < 1e-9 * weight && std::fabs(r[2]) < 1e-9 * weight) {
      return last;
    }
    Eigen::Matrix3d j;
    const double steps[3] = {1e-6, 1e-5, 1e-5};
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d qp = q;
      qp[k] += steps[k];
      j.col(k) = (res(solve(qp, last)) - r) / steps[k];
    }
    Eigen::Vector3d dq = j.fullPivLu().solve(-r);
    // Trust region: at most 0.1 ft of height and 1 deg of attitude per step.
    const double shrink = std::max({1.0, std::fabs(dq[0]) / 0.1, std::fabs(dq[1]), std::fabs(dq[2])});
    dq /= shrink;
    double a = 1;
    static_point trial = last;
    for (int k = 0; k < 20; ++k, a *= 0.5) {
      try {
        trial = solve(q + a * dq, last);
      } catch (const fatal_error&) {
        continue;  // a crushed segment: outside the model, shorten the step
      }
      if (trial.converged && res(trial).norm() < r.norm()) break;
    }
    q += a * dq;
    last = trial;
    r = res(last);
  }
  last.converged = false;
  return last;
}

/// A load map: the static points along one coordinate.
enum class load_axis { heave, pitch, roll };
template <bool D>
std::vector<static_point> load_map(const basic_foster_miller_trunk<double, D>& fm, load_axis axis,
                                   const std::vector<double>& values, const static_point& about,
                                   const static_conditions& sc = {}) {
  std::vector<static_point> out;
  double pt = about.pt > 0 ? about.pt : 60, pc = about.pc > 0 ? about.pc : 40;
  for (double v : values) {
    const double h = axis == load_axis::heave ? v : about.h;
    const double pit = axis == load_axis::pitch ? v : about.pitch;
    const double rol = axis == load_axis::roll ? v : about.roll;
    out.push_back(static_pressures(fm, h, pit, rol, sc, pt, pc));
    pt = out.back().pt;
    pc = out.back().pc;
  }
  return out;
}

}  // namespace easy::foster_miller
