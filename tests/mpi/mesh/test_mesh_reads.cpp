// What each rank reads from a mesh file, counted (MuscleMesh::file_bytes_read) at 1, 2 and 8
// ranks, against the box it should read, computed here from its fiber box and the file's
// strides: the geometry-grid columns of its fibers plus one 3D element on each side, over the
// whole length (24 B per grid node). The ratio to its own slices (+ one on each side) is what
// reading own slices only would save (docs/meshes.md: not done yet).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "../../support/over_ranks.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"

using namespace muscle_emg;

TEST_CASE("each rank reads the grid columns of its own fibers, counted", "[mesh][file][mpi]") {
  const std::string path = std::string(MUSCLE_EMG_BINARY_DIR) + "/tests/mpi/mesh/reads.h5";
  int rank = 0, status = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0) {
    const std::string command = "/usr/bin/python3 " + std::string(MUSCLE_EMG_SOURCE_DIR) +
                                "/scripts/make_mesh " + path +
                                " --fibers 25 --elements 96 --stride 3,3,3 > /dev/null";
    status = std::system(command.c_str());
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  REQUIRE(status == 0);
  MeshParameters p;
  p.geometry = {Shape::spindle, 4.0, 1.0, 1.0, 1.0, 0.4, 0.0};
  p.fibers_x = p.fibers_y = 25;
  p.fiber_elements = 96;
  p.stride_across = p.stride_along = 3;
  p.file = MeshFileHeader::read(path);
  p.geometry.shape = Shape::file;
  const MuscleMesh mesh(p, PETSC_COMM_WORLD);
  const GridBox& b = mesh.fiber_box();
  const MeshFileHeader& h = p.file;
  // Grid nodes covering fibers [f0, f1] along an axis of stride s: cells f0 / s .. f1 / s + 1.
  auto grid_nodes = [&](PetscInt first, PetscInt count, PetscInt fibers, int axis) {
    const std::int64_t s = h.stride[static_cast<std::size_t>(axis)],
                       G = h.grid[static_cast<std::size_t>(axis)];
    const std::int64_t f0 = std::max<std::int64_t>(first - p.stride_across, 0);
    const std::int64_t f1 = std::min<std::int64_t>(first + count - 1 + p.stride_across, fibers - 1);
    const std::int64_t lo = std::min(f0 / s, G - 2), hi = std::min(std::min(f1 / s, G - 2) + 2, G);
    return hi - lo;
  };
  const std::int64_t columns = grid_nodes(b.xs, b.nx, p.fibers_x, 0) * grid_nodes(b.ys, b.ny, p.fibers_y, 1);
  const std::int64_t expected = b.count() > 0 ? 24 * columns * h.grid[2] : 0;
  const std::int64_t own_slices =
      b.count() > 0 ? 24 * columns * std::min<std::int64_t>(b.nz / 3 + 3, h.grid[2]) : 0;
  const std::int64_t read = mesh.file_bytes_read();
  const std::int64_t file = 24 * h.grid[0] * h.grid[1] * h.grid[2];
  const std::int64_t all = test::sum_over_ranks(read);
  INFO("rank " << rank << " of " << test::ranks() << " (" << mesh.decomposition().text() << "): read " << read
               << " B, expected " << expected << " B, own slices would be " << own_slices << " B");
  WARN(test::ranks() << " ranks (" << mesh.decomposition().text() << "): " << all << " B read in all from a "
                     << file << " B grid (" << static_cast<double>(all) / static_cast<double>(file)
                     << "x); rank 0 " << read << " B, " << own_slices << " B with its own slices only");
  CHECK(test::sum_over_ranks(read == expected ? 0 : 1) == 0);
  CHECK(all >= file);  // the boxes cover the grid
}
