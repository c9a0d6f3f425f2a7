#include "muscle_emg/mesh/muscle_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <numeric>

#include <fmt/format.h>
#include <mpi.h>

#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/util/file_paths.hpp"

namespace muscle_emg {

namespace {

const char* mesh_file_expected =
    "an HDF5 muscle mesh as docs/meshes.md describes (scripts/make_mesh writes one)";

// geometry.shape: file: the header sets the fiber grid and the length; fiber keys the scenario
// gives must agree with it.
void read_file_header(const ScenarioView& s, MeshParameters& p, MPI_Comm comm) {
  std::string path = s.string("geometry.file");
  if (path.empty())
    s.fail("geometry.file", "geometry.shape is file but no file is given", "the path of a mesh file");
  // A relative path is the scenario file's directory's first, then the working directory's.
  const SourceLocation where = s.location("geometry.file");
  std::error_code ec;
  if (std::filesystem::path(path).is_relative() && std::filesystem::is_regular_file(where.file, ec)) {
    const std::filesystem::path beside = std::filesystem::path(where.file).parent_path() / path;
    if (std::filesystem::exists(beside, ec)) path = beside.lexically_normal().string();
  }
  // A symbolic link loop, a path through a file, no permission: one located line (the throwing
  // calls of std::filesystem ended in MPI_Abort).
  (void)std::filesystem::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    s.fail("geometry.file", shown_path(path) + ": " + ec.message(), mesh_file_expected);
  if (const std::string why = mpi_io_path_problem(path); !why.empty())
    s.fail("geometry.file", shown_path(path) + ": the path is too long: " + why,
           "a shorter path (relative to the working directory, or a symbolic link)");
  try {
    p.file = MeshFileHeader::read(path, comm);
  } catch (const MeshFileError& e) {
    s.fail("geometry.file", path + ": " + e.what(), mesh_file_expected);
  }
  p.file_location = s.location("geometry.file");
  const std::array<std::pair<const char*, std::int64_t>, 3> counts{
      {{"fibers.count_x", p.file.fibers_x},
       {"fibers.count_y", p.file.fibers_y},
       {"fibers.elements", p.file.fiber_nodes - 1}}};
  for (const auto& [key, value] : counts) {
    if (s.given(key) && s.integer(key) != value) {
      s.fail(key,
             fmt::format("{} disagrees with the mesh file {}, which has {}", s.integer(key), path, value),
             fmt::format("{} (or leave the key out)", value));
    }
    if (value > std::numeric_limits<int>::max())
      s.fail("geometry.file", path + ": fiber grid too large", "fewer fibers");
  }
  p.fibers_x = static_cast<int>(p.file.fibers_x);
  p.fibers_y = static_cast<int>(p.file.fibers_y);
  p.fiber_elements = static_cast<int>(p.file.fiber_nodes - 1);
  p.geometry.length = p.file.length;
}

}  // namespace

// ---------------------------------------------------------------- parameters

void MeshParameters::declare(ParameterRegistry& r) {
  r.choice("geometry.shape", {"cuboid", "spindle", "file"}, "cuboid",
           "Muscle shape: a cuboid, a fusiform spindle with a circular cross-section, or a mesh file "
           "(geometry.file, docs/meshes.md).");
  r.string(
      "geometry.file", std::string(""),
      "Mesh file for geometry.shape: file (HDF5, docs/meshes.md; scripts/make_mesh writes them); a relative "
      "path is taken from the scenario file's directory, else the working directory. It sets the fiber "
      "counts and the length.");
  r.real("geometry.bend", Dimension::length, 0.0, Range::between(0.0, 50),
         "Spindle: amplitude of the S-shaped bend of the centre line, x_c(z) = bend sin(2 pi z / length); at "
         "most 50 cm, as the radii.");
  r.real("geometry.length", Dimension::length, 14.8, Range::between(1e-4, 100),
         "Muscle length along the fibers; 1 um to 1 m (a sarcomere to longer than any human muscle).");
  r.real("geometry.width", Dimension::length, 1.0, Range::between(1e-4, 100),
         "Cuboid extent in x; 1 um to 1 m, as the length.");
  r.real("geometry.height", Dimension::length, 1.0, Range::between(1e-4, 100),
         "Cuboid extent in y; 1 um to 1 m, as the length.");
  r.real("geometry.radius_max", Dimension::length, 1.5, Range::between(1e-4, 50),
         "Spindle radius at mid-length (the belly); 1 um to 50 cm, as the width.");
  r.real("geometry.radius_end", Dimension::length, 0.5, Range::between(1e-4, 50),
         "Spindle radius at the two fiber ends (tendons); 1 um to 50 cm, as the width.");
  r.integer("fibers.count_x", 7, Range::at_least(1, 65536),
            "Fibers across the muscle in x; must be stride_across * Ex + 1, or 1 (one fiber along the middle "
            "of a single 3D element across). At most 65,536 (126 times the paper's 520); all fiber nodes "
            "together must fit the build's 32-bit PetscInt.");
  r.integer(
      "fibers.count_y", 7, Range::at_least(1, 65536),
      "Fibers across the muscle in y; must be stride_across * Ey + 1, or 1 (as count_x). At most 65,536, "
      "as count_x.");
  r.integer("fibers.elements", 1479, Range::at_least(1, 1000000),
            "1D elements per fiber (nodes - 1); must be a multiple of volume.stride_along and give at least "
            "two 3D elements along. At most 10^6 (1 um elements along a 1 m fiber).");
  r.integer("volume.stride_across", 3, Range::at_least(1, 1000),
            "Fiber spacings per 3D element edge across the fibers (paper: 3); at most 1000, a 3D element "
            "wider than that resolves nothing.");
  r.integer("volume.stride_along", 3, Range::at_least(1, 1000),
            "Fiber elements per 3D element along the fibers (paper: 3); at most 1000, as stride_across.");
  r.records(
      "tissue.layers",
      "Passive layers around the muscle in x and y, inside out (e.g. fat, then skin); none by default.");
  r.string("tissue.layers[].name", std::nullopt, "Name of the layer (e.g. fat, skin).");
  r.real("tissue.layers[].thickness", Dimension::length, std::nullopt, Range::between(1e-4, 10),
         "Thickness of the layer; 1 um to 10 cm (thicker than any fat or skin layer).");
  r.integer("tissue.layers[].elements", 1, Range::at_least(1, 1000),
            "3D element layers across the thickness; at most 1000 (finer than any layer's field needs).");
  r.real("tissue.layers[].conductivity", Dimension::conductivity, 0.4, Range::between(0.01, 1000),
         "Isotropic conductivity of the layer (fat 0.4 mS/cm, skin about 1 mS/cm); 0.01 to 1000 mS/cm "
         "(below, the 3D solve cannot resolve the contrast to the muscle's 10 mS/cm; above, 20 times sea "
         "water).");
  r.integer("parallel.px", 0, Range::non_negative(1000000),
            "Ranks across x (0: chosen automatically); at most 10^6, more ranks than any machine has.");
  r.integer("parallel.py", 0, Range::non_negative(1000000),
            "Ranks across y (0: chosen automatically); at most 10^6, as px.");
  r.integer(
      "parallel.pz", 0, Range::non_negative(1000000),
      "Ranks along the fibers (0: chosen automatically, a divisor of the ranks per node); at most 10^6, "
      "as px.");
  r.integer("parallel.ranks_per_node", 0, Range::non_negative(65536),
            "Ranks per compute node for the decomposition rule (0: detected from MPI); at most 65,536, more "
            "cores than any node has.");
}

MeshParameters MeshParameters::from(const ScenarioView& s, MPI_Comm comm) {
  MeshParameters p;
  const std::string shape = s.string("geometry.shape");
  p.geometry.shape = shape == "spindle" ? Shape::spindle : shape == "file" ? Shape::file : Shape::cuboid;
  p.geometry.length = s.real("geometry.length");
  p.geometry.width = s.real("geometry.width");
  p.geometry.height = s.real("geometry.height");
  p.geometry.radius_max = s.real("geometry.radius_max");
  p.geometry.radius_end = s.real("geometry.radius_end");
  p.geometry.bend = s.real("geometry.bend");
  p.fibers_x = static_cast<int>(s.integer("fibers.count_x"));
  p.fibers_y = static_cast<int>(s.integer("fibers.count_y"));
  p.fiber_elements = static_cast<int>(s.integer("fibers.elements"));
  p.stride_across = static_cast<int>(s.integer("volume.stride_across"));
  p.stride_along = static_cast<int>(s.integer("volume.stride_along"));
  if (p.geometry.shape == Shape::file) read_file_header(s, p, comm);
  for (const char* key : {"fibers.count_x", "fibers.count_y"}) {
    const long n = key[13] == 'x' ? p.fibers_x : p.fibers_y;
    if (n != 1 && (n - 1) % p.stride_across != 0) {
      const long lo = (n - 1) / p.stride_across * p.stride_across + 1;
      s.fail(key,
             std::to_string(n) + " fibers do not fill whole 3D elements of " +
                 std::to_string(p.stride_across) + " fiber spacings",
             "volume.stride_across * E + 1 (or 1 fiber), e.g. " + std::to_string(lo) + " or " +
                 std::to_string(lo + p.stride_across));
    }
  }
  if (p.fiber_elements % p.stride_along != 0) {
    s.fail("fibers.elements",
           std::to_string(p.fiber_elements) +
               " is not a multiple of volume.stride_along = " + std::to_string(p.stride_along),
           "a multiple of " + std::to_string(p.stride_along));
  }
  if (p.fiber_elements / p.stride_along < 2) {
    // The potential flow fixes both fiber ends: one element along leaves no free node.
    s.fail("volume.stride_along",
           std::to_string(p.stride_along) + " leaves " +
               (p.fiber_elements / p.stride_along == 1 ? "one" : "no") +
               " 3D element along the fibers (fibers.elements = " + std::to_string(p.fiber_elements) + ")",
           "at least two 3D elements along: stride_along <= fibers.elements / 2 = " +
               std::to_string(p.fiber_elements / 2));
  }
  if (p.geometry.shape == Shape::spindle && p.geometry.radius_end > p.geometry.radius_max) {
    s.fail("geometry.radius_end", "the end radius exceeds the belly radius", "<= geometry.radius_max");
  }
  if (p.geometry.shape == Shape::spindle && p.geometry.bend > 0.25 * p.geometry.length) {
    s.fail("geometry.bend", "the S-bend is steeper than the fibers can follow in this model",
           "at most a quarter of geometry.length");
  }
  for (const auto& layer : s.records("tissue.layers")) {
    p.layers.push_back({layer.string("name"), layer.real("thickness"),
                        static_cast<int>(layer.integer("elements")), layer.real("conductivity")});
  }
  // The one check of the grids' sizes against this build's index width: global counts in 64 bits
  // (layers included), each must fit PetscInt (the DMDAs index all nodes).
  const MeshSizes m = MeshSizes::of(p);
  for (const auto& [nodes, what] :
       {std::pair{m.fiber_grid_nodes(), "fiber grid"}, {m.volume_nodes(), "3D mesh"}}) {
    if (nodes > static_cast<std::int64_t>(std::numeric_limits<PetscInt>::max())) {
      s.fail("fibers.count_x",
             fmt::format("the {} has {} nodes, more than this build's PETSc indices hold ({}-bit)", what,
                         nodes, 8 * sizeof(PetscInt)),
             fmt::format("at most {} nodes (or a PETSc built with 64-bit indices)",
                         std::numeric_limits<PetscInt>::max()));
    }
  }
  p.requested = {static_cast<int>(s.integer("parallel.px")), static_cast<int>(s.integer("parallel.py")),
                 static_cast<int>(s.integer("parallel.pz"))};
  const int given = (p.requested.px > 0) + (p.requested.py > 0) + (p.requested.pz > 0);
  if (given != 0 && given != 3) {
    s.fail(given && p.requested.px == 0 ? "parallel.px"
           : p.requested.py == 0        ? "parallel.py"
                                        : "parallel.pz",
           "give all of parallel.px, py and pz, or none", "three positive integers, or all 0");
  }
  p.ranks_per_node = static_cast<int>(s.integer("parallel.ranks_per_node"));
  return p;
}

// ---------------------------------------------------------------- sizes and ownership

MeshSizes MeshSizes::of(const MeshParameters& p) {
  MeshSizes m{};
  m.fibers_x = p.fibers_x;
  m.fibers_y = p.fibers_y;
  m.fiber_nodes = p.fiber_elements + 1;
  m.elements_x = p.fibers_x == 1 ? 1 : (p.fibers_x - 1) / p.stride_across;
  m.elements_y = p.fibers_y == 1 ? 1 : (p.fibers_y - 1) / p.stride_across;
  m.elements_z = p.fiber_elements / p.stride_along;
  m.layer_elements = 0;
  for (const auto& l : p.layers) m.layer_elements += l.elements;
  m.volume_x = m.elements_x + 1 + 2 * m.layer_elements;
  m.volume_y = m.elements_y + 1 + 2 * m.layer_elements;
  m.volume_z = m.elements_z + 1;
  return m;
}

namespace {

// Ownership along one axis for part r of p: {fiber first, fiber count, 3D first, 3D count}.
// The fibers are split evenly (the 0D/1D work is most of the run); a part owns the 3D muscle
// nodes that coincide with its fibers' mesh lines (a with s a in [f0, f1)), so every fiber
// node's 3D element has its nodes owned or one ghost away. Layer nodes go to the edge parts.
// The last part owns the last muscle node (with one fiber across, both nodes of the one element).
std::array<PetscInt, 4> axis_ownership(PetscInt fibers, PetscInt stride, PetscInt elements, PetscInt layers,
                                       int p, int r) {
  const auto [f0, fn] = even_part(static_cast<int>(fibers), p, r);
  const PetscInt c0 = (f0 + stride - 1) / stride;
  const PetscInt c1 = r == p - 1 ? elements + 1 : (f0 + fn + stride - 1) / stride;
  const PetscInt v0 = c0 + (r == 0 ? 0 : layers);
  const PetscInt vn = (c1 - c0) + (r == 0 ? layers : 0) + (r == p - 1 ? layers : 0);
  return {f0, fn, v0, vn};
}

// Parts along an axis such that each holds at least one 3D node: at least `stride` fibers each.
int max_parts(PetscInt fibers, PetscInt stride) {
  return static_cast<int>(std::max<PetscInt>(1, fibers / stride));
}

}  // namespace

int ranks_per_node(MPI_Comm comm) {
  int rank = 0, per_node = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &per_node);
  MPI_Comm_free(&node);
  MPI_Allreduce(MPI_IN_PLACE, &per_node, 1, MPI_INT, MPI_MIN, comm);
  return per_node;
}

