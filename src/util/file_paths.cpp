#include "muscle_emg/util/file_paths.hpp"

#include <fmt/format.h>

namespace muscle_emg {

std::string mpi_io_path_problem(const std::string& path) {
  if (path.size() <= mpi_io_path_max) return "";
  return fmt::format("{} characters, more than the {} that Open MPI's parallel I/O takes", path.size(),
                     mpi_io_path_max);
}

std::string shown_path(const std::string& path) {
  if (path.size() <= 80) return path;
  return fmt::format("{}...{} ({} characters)", path.substr(0, 40), path.substr(path.size() - 20),
                     path.size());
}

}  // namespace muscle_emg
