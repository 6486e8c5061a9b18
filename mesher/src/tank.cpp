// Tank geometry: head profiles, exact volumes and the signed distance to the wall.
// Closed forms: docs/benchmarks.md section 6 (torispherical head; knuckle torus + spherical cap),
// the ellipsoid/sphere volumes 2/3 pi R^2 b. The signed distance is computed in the meridian
// half-plane (rho, s): for a surface of revolution the nearest wall point of x lies in x's own
// meridian plane.

#include "sloshkit/mesher/tank.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sloshkit::mesher {
namespace {

constexpr double pi = 3.14159265358979323846;

std::string end_name(TankEnd end) {
  return end == TankEnd::lower ? "lower_head" : "upper_head";
}

[[noreturn]] void bad_head(TankEnd end, const std::string& what) {
  throw std::invalid_argument("tank " + end_name(end) + ": " + what);
}

std::string number(double value) {
  std::ostringstream text;
  text.precision(12);
  text << value;
  return text.str();
}

HeadGeometry make_head(const HeadSpec& spec, double diameter, TankEnd end) {
  const double big_r = 0.5 * diameter;
  HeadGeometry head;
  head.kind = spec.kind;
  switch (spec.kind) {
  case HeadKind::flat:
    return head;
  case HeadKind::hemispherical:
    head.depth = big_r;
    head.volume = 2.0 / 3.0 * pi * big_r * big_r * big_r;
    head.crown_radius = big_r;
    head.knuckle_crown_radius = big_r;
    return head;
  case HeadKind::ellipsoidal: {
    const double factor = spec.depth_factor;
    if (!std::isfinite(factor) || !(factor > 0.0) || factor > 0.5) {
      bad_head(end, "ellipsoidal depth_factor (head depth / D) = " + number(factor) +
                        " is not allowed: it must be in (0, 0.5] (a head deeper than the tank "
                        "radius is not a head; 2:1 ellipsoidal is 0.25)");
    }
    head.depth = factor * diameter;
    head.volume = 2.0 / 3.0 * pi * big_r * big_r * head.depth;
    return head;
  }
  case HeadKind::torispherical: {
    const double dish = spec.dish_radius_factor;
    const double knuckle = spec.knuckle_radius_factor;
    if (!std::isfinite(dish) || !std::isfinite(knuckle) || !(dish > 0.0) || !(knuckle > 0.0)) {
      bad_head(end, "torispherical dish_radius_factor = " + number(dish) +
                        " and knuckle_radius_factor = " + number(knuckle) +
                        " must both be positive and finite");
    }
    if (!(knuckle < dish)) {
      bad_head(end, "knuckle radius (" + number(knuckle) +
                        " D) must be smaller than the dish radius (" + number(dish) + " D)");
    }
    if (!(knuckle < 0.5)) {
      bad_head(end, "knuckle radius (" + number(knuckle) +
                        " D) must be smaller than the tank radius (0.5 D)");
    }
    if (dish < 0.5) {
      bad_head(end, "dish radius (" + number(dish) +
                        " D) must be at least the tank radius (0.5 D): a smaller crown cannot meet "
                        "the knuckle, the head would be deeper than the tank radius");
    }
    const double crown = dish * diameter;
    const double r = knuckle * diameter;
    const double a = big_r - r;
    const double c = std::sqrt(std::max(0.0, (crown - r) * (crown - r) - a * a));
    head.crown_radius = crown;
    head.knuckle_radius = r;
    head.knuckle_centre_radius = a;
    head.crown_centre_offset = c;
    head.depth = crown - c;
    head.knuckle_height = r * c / (crown - r);
    head.knuckle_crown_radius = a + r * a / (crown - r);
    head.volume = head_volume_below_height(head, big_r, head.depth);
    return head;
  }
  }
  bad_head(end, "unknown head kind");
}

// Distance from (rho, z) to the circular arc of centre (centre_rho, centre_z), radius `radius`,
// between polar angles angle_from <= angle_to (measured from the +rho direction toward +z).
double distance_to_arc(double rho, double z, double centre_rho, double centre_z, double radius,
                       double angle_from, double angle_to) {
  const double dr = rho - centre_rho;
  const double dz = z - centre_z;
  const double angle = std::atan2(dz, dr);
  if (angle >= angle_from && angle <= angle_to) {
    return std::abs(std::hypot(dr, dz) - radius);
  }
  const double d_from = std::hypot(rho - centre_rho - radius * std::cos(angle_from),
                                   z - centre_z - radius * std::sin(angle_from));
  const double d_to = std::hypot(rho - centre_rho - radius * std::cos(angle_to),
                                 z - centre_z - radius * std::sin(angle_to));
  return std::min(d_from, d_to);
}

// Distance from (rho, z) to the segment between (rho0, z0) and (rho1, z1).
double distance_to_segment(double rho, double z, double rho0, double z0, double rho1, double z1) {
  const double er = rho1 - rho0;
  const double ez = z1 - z0;
  const double length2 = er * er + ez * ez;
  const double t =
      length2 > 0.0 ? std::clamp(((rho - rho0) * er + (z - z0) * ez) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(rho - rho0 - t * er, z - z0 - t * ez);
}

// Distance from (rho, z) to the ellipse quadrant (R cos t, b sin t), 0 <= t <= pi/2: the squared
// distance is sampled, and the best sample's bracket refined by golden-section search (the minimum
// is quadratic, so the distance is exact to round-off although t is only found to sqrt(eps)).
double distance_to_ellipse_quadrant(double rho, double z, double big_r, double b) {
  const auto squared = [&](double t) {
    const double dr = rho - big_r * std::cos(t);
    const double dz = z - b * std::sin(t);
    return dr * dr + dz * dz;
  };
  constexpr int samples = 64;
  const double step = 0.5 * pi / samples;
  int best = 0;
  for (int i = 1; i <= samples; ++i) {
    if (squared(i * step) < squared(best * step)) {
      best = i;
    }
  }
  double lo = std::max(0, best - 1) * step;
  double hi = std::min(samples, best + 1) * step;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - golden * (hi - lo);
  double x2 = lo + golden * (hi - lo);
  double f1 = squared(x1);
  double f2 = squared(x2);
  for (int iteration = 0; iteration < 100 && hi - lo > 1e-15; ++iteration) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - golden * (hi - lo);
      f1 = squared(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + golden * (hi - lo);
      f2 = squared(x2);
    }
  }
  return std::sqrt(std::min({f1, f2, squared(lo), squared(hi), squared(best * step)}));
}

// Distance from (rho, z) (z above the tangent plane) to a head's profile, the tangent-plane circle
// included; flat heads are the disk segment z = 0, 0 <= rho <= R.
double distance_to_head(const HeadGeometry& head, double big_r, double rho, double z) {
  switch (head.kind) {
  case HeadKind::flat:
    return distance_to_segment(rho, z, 0.0, 0.0, big_r, 0.0);
  case HeadKind::hemispherical:
    return distance_to_arc(rho, z, 0.0, 0.0, big_r, 0.0, 0.5 * pi);
  case HeadKind::ellipsoidal:
    return distance_to_ellipse_quadrant(rho, z, big_r, head.depth);
  case HeadKind::torispherical: {
    const double knuckle_angle =
        std::atan2(head.knuckle_height, head.knuckle_crown_radius - head.knuckle_centre_radius);
    const double crown_angle =
        std::atan2(head.knuckle_height + head.crown_centre_offset, head.knuckle_crown_radius);
    return std::min(distance_to_arc(rho, z, head.knuckle_centre_radius, 0.0, head.knuckle_radius,
                                    0.0, knuckle_angle),
                    distance_to_arc(rho, z, 0.0, -head.crown_centre_offset, head.crown_radius,
                                    crown_angle, 0.5 * pi));
  }
  }
  return std::numeric_limits<double>::infinity();
}

} // namespace

