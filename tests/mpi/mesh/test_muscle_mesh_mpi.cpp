// The distributed mesh at 1, 2, 3 and 4 ranks: every fiber node and every 3D node is owned
// exactly once, the fiber grid sits on the 3D grid as the stride says, and the spindle's
// coordinates are the analytic shape.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "../../support/over_ranks.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"

using namespace muscle_emg;

namespace {

// A value true on every rank.
bool all(bool v) {
  int in = v ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MIN, PETSC_COMM_WORLD);
  return out == 1;
}

MeshParameters spindle() {
  MeshParameters p;
  p.geometry = {Shape::spindle, 4.0, 1.0, 1.0, 1.0, 0.4};
  p.fibers_x = 10;
  p.fibers_y = 7;
  p.fiber_elements = 24;
  p.layers = {{"fat", 0.2, 2, 0.4}};
  return p;
}

}  // namespace

TEST_CASE("every node is owned exactly once, and ownership is aligned", "[mesh][mpi]") {
  const MeshParameters p = spindle();
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  const MeshSizes& m = mesh.sizes();
  // Mark owned nodes in a global Vec: each entry must end at exactly 1.
  for (DM dm : {mesh.fiber_dm(), mesh.volume_dm()}) {
    PetscVec count;
    MUSCLE_EMG_PETSC(DMCreateGlobalVector(dm, count.out()));
    MUSCLE_EMG_PETSC(VecSet(count, 0.0));
    PetscVec local;
    MUSCLE_EMG_PETSC(DMCreateLocalVector(dm, local.out()));
    MUSCLE_EMG_PETSC(VecSet(local, 0.0));
    DMDALocalInfo info;
    MUSCLE_EMG_PETSC(DMDAGetLocalInfo(dm, &info));
    {
      VecWriteView l(local);
      for (PetscInt k = info.zs; k < info.zs + info.zm; ++k)
        for (PetscInt j = info.ys; j < info.ys + info.ym; ++j)
          for (PetscInt i = info.xs; i < info.xs + info.xm; ++i) {
            l[(i - info.gxs) + info.gxm * ((j - info.gys) + info.gym * (k - info.gzs))] = 1.0;
          }
    }
    MUSCLE_EMG_PETSC(DMLocalToGlobal(dm, local, ADD_VALUES, count));
    PetscReal lo = 0, hi = 0;
    MUSCLE_EMG_PETSC(VecMin(count, nullptr, &lo));
    MUSCLE_EMG_PETSC(VecMax(count, nullptr, &hi));
    CHECK(lo == 1.0);
    CHECK(hi == 1.0);
  }
  CHECK(test::sum_over_ranks(mesh.fiber_box().count()) == m.fiber_grid_nodes());
  CHECK(test::sum_over_ranks(mesh.volume_box().count()) == m.volume_nodes());

  // Every owned fiber node's 3D element has its 8 nodes among this rank's owned or ghost nodes.
  DMDALocalInfo v;
  MUSCLE_EMG_PETSC(DMDAGetLocalInfo(mesh.volume_dm(), &v));
  bool inside = true;
  const GridBox& f = mesh.fiber_box();
  for (PetscInt k = f.zs; k < f.zs + f.nz; ++k)
    for (PetscInt j = f.ys; j < f.ys + f.ny; ++j)
      for (PetscInt i = f.xs; i < f.xs + f.nx; ++i) {
        PetscInt e[3];
        double ref[3];
        mesh.locate_fiber_node(i, j, k, e, ref);
        inside = inside && e[0] >= v.gxs && e[0] + 1 < v.gxs + v.gxm && e[1] >= v.gys &&
                 e[1] + 1 < v.gys + v.gym && e[2] >= v.gzs && e[2] + 1 < v.gzs + v.gzm;
        for (double r : ref) inside = inside && r >= 0.0 && r <= 1.0;
      }
  CHECK(all(inside));
}

