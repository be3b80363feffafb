// ROTATE, COORDN, PROFILE, CLRNCE: the rotation is orthonormal with determinant 1 and matches
// the elementary rotations; the clearance and its rate match the TK periphery's height_of and a
// finite difference along a motion.
#include "easy/components/cushion/foster_miller/fm_ground.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "easy/components/cushion/detail/periphery.hpp"

namespace {

namespace fm = easy::foster_miller;
namespace dc = easy::detail::cushion;

TEST(FosterMillerGround, RotateIsAProperRotation) {
  const auto r = fm::rotate(0.3, -0.2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += r[k][i] * r[k][j];
      EXPECT_NEAR(s, i == j ? 1.0 : 0.0, 1e-15);
    }
  const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                     r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                     r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  EXPECT_NEAR(det, 1.0, 1e-15);
  // Nose up 90°: the body x axis points up (−z inertial); body z points forward.
  const auto up = fm::rotate(fm::rotate(easy::pi / 2, 0.0), 1.0, 0.0, 0.0);
  EXPECT_NEAR(up[2], -1.0, 1e-15);
  const auto fwd = fm::rotate(fm::rotate(easy::pi / 2, 0.0), 0.0, 0.0, 1.0);
  EXPECT_NEAR(fwd[0], 1.0, 1e-15);
  // Right wing down 90°: body y points down.
  const auto down = fm::rotate(fm::rotate(0.0, easy::pi / 2), 0.0, 1.0, 0.0);
  EXPECT_NEAR(down[2], 1.0, 1e-15);
}

TEST(FosterMillerGround, ClearanceMatchesThePeripheryAndItsRate) {
  easy::terrain_params<double> tp;
  tp.kind = easy::terrain_kind::sinusoid;
  tp.amplitude = 0.2;
  tp.wavelength = 30;
  tp.count = 0;
  const easy::terrain_profile<double> ground(tp);
  const fm::vehicle_pose<double> v{2.5, 1.2, 0.05, -0.03, 0.2, 0.1, 7.0, 20.0};
  const dc::body_motion<double> m{v.h, v.zd, v.theta_rate, v.phi_rate, v.x_run, v.u,
                                  {std::sin(v.theta), std::cos(v.theta), std::sin(v.phi), std::cos(v.phi)}};
  const double x = 4.0, y = -2.5, z = 1.1;
  const auto c = fm::clrnce(v, x, y, z, ground);
  const auto ref = dc::height_of(m, x, y, z, ground);
  EXPECT_NEAR(c.h, ref.h, 1e-14);
  // TK's rate keeps only the runway speed on the slope; on flat ground the two agree exactly.
  const easy::terrain_profile<double> flat{};
  EXPECT_NEAR(fm::clrnce(v, x, y, z, flat).hdot, dc::height_of(m, x, y, z, flat).hdot, 1e-13);
  EXPECT_GT(std::abs(c.hdot - ref.hdot), 1e-4);
  // Rate by a central difference along the motion (dt = 1e-5 s: error ~ dt² · h''' ~ 1e-9).
  const double dt = 1e-5;
  auto at = [&](double t) {
    fm::vehicle_pose<double> w = v;
    w.h = v.h - v.zd * t;
    w.theta = v.theta + v.theta_rate * t;
    w.phi = v.phi + v.phi_rate * t;
    w.x_run = v.x_run + v.u * t;
    return fm::clrnce(w, x, y, z, ground).h;
  };
  EXPECT_NEAR((at(dt) - at(-dt)) / (2 * dt), c.hdot, 1e-7);
  // COORDN: the ground point is the rotated body point; PROFILE flat by default.
  const auto gp = fm::coordn(v, x, y, z);
  const auto r = fm::rotate(fm::rotate(v.theta, v.phi), x, y, z);
  EXPECT_NEAR(gp.x, v.x_run + r[0], 1e-14);
  EXPECT_EQ(fm::profile(easy::terrain_profile<double>{}, 12.0).z, 0.0);
}

}  // namespace