HeadSpec asme_flanged_and_dished_head() {
  return torispherical_head(1.0, 0.06);
}
HeadSpec ten_percent_torispherical_head() {
  return torispherical_head(1.0, 0.1);
}
HeadSpec korbbogen_head() {
  return torispherical_head(0.8, 0.154);
}
HeadSpec torispherical_head(double dish_radius_factor, double knuckle_radius_factor) {
  HeadSpec head;
  head.kind = HeadKind::torispherical;
  head.dish_radius_factor = dish_radius_factor;
  head.knuckle_radius_factor = knuckle_radius_factor;
  return head;
}
HeadSpec hemispherical_head() {
  HeadSpec head;
  head.kind = HeadKind::hemispherical;
  return head;
}
HeadSpec ellipsoidal_2_to_1_head() {
  HeadSpec head;
  head.kind = HeadKind::ellipsoidal;
  head.depth_factor = 0.25;
  return head;
}
HeadSpec flat_head() {
  HeadSpec head;
  head.kind = HeadKind::flat;
  return head;
}

TankSpec sphere_tank_spec(double inside_diameter, const Eigen::Vector3d& centre) {
  TankSpec spec;
  spec.inside_diameter = inside_diameter;
  spec.straight_length = 0.0;
  spec.lower_head = hemispherical_head();
  spec.upper_head = hemispherical_head();
  spec.centre = centre;
  return spec;
}

