#pragma once
/// @file
/// A parallel HDF5 file (MPI-IO, collective transfers) and collective writes of the owned box
/// of a structured grid into a dataset in natural ordering (node (i, j, k) at i + Nx (j + Ny k)),
/// so that files do not depend on the number of ranks. Every rank writes its own hyperslab;
/// nothing is gathered.

#include <hdf5.h>
#include <mpi.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace muscle_emg {

struct GridBox;

/// Owns one HDF5 identifier (file, group, dataset, dataspace, datatype, property list or
/// attribute) and releases it when it goes out of scope, also when an exception passes
/// (H5Idec_ref: the object closes when its last reference goes). Move-only. Never wrap the
/// library's predefined ids (H5T_NATIVE_DOUBLE, H5P_DEFAULT, H5S_ALL).
class Hdf5Handle {
 public:
  Hdf5Handle() = default;
  explicit Hdf5Handle(hid_t id) : id_(id) {}
  /// Takes `id`, or throws RuntimeError "HDF5: <what> failed" when it is negative (an error).
  static Hdf5Handle checked(hid_t id, const std::string& what);
  ~Hdf5Handle() { reset(); }
  Hdf5Handle(Hdf5Handle&& other) noexcept : id_(other.release()) {}
  Hdf5Handle& operator=(Hdf5Handle&& other) noexcept {
    if (this != &other) reset(other.release());
    return *this;
  }
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;

  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }  // NOLINT: passes straight to the H5 C API
  bool valid() const { return id_ >= 0; }
  /// Releases the current id (if any) and takes `id`.
  void reset(hid_t id = -1);
  /// Gives up ownership without releasing.
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
};

/// Turns HDF5's printing of its error stack off for its lifetime (the previous handler comes
/// back at the end, also when an exception passes): for probes whose failure is an answer
/// (does this file have that dataset?). Not thread-safe, like HDF5's default stack.
class Hdf5ErrorsSilenced {
 public:
  Hdf5ErrorsSilenced();
  ~Hdf5ErrorsSilenced();
  Hdf5ErrorsSilenced(const Hdf5ErrorsSilenced&) = delete;
  Hdf5ErrorsSilenced& operator=(const Hdf5ErrorsSilenced&) = delete;

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

/// Throws RuntimeError "HDF5: <what> failed" when `status` is negative.
void hdf5_check(herr_t status, const std::string& what);

class Hdf5File {
 public:
  enum class Mode { create, read, append };
  /// Collective on `comm`. `create` truncates an existing file; `append` opens one for
  /// reading and writing (a restarted run continuing its time series).
  Hdf5File(const std::string& path, Mode mode, MPI_Comm comm);
  ~Hdf5File();
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  hid_t id() const { return file_.get(); }

  /// Not collective (one rank opens the file serially, read-only). The number of rows of the
  /// dataset `dataset` in `path`, or -1 when the file, or the dataset, is missing or unreadable.
  static long series_length(const std::string& path, const std::string& dataset);

  /// Collective. Writes `data` (the box's nodes in local order i, j, k fastest to slowest,
  /// `components` values each) into dataset `path` of shape [Nx Ny Nz, components]
  /// (components == 1: shape [Nx Ny Nz]). Missing groups on the path are created.
  void write_box(const std::string& path, const std::array<std::int64_t, 3>& global, const GridBox& box,
                 int components, const double* data);
  void write_box(const std::string& path, const std::array<std::int64_t, 3>& global, const GridBox& box,
                 int components, const std::int64_t* data);

  /// Collective. Writes a small array that every rank holds identically (rank 0 writes it).
  void write_replicated(const std::string& path, const std::vector<double>& data,
                        const std::vector<std::int64_t>& shape);
  void write_replicated(const std::string& path, const std::vector<std::int64_t>& data,
                        const std::vector<std::int64_t>& shape);

  /// Collective. Writes a 1D dataset of `global_size` values from contiguous per-rank pieces
  /// that start at `offset` (ranks' pieces in any order, not overlapping).
  void write_pieces(const std::string& path, std::int64_t global_size, std::int64_t offset,
                    const std::vector<double>& piece);

  /// Collective. Appends one row (identical on every rank; rank 0 writes it) to the extendible
  /// dataset `path` of shape [rows, row_shape...], created chunked with unlimited rows by the
  /// first call. For time series that grow while a run goes on (the EMG). `row` must hold
  /// the product of `row_shape` values (at least one), or a whole multiple of it: then as
  /// many rows are appended, in one collective write.
  void append_row(const std::string& path, const std::vector<double>& row,
                  const std::vector<std::int64_t>& row_shape);

  /// Collective. A string attribute on the file's root group.
  void write_attribute(const std::string& name, const std::string& value);
  /// Flushes to disk (so a crashed run leaves readable steps).
  void flush();

  /// Collective. True when the dataset or group `path` exists.
  bool exists(const std::string& path) const;
  /// Collective. Removes the link `path` (a dataset or group) when it exists.
  void remove(const std::string& path);
  /// Collective. All values of the double dataset `path` (every rank reads them).
  std::vector<double> read_all(const std::string& path) const;
  /// Collective. Cuts every extendible dataset (unlimited rows, as append_row makes them) to at
  /// most `rows` rows: a restarted run drops what was recorded after its checkpoint.
  void truncate_rows(std::size_t rows);

 private:
  Hdf5Handle create_dataset(const std::string& path, hid_t type, const std::vector<hsize_t>& dims);
  void write_box_typed(const std::string& path, const std::array<std::int64_t, 3>& global, const GridBox& box,
                       int components, hid_t type, const void* data);
  void write_replicated_typed(const std::string& path, hid_t type, const void* data,
                              const std::vector<std::int64_t>& shape);
  Hdf5Handle file_;
  Hdf5Handle transfer_;
  MPI_Comm comm_;
};

}  // namespace muscle_emg
