#include "muscle_emg/mesh/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace muscle_emg {

double Geometry::radius(double z) const {
  if (p_.shape == Shape::cuboid) return 0.5 * std::max(p_.width, p_.height);
  return p_.radius_end + (p_.radius_max - p_.radius_end) * std::sin(std::numbers::pi * z / p_.length);
}

Point3 Geometry::muscle_point(double X, double Y, double z) const {
  if (p_.shape == Shape::cuboid) return {0.5 * p_.width * X, 0.5 * p_.height * Y, z};
  const double R = radius(z);
  const double u = X * std::sqrt(std::max(0.0, 1.0 - 0.5 * Y * Y));
  const double v = Y * std::sqrt(std::max(0.0, 1.0 - 0.5 * X * X));
  return {R * u, R * v, z};
}

Point3 Geometry::layer_point(double X, double Y, double ox, double oy, double tx, double ty, double z) const {
  if (tx == 0.0 && ty == 0.0) return muscle_point(X, Y, z);
  if (p_.shape == Shape::cuboid) {
    const double sx = X < 0 ? -1.0 : 1.0;
    const double sy = Y < 0 ? -1.0 : 1.0;
    return {0.5 * p_.width * X + sx * tx, 0.5 * p_.height * Y + sy * ty, z};
  }
  // Spindle: on the extended square, rho = 1 + max(ox, oy); the ray through (X', Y') =
  // (X+sign*ox, Y+sign*oy)/rho meets the muscle surface at a distinct point, pushed out
  // radially by the layer depth: corner nodes stay distinct, rings stay concentric.
  const double Xe = X + (X < 0 ? -ox : ox);
  const double Ye = Y + (Y < 0 ? -oy : oy);
  const double rho = 1.0 + std::max(ox, oy);
  const Point3 surface = muscle_point(Xe / rho, Ye / rho, z);
  const double R = radius(z);
  const double scale = (R + std::max(tx, ty)) / R;
  return {surface[0] * scale, surface[1] * scale, z};
}

}  // namespace muscle_emg
