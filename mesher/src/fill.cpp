// Initial liquid regions and fractions (see fill.hpp).
//
// Settled level: with u = up in tank-local coordinates (u_a axial, u_t transverse magnitude), the
// plane u . x = level cuts the disk of radius rho(s) at transverse distance t(s) = (level - u_a s)
// / u_t along the transverse part of u, so
//   V(level) = int A(rho(s), t(s)) ds,   A(rho, t) = rho^2 acos(-t / rho) + t sqrt(rho^2 - t^2)
// (A = 0 for t <= -rho, pi rho^2 for t >= rho). rho is concave, so rho -/+ t each cross zero at
// most twice; those crossings (found by bisection) and the profile junctions split the integral,
// and each piece is integrated by adaptive Gauss-Kronrod. Along the axis V(level) is the closed
// form Tank::volume_below_axial. V(level) = target is solved by Brent's method (Brent 1973, ch. 4).
// Cell fractions integrate exact cross-section areas over s: the cell rectangle clipped by the
// liquid half-plane, intersected with the disk (polygon-disk area in closed form).

#include "sloshkit/mesher/fill.hpp"
#include "sloshkit/mesher/polygon_clip.hpp"

#include "cell_integrals.hpp"
#include "first_exception.hpp"
#include "profile_sections.hpp"
#include "quadrature.hpp"
#include "section_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace sloshkit::mesher {
namespace {

constexpr double pi = 3.14159265358979323846;

// Area of the disk of radius rho on the side y <= t of a chord.
double segment_area(double rho, double t) {
  if (t >= rho) {
    return pi * rho * rho;
  }
  if (t <= -rho) {
    return 0.0;
  }
  return rho * rho * std::acos(-t / rho) + t * std::sqrt((rho - t) * (rho + t));
}

// Lens area of two disks with radii r1, r2 and centre distance d.
double lens_area(double r1, double r2, double d) {
  if (!(r1 > 0.0) || !(r2 > 0.0) || d >= r1 + r2) {
    return 0.0;
  }
  if (d <= std::abs(r1 - r2)) {
    const double r = std::min(r1, r2);
    return pi * r * r;
  }
  const double a1 = std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0));
  const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  return r1 * r1 * a1 + r2 * r2 * a2 - 0.5 * std::sqrt(std::max(0.0, k));
}

// Brent's root finder on a bracket [a, b] with f(a) <= 0 <= f(b) (or the reverse).
double brent_root(const std::function<double(double)>& f, double a, double b, double f_tolerance,
                  double x_tolerance, int& iterations) {
  double fa = f(a);
  double fb = f(b);
  if (fa * fb > 0.0) {
    throw std::runtime_error("fill level solve: the root is not bracketed (f(a) = " +
                             std::to_string(fa) + ", f(b) = " + std::to_string(fb) + ")");
  }
  double c = a;
  double fc = fa;
  double d = b - a;
  double e = d;
  for (iterations = 1; iterations <= 200; ++iterations) {
    if ((fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0)) {
      c = a;
      fc = fa;
      d = b - a;
      e = d;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol =
        2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) + 0.5 * x_tolerance;
    const double m = 0.5 * (c - b);
    if (std::abs(fb) <= f_tolerance || std::abs(m) <= tol) {
      return b;
    }
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      double p = 0.0;
      double q = 0.0;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qq = fa / fc;
        const double r = fb / fc;
        p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) {
        q = -q;
      } else {
        p = -p;
      }
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
  }
  throw std::runtime_error("fill level solve: Brent's method did not converge in 200 iterations");
}

// Maximiser of a concave function on [a, b] by golden-section search.
double golden_maximum(const std::function<double(double)>& f, double a, double b) {
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - golden * (b - a);
  double x2 = a + golden * (b - a);
  double f1 = f(x1);
  double f2 = f(x2);
  for (int i = 0; i < 200 && b - a > 0.0; ++i) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + golden * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - golden * (b - a);
      f1 = f(x1);
    }
    if (!(x1 < x2)) {
      break;
    }
  }
  return f1 > f2 ? x1 : x2;
}

