// The pure-Neumann operator div(M grad u) on the curved spindle mesh, with a constant
// anisotropic tensor M, against a manufactured solution: u = sin(1.3x) cos(0.9y) sin(0.7z + 0.3),
// f = -div(M grad u) in the volume and g = (M grad u) . n on the boundary (both analytic),
// b = int f N + int g N dS. Observed orders over three refinements: 2 in L2, 1 in H1
// (errors after removing the mean, the problem's gauge).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "muscle_emg/volume/hexahedral_elements.hpp"
#include "muscle_emg/volume/pure_neumann_solver.hpp"

using namespace muscle_emg;

namespace {

const Point3 k{1.3, 0.9, 0.7};
double u(const Point3& x) {
  return std::sin(k[0] * x[0]) * std::cos(k[1] * x[1]) * std::sin(k[2] * x[2] + 0.3);
}
Point3 grad_u(const Point3& x) {
  const double s0 = std::sin(k[0] * x[0]), c0 = std::cos(k[0] * x[0]);
  const double s1 = std::sin(k[1] * x[1]), c1 = std::cos(k[1] * x[1]);
  const double s2 = std::sin(k[2] * x[2] + 0.3), c2 = std::cos(k[2] * x[2] + 0.3);
  return {k[0] * c0 * c1 * s2, -k[1] * s0 * s1 * s2, k[2] * s0 * c1 * c2};
}
trilinear::Matrix3 hessian_u(const Point3& x) {
  const double s0 = std::sin(k[0] * x[0]), c0 = std::cos(k[0] * x[0]);
  const double s1 = std::sin(k[1] * x[1]), c1 = std::cos(k[1] * x[1]);
  const double s2 = std::sin(k[2] * x[2] + 0.3), c2 = std::cos(k[2] * x[2] + 0.3);
  trilinear::Matrix3 h{};
  h[0][0] = -k[0] * k[0] * u(x);
  h[1][1] = -k[1] * k[1] * u(x);
  h[2][2] = -k[2] * k[2] * u(x);
  h[0][1] = h[1][0] = -k[0] * k[1] * c0 * s1 * s2;
  h[0][2] = h[2][0] = k[0] * k[2] * c0 * c1 * c2;
  h[1][2] = h[2][1] = -k[1] * k[2] * s0 * s1 * c2;
  return h;
}

Tensor3 tensor() {
  const double n = std::sqrt(0.3 * 0.3 + 0.2 * 0.2 + 1.0);
  return transversely_isotropic({0.3 / n, -0.2 / n, 1.0 / n}, 3.0, 0.5);
}

// Adds int_face g N_a dS over the 6 boundary faces of the owned boundary elements into b.
void add_boundary_flux(const HexElements& elements, const Tensor3& M, Vec b) {
  const auto& E = elements.counts();
  const double gp[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double gw[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  assemble_element_vectors(
      elements, b,
      [&](PetscInt ex, PetscInt ey, PetscInt ez, const trilinear::Corners& x, std::array<double, 8>& fe) {
        const PetscInt e[3] = {ex, ey, ez};
        const Point3 centre = trilinear::map(x, {0.5, 0.5, 0.5});
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side) {
            if (e[axis] != (side ? E[axis] - 1 : 0)) continue;
            const int t1 = (axis + 1) % 3, t2 = (axis + 2) % 3;
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) {
                Point3 r{};
                r[axis] = side;
                r[t1] = gp[i];
                r[t2] = gp[j];
                const auto J = trilinear::jacobian(x, r).J;
                const Point3 a{J[0][t1], J[1][t1], J[2][t1]}, c{J[0][t2], J[1][t2], J[2][t2]};
                Point3 n{a[1] * c[2] - a[2] * c[1], a[2] * c[0] - a[0] * c[2], a[0] * c[1] - a[1] * c[0]};
                const Point3 p = trilinear::map(x, r);
                const double out =
                    (p[0] - centre[0]) * n[0] + (p[1] - centre[1]) * n[1] + (p[2] - centre[2]) * n[2];
                if (out < 0) n = {-n[0], -n[1], -n[2]};  // |n| = the area element
                const Point3 gu = grad_u(p);
                double flux = 0.0;
                for (int q = 0; q < 3; ++q)
                  flux += n[q] * (M[q][0] * gu[0] + M[q][1] * gu[1] + M[q][2] * gu[2]);
                const auto N = trilinear::shape(r);
                for (int node = 0; node < 8; ++node) fe[node] += gw[i] * gw[j] * flux * N[node];
              }
          }
      });
}

// {L2 error, H1 seminorm error} of the discrete solution after removing the mean difference.
std::array<double, 2> errors(const HexElements& elements, Vec solution) {
  DM dm = elements.dm();
  PetscVec local;
  MUSCLE_EMG_PETSC(DMCreateLocalVector(dm, local.out()));
  MUSCLE_EMG_PETSC(DMGlobalToLocalBegin(dm, solution, INSERT_VALUES, local));
  MUSCLE_EMG_PETSC(DMGlobalToLocalEnd(dm, solution, INSERT_VALUES, local));
  const PetscScalar*** v = nullptr;
  MUSCLE_EMG_PETSC(DMDAVecGetArrayRead(dm, local, &v));
  double volume = 0, mean = 0, square = 0, h1 = 0;
  elements.for_each([&](PetscInt ex, PetscInt ey, PetscInt ez) {
    const auto x = elements.corners(ex, ey, ez);
    double ua[8];
    for (int a = 0; a < 8; ++a) ua[a] = v[ez + ((a >> 2) & 1)][ey + ((a >> 1) & 1)][ex + (a & 1)];
    trilinear::gauss(3, [&](const Point3& r, double w) {
      const auto j = trilinear::jacobian(x, r);
      const auto n = trilinear::shape(r);
      const auto g = trilinear::physical_gradients(r, j);
      const Point3 p = trilinear::map(x, r);
      double uh = 0.0;
      Point3 guh{0, 0, 0};
      for (int a = 0; a < 8; ++a) {
        uh += n[a] * ua[a];
        for (int i = 0; i < 3; ++i) guh[i] += g[a][i] * ua[a];
      }
      const double dv = w * std::abs(j.det), e = uh - u(p);
      const Point3 gu = grad_u(p);
      volume += dv;
      mean += dv * e;
      square += dv * e * e;
      for (int i = 0; i < 3; ++i) h1 += dv * (guh[i] - gu[i]) * (guh[i] - gu[i]);
    });
  });
  MUSCLE_EMG_PETSC(DMDAVecRestoreArrayRead(dm, local, &v));
  return {std::sqrt(square - mean * mean / volume), std::sqrt(h1)};
}

std::array<double, 2> solve_on_spindle(int elements_per_direction) {
  MeshParameters p;
  p.geometry.shape = Shape::spindle;
  p.geometry.length = 2.0;
  p.geometry.radius_max = 1.0;
  p.geometry.radius_end = 0.6;
  p.stride_across = p.stride_along = 1;
  p.fibers_x = p.fibers_y = elements_per_direction + 1;
  p.fiber_elements = elements_per_direction;
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  const HexElements elements(mesh.volume_dm());
  const Tensor3 M = tensor();
  PetscMat A;
  MUSCLE_EMG_PETSC(DMCreateMatrix(mesh.volume_dm(), A.out()));
  assemble_stiffness(
      elements,
      [&](PetscInt, PetscInt, PetscInt, Tensor3& t) {
        t = M;
        return true;
      },
      A);
  PetscVec b, x;
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), b.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), x.out()));
  MUSCLE_EMG_PETSC(VecSet(b, 0.0));
  MUSCLE_EMG_PETSC(VecSet(x, 0.0));
  assemble_load(
      elements,
      [&](const Point3& q) {
        const auto h = hessian_u(q);
        double f = 0.0;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) f -= M[i][j] * h[i][j];
        return f;
      },
      b);
  add_boundary_flux(elements, M, b);
  KrylovParameters kp;
  kp.rtol = 1e-11;
  kp.prefix = "mms_";
  PureNeumannSolver solver(std::move(A), elements, kp);
  solver.solve(b, x);
  return errors(elements, x);
}

}  // namespace

TEST_CASE("phi_e operator on the spindle, anisotropic tensor: order 2 in L2 and 1 in H1") {
  std::vector<std::array<double, 2>> e;
  for (int n : {8, 16, 32}) e.push_back(solve_on_spindle(n));
  for (std::size_t i = 0; i + 1 < e.size(); ++i) {
    const double l2 = std::log2(e[i][0] / e[i + 1][0]), h1 = std::log2(e[i][1] / e[i + 1][1]);
    INFO("refinement " << i << ": L2 " << e[i][0] << " -> " << e[i + 1][0] << " (order " << l2 << "), H1 "
                       << e[i][1] << " -> " << e[i + 1][1] << " (order " << h1 << ")");
    CHECK(l2 > 1.8);
    CHECK(l2 < 2.3);
    CHECK(h1 > 0.9);
    CHECK(h1 < 1.25);
  }
}
