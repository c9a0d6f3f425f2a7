#include "muscle_emg/volume/hexahedral_elements.hpp"

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

Tensor3 transversely_isotropic(const Point3& d, double along, double across) {
  Tensor3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = (i == j ? across : 0.0) + (along - across) * d[i] * d[j];
  return t;
}

HexElements::HexElements(DM dm) : dm_(dm) {
  PetscInt M = 0, N = 0, P = 0;
  MUSCLE_EMG_PETSC(DMDAGetInfo(dm, nullptr, &M, &N, &P, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                               nullptr, nullptr, nullptr));
  counts_ = {M - 1, N - 1, P - 1};
  GridBox n;
  MUSCLE_EMG_PETSC(DMDAGetCorners(dm, &n.xs, &n.ys, &n.zs, &n.nx, &n.ny, &n.nz));
  auto clip = [](PetscInt start, PetscInt count, PetscInt last) {
    return std::max<PetscInt>(0, std::min(start + count, last) - start);
  };
  owned_ = {n.xs, n.ys, n.zs, clip(n.xs, n.nx, M - 1), clip(n.ys, n.ny, N - 1), clip(n.zs, n.nz, P - 1)};
  MUSCLE_EMG_PETSC(DMGetCoordinateDM(dm, &coordinate_dm_));
  MUSCLE_EMG_PETSC(DMGetCoordinatesLocal(dm, &local_coordinates_));
  MUSCLE_EMG_VERIFY(local_coordinates_ != nullptr, "the 3D DMDA has no coordinates");
  MUSCLE_EMG_PETSC(DMDAVecGetArrayDOFRead(coordinate_dm_, local_coordinates_, &xyz_));
}

HexElements::~HexElements() {
  if (xyz_) DMDAVecRestoreArrayDOFRead(coordinate_dm_, local_coordinates_, &xyz_);
}

trilinear::Corners HexElements::corners(PetscInt ex, PetscInt ey, PetscInt ez) const {
  trilinear::Corners c{};
  for (int a = 0; a < 8; ++a) {
    const PetscScalar* p = xyz_[ez + ((a >> 2) & 1)][ey + ((a >> 1) & 1)][ex + (a & 1)];
    c[a] = {p[0], p[1], p[2]};
  }
  return c;
}

std::array<std::array<double, 8>, 8> element_stiffness(const trilinear::Corners& x, const Tensor3& t) {
  std::array<std::array<double, 8>, 8> k{};
  trilinear::gauss(2, [&](const Point3& r, double w) {
    const auto j = trilinear::jacobian(x, r);
    const auto g = trilinear::physical_gradients(r, j);
    const double dv = w * std::abs(j.det);
    std::array<Point3, 8> tg{};  // T grad N_b
    for (int b = 0; b < 8; ++b)
      for (int i = 0; i < 3; ++i) tg[b][i] = t[i][0] * g[b][0] + t[i][1] * g[b][1] + t[i][2] * g[b][2];
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b)
        k[a][b] += dv * (g[a][0] * tg[b][0] + g[a][1] * tg[b][1] + g[a][2] * tg[b][2]);
  });
  return k;
}

namespace {

std::array<MatStencil, 8> element_stencil(PetscInt ex, PetscInt ey, PetscInt ez) {
  std::array<MatStencil, 8> s{};
  for (int a = 0; a < 8; ++a) {
    s[a].i = ex + (a & 1);
    s[a].j = ey + ((a >> 1) & 1);
    s[a].k = ez + ((a >> 2) & 1);
    s[a].c = 0;
  }
  return s;
}

}  // namespace

void assemble_element_vectors(const HexElements& elements, Vec b, const ElementVector& element_vector) {
  DM dm = elements.dm();
  PetscVec local, sum;
  MUSCLE_EMG_PETSC(DMCreateLocalVector(dm, local.out()));
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, sum.out()));
  MUSCLE_EMG_PETSC(VecSet(local, 0.0));
  MUSCLE_EMG_PETSC(VecSet(sum, 0.0));
  PetscScalar*** v = nullptr;
  MUSCLE_EMG_PETSC(DMDAVecGetArray(dm, local, &v));
  elements.for_each([&](PetscInt ex, PetscInt ey, PetscInt ez) {
    std::array<double, 8> fe{};
    element_vector(ex, ey, ez, elements.corners(ex, ey, ez), fe);
    for (int a = 0; a < 8; ++a) v[ez + ((a >> 2) & 1)][ey + ((a >> 1) & 1)][ex + (a & 1)] += fe[a];
  });
  MUSCLE_EMG_PETSC(DMDAVecRestoreArray(dm, local, &v));
  MUSCLE_EMG_PETSC(DMLocalToGlobalBegin(dm, local, ADD_VALUES, sum));
  MUSCLE_EMG_PETSC(DMLocalToGlobalEnd(dm, local, ADD_VALUES, sum));
  MUSCLE_EMG_PETSC(VecAXPY(b, 1.0, sum));
}

void assemble_stiffness(const HexElements& elements, const ElementTensor& tensor, Mat A) {
  elements.for_each([&](PetscInt ex, PetscInt ey, PetscInt ez) {
    Tensor3 t{};
    if (!tensor(ex, ey, ez, t)) return;
    const auto k = element_stiffness(elements.corners(ex, ey, ez), t);
    const auto s = element_stencil(ex, ey, ez);
    MUSCLE_EMG_PETSC(MatSetValuesStencil(A, 8, s.data(), 8, s.data(), &k[0][0], ADD_VALUES));
  });
  MUSCLE_EMG_PETSC(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  MUSCLE_EMG_PETSC(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
}

void assemble_lumped_mass(const HexElements& elements, Vec m) {
  MUSCLE_EMG_PETSC(VecSet(m, 0.0));
  assemble_element_vectors(
      elements, m, [](PetscInt, PetscInt, PetscInt, const trilinear::Corners& x, std::array<double, 8>& fe) {
        trilinear::gauss(2, [&](const Point3& r, double w) {
          const auto n = trilinear::shape(r);
          const double dv = w * std::abs(trilinear::jacobian(x, r).det);
          for (int a = 0; a < 8; ++a) fe[a] += dv * n[a];
        });
      });
}

void assemble_load(const HexElements& elements, const std::function<double(const Point3&)>& g, Vec b) {
  assemble_element_vectors(
      elements, b, [&](PetscInt, PetscInt, PetscInt, const trilinear::Corners& x, std::array<double, 8>& fe) {
        trilinear::gauss(3, [&](const Point3& r, double w) {
          const auto n = trilinear::shape(r);
          const double value = g(trilinear::map(x, r)) * w * std::abs(trilinear::jacobian(x, r).det);
          for (int a = 0; a < 8; ++a) fe[a] += value * n[a];
        });
      });
}

}  // namespace muscle_emg