// Zero of the concave g on [a, b] given g(a) < 0 <= g(b) or the reverse, by bisection to round-off.
double bisect(const std::function<double(double)>& g, double a, double b) {
  double ga = g(a);
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    if (!(m > a && m < b)) {
      break;
    }
    const double gm = g(m);
    if ((gm < 0.0) == (ga < 0.0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// Tank-local unit up vector (axial, p, q).
Eigen::Vector3d local_direction(const Tank& tank, const Eigen::Vector3d& up) {
  const int a = tank.axis_index();
  const Eigen::Vector3d unit = up.normalized();
  return Eigen::Vector3d(unit[a], unit[(a + 1) % 3], unit[(a + 2) % 3]);
}

bool is_axial(const Eigen::Vector3d& local_up) {
  return std::hypot(local_up[1], local_up[2]) <= 1e-14;
}

void check_direction(const Eigen::Vector3d& direction, const char* what) {
  if (!direction.allFinite() || !(direction.norm() > 0.0)) {
    throw std::invalid_argument(std::string(what) + " must be a finite, non-zero vector");
  }
}

void check_fill_ratio(double fill_ratio) {
  if (!std::isfinite(fill_ratio) || !(fill_ratio > 0.0) || !(fill_ratio < 1.0)) {
    throw std::invalid_argument("fill_ratio = " + std::to_string(fill_ratio) +
                                " is not allowed: it must lie in (0, 1)");
  }
}

} // namespace

bool liquid_contains(const Tank& tank, const LiquidRegion& region, const Eigen::Vector3d& point) {
  if (!tank.contains(point)) {
    return false;
  }
  switch (region.kind) {
  case LiquidRegionKind::settled:
    return region.up.normalized().dot(point - tank.spec().centre) <= region.level;
  case LiquidRegionKind::both_ends:
    return std::abs(tank.to_local(point)[0]) >= region.gas_half_width;
  case LiquidRegionKind::menisci: {
    const Eigen::Vector3d local = tank.to_local(point);
    const double from_centre = std::abs(local[0]) + region.meniscus_centre_offset;
    return from_centre * from_centre + local[1] * local[1] + local[2] * local[2] >=
           region.meniscus_radius * region.meniscus_radius;
  }
  case LiquidRegionKind::sphere:
    return (point - region.sphere_centre).norm() <= region.sphere_radius;
  case LiquidRegionKind::box:
    return (point.array() >= region.box_min.array()).all() &&
           (point.array() <= region.box_max.array()).all();
  }
  return false;
}

Eigen::Vector2d level_range(const Tank& tank, const Eigen::Vector3d& up) {
  check_direction(up, "level direction");
  const Eigen::Vector3d u = local_direction(tank, up);
  const double lo = tank.lower_end();
  const double hi = tank.upper_end();
  if (is_axial(u)) {
    return Eigen::Vector2d(std::min(u[0] * lo, u[0] * hi), std::max(u[0] * lo, u[0] * hi));
  }
  const double ut = std::hypot(u[1], u[2]);
  const auto highest = [&](double s) { return u[0] * s + ut * tank.profile_radius(s); };
  const auto lowest = [&](double s) { return -(u[0] * s - ut * tank.profile_radius(s)); };
  return Eigen::Vector2d(-lowest(golden_maximum(lowest, lo, hi)),
                         highest(golden_maximum(highest, lo, hi)));
}

double volume_below_level(const Tank& tank, const Eigen::Vector3d& up, double level) {
  check_direction(up, "level direction");
  const Eigen::Vector3d u = local_direction(tank, up);
  if (is_axial(u)) {
    return u[0] > 0.0 ? tank.volume_below_axial(level / u[0])
                      : tank.volume() - tank.volume_below_axial(level / u[0]);
  }
  const double ut = std::hypot(u[1], u[2]);
  const auto chord_offset = [&](double s) { return (level - u[0] * s) / ut; };
  const double lo = tank.lower_end();
  const double hi = tank.upper_end();
  // Breakpoints: where rho(s) = +t(s) or rho(s) = -t(s) (each g concave, <= 2 zeros).
  std::vector<double> radii;
  std::vector<double> breaks;
  detail::axial_breaks(tank, lo, hi, radii, breaks);
  for (const double sign : {1.0, -1.0}) {
    const std::function<double(double)> g = [&](double s) {
      return tank.profile_radius(s) - sign * chord_offset(s);
    };
    const double top = golden_maximum(g, lo, hi);
    if (!(g(top) > 0.0)) {
      continue;
    }
    if (g(lo) < 0.0) {
      breaks.push_back(bisect(g, lo, top));
    }
    if (g(hi) < 0.0) {
      breaks.push_back(bisect(g, top, hi));
    }
  }
  std::sort(breaks.begin(), breaks.end());
  const auto area = [&](double s) { return segment_area(tank.profile_radius(s), chord_offset(s)); };
  const double tolerance = 1e-15 * tank.volume();
  double volume = 0.0;
  for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
    volume += detail::integrate_smoothed(area, breaks[piece], breaks[piece + 1], tolerance, 0.0);
  }
  return volume;
}

SettledFill settled_liquid(const Tank& tank, double fill_ratio,
                           const Eigen::Vector3d& settling_direction) {
  check_fill_ratio(fill_ratio);
  check_direction(settling_direction, "settling direction");
  SettledFill fill;
  fill.region.kind = LiquidRegionKind::settled;
  fill.region.up = -settling_direction.normalized();
  const Eigen::Vector2d range = level_range(tank, fill.region.up);
  const double target = fill_ratio * tank.volume();
  const auto residual = [&](double level) {
    return volume_below_level(tank, fill.region.up, level) - target;
  };
  fill.region.level = brent_root(residual, range[0], range[1], 1e-14 * tank.volume(),
                                 1e-16 * (range[1] - range[0]), fill.iterations);
  fill.level_above_lowest_point = fill.region.level - range[0];
  fill.liquid_volume = volume_below_level(tank, fill.region.up, fill.region.level);
  return fill;
}

LiquidRegion both_ends_liquid(const Tank& tank, double fill_ratio) {
  check_fill_ratio(fill_ratio);
  const double gas = (1.0 - fill_ratio) * tank.volume();
  const auto residual = [&](double w) {
    return tank.volume_below_axial(w) - tank.volume_below_axial(-w) - gas;
  };
  LiquidRegion region;
  region.kind = LiquidRegionKind::both_ends;
  int iterations = 0;
  const double reach = std::max(-tank.lower_end(), tank.upper_end());
  region.gas_half_width =
      brent_root(residual, 0.0, reach, 1e-14 * tank.volume(), 1e-16 * reach, iterations);
  return region;
}

LiquidRegion menisci_liquid(const Tank& tank, double fill_ratio, double contact_angle) {
  check_fill_ratio(fill_ratio);
  constexpr double right_angle = 1.5707963267948966;
  if (!(contact_angle > 0.0 && contact_angle < right_angle)) {
    throw std::invalid_argument("menisci: the contact angle must lie in (0, 90) deg, got " +
                                std::to_string(contact_angle / right_angle * 90.0) +
                                " deg (at 90 deg the flat both_ends state is the equilibrium)");
  }
  // Gas = 2 pi [R^2 (e - d) + R_m^2 (R_m - e) - (R_m^3 - e^3) / 3], e = sqrt(R_m^2 - R^2): the
  // band of the cylinder between the contact lines at s = +-(e - d) and the two caps beyond it.
  const double pi = 2.0 * right_angle;
  const double radius = tank.radius();
  const double cap_radius = radius / std::cos(contact_angle);
  const double e = std::sqrt(cap_radius * cap_radius - radius * radius);
  const double gas = (1.0 - fill_ratio) * tank.volume();
  const double cap_term =
      cap_radius * cap_radius * (cap_radius - e) - (std::pow(cap_radius, 3) - std::pow(e, 3)) / 3.0;
  const double band = gas / (2.0 * pi) - cap_term; // R^2 (e - d)
  const double offset = e - band / (radius * radius);
  if (!(band > 0.0)) {
    throw std::invalid_argument(
        "menisci: " + std::to_string(gas) + " m^3 of gas is too little for two caps of radius " +
        std::to_string(cap_radius) + " m meeting the wall apart (" +
        std::to_string(2.0 * pi * cap_term) + " m^3 and up); use a lower fill ratio or both_ends");
  }
  if (!(offset > -e) || cap_radius - offset > 0.5 * tank.spec().straight_length) {
    throw std::invalid_argument("menisci: the gas reaches " + std::to_string(cap_radius - offset) +
                                " m from the tank centre, beyond the cylindrical part (" +
                                std::to_string(0.5 * tank.spec().straight_length) +
                                " m); use a higher fill ratio or both_ends");
  }
  LiquidRegion region;
  region.kind = LiquidRegionKind::menisci;
  region.meniscus_radius = cap_radius;
  region.meniscus_centre_offset = offset;
  return region;
}

LiquidRegion sphere_liquid(const Eigen::Vector3d& centre, double radius) {
  if (!centre.allFinite() || !std::isfinite(radius) || !(radius > 0.0)) {
    throw std::invalid_argument("liquid sphere: radius = " + std::to_string(radius) +
                                " m must be positive and the centre finite");
  }
  LiquidRegion region;
  region.kind = LiquidRegionKind::sphere;
  region.sphere_centre = centre;
  region.sphere_radius = radius;
  return region;
}

LiquidRegion box_liquid(const Eigen::Vector3d& min_corner, const Eigen::Vector3d& max_corner) {
  if (!min_corner.allFinite() || !max_corner.allFinite() ||
      !(min_corner.array() < max_corner.array()).all()) {
    throw std::invalid_argument(
        "liquid box: every component of the min corner must be below the max corner");
  }
  LiquidRegion region;
  region.kind = LiquidRegionKind::box;
  region.box_min = min_corner;
  region.box_max = max_corner;
  return region;
}

namespace {

// Volume of box ∩ tank ∩ liquid for a local box, to an absolute error estimate `tolerance`.
struct LiquidIntegrator {
  const Tank& tank;
  const LiquidRegion& region;
  Eigen::Vector3d local_up = Eigen::Vector3d::Zero();
  Eigen::Vector3d local_sphere_centre = Eigen::Vector3d::Zero();
  std::vector<double> radii;
  std::vector<double> breaks;
  std::vector<double> inner_breaks;

  LiquidIntegrator(const Tank& t, const LiquidRegion& r) : tank(t), region(r) {
    if (region.kind == LiquidRegionKind::settled) {
      local_up = local_direction(tank, region.up);
    }
    local_sphere_centre = tank.to_local(region.sphere_centre);
  }

  double volume(detail::LocalBox box, double tolerance) {
    switch (region.kind) {
    case LiquidRegionKind::both_ends: {
      detail::LocalBox lower = box;
      lower.s1 = std::min(box.s1, -region.gas_half_width);
      detail::LocalBox upper = box;
      upper.s0 = std::max(box.s0, region.gas_half_width);
      return detail::box_tank_volume(tank, lower, tolerance, radii, breaks) +
             detail::box_tank_volume(tank, upper, tolerance, radii, breaks);
    }
    case LiquidRegionKind::box: {
      const detail::LocalBox liquid = detail::body_local_box(tank, region.box_min, region.box_max);
      box.s0 = std::max(box.s0, liquid.s0);
      box.s1 = std::min(box.s1, liquid.s1);
      box.rect = {std::max(box.rect.p0, liquid.rect.p0), std::min(box.rect.p1, liquid.rect.p1),
                  std::max(box.rect.q0, liquid.rect.q0), std::min(box.rect.q1, liquid.rect.q1)};
      if (!(box.rect.p1 > box.rect.p0) || !(box.rect.q1 > box.rect.q0)) {
        return 0.0;
      }
      return detail::box_tank_volume(tank, box, tolerance, radii, breaks);
    }
    case LiquidRegionKind::settled:
      return settled_volume(box, tolerance);
    case LiquidRegionKind::sphere: // nested quadrature: 1e-9 of a cell
      return sphere_volume(box, local_sphere_centre, region.sphere_radius, 1e4 * tolerance);
    case LiquidRegionKind::menisci: {
      // The gas is the sphere centred at +d on the s < 0 side and the one at -d on the other.
      const Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
      const double d = region.meniscus_centre_offset;
      const double r = region.meniscus_radius;
      const double whole = detail::box_tank_volume(tank, box, tolerance, radii, breaks);
      double gas = 0.0;
      if (box.s0 < 0.0) {
        detail::LocalBox lower = box;
        lower.s1 = std::min(box.s1, 0.0);
        gas += sphere_volume(lower, d * axis, r, 1e4 * tolerance);
      }
      if (box.s1 > 0.0) {
        detail::LocalBox upper = box;
        upper.s0 = std::max(box.s0, 0.0);
        gas += sphere_volume(upper, -d * axis, r, 1e4 * tolerance);
      }
      return std::max(whole - gas, 0.0);
    }
    }
    return 0.0;
  }

  double settled_volume(detail::LocalBox box, double tolerance) {
    const Eigen::Vector3d& u = local_up;
    if (is_axial(u)) {
      if (u[0] > 0.0) {
        box.s1 = std::min(box.s1, region.level / u[0]);
      } else {
        box.s0 = std::max(box.s0, region.level / u[0]);
      }
      return detail::box_tank_volume(tank, box, tolerance, radii, breaks);
    }
    radii.clear();
    detail::rectangle_critical_radii(box.rect, radii);
    detail::axial_breaks(tank, box.s0, box.s1, radii, breaks);
    if (breaks.empty()) {
      return 0.0;
    }
    if (u[0] != 0.0) {
      // s at which the free surface passes a corner of the rectangle.
      for (const double p : {box.rect.p0, box.rect.p1}) {
        for (const double q : {box.rect.q0, box.rect.q1}) {
          const double s = (region.level - u[1] * p - u[2] * q) / u[0];
          if (s > breaks.front() && s < breaks.back()) {
            breaks.push_back(s);
          }
        }
      }
      std::sort(breaks.begin(), breaks.end());
    }
    const std::vector<Eigen::Vector2d> rectangle = {{box.rect.p0, box.rect.q0},
                                                    {box.rect.p1, box.rect.q0},
                                                    {box.rect.p1, box.rect.q1},
                                                    {box.rect.p0, box.rect.q1}};
    const Eigen::Vector2d normal(u[1], u[2]);
    const auto area = [&](double s) {
      const std::vector<Eigen::Vector2d> clipped =
          clipped_by_plane(rectangle, normal, region.level - u[0] * s);
      return detail::polygon_disk_area(clipped, tank.profile_radius(s));
    };
    double volume = 0.0;
    for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
      volume += detail::integrate_smoothed(area, breaks[piece], breaks[piece + 1], tolerance, 0.0);
    }
    return volume;
  }

  // Nested: over s, over p, the exact length of [q0, q1] ∩ tank chord ∩ sphere chord, for the
  // sphere of local centre c and radius r.
  double sphere_volume(detail::LocalBox box, const Eigen::Vector3d& c, double r, double tolerance) {
    box.s0 = std::max(box.s0, c[0] - r);
    box.s1 = std::min(box.s1, c[0] + r);
    radii.clear();
    detail::rectangle_critical_radii(box.rect, radii);
    detail::axial_breaks(tank, box.s0, box.s1, radii, breaks);
    const double depth = box.s1 - box.s0;
    const auto section = [&](double s) {
      const double rho = tank.profile_radius(s);
      const double rs2 = r * r - (s - c[0]) * (s - c[0]);
      if (!(rs2 > 0.0)) {
        return 0.0;
      }
      const double rs = std::sqrt(rs2);
      const double p0 = std::max({box.rect.p0, -rho, c[1] - rs});
      const double p1 = std::min({box.rect.p1, rho, c[1] + rs});
      if (!(p1 > p0)) {
        return 0.0;
      }
      const auto length = [&](double p) {
        const double wt = std::sqrt(std::max(0.0, (rho - p) * (rho + p)));
        const double ws = std::sqrt(std::max(0.0, rs2 - (p - c[1]) * (p - c[1])));
        const double lo = std::max({box.rect.q0, -wt, c[2] - ws});
        const double hi = std::min({box.rect.q1, wt, c[2] + ws});
        return hi > lo ? hi - lo : 0.0;
      };
      // Breakpoints in p where a bound of the q-interval changes: the circles meet q = q0, q1 or
      // each other. Between them the chord length is smooth, so the inner integral is accurate to
      // round-off and does not feed noise into the outer adaptive integral.
      inner_breaks.assign({p0, p1});
      const auto add = [&](double p) {
        if (p > p0 && p < p1) {
          inner_breaks.push_back(p);
        }
      };
      for (const double q : {box.rect.q0, box.rect.q1}) {
        if (std::abs(q) < rho) {
          const double w = std::sqrt((rho - q) * (rho + q));
          add(-w);
          add(w);
        }
        if (std::abs(q - c[2]) < rs) {
          const double w = std::sqrt((rs - (q - c[2])) * (rs + (q - c[2])));
          add(c[1] - w);
          add(c[1] + w);
        }
      }
      const double d = std::hypot(c[1], c[2]);
      if (d > std::abs(rho - rs) && d < rho + rs) {
        const double along = (rho * rho - rs * rs + d * d) / (2.0 * d);
        const double across = std::sqrt(std::max(0.0, rho * rho - along * along));
        add((along * c[1] - across * c[2]) / d);
        add((along * c[1] + across * c[2]) / d);
      }
      std::sort(inner_breaks.begin(), inner_breaks.end());
      double area = 0.0;
      for (std::size_t piece = 0; piece + 1 < inner_breaks.size(); ++piece) {
        area += detail::integrate_smoothed(length, inner_breaks[piece], inner_breaks[piece + 1],
                                           1e-3 * tolerance / std::max(depth, 1e-300), 0.0);
      }
      return area;
    };
    double volume = 0.0;
    for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
      volume +=
          detail::integrate_smoothed(section, breaks[piece], breaks[piece + 1], tolerance, 0.0);
    }
    return volume;
  }
};

