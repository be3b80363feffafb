#pragma once
/// EASY XP, static transformation of angular rates between coordinate systems (seed Vol. II
/// §3.5.21: "static transformation on three vector quantities (angular rates) from one
/// coordinate system to another coordinate system using a matrix transformation technique"):
///
///   (PB, QB, RB) = A · (PA, QA, RA)
///
/// with a constant user matrix A (easy::frame_matrix, row by row), e.g. from Euler angles with
/// frame_matrix<>::rotation(φ, θ, ψ); body to stability axes at angle of attack α is
/// rotation(0, −α, 0). "Static": A does not change during a run. A must be invertible; it need
/// not be orthonormal (the seed does not restrict it), though a change of Cartesian frame is.
/// XT (torque_transform.hpp) is the same operation on torques (easy::frame_transform).
///
/// ports   in: pa, qa, ra [deg/s] (frame A)    out: pb, qb, rb [deg/s] (frame B)
/// params  a11 .. a33 [1], the matrix A row by row (identity by default)

#include "easy/components/transforms/frame_matrix.hpp"
#include "easy/core/component.hpp"
#include "easy/core/fixed_string.hpp"

namespace easy {

/// Names and units of XP.
struct angular_rate_quantity {
  static constexpr component_info info{"rate_transform", "XP", "easy"};
  static constexpr fixed_string unit = "deg/s";
  static constexpr fixed_string in_x = "pa", in_y = "qa", in_z = "ra";
  static constexpr fixed_string out_x = "pb", out_y = "qb", out_z = "rb";
};

template <class T = double>
using rate_transform = frame_transform<T, angular_rate_quantity>;

}  // namespace easy