Decomposition MuscleMesh::plan(const MeshParameters& p, int ranks, int ranks_per_node) {
  const MeshSizes m = MeshSizes::of(p);
  if (p.requested.px > 0) {
    const Decomposition& d = p.requested;
    if (d.ranks() != ranks) {
      throw InputError("parallel: px * py * pz = " + std::to_string(d.ranks()) + " but the job has " +
                       std::to_string(ranks) + " ranks (expected a product equal to the rank count)");
    }
    const int mx = max_parts(m.fibers_x, p.stride_across), my = max_parts(m.fibers_y, p.stride_across);
    const int mz = max_parts(m.fiber_nodes, p.stride_along);
    if (d.px > mx || d.py > my || d.pz > mz) {
      throw InputError("parallel: " + d.text() + " parts are too many for the grid (expected at most " +
                       std::to_string(mx) + " x " + std::to_string(my) + " x " + std::to_string(mz) +
                       ": every part needs a stride's worth of fibers and fiber nodes)");
    }
    return d;
  }
  return Decomposition::choose(ranks, ranks_per_node, max_parts(m.fibers_x, p.stride_across),
                               max_parts(m.fibers_y, p.stride_across),
                               max_parts(m.fiber_nodes, p.stride_along));
}

std::array<GridBox, 2> MuscleMesh::boxes(const MeshParameters& p, const Decomposition& d, int ix, int iy,
                                         int iz) {
  const MeshSizes m = MeshSizes::of(p);
  const auto x = axis_ownership(m.fibers_x, p.stride_across, m.elements_x, m.layer_elements, d.px, ix);
  const auto y = axis_ownership(m.fibers_y, p.stride_across, m.elements_y, m.layer_elements, d.py, iy);
  const auto z = axis_ownership(m.fiber_nodes, p.stride_along, m.elements_z, 0, d.pz, iz);
  return {GridBox{x[0], y[0], z[0], x[1], y[1], z[1]}, GridBox{x[2], y[2], z[2], x[3], y[3], z[3]}};
}