// -1: the box is entirely outside the liquid, +1 entirely inside, 0 cut by the liquid boundary.
int classify(const Tank& tank, const LiquidRegion& region, const Eigen::Vector3d& lower,
             const Eigen::Vector3d& upper) {
  switch (region.kind) {
  case LiquidRegionKind::settled: {
    const Eigen::Vector3d up = region.up.normalized();
    const Eigen::Vector3d centre = 0.5 * (lower + upper) - tank.spec().centre;
    const double half_range = 0.5 * up.cwiseAbs().dot(upper - lower);
    const double value = up.dot(centre);
    return value + half_range <= region.level ? 1 : (value - half_range >= region.level ? -1 : 0);
  }
  case LiquidRegionKind::both_ends: {
    const int a = tank.axis_index();
    const double s0 = lower[a] - tank.spec().centre[a];
    const double s1 = upper[a] - tank.spec().centre[a];
    const double w = region.gas_half_width;
    if (s1 <= -w || s0 >= w) {
      return 1;
    }
    return (s0 >= -w && s1 <= w) ? -1 : 0;
  }
  case LiquidRegionKind::menisci: {
    // Liquid if each axial half of the box misses the sphere bounding the gas on that side; gas
    // if every corner is gas (the gas in the tank is convex: a cylindrical band with a cap of a
    // sphere at either end).
    const int a = tank.axis_index();
    const double mid = tank.spec().centre[a];
    const double d = region.meniscus_centre_offset;
    const double r = region.meniscus_radius;
    bool touches_gas = false;
    for (const double side : {-1.0, 1.0}) {
      Eigen::Vector3d low = lower;
      Eigen::Vector3d high = upper;
      if (side < 0.0) {
        high[a] = std::min(high[a], mid);
      } else {
        low[a] = std::max(low[a], mid);
      }
      if (!(high[a] >= low[a])) {
        continue;
      }
      Eigen::Vector3d centre = tank.spec().centre;
      centre[a] -= side * d; // the s < 0 side is bounded by the sphere centred at s = +d
      touches_gas = touches_gas || (centre.cwiseMax(low).cwiseMin(high) - centre).norm() < r;
    }
    if (!touches_gas) {
      return 1;
    }
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d x((corner & 1) ? upper.x() : lower.x(),
                              (corner & 2) ? upper.y() : lower.y(),
                              (corner & 4) ? upper.z() : lower.z());
      if (liquid_contains(tank, region, x) || !tank.contains(x)) {
        return 0;
      }
    }
    return -1;
  }
  case LiquidRegionKind::sphere: {
    const Eigen::Vector3d nearest = region.sphere_centre.cwiseMax(lower).cwiseMin(upper);
    if ((nearest - region.sphere_centre).norm() >= region.sphere_radius) {
      return -1;
    }
    const Eigen::Vector3d far = (region.sphere_centre - lower)
                                    .cwiseAbs()
                                    .cwiseMax((region.sphere_centre - upper).cwiseAbs());
    return far.norm() <= region.sphere_radius ? 1 : 0;
  }
  case LiquidRegionKind::box:
    if ((upper.array() <= region.box_min.array()).any() ||
        (lower.array() >= region.box_max.array()).any()) {
      return -1;
    }
    return ((lower.array() >= region.box_min.array()).all() &&
            (upper.array() <= region.box_max.array()).all())
               ? 1
               : 0;
  }
  return 0;
}

} // namespace

