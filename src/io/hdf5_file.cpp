#include "muscle_emg/io/hdf5_file.hpp"

#include <filesystem>

#include <algorithm>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

void hdf5_check(herr_t status, const std::string& what) {
  if (status < 0) throw RuntimeError("HDF5: " + what + " failed");
}

Hdf5Handle Hdf5Handle::checked(hid_t id, const std::string& what) {
  if (id < 0) throw RuntimeError("HDF5: " + what + " failed");
  return Hdf5Handle(id);
}

void Hdf5Handle::reset(hid_t id) {
  if (id_ >= 0) H5Idec_ref(id_);
  id_ = id;
}

Hdf5ErrorsSilenced::Hdf5ErrorsSilenced() {
  H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

Hdf5ErrorsSilenced::~Hdf5ErrorsSilenced() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }

long Hdf5File::series_length(const std::string& path, const std::string& dataset) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return -1;
  const Hdf5ErrorsSilenced quiet;
  const Hdf5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid()) return -1;
  const Hdf5Handle set(H5Dopen2(file.get(), dataset.c_str(), H5P_DEFAULT));
  if (!set.valid()) return -1;
  const Hdf5Handle space(H5Dget_space(set.get()));
  hsize_t dims[8] = {};
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) < 1 ||
      H5Sget_simple_extent_ndims(space.get()) > 8 ||
      H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
    return -1;
  return static_cast<long>(dims[0]);
}

namespace {
const auto& check = hdf5_check;
Hdf5Handle checked(hid_t id, const std::string& what) { return Hdf5Handle::checked(id, what); }
}  // namespace

Hdf5File::Hdf5File(const std::string& path, Mode mode, MPI_Comm comm) : comm_(comm) {
  const Hdf5Handle access = checked(H5Pcreate(H5P_FILE_ACCESS), "file access list");
  check(H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL), "MPI-IO driver");
  if (mode == Mode::create) {
    file_.reset(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access));
  } else {
    file_.reset(H5Fopen(path.c_str(), mode == Mode::append ? H5F_ACC_RDWR : H5F_ACC_RDONLY, access));
  }
  if (!file_.valid())
    throw RuntimeError("HDF5: cannot " + std::string(mode == Mode::create ? "create " : "open ") + path);
  transfer_ = checked(H5Pcreate(H5P_DATASET_XFER), "transfer list");
  check(H5Pset_dxpl_mpio(transfer_, H5FD_MPIO_COLLECTIVE), "collective transfer");
}

Hdf5File::~Hdf5File() {
  transfer_.reset();
  if (file_.valid()) H5Fclose(file_.release());  // the file itself: closed now, not at the last reference
}

void Hdf5File::flush() { check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush"); }

Hdf5Handle Hdf5File::create_dataset(const std::string& path, hid_t type, const std::vector<hsize_t>& dims) {
  const Hdf5Handle links = checked(H5Pcreate(H5P_LINK_CREATE), "link list");
  H5Pset_create_intermediate_group(links, 1);
  const Hdf5Handle space =
      checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "dataspace");
  return checked(H5Dcreate2(file_, path.c_str(), type, space, links, H5P_DEFAULT, H5P_DEFAULT),
                 "create dataset " + path);
}