// ---------------------------------------------------------------- construction

namespace {

Decomposition plan_for(const MeshParameters& p, MPI_Comm comm) {
  int ranks = 0;
  MPI_Comm_size(comm, &ranks);
  return MuscleMesh::plan(p, ranks, p.ranks_per_node > 0 ? p.ranks_per_node : ranks_per_node(comm));
}

// The part (ix, iy, iz) of rank `rank` of the communicator MuscleMesh renumbers: consecutive
// ranks (one node under block placement) form whole fiber columns, iz = rank % pz fastest.
std::array<int, 3> part_of(const Decomposition& d, int rank) {
  return {(rank / d.pz) % d.px, rank / (d.pz * d.px), rank % d.pz};
}

// The box of a mesh file's grid that the rank with fiber box `box` reads: the grid cells of its
// fiber columns, one 3D element (s fibers) wider on each side for the layers' outward
// directions, over the whole length (every k of an owned column). {lo, n}; n = 0 without fibers.
std::array<std::array<std::int64_t, 3>, 2> file_columns_box(const MeshParameters& p, const MeshSizes& sizes,
                                                            const GridBox& box) {
  const MeshFileHeader& h = p.file;
  std::array<std::int64_t, 3> lo{0, 0, 0}, n{0, 0, h.grid[2]};
  const std::array<std::int64_t, 2> first{box.xs, box.ys}, count{box.nx, box.ny};
  const std::array<std::int64_t, 2> fibers{sizes.fibers_x, sizes.fibers_y};
  for (int a = 0; a < 2; ++a) {
    const std::int64_t s = p.stride_across;
    const std::int64_t f0 = std::max<std::int64_t>(first[a] - s, 0);
    const std::int64_t f1 = std::min<std::int64_t>(first[a] + count[a] - 1 + s, fibers[a] - 1);
    lo[a] = grid_cell(h, a, f0).first;
    n[a] = std::min(grid_cell(h, a, f1).first + 2, h.grid[a]) - lo[a];
  }
  if (box.count() == 0) n = {0, 0, 0};
  return {lo, n};
}

}  // namespace

