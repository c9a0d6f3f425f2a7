#pragma once
/// @file
/// The trilinear (isoparametric Q1) hexahedron on the reference cube [0, 1]^3: shape
/// functions, their gradients, the map to a curved physical element, its Jacobian, 2x2x2
/// Gauss quadrature, and the inversion of the map (Newton) to locate physical points.
///
/// Corner a = ax + 2 ay + 4 az (ax, ay, az in {0, 1}) sits at reference point (ax, ay, az);
/// for a DMDA element (ex, ey, ez) it is node (ex + ax, ey + ay, ez + az).
/// Pure math: no PETSc, no MPI. Positions in [cm].

#include <array>
#include <cmath>

#include "muscle_emg/mesh/geometry.hpp"

namespace muscle_emg::trilinear {

using Corners = std::array<Point3, 8>;
using Matrix3 = std::array<std::array<double, 3>, 3>;

/// Shape functions N_a(r) at reference point r.
inline std::array<double, 8> shape(const Point3& r) {
  std::array<double, 8> n{};
  for (int a = 0; a < 8; ++a) {
    const double fx = (a & 1) ? r[0] : 1.0 - r[0];
    const double fy = (a & 2) ? r[1] : 1.0 - r[1];
    const double fz = (a & 4) ? r[2] : 1.0 - r[2];
    n[a] = fx * fy * fz;
  }
  return n;
}

/// Reference gradients dN_a/dr_d at r: g[a][d].
inline std::array<Point3, 8> reference_gradients(const Point3& r) {
  std::array<Point3, 8> g{};
  for (int a = 0; a < 8; ++a) {
    const double fx = (a & 1) ? r[0] : 1.0 - r[0], dx = (a & 1) ? 1.0 : -1.0;
    const double fy = (a & 2) ? r[1] : 1.0 - r[1], dy = (a & 2) ? 1.0 : -1.0;
    const double fz = (a & 4) ? r[2] : 1.0 - r[2], dz = (a & 4) ? 1.0 : -1.0;
    g[a] = {dx * fy * fz, fx * dy * fz, fx * fy * dz};
  }
  return g;
}

/// Physical position x(r) = sum_a N_a(r) x_a [cm].
inline Point3 map(const Corners& x, const Point3& r) {
  const auto n = shape(r);
  Point3 p{0.0, 0.0, 0.0};
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i) p[i] += n[a] * x[a][i];
  return p;
}

/// The map's derivative at r: J[i][d] = dx_i/dr_d, its determinant [cm^3] and inverse
/// inv[d][i] = dr_d/dx_i [1/cm].
struct Jacobian {
  Matrix3 J{};
  double det = 0.0;
  Matrix3 inv{};
};

inline Jacobian jacobian(const Corners& x, const Point3& r) {
  const auto g = reference_gradients(r);
  Jacobian j;
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i)
      for (int d = 0; d < 3; ++d) j.J[i][d] += x[a][i] * g[a][d];
  const Matrix3& m = j.J;
  j.det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
          m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
          m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const double s = 1.0 / j.det;
  j.inv[0][0] = s * (m[1][1] * m[2][2] - m[1][2] * m[2][1]);
  j.inv[0][1] = s * (m[0][2] * m[2][1] - m[0][1] * m[2][2]);
  j.inv[0][2] = s * (m[0][1] * m[1][2] - m[0][2] * m[1][1]);
  j.inv[1][0] = s * (m[1][2] * m[2][0] - m[1][0] * m[2][2]);
  j.inv[1][1] = s * (m[0][0] * m[2][2] - m[0][2] * m[2][0]);
  j.inv[1][2] = s * (m[0][2] * m[1][0] - m[0][0] * m[1][2]);
  j.inv[2][0] = s * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  j.inv[2][1] = s * (m[0][1] * m[2][0] - m[0][0] * m[2][1]);
  j.inv[2][2] = s * (m[0][0] * m[1][1] - m[0][1] * m[1][0]);
  return j;
}

/// Physical gradients grad N_a [1/cm] at r, given the Jacobian there.
inline std::array<Point3, 8> physical_gradients(const Point3& r, const Jacobian& j) {
  const auto g = reference_gradients(r);
  std::array<Point3, 8> p{};
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i)
      p[a][i] = g[a][0] * j.inv[0][i] + g[a][1] * j.inv[1][i] + g[a][2] * j.inv[2][i];
  return p;
}

/// Gauss-Legendre rule with `n` points per direction (n = 2: exact for degree 3) on [0, 1]^3:
/// calls f(r, weight) for each of its n^3 points (weights sum to 1). n in {2, 3}.
template <typename F>
void gauss(int n, F&& f) {
  const double g2[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  const double w2[2] = {0.5, 0.5};
  const double g3[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double w3[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  const double* g = n == 2 ? g2 : g3;
  const double* w = n == 2 ? w2 : w3;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) f(Point3{g[i], g[j], g[k]}, w[i] * w[j] * w[k]);
}

/// Newton inversion of the map: finds r with x(r) = p. When `fixed_axis` is 0, 1 or 2, r on
/// that axis stays at `fixed_value` (a point on a face) and only the other two physical
/// components of p are matched. Returns false when Newton does not converge; `r` then holds
/// the last iterate. Converged points outside [0, 1]^3 lie outside the element.
inline bool invert(const Corners& x, const Point3& p, Point3& r, int fixed_axis = -1,
                   double fixed_value = 0.0) {
  r = {0.5, 0.5, 0.5};
  if (fixed_axis >= 0) r[fixed_axis] = fixed_value;
  double scale = 0.0;  // element size for the stopping test
  for (int a = 1; a < 8; ++a)
    for (int i = 0; i < 3; ++i) scale = std::max(scale, std::abs(x[a][i] - x[0][i]));
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Point3 q = map(x, r);
    const Jacobian j = jacobian(x, r);
    Point3 step{0.0, 0.0, 0.0};
    double residual = 0.0;
    if (fixed_axis < 0) {
      for (int d = 0; d < 3; ++d)
        for (int i = 0; i < 3; ++i) step[d] += j.inv[d][i] * (p[i] - q[i]);
      for (int i = 0; i < 3; ++i) residual = std::max(residual, std::abs(p[i] - q[i]));
    } else {
      // The 2x2 system of the two free reference axes against the two other physical axes.
      int free[2], phys[2];
      for (int d = 0, n = 0; d < 3; ++d)
        if (d != fixed_axis) free[n++] = d;
      for (int i = 0, n = 0; i < 3; ++i)
        if (i != fixed_axis) phys[n++] = i;
      const double a = j.J[phys[0]][free[0]], b = j.J[phys[0]][free[1]];
      const double c = j.J[phys[1]][free[0]], d = j.J[phys[1]][free[1]];
      const double e0 = p[phys[0]] - q[phys[0]], e1 = p[phys[1]] - q[phys[1]];
      const double det = a * d - b * c;
      if (det == 0.0) return false;
      step[free[0]] = (d * e0 - b * e1) / det;
      step[free[1]] = (a * e1 - c * e0) / det;
      residual = std::max(std::abs(e0), std::abs(e1));
    }
    if (!std::isfinite(step[0] + step[1] + step[2])) return false;
    for (int d = 0; d < 3; ++d) r[d] += step[d];
    if (residual <= 1e-13 * scale) return true;
    // Far outside the element the iterate may run off: give up early.
    if (std::abs(r[0]) > 10 || std::abs(r[1]) > 10 || std::abs(r[2]) > 10) return false;
  }
  return false;
}

}  // namespace muscle_emg::trilinear