TEST_CASE("fibers on 3D mesh lines coincide with 3D nodes", "[mesh][mpi]") {
  MeshParameters p = spindle();
  p.layers.clear();  // ranks own coinciding nodes when no layer shifts the 3D indices
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  Vec fc = nullptr, vc = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(mesh.fiber_dm(), &fc));
  MUSCLE_EMG_PETSC(DMGetCoordinatesLocal(mesh.volume_dm(), &vc));
  VecReadView fxyz(fc), vxyz(vc);
  DMDALocalInfo v;
  MUSCLE_EMG_PETSC(DMDAGetLocalInfo(mesh.volume_dm(), &v));
  const GridBox& f = mesh.fiber_box();
  double worst = 0.0;
  PetscInt checked = 0;
  PetscInt n = 0;
  for (PetscInt k = f.zs; k < f.zs + f.nz; ++k)
    for (PetscInt j = f.ys; j < f.ys + f.ny; ++j)
      for (PetscInt i = f.xs; i < f.xs + f.nx; ++i, ++n) {
        if (i % p.stride_across || j % p.stride_across || k % p.stride_along) continue;
        const PetscInt a = i / p.stride_across, b = j / p.stride_across, c = k / p.stride_along;
        const PetscInt l = (a - v.gxs) + v.gxm * ((b - v.gys) + v.gym * (c - v.gzs));
        for (int d = 0; d < 3; ++d) worst = std::max(worst, std::abs(fxyz[3 * n + d] - vxyz[3 * l + d]));
        ++checked;
      }
  // (Fx-1)/3+1 x (Fy-1)/3+1 x Nz/3+1 coinciding nodes
  CHECK(test::sum_over_ranks(checked) == 4 * 3 * 9);
  CHECK(all(worst < 1e-14));
}

TEST_CASE("spindle coordinates follow the analytic shape", "[mesh][mpi]") {
  const MeshParameters p = spindle();
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  const auto radius = [&](double z) { return 0.4 + (1.0 - 0.4) * std::sin(std::numbers::pi * z / 4.0); };
  Vec fc = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(mesh.fiber_dm(), &fc));
  VecReadView c(fc);
  const GridBox& f = mesh.fiber_box();
  bool ok = true;
  PetscInt n = 0;
  for (PetscInt k = f.zs; k < f.zs + f.nz; ++k)
    for (PetscInt j = f.ys; j < f.ys + f.ny; ++j)
      for (PetscInt i = f.xs; i < f.xs + f.nx; ++i, ++n) {
        const double x = c[3 * n], y = c[3 * n + 1], z = c[3 * n + 2];
        const double r = std::hypot(x, y);
        ok = ok && std::abs(z - 4.0 * k / 24.0) < 1e-12 && r <= radius(z) * (1 + 1e-12);
        // Fibers on the muscle's boundary square lie on the circle of radius R(z).
        if (i == 0 || j == 0 || i == p.fibers_x - 1 || j == p.fibers_y - 1)
          ok = ok && std::abs(r - radius(z)) < 1e-12;
        if (2 * i == p.fibers_x - 1 && 2 * j == p.fibers_y - 1) ok = ok && r < 1e-12;
      }
  CHECK(all(ok));
  // The outermost 3D nodes lie on the fat layer's outer surface, R(z) + 0.2 cm.
  Vec vc = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(mesh.volume_dm(), &vc));
  VecReadView w(vc);
  const GridBox& b = mesh.volume_box();
  const MeshSizes& m = mesh.sizes();
  bool outer = true;
  n = 0;
  for (PetscInt k = b.zs; k < b.zs + b.nz; ++k)
    for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
      for (PetscInt i = b.xs; i < b.xs + b.nx; ++i, ++n) {
        const double r = std::hypot(w[3 * n], w[3 * n + 1]);
        if (i == 0 || j == 0 || i == m.volume_x - 1 || j == m.volume_y - 1) {
          outer = outer && std::abs(r - radius(w[3 * n + 2]) - 0.2) < 1e-12;
        }
      }
  CHECK(all(outer));
}

TEST_CASE("the ranks of one fiber column are consecutive (one node under block placement)", "[mesh][mpi]") {
  int size = 1, rank = 0;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MeshParameters p = spindle();
  if (size == 4) p.requested = {1, 2, 2};  // two fiber columns of two ranks each
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  const int pz = mesh.decomposition().pz;
  // Every rank's (xs, ys) fiber corner, by world rank.
  const GridBox& f = mesh.fiber_box();
  std::vector<PetscInt> mine{f.xs, f.ys, f.zs}, all_boxes(3 * size);
  MPI_Allgather(mine.data(), 3, MPIU_INT, all_boxes.data(), 3, MPIU_INT, PETSC_COMM_WORLD);
  bool consecutive = true;
  for (int r = 0; r < size; ++r) {
    const int first = r - r % pz;  // the column's first world rank
    consecutive = consecutive && all_boxes[3 * r] == all_boxes[3 * first] &&
                  all_boxes[3 * r + 1] == all_boxes[3 * first + 1] &&
                  (r == first || all_boxes[3 * r + 2] > all_boxes[3 * (r - 1) + 2]);
  }
  CHECK(consecutive);
  if (size == 4) CHECK(mesh.decomposition().text() == "1 x 2 x 2");
}