void MuscleMesh::validate(MeshParameters& p, MPI_Comm comm, const Decomposition* d) {
  if (p.geometry.shape != Shape::file) return;
  try {
    if (d == nullptr) {
      check_mesh_file(p.file, comm);
      return;
    }
    // Each rank reads and checks the columns it will own (their boxes with margins cover every
    // grid cell; each checks the grid slices K of its own fiber nodes): the file is read once.
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    const auto [ix, iy, iz] = part_of(*d, rank);
    const GridBox box = boxes(p, *d, ix, iy, iz)[0];
    const auto [lo, n] = file_columns_box(p, MeshSizes::of(p), box);
    const std::int64_t sz = p.file.stride[2];
    const std::int64_t k0 = box.zs / sz;
    const std::int64_t k1 = box.count() > 0 ? std::min(p.file.grid[2], (box.zs + box.nz - 1) / sz + 1) : k0;
    p.file_columns =
        std::make_shared<const GeometryBlock>(read_checked_columns(p.file, lo, n, k0, k1 - k0, comm));
  } catch (const MeshFileError& e) {
    throw InputError(p.file_location, "geometry.file", p.file.path + ": " + e.what(), mesh_file_expected);
  }
}

MuscleMesh::MuscleMesh(const MeshParameters& parameters, MPI_Comm comm)
    : MuscleMesh(parameters, plan_for(parameters, comm), comm) {}