double liquid_volume(const Tank& tank, const LiquidRegion& region) {
  switch (region.kind) {
  case LiquidRegionKind::settled:
    return volume_below_level(tank, region.up, region.level);
  case LiquidRegionKind::both_ends:
    return tank.volume() - (tank.volume_below_axial(region.gas_half_width) -
                            tank.volume_below_axial(-region.gas_half_width));
  case LiquidRegionKind::menisci: {
    // The gas lies in the cylindrical part (menisci_liquid): its cross-sections are disks of
    // radius min(R, sqrt(R_m^2 - (|s| + d)^2)), integrated by Gauss-Legendre over each smooth
    // piece as a check of the closed form the builder inverted.
    const double r = region.meniscus_radius;
    const double d = region.meniscus_centre_offset;
    const double wall = tank.radius();
    const double e = std::sqrt(r * r - wall * wall);
    const auto gas_area = [&](double s) {
      const double from_centre = std::abs(s) + d;
      return 3.14159265358979323846 * std::min(wall * wall, r * r - from_centre * from_centre);
    };
    double gas = 0.0;
    for (const auto& [from, to] : {std::pair<double, double>{0.0, e - d}, {e - d, r - d}}) {
      gas += 2.0 * detail::integrate_smoothed(gas_area, from, to, 1e-15 * tank.volume(), 0.0);
    }
    return tank.volume() - gas;
  }
  case LiquidRegionKind::box: {
    std::vector<double> radii;
    std::vector<double> breaks;
    const detail::LocalBox box = detail::body_local_box(tank, region.box_min, region.box_max);
    return detail::box_tank_volume(tank, box, 1e-15 * tank.volume(), radii, breaks);
  }
  case LiquidRegionKind::sphere: {
    // Cross-sections normal to the axis: the tank disk against the sphere's disk (a lens).
    const Eigen::Vector3d c = tank.to_local(region.sphere_centre);
    const double r = region.sphere_radius;
    const double offset = std::hypot(c[1], c[2]);
    const auto area = [&](double s) {
      const double rs2 = r * r - (s - c[0]) * (s - c[0]);
      return rs2 > 0.0 ? lens_area(tank.profile_radius(s), std::sqrt(rs2), offset) : 0.0;
    };
    std::vector<double> radii;
    std::vector<double> breaks;
    detail::axial_breaks(tank, c[0] - r, c[0] + r, radii, breaks);
    double volume = 0.0;
    for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
      volume += detail::integrate_smoothed(area, breaks[piece], breaks[piece + 1],
                                           1e-15 * tank.volume(), 0.0);
    }
    return volume;
  }
  }
  return 0.0;
}