void Hdf5File::append_row(const std::string& path, const std::vector<double>& row,
                          const std::vector<std::int64_t>& row_shape) {
  hsize_t row_size = 1;
  for (const std::int64_t n : row_shape) row_size *= static_cast<hsize_t>(n);
  MUSCLE_EMG_VERIFY(row_size > 0 && !row.empty() && row.size() % row_size == 0,
                    "append_row: " + path + " has the wrong row size");
  const hsize_t added = row.size() / row_size;  // whole rows, appended in one collective write
  std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{std::max<hsize_t>(1, 8192 / row_size)};
  for (const std::int64_t n : row_shape) {
    dims.push_back(static_cast<hsize_t>(n));
    max_dims.push_back(static_cast<hsize_t>(n));
    chunk.push_back(static_cast<hsize_t>(n));
  }
  Hdf5Handle set;
  if (H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0) {
    set = checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), "open " + path);
  } else {
    const Hdf5Handle links = checked(H5Pcreate(H5P_LINK_CREATE), "link list");
    H5Pset_create_intermediate_group(links, 1);
    const Hdf5Handle layout = checked(H5Pcreate(H5P_DATASET_CREATE), "dataset creation list");
    check(H5Pset_chunk(layout, static_cast<int>(chunk.size()), chunk.data()), "chunk " + path);
    const Hdf5Handle space =
        checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()), "dataspace");
    set = checked(H5Dcreate2(file_, path.c_str(), H5T_NATIVE_DOUBLE, space, links, layout, H5P_DEFAULT),
                  "create dataset " + path);
  }
  {
    const Hdf5Handle old_space = checked(H5Dget_space(set), "dataspace of " + path);
    H5Sget_simple_extent_dims(old_space, dims.data(), nullptr);
  }
  const hsize_t rows = dims[0];
  dims[0] = rows + added;
  check(H5Dset_extent(set, dims.data()), "extend " + path);
  const Hdf5Handle file_space = checked(H5Dget_space(set), "dataspace of " + path);
  std::vector<hsize_t> start(dims.size(), 0), count(dims.begin(), dims.end());
  start[0] = rows;
  count[0] = added;
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  const hsize_t values = row.size();
  const Hdf5Handle mem_space = checked(H5Screate_simple(1, &values, nullptr), "dataspace");
  if (rank == 0) {
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
          "hyperslab");
  } else {
    H5Sselect_none(file_space);
    H5Sselect_none(mem_space);
  }
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, mem_space, file_space, transfer_, row.data()), "write " + path);
}

void Hdf5File::write_box_typed(const std::string& path, const std::array<std::int64_t, 3>& global,
                               const GridBox& box, int components, hid_t type, const void* data) {
  const hsize_t n = static_cast<hsize_t>(global[0] * global[1] * global[2]);
  std::vector<hsize_t> dims{n};
  if (components > 1) dims.push_back(static_cast<hsize_t>(components));
  const Hdf5Handle set = create_dataset(path, type, dims);
  const Hdf5Handle file_space = checked(H5Dget_space(set), "dataspace of " + path);
  const hsize_t local = static_cast<hsize_t>(box.count());
  if (local == 0) {
    H5Sselect_none(file_space);
  } else {
    // The box is nz planes, each ny runs of nx nodes at stride Nx: one regular hyperslab per plane.
    H5Sselect_none(file_space);
    const hsize_t c = static_cast<hsize_t>(components);
    for (PetscInt k = box.zs; k < box.zs + box.nz; ++k) {
      const hsize_t first = static_cast<hsize_t>(box.xs + global[0] * (box.ys + global[1] * k));
      hsize_t start[2] = {first, 0};
      hsize_t stride[2] = {static_cast<hsize_t>(global[0]), 1};
      hsize_t count[2] = {static_cast<hsize_t>(box.ny), 1};
      hsize_t block[2] = {static_cast<hsize_t>(box.nx), c};
      check(H5Sselect_hyperslab(file_space, H5S_SELECT_OR, start, stride, count, block), "hyperslab");
    }
  }
  std::vector<hsize_t> mem_dims{local > 0 ? local : 1};
  if (components > 1) mem_dims.push_back(static_cast<hsize_t>(components));
  const Hdf5Handle mem_space =
      checked(H5Screate_simple(static_cast<int>(mem_dims.size()), mem_dims.data(), nullptr), "dataspace");
  if (local == 0) H5Sselect_none(mem_space);
  check(H5Dwrite(set, type, mem_space, file_space, transfer_, data), "write " + path);
}

void Hdf5File::write_box(const std::string& path, const std::array<std::int64_t, 3>& global,
                         const GridBox& box, int components, const double* data) {
  write_box_typed(path, global, box, components, H5T_NATIVE_DOUBLE, data);
}

void Hdf5File::write_box(const std::string& path, const std::array<std::int64_t, 3>& global,
                         const GridBox& box, int components, const std::int64_t* data) {
  write_box_typed(path, global, box, components, H5T_NATIVE_INT64, data);
}

void Hdf5File::write_replicated_typed(const std::string& path, hid_t type, const void* data,
                                      const std::vector<std::int64_t>& shape) {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  const Hdf5Handle set = create_dataset(path, type, dims);
  hsize_t total = 1;
  for (const hsize_t d : dims) total *= d;
  if (total == 0) return;  // an empty dataset has no storage: HDF5 1.10 fails a collective write to it
  const Hdf5Handle file_space = checked(H5Dget_space(set), "dataspace of " + path);
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank != 0) H5Sselect_none(file_space);
  const Hdf5Handle mem_space = checked(H5Scopy(file_space), "dataspace");
  check(H5Dwrite(set, type, mem_space, file_space, transfer_, data), "write " + path);
}