MuscleMesh::MuscleMesh(const MeshParameters& parameters, const Decomposition& decomposition, MPI_Comm comm)
    : parameters_(parameters),
      sizes_(MeshSizes::of(parameters)),
      geometry_(parameters.geometry),
      decomposition_(decomposition) {
  int ranks = 0, rank = 0;
  MPI_Comm_size(comm, &ranks);
  MPI_Comm_rank(comm, &rank);
  MUSCLE_EMG_VERIFY(decomposition.ranks() == ranks,
                    "MuscleMesh: the decomposition is for another rank count");
  const Decomposition& d = decomposition_;

  // PETSc numbers DMDA parts x fastest, z slowest, which would spread the pz ranks of a fiber
  // px*py ranks apart, i.e. over different nodes. Renumber so that consecutive ranks of `comm`
  // (one node under block placement) form whole fiber columns: rank r gets part
  // (ix, iy, iz) with iz = r % pz fastest, and its PETSc number ix + px (iy + py iz).
  const auto [ix, iy, iz] = part_of(d, rank);
  MPI_Comm_split(comm, 0, ix + d.px * (iy + d.py * iz), &comm_);
  comm = comm_;

  std::vector<PetscInt> flx(d.px), fly(d.py), flz(d.pz), vlx(d.px), vly(d.py), vlz(d.pz);
  for (int r = 0; r < d.px; ++r) {
    const auto b = boxes(parameters, d, r, 0, 0);
    flx[r] = b[0].nx;
    vlx[r] = b[1].nx;
  }
  for (int r = 0; r < d.py; ++r) {
    const auto b = boxes(parameters, d, 0, r, 0);
    fly[r] = b[0].ny;
    vly[r] = b[1].ny;
  }
  for (int r = 0; r < d.pz; ++r) {
    const auto b = boxes(parameters, d, 0, 0, r);
    flz[r] = b[0].nz;
    vlz[r] = b[1].nz;
  }
  const MeshSizes& m = sizes_;
  MUSCLE_EMG_PETSC(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_STAR,
                                m.fibers_x, m.fibers_y, m.fiber_nodes, d.px, d.py, d.pz, 1, 1, flx.data(),
                                fly.data(), flz.data(), fiber_dm_.out()));
  MUSCLE_EMG_PETSC(DMSetUp(fiber_dm_));
  MUSCLE_EMG_PETSC(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX,
                                m.volume_x, m.volume_y, m.volume_z, d.px, d.py, d.pz, 1, 1, vlx.data(),
                                vly.data(), vlz.data(), volume_dm_.out()));
  MUSCLE_EMG_PETSC(DMSetUp(volume_dm_));

  for (auto [dm, box] :
       {std::pair{fiber_dm_.get(), &fiber_box_}, std::pair{volume_dm_.get(), &volume_box_}}) {
    MUSCLE_EMG_PETSC(DMDAGetCorners(dm, &box->xs, &box->ys, &box->zs, &box->nx, &box->ny, &box->nz));
  }
  if (parameters_.geometry.shape == Shape::file) read_file_columns();
  set_fiber_coordinates();
  set_volume_coordinates();
}

