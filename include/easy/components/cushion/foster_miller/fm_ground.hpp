#pragma once
/// EASY ROTATE, COORDN, PROFILE and CLRNCE, the Foster-Miller ground geometry (seed Vol. II
/// §3.8.13, §3.8.3, §3.8.12, §3.8.2). Our derivation (the FMA report is not available):
///
/// Frames: the vehicle frame (x forward, y right, z down, origin at the c.g.) and the inertial
/// frame (x along the runway, y right, z down; the seed's FM uses an inertial frame fixed in
/// space and a vehicle frame fixed to the vehicle). Heave-pitch-roll vehicle: no yaw.
///
///   ROTATE:  r_i = R(θ, φ)·r_v,  R = R_y(θ)·R_x(φ)                                  eq. G1
///            = [[cθ, sθ sφ, sθ cφ], [0, cφ, −sφ], [−sθ, cθ sφ, cθ cφ]]
///   COORDN:  ground point of a segment at body point r_v:  X = x_run + (R r_v)_x,
///            Y = (R r_v)_y,  depth below the c.g. D = (R r_v)_z                      eq. G2
///   PROFILE: ground elevation z_g(X) [ft, up]: the library's TERRA profile, flat by default
///            (the seed's default PROFILE is a flat ground; a user PROFILE is a terrain_params
///            table, sinusoid, bumps or random profile)
///   CLRNCE:  local height of the segment's attachment point over the ground,
///            h_j = h − D − z_g(X), and its rate dh_j/dt (vertical, up positive);
///            the trunk-ground clearance of a segment of free height H is h_j − H          eq. G3
///
/// These reproduce detail::cushion::height_of (the TK periphery) term by term, except that the
/// rate over a sloping runway includes the ground point's motion from pitch and roll rates
/// (TK keeps only the runway speed): the test checks both.

#include <array>

#include "easy/components/environment/terrain.hpp"
#include "easy/core/scalar.hpp"

namespace easy::foster_miller {

/// eq. G1: the vehicle-to-inertial rotation matrix (row-major) for pitch θ and roll φ [rad].
template <class T>
std::array<std::array<T, 3>, 3> rotate(const T& theta, const T& phi) {
  using std::cos;
  using std::sin;
  const T ct = cos(theta), st = sin(theta), cp = cos(phi), sp = sin(phi);
  return {{{ct, T(st * sp), T(st * cp)}, {T(0), cp, T(-sp)}, {T(-st), T(ct * sp), T(ct * cp)}}};
}

/// eq. G1 applied to a vector.
template <class T>
std::array<T, 3> rotate(const std::array<std::array<T, 3>, 3>& r, const T& x, const T& y, const T& z) {
  return {T(r[0][0] * x + r[0][1] * y + r[0][2] * z), T(r[1][0] * x + r[1][1] * y + r[1][2] * z),
          T(r[2][0] * x + r[2][1] * y + r[2][2] * z)};
}

/// The vehicle state the segments see: c.g. height over the datum h [ft], earth-down velocity
/// zd [ft/s], pitch and roll [rad] and their rates [rad/s], runway position and speed [ft, ft/s].
template <class T>
struct vehicle_pose {
  T h, zd, theta, phi, theta_rate, phi_rate, x_run, u;
};

/// eq. G2, COORDN: ground coordinates (X, Y) [ft] and depth D [ft] below the c.g. of body point r.
template <class T>
struct ground_point {
  T x, y, depth;
};
template <class T>
ground_point<T> coordn(const vehicle_pose<T>& v, const T& x, const T& y, const T& z) {
  const auto r = rotate(rotate(v.theta, v.phi), x, y, z);
  return {T(v.x_run + r[0]), r[1], r[2]};
}

/// PROFILE: ground elevation [ft, up] and slope at runway position X (TERRA, carried to T to
/// first order through the slope, as the TK periphery does).
template <class T>
struct ground_elevation {
  T z, slope;
};
template <class T>
ground_elevation<T> profile(const terrain_profile<double>& ground, const T& x) {
  const auto g = ground.at(value_of(x));
  return {T(g.elevation + g.slope * (x - value_of(x))), T(g.slope)};
}

/// eq. G3, CLRNCE: local height [ft] of body point r over the ground and its rate [ft/s].
template <class T>
struct clearance {
  T h, hdot;
};
template <class T>
clearance<T> clrnce(const vehicle_pose<T>& v, const T& x, const T& y, const T& z,
                    const terrain_profile<double>& ground) {
  using std::cos;
  using std::sin;
  const auto gp = coordn(v, x, y, z);
  const auto g = profile(ground, gp.x);
  // d(depth)/dt: the third row of R differentiated in θ and φ.
  const T ct = cos(v.theta), st = sin(v.theta), cp = cos(v.phi), sp = sin(v.phi);
  const T depth_rate = -ct * x * v.theta_rate + (cp * ct * v.phi_rate - sp * st * v.theta_rate) * y +
                       (-sp * ct * v.phi_rate - cp * st * v.theta_rate) * z;
  // dX/dt: the runway speed and the first row of R differentiated (the ground point slides
  // along the runway as the vehicle pitches and rolls).
  const T x_rate = v.u - st * x * v.theta_rate + (ct * sp * v.theta_rate + st * cp * v.phi_rate) * y +
                   (ct * cp * v.theta_rate - st * sp * v.phi_rate) * z;
  return {T(v.h - gp.depth - g.z), T(-v.zd - depth_rate - g.slope * x_rate)};
}

}  // namespace easy::foster_miller
