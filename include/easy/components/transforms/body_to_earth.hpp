#pragma once
/// EASY TR, vector transform from body to earth axes (seed Vol. II §3.5.20): "transform a set
/// of vector quantities from body axes to earth axes using roll, pitch, yaw angle inputs and
/// direct multiplication method". The direction cosine matrix of the 3-2-1 Euler angles is
/// formed in full and multiplied with the body-axis vector:
///
///   (XE, YE, ZE) = L_EB(φ, θ, ψ) · (XB, YB, ZB)        (L_EB: see frame_matrix.hpp)
///
/// Earth axes x north, y east, z down; body axes x forward, y right wing, z down. The angles
/// are in degrees at the ports (as the seed's other Jindivik components) and converted inside.
/// Assumption (the listing is lost): the standard aerospace 3-2-1 sequence (yaw, pitch, roll).
///
/// ports   in: phi, theta, psi [deg]; xb, yb, zb [any]    out: xe, ye, ze [any]
/// params  none

#include "easy/components/transforms/frame_matrix.hpp"
#include "easy/core/component.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class body_to_earth {
 public:
  static constexpr component_info info{"body_to_earth", "TR", "easy"};

  static constexpr input<"phi", "deg"> phi{};      // roll angle
  static constexpr input<"theta", "deg"> theta{};  // pitch angle
  static constexpr input<"psi", "deg"> psi{};      // yaw (heading) angle
  static constexpr input<"xb", "any"> xb{};
  static constexpr input<"yb", "any"> yb{};
  static constexpr input<"zb", "any"> zb{};
  static constexpr output<"xe", "any"> xe{};
  static constexpr output<"ye", "any"> ye{};
  static constexpr output<"ze", "any"> ze{};
  static constexpr port_list ports{phi, theta, psi, xb, yb, zb, xe, ye, ze};

  struct params {};
  static constexpr parameter_table<0> parameter_info{};

  explicit body_to_earth(const params& p = {}) : p_(p) {}
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    const matrix3<T> l = body_to_earth_matrix<T>(T(c[phi] * rad_per_deg), T(c[theta] * rad_per_deg),
                                                 T(c[psi] * rad_per_deg));
    const auto v = multiply(l, c[xb], c[yb], c[zb]);
    c[xe] = v[0];
    c[ye] = v[1];
    c[ze] = v[2];
  }

 private:
  params p_;
};

}  // namespace easy