void MuscleMesh::read_file_columns() {
  const double start = MPI_Wtime();
  const auto [lo, n] = file_columns_box(parameters_, sizes_, fiber_box_);
  const std::shared_ptr<const GeometryBlock>& checked = parameters_.file_columns;
  if (checked && checked->lo == lo && checked->n == n) {
    columns_ = checked;  // read and checked by validate(): the file is read once
    return;
  }
  try {
    columns_ = std::make_shared<const GeometryBlock>(read_geometry_block(parameters_.file, lo, n, comm_));
  } catch (const MeshFileError& e) {
    throw InputError(parameters_.file_location, "geometry.file", parameters_.file.path + ": " + e.what(),
                     mesh_file_expected);
  }
  read_seconds_ = MPI_Wtime() - start;
}

Point3 MuscleMesh::fiber_point(PetscInt i, PetscInt j, PetscInt k) const {
  if (parameters_.geometry.shape == Shape::file)
    return interpolate_fiber_node(parameters_.file, *columns_, i, j, k);
  auto logical = [](PetscInt a, std::int64_t n) {
    return n == 1 ? 0.0 : -1.0 + 2.0 * static_cast<double>(a) / static_cast<double>(n - 1);
  };
  const double hz = parameters_.geometry.length / static_cast<double>(sizes_.fiber_nodes - 1);
  return geometry_.muscle_point(logical(i, sizes_.fibers_x), logical(j, sizes_.fibers_y), hz * k);
}

