// Collective HDF5 writes at 1 and 2 ranks, including the empty datasets a run without
// firings (or without electrodes) produces.
#include <petscsys.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "muscle_emg/io/hdf5_file.hpp"

using namespace muscle_emg;

namespace {

std::vector<hsize_t> dims_of(hid_t file, const char* path) {
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims;
}

}  // namespace

TEST_CASE("empty and replicated datasets are written collectively", "[io][mpi]") {
  int rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  const std::string path =
      std::string(MUSCLE_EMG_BINARY_DIR) + "/test_hdf5_file_np" + std::to_string(size) + ".h5";
  {
    Hdf5File file(path, Hdf5File::Mode::create, PETSC_COMM_WORLD);
    file.write_replicated("/empty/time", std::vector<double>{}, {0});
    file.write_replicated("/empty/ids", std::vector<std::int64_t>{}, {0, 3});
    file.write_pieces("/empty/pieces", 0, 0, {});
    file.write_replicated("/small", std::vector<double>{1.0, 2.0, 3.0}, {3});
    // Rank r writes values r*2, r*2+1 at offset 2 r.
    file.write_pieces("/pieces", 2 * size, 2 * rank, {2.0 * rank, 2.0 * rank + 1});
  }
  int ok = 1;
  if (rank == 0) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ok = ok && dims_of(file, "/empty/time") == std::vector<hsize_t>{0};
    ok = ok && dims_of(file, "/empty/ids") == std::vector<hsize_t>{0, 3};
    ok = ok && dims_of(file, "/empty/pieces") == std::vector<hsize_t>{0};
    std::vector<double> small(3), pieces(2 * static_cast<std::size_t>(size));
    const hid_t s = H5Dopen2(file, "/small", H5P_DEFAULT);
    H5Dread(s, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, small.data());
    H5Dclose(s);
    const hid_t p = H5Dopen2(file, "/pieces", H5P_DEFAULT);
    H5Dread(p, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, pieces.data());
    H5Dclose(p);
    H5Fclose(file);
    ok = ok && small == std::vector<double>{1.0, 2.0, 3.0};
    for (std::size_t i = 0; i < pieces.size(); ++i) ok = ok && pieces[i] == static_cast<double>(i);
    std::filesystem::remove(path);
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  CHECK(ok == 1);
}
