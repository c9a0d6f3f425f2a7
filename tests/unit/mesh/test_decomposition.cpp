// The decomposition rule against the paper's own table (Maier et al. 2019, table 1: 24 cores
// per node), and the ownership arithmetic of the two grids.
#include <catch2/catch.hpp>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/error.hpp"

using namespace muscle_emg;

TEST_CASE("the decomposition rule reproduces the paper's weak-scaling table", "[mesh]") {
  struct Row {
    int ranks, px, py, pz;
  };
  // ranks, then x * y * z as published; the 3D grids are large enough not to limit any split.
  const Row table[] = {{4, 2, 2, 1},        {18, 3, 3, 2},      {64, 4, 4, 4},      {150, 5, 5, 6},
                       {448, 7, 8, 8},      {1200, 10, 10, 12}, {3468, 17, 17, 12}, {7776, 18, 18, 24},
                       {17496, 27, 27, 24}, {27744, 34, 34, 24}};
  for (const Row& row : table) {
    const Decomposition d = Decomposition::choose(row.ranks, 24, 1000, 1000, 1000);
    INFO(row.ranks << " ranks -> " << d.text());
    CHECK(d.px == row.px);
    CHECK(d.py == row.py);
    CHECK(d.pz == row.pz);
  }
}

TEST_CASE("the decomposition respects the grid and the node size", "[mesh]") {
  const Decomposition d = Decomposition::choose(8, 8, 1, 1, 100);  // one fiber column: all along z
  CHECK(d.text() == "1 x 1 x 8");
  CHECK_THROWS_AS(Decomposition::choose(7, 1, 2, 2, 1), RuntimeError);
}

TEST_CASE("the boxes of all ranks tile both grids, aligned", "[mesh]") {
  MeshParameters p;
  p.fibers_x = 13;
  p.fibers_y = 10;
  p.fiber_elements = 30;
  p.layers = {{"fat", 0.2, 2, 0.4}, {"skin", 0.1, 1, 1.0}};
  const MeshSizes m = MeshSizes::of(p);
  CHECK(m.elements_x == 4);
  CHECK(m.elements_y == 3);
  CHECK(m.elements_z == 10);
  CHECK(m.volume_x == 4 + 1 + 6);
  for (const Decomposition d : {Decomposition{1, 1, 1}, Decomposition{2, 3, 2}, Decomposition{4, 3, 10}}) {
    PetscInt fiber_total = 0, volume_total = 0;
    for (int ix = 0; ix < d.px; ++ix)
      for (int iy = 0; iy < d.py; ++iy)
        for (int iz = 0; iz < d.pz; ++iz) {
          const auto b = MuscleMesh::boxes(p, d, ix, iy, iz);
          CHECK(b[0].count() > 0);
          CHECK(b[1].count() > 0);
          fiber_total += b[0].count();
          volume_total += b[1].count();
          // Alignment: every owned fiber's 3D element nodes lie in the owned 3D range +- 1 (ghosts).
          for (PetscInt i = b[0].xs; i < b[0].xs + b[0].nx; ++i) {
            const PetscInt e = std::min<PetscInt>(i / p.stride_across, m.elements_x - 1) + m.layer_elements;
            CHECK(e >= b[1].xs - 1);
            CHECK(e + 1 <= b[1].xs + b[1].nx);
          }
          for (PetscInt k = b[0].zs; k < b[0].zs + b[0].nz; ++k) {
            const PetscInt e = std::min<PetscInt>(k / p.stride_along, m.elements_z - 1);
            CHECK(e >= b[1].zs - 1);
            CHECK(e + 1 <= b[1].zs + b[1].nz);
          }
        }
    CHECK(fiber_total == m.fiber_grid_nodes());
    // Fibers are balanced: per axis, part sizes differ by at most one fiber (node).
    for (int ix = 0; ix < d.px; ++ix)
      CHECK(std::abs(MuscleMesh::boxes(p, d, ix, 0, 0)[0].nx - 13 / d.px) <= 1);
    CHECK(volume_total == m.volume_nodes());
  }
}
