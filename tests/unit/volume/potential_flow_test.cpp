// Potential-flow fiber directions against geometry: a cuboid gives the z axis exactly; in a
// spindle the directions follow the curved surface.
#include "muscle_emg/volume/potential_flow.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "muscle_emg/volume/hexahedral_elements.hpp"

using namespace muscle_emg;

namespace {
MeshParameters box_mesh(Shape shape, int elements_across, int elements_along) {
  MeshParameters p;
  p.geometry.shape = shape;
  p.geometry.length = 4.0;
  p.geometry.width = 1.0;
  p.geometry.height = 0.6;
  p.geometry.radius_max = 1.0;
  p.geometry.radius_end = 0.4;
  p.stride_across = 1;
  p.stride_along = 1;
  p.fibers_x = p.fibers_y = elements_across + 1;
  p.fiber_elements = elements_along;
  return p;
}
double angle_degrees(const Point3& a, const Point3& b) {
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  return std::acos(std::clamp(dot / (na * nb), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}
}  // namespace

TEST_CASE("potential flow in a cuboid with a fat layer: the z axis in the muscle, none in the layer") {
  MeshParameters p = box_mesh(Shape::cuboid, 4, 6);
  p.layers.push_back({"fat", 0.2, 2, 0.4});
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  const PotentialFlow flow(mesh);
  const HexElements elements(mesh.volume_dm());
  int muscle = 0, layer = 0;
  elements.for_each([&](PetscInt ex, PetscInt ey, PetscInt ez) {
    const Point3& d = flow.directions()[elements.local_index(ex, ey, ez)];
    if (mesh.element_tissue(ex, ey) == 0) {
      ++muscle;
      CHECK(std::abs(d[0]) < 1e-9);
      CHECK(std::abs(d[1]) < 1e-9);
      CHECK(d[2] == Approx(1.0).epsilon(1e-12));
    } else {
      ++layer;
      CHECK(d == Point3{0.0, 0.0, 0.0});
    }
  });
  CHECK(muscle == 4 * 4 * 6);
  CHECK(layer == (8 * 8 - 4 * 4) * 6);
}

TEST_CASE("potential flow in a spindle follows the lateral surface (away from the end faces)") {
  const MuscleMesh mesh(box_mesh(Shape::spindle, 8, 16), PETSC_COMM_WORLD);
  const Geometry& g = mesh.geometry();
  const double L = g.parameters().length, dR = g.parameters().radius_max - g.parameters().radius_end;
  const PotentialFlow flow(mesh);
  const HexElements elements(mesh.volume_dm());
  const auto& E = elements.counts();
  double worst = 0.0, worst_axis = 0.0, worst_interior = 0.0;
  elements.for_each([&](PetscInt ex, PetscInt ey, PetscInt ez) {
    const Point3& d = flow.directions()[elements.local_index(ex, ey, ez)];
    const Point3 c = trilinear::map(elements.corners(ex, ey, ez), {0.5, 0.5, 0.5});
    // The lines of constant r/R(z) (exact on the surface): t = (x R'/R, y R'/R, 1).
    const double slope = dR * std::numbers::pi / L * std::cos(std::numbers::pi * c[2] / L) / g.radius(c[2]);
    const Point3 t{c[0] * slope, c[1] * slope, 1.0};
    const bool surface = ex == 0 || ey == 0 || ex == E[0] - 1 || ey == E[1] - 1;
    // The end faces are equipotentials: the flow leaves them axially, and turns to the
    // surface within about one belly radius; compare in the middle 3/4.
    if (c[2] < L / 8 || c[2] > 7 * L / 8) return;
    if (surface) {
      worst = std::max(worst, angle_degrees(d, t));
      worst_axis = std::max(worst_axis, angle_degrees({0, 0, 1}, t));
    } else {
      worst_interior = std::max(worst_interior, angle_degrees(d, t));
    }
  });
  INFO("largest angle to the surface-following direction: surface elements "
       << worst << " deg, interior " << worst_interior << " deg; the z axis deviates up to " << worst_axis
       << " deg");
  CHECK(worst_axis > 15.0);  // the test geometry is clearly curved
  CHECK(worst < 2.5);
  CHECK(worst_interior < 2.5);
}