double head_radius_at_height(const HeadGeometry& head, double cylinder_radius, double height) {
  const double z = std::clamp(height, 0.0, head.depth);
  switch (head.kind) {
  case HeadKind::flat:
    return cylinder_radius;
  case HeadKind::hemispherical:
    return std::sqrt(std::max(0.0, (cylinder_radius - z) * (cylinder_radius + z)));
  case HeadKind::ellipsoidal: {
    const double u = z / head.depth;
    return cylinder_radius * std::sqrt(std::max(0.0, (1.0 - u) * (1.0 + u)));
  }
  case HeadKind::torispherical:
    if (z <= head.knuckle_height) {
      return head.knuckle_centre_radius +
             std::sqrt(std::max(0.0, (head.knuckle_radius - z) * (head.knuckle_radius + z)));
    } else {
      const double w = z + head.crown_centre_offset;
      return std::sqrt(std::max(0.0, (head.crown_radius - w) * (head.crown_radius + w)));
    }
  }
  return 0.0;
}

double head_height_at_radius(const HeadGeometry& head, double cylinder_radius, double rho) {
  const double r = std::clamp(rho, 0.0, cylinder_radius);
  switch (head.kind) {
  case HeadKind::flat:
    return 0.0;
  case HeadKind::hemispherical:
    return std::sqrt(std::max(0.0, (cylinder_radius - r) * (cylinder_radius + r)));
  case HeadKind::ellipsoidal: {
    const double u = r / cylinder_radius;
    return head.depth * std::sqrt(std::max(0.0, (1.0 - u) * (1.0 + u)));
  }
  case HeadKind::torispherical:
    if (r >= head.knuckle_crown_radius) {
      const double d = r - head.knuckle_centre_radius;
      return std::min(head.knuckle_height, std::sqrt(std::max(0.0, (head.knuckle_radius - d) *
                                                                       (head.knuckle_radius + d))));
    } else {
      const double z = std::sqrt(std::max(0.0, (head.crown_radius - r) * (head.crown_radius + r))) -
                       head.crown_centre_offset;
      return std::clamp(z, head.knuckle_height, head.depth);
    }
  }
  return 0.0;
}

double head_volume_below_height(const HeadGeometry& head, double cylinder_radius, double height) {
  const double z = std::clamp(height, 0.0, head.depth);
  const double big_r2 = cylinder_radius * cylinder_radius;
  switch (head.kind) {
  case HeadKind::flat:
    return 0.0;
  case HeadKind::hemispherical:
    return pi * (big_r2 * z - z * z * z / 3.0);
  case HeadKind::ellipsoidal: {
    const double b = head.depth;
    return pi * big_r2 * (z - z * z * z / (3.0 * b * b));
  }
  case HeadKind::torispherical: {
    // Knuckle: int_0^zk pi (a + sqrt(r^2 - t^2))^2 dt; crown: int pi (L^2 - (t + c)^2) dt.
    const double a = head.knuckle_centre_radius;
    const double r = head.knuckle_radius;
    const double zk = std::min(z, head.knuckle_height);
    const double knuckle =
        pi * (a * a * zk + a * (zk * std::sqrt((r - zk) * (r + zk)) + r * r * std::asin(zk / r)) +
              r * r * zk - zk * zk * zk / 3.0);
    if (z <= head.knuckle_height) {
      return knuckle;
    }
    // Spherical cap difference written as pi [L^2 t - (t + c)^3 / 3] between z_t and z.
    const double c = head.crown_centre_offset;
    const double l2 = head.crown_radius * head.crown_radius;
    const double w0 = head.knuckle_height + c;
    const double w1 = z + c;
    const double crown =
        pi * (l2 * (z - head.knuckle_height) - (w1 - w0) * (w1 * w1 + w1 * w0 + w0 * w0) / 3.0);
    return knuckle + crown;
  }
  }
  return 0.0;
}