std::vector<double> initial_liquid_fraction(const Tank& tank, const CutCellGrid& grid,
                                            const LiquidRegion& region) {
  std::vector<double> fraction(grid.cell_count(), 0.0);
  const double cell_volume = grid.cell_volume();
  const int nx = grid.cells.x();
  const int ny = grid.cells.y();
  const int columns = ny * grid.cells.z();
  detail::FirstException failure;
#pragma omp parallel
  {
    LiquidIntegrator integrator(tank, region);
#pragma omp for schedule(dynamic, 4)
    for (int column = 0; column < columns; ++column) {
      failure.run([&] {
        const int j = column % ny;
        const int k = column / ny;
        for (int i = 0; i < nx; ++i) {
          const std::size_t c = grid.cell_index(i, j, k);
          const double open = grid.open_volume_fraction[c];
          if (!(open > 0.0)) {
            continue;
          }
          const Eigen::Vector3d lower = grid.origin + grid.spacing * Eigen::Vector3d(i, j, k);
          const Eigen::Vector3d upper = lower + Eigen::Vector3d::Constant(grid.spacing);
          const int side = classify(tank, region, lower, upper);
          if (side != 0) {
            fraction[c] = side > 0 ? 1.0 : 0.0;
            continue;
          }
          const detail::LocalBox box = detail::body_local_box(tank, lower, upper);
          const double liquid = integrator.volume(box, 1e-13 * cell_volume);
          fraction[c] = std::clamp(liquid / (open * cell_volume), 0.0, 1.0);
        }
      });
    }
  }
  failure.rethrow();
  return fraction;
}

double grid_liquid_volume(const CutCellGrid& grid, const std::vector<double>& liquid_fraction) {
  if (liquid_fraction.size() != grid.cell_count()) {
    throw std::invalid_argument("grid_liquid_volume: the fraction field has " +
                                std::to_string(liquid_fraction.size()) + " values, the grid " +
                                std::to_string(grid.cell_count()) + " cells");
  }
  double sum = 0.0;
  for (std::size_t c = 0; c < liquid_fraction.size(); ++c) {
    sum += liquid_fraction[c] * grid.open_volume_fraction[c];
  }
  return sum * grid.cell_volume();
}

} // namespace sloshkit::mesher
