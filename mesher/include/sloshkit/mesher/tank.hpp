#pragma once
// Tank geometry: a circular cylinder closed by two heads of revolution (or a sphere), described by
// its meridian profile rho(s), the inside radius at axial position s from the tank centre.
//
// Torispherical head (crown/dish radius L, knuckle radius r, cylinder radius R; a = R - r,
// c = sqrt((L - r)^2 - a^2)), z = height above the tangent line:
//   knuckle 0 <= z <= z_t: rho = a + sqrt(r^2 - z^2);  crown z_t <= z <= h: rho = sqrt(L^2 - (z +
//   c)^2) depth h = L - c, z_t = r sin(phi_t), phi_t = pi/2 - asin(a / (L - r)) V_head = pi [a^2
//   z_t + a (z_t sqrt(r^2 - z_t^2) + r^2 asin(z_t / r)) + r^2 z_t - z_t^3 / 3]
//            + pi H^2 (3 L - H) / 3,  H = h - z_t
// (ASME BPVC VIII-1 UG-32 flanged-and-dished head; closed form derived in docs/benchmarks.md
// section 6.) Ellipsoidal head of depth b: rho = R sqrt(1 - (z / b)^2), V = 2/3 pi R^2 b;
// hemisphere b = R.

#include <Eigen/Core>

#include <array>

namespace sloshkit::mesher {

/// Body axis the tank's symmetry axis lies along.
enum class TankAxis { x = 0, y = 1, z = 2 };

/// Which end of the tank a head closes: `lower` at the -axis end, `upper` at the +axis end.
enum class TankEnd { lower = 0, upper = 1 };

enum class HeadKind {
  torispherical, ///< knuckle torus + spherical crown; radii given as factors of D
  hemispherical, ///< half sphere of radius D/2
  ellipsoidal,   ///< half ellipsoid of revolution, depth = depth_factor * D (2:1 head: 0.25)
  flat           ///< flat end plate, depth 0
};

/// Shape of one head. Factors multiply the cylinder's inside diameter D.
struct HeadSpec {
  HeadKind kind = HeadKind::torispherical;
  double dish_radius_factor = 1.0; ///< torispherical: crown (dish) radius L / D, >= 0.5
  double knuckle_radius_factor =
      0.06;                   ///< torispherical: knuckle radius r / D, in (0, 0.5) and < L / D
  double depth_factor = 0.25; ///< ellipsoidal: head depth / D, in (0, 0.5]
};

HeadSpec asme_flanged_and_dished_head();   ///< torispherical L = 1.0 D, r = 0.06 D
HeadSpec ten_percent_torispherical_head(); ///< torispherical L = 1.0 D, r = 0.1 D (Kloepper)
HeadSpec korbbogen_head();                 ///< torispherical L = 0.8 D, r = 0.154 D (DIN 28013)
HeadSpec torispherical_head(double dish_radius_factor, double knuckle_radius_factor);
HeadSpec hemispherical_head();
HeadSpec ellipsoidal_2_to_1_head(); ///< depth D / 4
HeadSpec flat_head();

/// Inside dimensions of a tank, SI units. The centre is the midpoint of the straight section.
struct TankSpec {
  double inside_diameter = 0.0; ///< D, m, > 0
  double straight_length = 0.0; ///< cylinder length between the tangent lines, m, >= 0
  HeadSpec lower_head = asme_flanged_and_dished_head();
  HeadSpec upper_head = asme_flanged_and_dished_head();
  TankAxis axis = TankAxis::x;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(); ///< body-frame position, m
};

/// A sphere of the given inside diameter: straight length 0 closed by two hemispherical heads.
TankSpec sphere_tank_spec(double inside_diameter, const Eigen::Vector3d& centre);

/// Derived, validated geometry of one head (all lengths in m, measured from the tangent plane).
struct HeadGeometry {
  HeadKind kind = HeadKind::flat;
  double depth = 0.0;  ///< tangent plane to apex
  double volume = 0.0; ///< volume enclosed between the tangent plane and the head
  // Torispherical (hemispherical: crown only, knuckle_height = 0, crown_radius = R,
  // crown_centre_offset = 0).
  double crown_radius = 0.0;          ///< L
  double knuckle_radius = 0.0;        ///< r
  double knuckle_centre_radius = 0.0; ///< a = R - r
  double crown_centre_offset = 0.0;   ///< c: crown centre lies c below the tangent plane
  double knuckle_height =
      0.0; ///< z_t, height of the knuckle-crown tangency above the tangent plane
  double knuckle_crown_radius = 0.0; ///< rho_t, radius at the tangency
  // Ellipsoidal: semi-axes R (radial) and depth (axial).
};

/// A validated tank. Construction throws std::invalid_argument naming the bad input and the allowed
/// range (non-positive diameter, negative straight length, knuckle radius >= dish radius, dish
/// radius below the tank radius, head deeper than the tank radius, non-finite values ...).
///
/// Local coordinates: s = axial position from the centre along +axis; the profile radius rho(s) is
/// the inside radius of the cross-section at s, 0 outside [lower_end(), upper_end()].
class Tank {
 public:
  explicit Tank(const TankSpec& spec);

  const TankSpec& spec() const { return spec_; }
  double radius() const { return 0.5 * spec_.inside_diameter; }
  int axis_index() const { return static_cast<int>(spec_.axis); }
  Eigen::Vector3d axis_direction() const { return Eigen::Vector3d::Unit(axis_index()); }
  const HeadGeometry& head(TankEnd end) const { return heads_[static_cast<int>(end)]; }

  double head_depth(TankEnd end) const { return head(end).depth; }
  double head_volume(TankEnd end) const { return head(end).volume; }
  double cylinder_volume() const;
  double volume() const; ///< exact enclosed volume, m^3
  double overall_length() const { return upper_end() - lower_end(); }
  double lower_end() const { return -0.5 * spec_.straight_length - head_depth(TankEnd::lower); }
  double upper_end() const { return 0.5 * spec_.straight_length + head_depth(TankEnd::upper); }

  /// Inside radius at axial position s (m from the centre); 0 outside the tank.
  double profile_radius(double axial) const;
  /// Exact volume of the part of the tank with axial coordinate below `axial`.
  double volume_below_axial(double axial) const;
  /// Signed distance to the wall: negative inside, positive outside, m (exact, in the meridian
  /// plane).
  double signed_distance(const Eigen::Vector3d& point) const;
  bool contains(const Eigen::Vector3d& point) const;

  /// Axial coordinate s of a body-frame point, and its two transverse coordinates (p, q) along the
  /// body axes (axis + 1) % 3 and (axis + 2) % 3, all relative to the centre.
  Eigen::Vector3d to_local(const Eigen::Vector3d& point) const;
  Eigen::Vector3d to_body(const Eigen::Vector3d& local) const;

 private:
  TankSpec spec_;
  std::array<HeadGeometry, 2> heads_;
};

/// Radius of a head's profile at height z above its tangent plane (0 <= z <= depth), m.
double head_radius_at_height(const HeadGeometry& head, double cylinder_radius, double height);
/// Height above the tangent plane where the head's radius equals rho (0 <= rho <= R), m.
double head_height_at_radius(const HeadGeometry& head, double cylinder_radius, double rho);
/// Volume of the head between its tangent plane and height z, m^3.
double head_volume_below_height(const HeadGeometry& head, double cylinder_radius, double height);

} // namespace sloshkit::mesher
