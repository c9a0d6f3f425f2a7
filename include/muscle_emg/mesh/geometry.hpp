#pragma once
/// @file
/// The muscle's shape: a map from logical coordinates to physical positions [cm].
///
/// Logical coordinates: (X, Y) in [-1, 1]^2 span the muscle's cross-section, z in [0, L] runs
/// along the fibers. Passive tissue layers (fat, skin) lie outside, at |X| > 1 or |Y| > 1: a
/// node there carries the outward depth `t` [cm] below the muscle surface.
///   - cuboid: x = X W/2, y = Y H/2 inside; outside, each axis is pushed out by its own depth.
///   - spindle (fusiform, like a biceps belly): a circular cross-section of radius
///     R(z) = R_end + (R_max - R_end) sin(pi z / L); the square maps to the disc by
///     (u, v) = (X sqrt(1 - Y^2/2), Y sqrt(1 - X^2/2)). Layers are rings of radius R(z) + t.
///     An S-shaped bend moves every cross-section sideways: its centre is at
///     x_c(z) = b sin(2 pi z / L) (b = `bend`; 0 is straight), so the fibers curve.
///   - file: the positions come from a mesh file (mesh_file.hpp); muscle_point() is not
///     available (there is no formula), the mesh's DM coordinates are the geometry.

#include <array>

namespace muscle_emg {

using Point3 = std::array<double, 3>;

enum class Shape { cuboid, spindle, file };

struct GeometryParameters {
  Shape shape = Shape::cuboid;
  double length = 1.0;      ///< along the fibers [cm]
  double width = 0.2;       ///< cuboid extent in x [cm]
  double height = 0.2;      ///< cuboid extent in y [cm]
  double radius_max = 0.5;  ///< spindle belly radius [cm]
  double radius_end = 0.2;  ///< spindle radius at the fiber ends [cm]
  double bend = 0.0;        ///< spindle: amplitude of the centre line's S-bend in x [cm]
};

class Geometry {
 public:
  explicit Geometry(const GeometryParameters& p) : p_(p) {}

  /// Position of the point with logical coordinates (X, Y, z) inside the muscle (|X|,|Y| <= 1).
  Point3 muscle_point(double X, double Y, double z) const;

  /// Position of a point in a passive layer, or in the muscle when both depths are 0.
  /// `X`, `Y`: logical coordinates clamped to [-1, 1] on the muscle surface; `tx`, `ty`:
  /// outward depth [cm] beyond that surface in x and y (>= 0); `ox`, `oy`: the logical
  /// overshoot (|X|-1, |Y|-1 before clamping) that orders the corner nodes.
  Point3 layer_point(double X, double Y, double ox, double oy, double tx, double ty, double z) const;

  /// Spindle radius R(z) [cm] (cuboid: half the larger width).
  double radius(double z) const;
  /// x of the cross-section's centre at z [cm] (the spindle's bend; 0 otherwise).
  double centre_x(double z) const;
  const GeometryParameters& parameters() const { return p_; }

 private:
  GeometryParameters p_;
};

}  // namespace muscle_emg