// A 3D node of a mesh file's muscle: muscle nodes are fiber nodes (s a, s b, s_z c); with one
// fiber across an axis, the element's two nodes lie geometry.width (height) / 2 to each side.
// A layer node is its surface node pushed out by the depths along the outward directions in x
// and y (the grid line's direction into the surface, in the cross-section plane).
Point3 MuscleMesh::file_volume_point(PetscInt a, PetscInt b, PetscInt c) const {
  const PetscInt L = sizes_.layer_elements, s = parameters_.stride_across;
  const std::array<std::int64_t, 2> E{sizes_.elements_x, sizes_.elements_y};
  const std::array<std::int64_t, 2> fibers{sizes_.fibers_x, sizes_.fibers_y};
  const std::array<double, 2> half{0.5 * parameters_.geometry.width, 0.5 * parameters_.geometry.height};
  const std::array<PetscInt, 2> node{a, b};
  std::array<PetscInt, 2> muscle{}, fiber{};
  std::array<double, 2> depth{};
  for (int d = 0; d < 2; ++d) {
    muscle[d] = std::clamp<PetscInt>(node[d] - L, 0, E[d]);
    fiber[d] = fibers[d] == 1 ? 0 : s * muscle[d];
    depth[d] = volume_axis(node[d], E[d])[2];
  }
  const PetscInt k = parameters_.stride_along * c;
  Point3 p = fiber_point(fiber[0], fiber[1], k);
  for (int d = 0; d < 2; ++d) {
    const double side = muscle[d] == 0 ? -1.0 : 1.0;
    if (fibers[d] == 1) p[d] += side * half[d];
  }
  for (int d = 0; d < 2; ++d) {
    if (depth[d] == 0.0) continue;
    const double side = muscle[d] == 0 ? -1.0 : 1.0;
    std::array<double, 2> out{0.0, 0.0};
    out[d] = side;
    if (fibers[d] > 1) {
      std::array<PetscInt, 2> inner = fiber;
      inner[d] -= static_cast<PetscInt>(side) * s;
      const Point3 q = fiber_point(inner[0], inner[1], k);
      const Point3 e = fiber_point(fiber[0], fiber[1], k);
      const double norm = std::hypot(e[0] - q[0], e[1] - q[1]);
      if (norm > 0) out = {(e[0] - q[0]) / norm, (e[1] - q[1]) / norm};
    }
    p[0] += depth[d] * out[0];
    p[1] += depth[d] * out[1];
  }
  return p;
}

