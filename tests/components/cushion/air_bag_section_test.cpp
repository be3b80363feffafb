// ICFSB, ICLSB (easy::air_bag_free_shape, easy::air_bag_loaded_shape): membrane checks
// (length, attachments on their circles, symmetry, continuity at touchdown, Green's-theorem
// area against a fine polygon), the closed-form free arc, the friction law eq. B1 against the
// force balance of the hard structure, the lateral shift bounded by the friction limit, errors.
#include "easy/components/cushion/air_bag_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using easy::air_bag_shape;
using easy::trunk_section;
constexpr double pi = 3.14159265358979323846;

// A bag hung from level attachments 1 ft apart, l = 3 ft (symmetric).
trunk_section bag() {
  return {.length = 3.0, .outer_y = 0.5, .outer_z = 0.0, .inner_y = -0.5, .inner_z = 0.0,
          .name = "bag"};
}
// An asymmetric bag: B 0.2 ft higher than A.
trunk_section skew() {
  return {.length = 3.0, .outer_y = 0.6, .outer_z = 0.2, .inner_y = -0.4, .inner_z = 0.0,
          .name = "skew"};
}

// Angle swept from the bottom tangent point of a circle (centre cy, cz) to (y, z), on the
// outboard (+1) or inboard (-1) side, in [0, 2 pi).
double swept(double cy, double cz, double y, double z, double side) {
  double a = std::atan2(side * (y - cy), z - cz);
  if (a < 0) a += 2 * pi;
  return a;
}

struct rebuilt {
  double oy, oz, iy, iz, to, ti;  // circle centres and swept angles, from the outputs only
};
rebuilt rebuild(const trunk_section& s, const air_bag_shape& r) {
  rebuilt c{r.outer_edge_y, r.height - r.outer_radius, r.inner_edge_y, r.height - r.inner_radius, 0, 0};
  c.to = swept(c.oy, c.oz, s.outer_y, s.outer_z, +1);
  c.ti = swept(c.iy, c.iz, s.inner_y, s.inner_z, -1);
  return c;
}

// A and B on their circles and arcs + footprint of length l: to 1e-10 l (the solver stops at
// 1e-13 l; the reconstruction through atan2 loses a few digits).
void expect_membrane(const trunk_section& s, const air_bag_shape& r) {
  const rebuilt c = rebuild(s, r);
  const double tol = 1e-10 * s.length;
  EXPECT_NEAR(std::hypot(s.outer_y - c.oy, s.outer_z - c.oz), r.outer_radius, tol);
  EXPECT_NEAR(std::hypot(s.inner_y - c.iy, s.inner_z - c.iz), r.inner_radius, tol);
  EXPECT_NEAR(r.outer_radius * c.to + r.inner_radius * c.ti + r.footprint, s.length, tol);
  EXPECT_NEAR(r.outer_edge_y - r.inner_edge_y, r.footprint, tol);
}

// The area by a polygon of 20,000 points along the rebuilt arcs, footprint and chord.
double polygon_area(const trunk_section& s, const air_bag_shape& r) {
  const rebuilt c = rebuild(s, r);
  std::vector<std::pair<double, double>> p;
  const int n = 10000;
  for (int k = 0; k <= n; ++k) {  // A down the outer arc to the footprint's outer end
    const double a = c.to * (1 - double(k) / n);
    p.emplace_back(c.oy + r.outer_radius * std::sin(a), c.oz + r.outer_radius * std::cos(a));
  }
  for (int k = 0; k <= n; ++k) {  // from the footprint's inner end up to B
    const double a = c.ti * double(k) / n;
    p.emplace_back(c.iy - r.inner_radius * std::sin(a), c.iz + r.inner_radius * std::cos(a));
  }
  double area = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& [y0, z0] = p[k];
    const auto& [y1, z1] = p[(k + 1) % p.size()];
    area += 0.5 * (y0 * z1 - y1 * z0);
  }
  return std::abs(area);
}

// ---- ICFSB -----------------------------------------------------------------------------------

