#include "muscle_emg/volume/trilinear_hexahedron.hpp"

#include <catch2/catch.hpp>

using namespace muscle_emg;

namespace {
// A curved, skewed element: the unit cube with displaced corners.
trilinear::Corners skewed() {
  trilinear::Corners x{};
  for (int a = 0; a < 8; ++a) {
    const double X = a & 1, Y = (a >> 1) & 1, Z = (a >> 2) & 1;
    x[a] = {X + 0.2 * Y * Z + 0.1 * Z, Y + 0.15 * X - 0.1 * X * Z, 0.5 * Z + 0.1 * X * Y};
  }
  return x;
}
}  // namespace

TEST_CASE("trilinear shape functions: partition of unity, nodal values, exact gradient of linear fields") {
  const auto x = skewed();
  const Point3 r{0.3, 0.7, 0.2};
  const auto n = trilinear::shape(r);
  double sum = 0.0;
  for (double v : n) sum += v;
  CHECK(sum == Approx(1.0).epsilon(1e-14));
  const auto nodal = trilinear::shape({1.0, 0.0, 1.0});  // corner 1 + 4 = 5
  for (int a = 0; a < 8; ++a) CHECK(nodal[a] == Approx(a == 5 ? 1.0 : 0.0).margin(1e-15));
  // Isoparametric: f(x) = c . x has nodal values c . x_a, and its FE gradient is c everywhere.
  const Point3 c{0.4, -1.3, 2.1};
  const auto g = trilinear::physical_gradients(r, trilinear::jacobian(x, r));
  for (int i = 0; i < 3; ++i) {
    double d = 0.0;
    for (int a = 0; a < 8; ++a) d += g[a][i] * (c[0] * x[a][0] + c[1] * x[a][1] + c[2] * x[a][2]);
    CHECK(d == Approx(c[i]).epsilon(1e-12));
  }
}

TEST_CASE("trilinear map inversion: inside points, face points, points outside") {
  const auto x = skewed();
  for (const Point3 r0 : {Point3{0.1, 0.2, 0.9}, Point3{0.5, 0.5, 0.5}, Point3{0.99, 0.01, 0.4}}) {
    Point3 r{};
    REQUIRE(trilinear::invert(x, trilinear::map(x, r0), r));
    for (int d = 0; d < 3; ++d) CHECK(r[d] == Approx(r0[d]).margin(1e-12));
  }
  // On the face r_y = 1: match x and z only, y follows from the face.
  const Point3 on_face = trilinear::map(x, {0.3, 1.0, 0.6});
  Point3 target = on_face;
  target[1] += 5.0;  // the normal component is ignored
  Point3 r{};
  REQUIRE(trilinear::invert(x, target, r, 1, 1.0));
  CHECK(r[0] == Approx(0.3).margin(1e-12));
  CHECK(r[1] == 1.0);
  CHECK(r[2] == Approx(0.6).margin(1e-12));
  // A point outside converges to reference coordinates outside [0, 1].
  Point3 q{};
  const bool converged = trilinear::invert(x, {2.5, 0.5, 0.25}, q);
  CHECK((!converged || q[0] > 1.0));
}