MuscleMesh::~MuscleMesh() {
  fiber_dm_.reset();
  volume_dm_.reset();
  if (comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

std::array<double, 3> volume_axis(const MeshParameters& p, const MeshSizes& sizes, PetscInt a,
                                  PetscInt muscle_elements) {
  const PetscInt L = sizes.layer_elements;
  const PetscInt m = a - L;
  const double h = 2.0 / static_cast<double>(muscle_elements);
  if (m >= 0 && m <= muscle_elements) return {-1.0 + h * static_cast<double>(m), 0.0, 0.0};
  const bool low = m < 0;
  const PetscInt depth = low ? -m : m - muscle_elements;  // 1..L
  double t = 0.0;
  PetscInt left = depth;
  for (const auto& layer : p.layers) {
    const PetscInt take = std::min<PetscInt>(left, layer.elements);
    t += layer.thickness * static_cast<double>(take) / layer.elements;
    left -= take;
    if (left == 0) break;
  }
  return {low ? -1.0 : 1.0, h * static_cast<double>(depth), t};
}

Point3 volume_node_position(const MeshParameters& p, const MeshSizes& sizes, PetscInt i, PetscInt j,
                            PetscInt k) {
  const double hz = p.geometry.length / static_cast<double>(sizes.elements_z);
  const auto ax = volume_axis(p, sizes, i, sizes.elements_x);
  const auto ay = volume_axis(p, sizes, j, sizes.elements_y);
  return Geometry(p.geometry)
      .layer_point(ax[0], ay[0], ax[1], ay[1], ax[2], ay[2], hz * static_cast<double>(k));
}

std::array<double, 3> MuscleMesh::volume_axis(PetscInt a, PetscInt muscle_elements) const {
  return muscle_emg::volume_axis(parameters_, sizes_, a, muscle_elements);
}

int MuscleMesh::element_tissue(PetscInt ex, PetscInt ey) const {
  const PetscInt L = sizes_.layer_elements;
  auto depth = [L](PetscInt e, PetscInt E) -> PetscInt {  // element layers outside the muscle
    if (e < L) return L - e;
    if (e >= L + E) return e - (L + E) + 1;
    return 0;
  };
  const PetscInt d = std::max(depth(ex, sizes_.elements_x), depth(ey, sizes_.elements_y));
  if (d == 0) return 0;
  PetscInt passed = 0;
  for (std::size_t k = 0; k < parameters_.layers.size(); ++k) {
    passed += parameters_.layers[k].elements;
    if (d <= passed) return static_cast<int>(k) + 1;
  }
  return static_cast<int>(parameters_.layers.size());
}

void MuscleMesh::locate_fiber_node(PetscInt i, PetscInt j, PetscInt k, PetscInt element[3],
                                   double ref[3]) const {
  const PetscInt s = parameters_.stride_across;
  const PetscInt sz = parameters_.stride_along;
  const PetscInt ex = std::min<PetscInt>(i / s, sizes_.elements_x - 1);
  const PetscInt ey = std::min<PetscInt>(j / s, sizes_.elements_y - 1);
  const PetscInt ez = std::min<PetscInt>(k / sz, sizes_.elements_z - 1);
  element[0] = ex + sizes_.layer_elements;
  element[1] = ey + sizes_.layer_elements;
  element[2] = ez;
  // One fiber across an axis runs along the middle of its one element.
  ref[0] = sizes_.fibers_x == 1 ? 0.5 : static_cast<double>(i - s * ex) / s;
  ref[1] = sizes_.fibers_y == 1 ? 0.5 : static_cast<double>(j - s * ey) / s;
  ref[2] = static_cast<double>(k - sz * ez) / sz;
}

void set_dmda_coordinates(DM dm, const std::function<Point3(PetscInt, PetscInt, PetscInt)>& position) {
  GridBox b;
  MUSCLE_EMG_PETSC(DMDAGetCorners(dm, &b.xs, &b.ys, &b.zs, &b.nx, &b.ny, &b.nz));
  MUSCLE_EMG_PETSC(DMDASetUniformCoordinates(dm, 0, 1, 0, 1, 0, 1));
  Vec coordinates = nullptr;
  MUSCLE_EMG_PETSC(DMGetCoordinates(dm, &coordinates));
  {
    VecWriteView c(coordinates);
    PetscInt n = 0;
    for (PetscInt k = b.zs; k < b.zs + b.nz; ++k)
      for (PetscInt j = b.ys; j < b.ys + b.ny; ++j)
        for (PetscInt i = b.xs; i < b.xs + b.nx; ++i, ++n) {
          const Point3 p = position(i, j, k);
          for (int d = 0; d < 3; ++d) c[3 * n + d] = p[d];
        }
  }
  MUSCLE_EMG_PETSC(DMSetCoordinates(dm, coordinates));  // invalidates the cached local copy
}

void MuscleMesh::set_fiber_coordinates() {
  set_dmda_coordinates(fiber_dm_, [&](PetscInt i, PetscInt j, PetscInt k) { return fiber_point(i, j, k); });
}

void MuscleMesh::set_volume_coordinates() {
  if (parameters_.geometry.shape == Shape::file) {
    set_dmda_coordinates(volume_dm_,
                         [&](PetscInt i, PetscInt j, PetscInt k) { return file_volume_point(i, j, k); });
    return;
  }
  set_dmda_coordinates(volume_dm_, [&](PetscInt i, PetscInt j, PetscInt k) {
    return volume_node_position(parameters_, sizes_, i, j, k);
  });
}

}  // namespace muscle_emg