// The free bag is the circular arc of length l through A and B: chord c = 2 R sin(a),
// l = 2 R a, area = R^2 (2a - sin 2a)/2, depth H = R (1 - cos a) below the attachments (level).
TEST(AirBagSection, FreeShapeIsTheClosedFormArc) {
  const auto s = bag();
  const auto r = easy::air_bag_free_shape(s);
  double lo = 0, hi = pi;  // sin(a)/a = c/l
  for (int k = 0; k < 200; ++k) {
    const double a = 0.5 * (lo + hi);
    (std::sin(a) / a > 1.0 / 3.0 ? lo : hi) = a;
  }
  const double a = 0.5 * (lo + hi), R = 1.5 / a;
  EXPECT_FALSE(r.contact);
  EXPECT_NEAR(r.outer_radius, R, 1e-12);
  EXPECT_NEAR(r.inner_radius, R, 1e-12);
  EXPECT_NEAR(r.free_height, R * (1 - std::cos(a)), 1e-12);
  EXPECT_NEAR(r.area, 0.5 * R * R * (2 * a - std::sin(2 * a)), 1e-12);
  EXPECT_NEAR(r.footprint_center_y, 0.0, 1e-12);  // symmetric
  EXPECT_DOUBLE_EQ(r.footprint, 0.0);
}

// The compressions tested stop where the frictionless spans sweep about 2.9 rad: as the sweep
// approaches pi the bag's lateral stiffness vanishes (the antisymmetric mode of the Newton
// matrix scales with sin of the sweep), and beyond it the symmetric shape bifurcates; the
// header documents the limit.

// ---- ICLSB without friction -----------------------------------------------------------------

TEST(AirBagSection, LoadedShapesSatisfyTheMembraneEquations) {
  for (const auto& s : {bag(), skew()}) {
    const double H = easy::air_bag_free_shape(s).free_height;
    for (double f : {0.98, 0.9, 0.8, 0.7}) {  // spans sweep < 2.9 rad (see below)
      const double z0 = std::max(s.outer_z, s.inner_z) + f * (H - std::max(s.outer_z, s.inner_z));
      for (double mut : {0.0, 0.3, -0.3}) {
        const auto r = easy::air_bag_loaded_shape(s, z0, mut);
        ASSERT_TRUE(r.contact);
        expect_membrane(s, r);
        // Green's theorem against the polygon: the polygon's error is ~ l^2 (pi/n)^2/12 ~ 1e-8.
        EXPECT_NEAR(r.area, polygon_area(s, r), 1e-7) << s.name << " f " << f << " mut " << mut;
      }
    }
  }
}

// Without friction both spans have one radius, and a symmetric bag has a centred footprint.
TEST(AirBagSection, FrictionlessSymmetricBagIsSymmetric) {
  const auto r = easy::air_bag_loaded_shape(bag(), 0.6, 0.0);
  EXPECT_NEAR(r.inner_radius, r.outer_radius, 1e-12);
  EXPECT_NEAR(r.footprint_center_y, 0.0, 1e-12);
  EXPECT_NEAR(r.outer_angle, r.inner_angle, 1e-12);
  EXPECT_NEAR(r.footprint_s_begin + r.footprint_s_end, 3.0, 1e-12);  // centred on the membrane
}

// b -> 0 and the area -> the free area as Z0 -> H (continuity at touchdown): b grows like
// sqrt(H - Z0) for a circle, so at 1e-8 ft of penetration b ~ 1e-4 ft.
TEST(AirBagSection, ContinuousAtTouchdown) {
  for (const auto& s : {bag(), skew()}) {
    const auto f = easy::air_bag_free_shape(s);
    const auto r = easy::air_bag_loaded_shape(s, f.free_height - 1e-8, 0.0);
    EXPECT_LT(r.footprint, 1e-3);
    EXPECT_NEAR(r.area, f.area, 1e-6);
    EXPECT_NEAR(r.outer_radius, f.outer_radius, 1e-6);
    const auto above = easy::air_bag_loaded_shape(s, f.free_height + 0.1, 0.3);
    EXPECT_FALSE(above.contact);
    EXPECT_DOUBLE_EQ(above.area, f.area);
    EXPECT_DOUBLE_EQ(above.friction_ratio, 0.0);
  }
}

// ---- friction (eq. B1) ------------------------------------------------------------------------

