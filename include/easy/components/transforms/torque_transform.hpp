#pragma once
/// EASY XT, static transformation of torques between coordinate systems (seed Vol. II
/// §3.5.22: "static transformation on three vector quantities (torques) from one coordinate
/// system to another coordinate system using a matrix transformation technique"):
///
///   (MXB, MYB, MZB) = A · (MXA, MYA, MZA)
///
/// with a constant, invertible user matrix A (easy::frame_matrix, row by row), e.g.
/// frame_matrix<>::rotation(φ, θ, ψ). A changes the axes only: the torques stay about the same
/// point (moving the point adds r × F; see TG). XP (rate_transform.hpp) is the same operation
/// on angular rates (easy::frame_transform).
///
/// ports   in: mxa, mya, mza [ft*lb] (frame A)    out: mxb, myb, mzb [ft*lb] (frame B)
/// params  a11 .. a33 [1], the matrix A row by row (identity by default)

#include "easy/components/transforms/frame_matrix.hpp"
#include "easy/core/component.hpp"
#include "easy/core/fixed_string.hpp"

namespace easy {

/// Names and units of XT.
struct torque_quantity {
  static constexpr component_info info{"torque_transform", "XT", "easy"};
  static constexpr fixed_string unit = "ft*lb";
  static constexpr fixed_string in_x = "mxa", in_y = "mya", in_z = "mza";
  static constexpr fixed_string out_x = "mxb", out_y = "myb", out_z = "mzb";
};

template <class T = double>
using torque_transform = frame_transform<T, torque_quantity>;

}  // namespace easy