void Hdf5File::write_replicated(const std::string& path, const std::vector<double>& data,
                                const std::vector<std::int64_t>& shape) {
  write_replicated_typed(path, H5T_NATIVE_DOUBLE, data.data(), shape);
}

void Hdf5File::write_replicated(const std::string& path, const std::vector<std::int64_t>& data,
                                const std::vector<std::int64_t>& shape) {
  write_replicated_typed(path, H5T_NATIVE_INT64, data.data(), shape);
}

void Hdf5File::write_pieces(const std::string& path, std::int64_t global_size, std::int64_t offset,
                            const std::vector<double>& piece) {
  const Hdf5Handle set = create_dataset(path, H5T_NATIVE_DOUBLE, {static_cast<hsize_t>(global_size)});
  if (global_size == 0) return;  // no storage to write to (see write_replicated_typed)
  const Hdf5Handle file_space = checked(H5Dget_space(set), "dataspace of " + path);
  const hsize_t count = piece.size();
  hsize_t start = static_cast<hsize_t>(offset);
  if (count == 0) {
    H5Sselect_none(file_space);
  } else {
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, &start, nullptr, &count, nullptr), "hyperslab");
  }
  const hsize_t mem_count = count > 0 ? count : 1;
  const Hdf5Handle mem_space = checked(H5Screate_simple(1, &mem_count, nullptr), "dataspace");
  if (count == 0) H5Sselect_none(mem_space);
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, mem_space, file_space, transfer_, piece.data()), "write " + path);
}

void Hdf5File::write_attribute(const std::string& name, const std::string& value) {
  const Hdf5Handle type = checked(H5Tcopy(H5T_C_S1), "string type");
  H5Tset_size(type, value.size() + 1);
  const Hdf5Handle space = checked(H5Screate(H5S_SCALAR), "dataspace");
  const Hdf5Handle attribute =
      checked(H5Acreate2(file_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name);
  check(H5Awrite(attribute, type, value.c_str()), "attribute " + name);
}

bool Hdf5File::exists(const std::string& path) const {
  // Each component must exist for H5Lexists on the full path to be defined.
  std::size_t from = 1;
  while (true) {
    const std::size_t slash = path.find('/', from);
    const std::string part = path.substr(0, slash);
    if (H5Lexists(file_, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
    from = slash + 1;
  }
}

void Hdf5File::remove(const std::string& path) {
  if (exists(path)) check(H5Ldelete(file_, path.c_str(), H5P_DEFAULT), "remove " + path);
}

std::vector<double> Hdf5File::read_all(const std::string& path) const {
  const Hdf5Handle set = checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), "open " + path);
  const hssize_t n = H5Sget_simple_extent_npoints(checked(H5Dget_space(set), "dataspace of " + path));
  std::vector<double> values(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  const herr_t status =
      values.empty() ? 0 : H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, transfer_, values.data());
  check(status, "read " + path);
  return values;
}

namespace {

struct TruncateVisit {
  hsize_t rows;
  std::vector<std::string> paths;
};

herr_t collect_extendible(hid_t object, const char* name, const H5O_info_t* info, void* data) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  const Hdf5Handle set(H5Dopen2(object, name, H5P_DEFAULT));
  if (!set.valid()) return 0;
  const Hdf5Handle space(H5Dget_space(set));
  if (!space.valid()) return 0;
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank > 0) {
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank)), max_dims(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space, dims.data(), max_dims.data());
    auto* visit = static_cast<TruncateVisit*>(data);
    if (max_dims[0] == H5S_UNLIMITED && dims[0] > visit->rows) visit->paths.emplace_back(name);
  }
  return 0;
}

}  // namespace

void Hdf5File::truncate_rows(std::size_t rows) {
  TruncateVisit visit{static_cast<hsize_t>(rows), {}};
  check(H5Ovisit(file_, H5_INDEX_NAME, H5_ITER_NATIVE, collect_extendible, &visit), "visit datasets");
  for (const std::string& path : visit.paths) {  // the same list on every rank: collective calls
    const Hdf5Handle set = checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), "open " + path);
    std::vector<hsize_t> dims;
    {
      const Hdf5Handle space = checked(H5Dget_space(set), "dataspace of " + path);
      dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
      H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    }
    dims[0] = visit.rows;
    check(H5Dset_extent(set, dims.data()), "truncate " + path);
  }
}

}  // namespace muscle_emg