// The hard structure's loads per ft and per unit pressure from the shape's own tensions and
// angles: the membrane pulls at A along (-cos t_o, sin t_o) R_o and at B along (cos t_i,
// sin t_i) R_i, and the air pushes the chord BA with (z_A - z_B, y_B - y_A). Their sum must be
// (MUT b, -b): the ground's lateral and vertical reaction (massless bag). 1e-10: rounding of
// the rebuilt angles.
TEST(AirBagSection, HardStructureCarriesTheGroundReaction) {
  for (const auto& s : {bag(), skew()}) {
    for (double mut : {-0.5, -0.2, 0.0, 0.2, 0.5}) {
      const auto r = easy::air_bag_loaded_shape(s, 0.5 * (easy::air_bag_free_shape(s).free_height + 0.2), mut);
      const rebuilt c = rebuild(s, r);
      const double fy = -r.outer_radius * std::cos(c.to) + r.inner_radius * std::cos(c.ti) +
                        (s.outer_z - s.inner_z);
      const double fz = r.outer_radius * std::sin(c.to) + r.inner_radius * std::sin(c.ti) +
                        (s.inner_y - s.outer_y);
      EXPECT_NEAR(fy, mut * r.footprint, 1e-10) << s.name << " " << mut;
      EXPECT_NEAR(fz, -r.footprint, 1e-10);
      EXPECT_NEAR(r.inner_radius - r.outer_radius, mut * r.footprint, 1e-12);
    }
  }
}

// The mirror image of a symmetric bag at -MUT is the bag at MUT.
TEST(AirBagSection, FrictionMirrorSymmetry) {
  const auto p = easy::air_bag_loaded_shape(bag(), 0.85, 0.4);
  const auto n = easy::air_bag_loaded_shape(bag(), 0.85, -0.4);
  EXPECT_NEAR(p.footprint, n.footprint, 1e-12);
  EXPECT_NEAR(p.area, n.area, 1e-12);
  EXPECT_NEAR(p.footprint_center_y, -n.footprint_center_y, 1e-12);
  EXPECT_NEAR(p.outer_radius, n.inner_radius, 1e-12);
  EXPECT_GT(std::abs(p.footprint_center_y), 1e-3);  // friction does shift the footprint
}

// The friction law limits the lateral movement: the footprint's shift against the hard
// structure is monotone in MUT, so with |MUT| <= mu it stays between the shifts at -mu and +mu,
// and that range shrinks to nothing at touchdown (a bag that barely touches carries no lateral
// force). A positive MUT (ground pushing the bag outboard) moves the footprint inboard relative
// to the structure... the sign is whatever the geometry says; the test checks monotonicity.
TEST(AirBagSection, LateralShiftIsBoundedByTheFrictionLimit) {
  const auto s = skew();
  const double H = easy::air_bag_free_shape(s).free_height;
  const double mu = 0.6;
  double range_deep = 0, range_light = 0;
  for (double z0 : {0.5 * (H + 0.2), H - 1e-3}) {
    double prev = -HUGE_VAL, sign = 0;
    std::vector<double> shifts;
    for (double mut = -mu; mut <= mu + 1e-12; mut += 0.1) {
      const double y = easy::air_bag_loaded_shape(s, z0, mut).footprint_center_y;
      shifts.push_back(y);
      if (prev != -HUGE_VAL) {
        const double d = y - prev;
        if (sign == 0) sign = d > 0 ? 1 : -1;
        EXPECT_GT(sign * d, 0) << "not monotone at MUT " << mut;
      }
      prev = y;
    }
    const double range = std::abs(shifts.back() - shifts.front());
    (z0 < H - 0.01 ? range_deep : range_light) = range;
  }
  EXPECT_GT(range_deep, 1e-2);
  EXPECT_LT(range_light, 0.05 * range_deep);
}

// ---- errors ----------------------------------------------------------------------------------

TEST(AirBagSection, RejectsBadInput) {
  auto s = bag();
  s.length = 0.9;  // shorter than the 1 ft chord
  try {
    (void)easy::air_bag_free_shape(s);
    FAIL();
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.component(), "air_bag_section (ICB)");
    EXPECT_EQ(e.instance(), "bag");
    EXPECT_EQ(e.parameter(), "length");
    EXPECT_EQ(e.value(), "0.9");
  }
  try {
    (void)easy::air_bag_loaded_shape(bag(), 0.5, 1.5);
    FAIL();
  } catch (const easy::parameter_error& e) {
    EXPECT_EQ(e.parameter(), "friction_ratio");
    EXPECT_EQ(e.value(), "1.5");
    EXPECT_NE(e.rule().find("[-1, 1]"), std::string::npos);
  }
  EXPECT_THROW((void)easy::air_bag_loaded_shape(bag(), -0.1, 0.0), easy::parameter_error);
  EXPECT_THROW((void)easy::air_bag_loaded_shape(bag(), std::nan(""), 0.0), easy::parameter_error);
}

}  // namespace