Tank::Tank(const TankSpec& spec) : spec_(spec) {
  if (!std::isfinite(spec.inside_diameter) || !(spec.inside_diameter > 0.0)) {
    throw std::invalid_argument("tank inside_diameter = " + number(spec.inside_diameter) +
                                " m is not allowed: it must be a positive length");
  }
  if (!std::isfinite(spec.straight_length) || spec.straight_length < 0.0) {
    throw std::invalid_argument("tank straight_length = " + number(spec.straight_length) +
                                " m is not allowed: it must be >= 0 (0 joins the heads directly)");
  }
  if (!spec.centre.allFinite()) {
    throw std::invalid_argument("tank centre must be a finite point");
  }
  const int axis = static_cast<int>(spec.axis);
  if (axis < 0 || axis > 2) {
    throw std::invalid_argument("tank axis must be x, y or z");
  }
  heads_[0] = make_head(spec.lower_head, spec.inside_diameter, TankEnd::lower);
  heads_[1] = make_head(spec.upper_head, spec.inside_diameter, TankEnd::upper);
  if (!(overall_length() > 0.0)) {
    throw std::invalid_argument(
        "tank straight_length = 0 with two flat heads encloses no volume: give a positive "
        "straight_length or curved heads");
  }
}

double Tank::cylinder_volume() const {
  return pi * radius() * radius() * spec_.straight_length;
}

double Tank::volume() const {
  return cylinder_volume() + heads_[0].volume + heads_[1].volume;
}

double Tank::profile_radius(double axial) const {
  const double half = 0.5 * spec_.straight_length;
  if (axial < lower_end() || axial > upper_end()) {
    return 0.0;
  }
  if (axial > half) {
    return head_radius_at_height(heads_[1], radius(), axial - half);
  }
  if (axial < -half) {
    return head_radius_at_height(heads_[0], radius(), -half - axial);
  }
  return radius();
}

double Tank::volume_below_axial(double axial) const {
  const double half = 0.5 * spec_.straight_length;
  if (axial <= lower_end()) {
    return 0.0;
  }
  if (axial < -half) {
    return heads_[0].volume - head_volume_below_height(heads_[0], radius(), -half - axial);
  }
  if (axial <= half) {
    return heads_[0].volume + pi * radius() * radius() * (axial + half);
  }
  if (axial < upper_end()) {
    return heads_[0].volume + cylinder_volume() +
           head_volume_below_height(heads_[1], radius(), axial - half);
  }
  return volume();
}

Eigen::Vector3d Tank::to_local(const Eigen::Vector3d& point) const {
  const int a = axis_index();
  const Eigen::Vector3d d = point - spec_.centre;
  return Eigen::Vector3d(d[a], d[(a + 1) % 3], d[(a + 2) % 3]);
}

Eigen::Vector3d Tank::to_body(const Eigen::Vector3d& local) const {
  const int a = axis_index();
  Eigen::Vector3d d;
  d[a] = local[0];
  d[(a + 1) % 3] = local[1];
  d[(a + 2) % 3] = local[2];
  return spec_.centre + d;
}

bool Tank::contains(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d local = to_local(point);
  if (local[0] < lower_end() || local[0] > upper_end()) {
    return false;
  }
  return std::hypot(local[1], local[2]) <= profile_radius(local[0]);
}

double Tank::signed_distance(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d local = to_local(point);
  const double s = local[0];
  const double rho = std::hypot(local[1], local[2]);
  const double half = 0.5 * spec_.straight_length;
  const double big_r = radius();
  double distance = std::min(distance_to_head(heads_[1], big_r, rho, s - half),
                             distance_to_head(heads_[0], big_r, rho, -half - s));
  if (spec_.straight_length > 0.0) {
    distance = std::min(distance, distance_to_segment(rho, s, big_r, -half, big_r, half));
  }
  const bool inside = s > lower_end() && s < upper_end() && rho < profile_radius(s) &&
                      !(heads_[0].kind == HeadKind::flat && s <= -half) &&
                      !(heads_[1].kind == HeadKind::flat && s >= half);
  return inside ? -distance : distance;
}

} // namespace sloshkit::mesher
