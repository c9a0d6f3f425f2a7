#pragma once
/// @file
/// Bounds on the paths of files opened through MPI-IO (parallel HDF5).
///
/// Open MPI 4.1's MPI-IO (ompio) tests file locking at every MPI_File_open by writing the file's
/// name plus ".locktest.RANK" into a 256-byte stack buffer with sprintf (sharedfp/lockedfile):
/// a longer name overflows it and glibc's fortify check aborts the process ("buffer overflow
/// detected"). So the name of every file muscle-emg opens that way, as it is passed (relative
/// paths count as written), is checked against this bound before the run.

#include <cstddef>
#include <string>

namespace muscle_emg {

/// The longest path of a file opened through MPI-IO: 255 bytes less ".locktest." and 7 digits
/// of rank.
constexpr std::size_t mpi_io_path_max = 255 - 10 - 7;

/// "" when `path` fits, else what is wrong with it ("N characters, more than the 238 ...").
std::string mpi_io_path_problem(const std::string& path);

/// `path` for a message: whole up to 80 characters, else its start and end and its length.
std::string shown_path(const std::string& path);

}  // namespace muscle_emg
