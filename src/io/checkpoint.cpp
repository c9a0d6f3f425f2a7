#include "muscle_emg/io/checkpoint.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <petscviewerhdf5.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "muscle_emg/io/hdf5_file.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg {

namespace {

std::string path_of(const std::string& directory) { return directory + "/" + Checkpoint::file_name; }

// Rank 0's serial access to the record dataset (the parallel library opens a file serially
// with the default access list). Every handle is owned, so a failure on the way closes them;
// the file is closed explicitly, last, so that a failed close (the data not on disk) is seen.
void write_record_serial(const std::string& path, const std::string& text) {
  Hdf5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  if (!file.valid()) throw RuntimeError("checkpoint: cannot reopen " + path + " to write its record");
  herr_t written = -1;
  {
    const Hdf5Handle type(H5Tcopy(H5T_C_S1));
    const Hdf5Handle space(H5Screate(H5S_SCALAR));
    if (type.valid() && space.valid() && H5Tset_size(type, text.empty() ? 1 : text.size()) >= 0) {
      const Hdf5Handle set(H5Dcreate2(file, "record", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
      if (set.valid()) written = H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str());
    }
  }
  const herr_t closed = H5Fclose(file.release());
  if (written < 0 || closed < 0) throw RuntimeError("checkpoint: cannot write the record of " + path);
}

// The record text, or "" when the file or its record is missing (HDF5's own error stack off).
std::string read_record_serial(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) return "";
  const Hdf5ErrorsSilenced quiet;
  const Hdf5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid()) return "";
  const Hdf5Handle set(H5Dopen2(file, "record", H5P_DEFAULT));
  if (!set.valid()) return "";
  const Hdf5Handle type(H5Dget_type(set));
  const std::size_t size = type.valid() ? H5Tget_size(type) : 0;
  if (size == 0) return "";
  std::string text(size, '\0');
  const Hdf5Handle memory(H5Tcopy(H5T_C_S1));
  if (!memory.valid() || H5Tset_size(memory, size) < 0 ||
      H5Dread(set, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) < 0) {
    return "";
  }
  while (!text.empty() && text.back() == '\0') text.pop_back();
  return text;
}

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Collective. Views (FILE_MODE_WRITE) or loads (FILE_MODE_READ) each Vec as the dataset of its
// checkpoint name, its own object name restored afterwards.
void transfer_vecs(const std::string& path, PetscFileMode mode,
                   const std::vector<std::pair<std::string, Vec>>& vecs, MPI_Comm comm) {
  PetscHandle<PetscViewer, PetscViewerDestroy> viewer;
  MUSCLE_EMG_PETSC(PetscViewerHDF5Open(comm, path.c_str(), mode, viewer.out()));
  for (const auto& [name, v] : vecs) {
    const char* old_name = nullptr;
    MUSCLE_EMG_PETSC(PetscObjectGetName(reinterpret_cast<PetscObject>(v), &old_name));
    const std::string keep = old_name ? old_name : "";
    MUSCLE_EMG_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(v), name.c_str()));
    MUSCLE_EMG_PETSC(mode == FILE_MODE_WRITE ? VecView(v, viewer) : VecLoad(v, viewer));
    MUSCLE_EMG_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(v), keep.c_str()));
  }
}

}  // namespace

bool Checkpoint::exists(const std::string& directory) {
  return !read_record_serial(path_of(directory)).empty();
}

void Checkpoint::write(const std::string& directory, const nlohmann::json& record,
                       const std::vector<std::pair<std::string, Vec>>& vecs, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string final_path = path_of(directory), tmp = final_path + ".tmp";
  transfer_vecs(tmp, FILE_MODE_WRITE, vecs, comm);
  int failed = 0;
  std::string message;
  if (rank == 0) {
    try {
      write_record_serial(tmp, record.dump());
      sync_file(tmp);
      // Fault injection for the tests: die as a kill -9 would, with the new checkpoint complete
      // under its temporary name and the previous one still in place.
      if (fault_requested("kill-in-checkpoint")) std::raise(SIGKILL);
      if (std::rename(tmp.c_str(), final_path.c_str()) != 0) {
        throw RuntimeError("checkpoint: cannot rename " + tmp + " to " + final_path);
      }
      sync_file(directory);
    } catch (const RuntimeError& e) {
      failed = 1;
      message = e.what();
    }
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, comm);
  if (failed) throw RuntimeError(rank == 0 ? message : "checkpoint: rank 0 failed to write " + final_path);
}

nlohmann::json Checkpoint::read_record(const std::string& directory, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string text;
  if (rank == 0) text = read_record_serial(path_of(directory));
  unsigned long size = text.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG, 0, comm);
  text.resize(size);
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, comm);
  if (text.empty()) {
    throw InputError("--restart: " + path_of(directory) +
                     ": no complete checkpoint there (expected a run's output directory with checkpoint.h5)");
  }
  nlohmann::json record = nlohmann::json::parse(text, nullptr, false);
  if (record.is_discarded() || !record.contains("format")) {
    throw InputError("--restart: " + path_of(directory) + ": the checkpoint's record is not valid");
  }
  return record;
}

void Checkpoint::read_vecs(const std::string& directory, const std::vector<std::pair<std::string, Vec>>& vecs,
                           MPI_Comm comm) {
  transfer_vecs(path_of(directory), FILE_MODE_READ, vecs, comm);
}

}  // namespace muscle_emg
