#include "muscle_emg/mesh/muscle_mesh.hpp"

#include <algorithm>
#include <numeric>

#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

// ---------------------------------------------------------------- parameters

void MeshParameters::declare(ParameterRegistry& r) {
  r.choice("geometry.shape", {"cuboid", "spindle"}, "cuboid",
           "Muscle shape: a cuboid, or a fusiform spindle with a circular cross-section.");
  r.real("geometry.length", Dimension::length, 14.8, Range::positive(), "Muscle length along the fibers.");
  r.real("geometry.width", Dimension::length, 1.0, Range::positive(), "Cuboid extent in x.");
  r.real("geometry.height", Dimension::length, 1.0, Range::positive(), "Cuboid extent in y.");
  r.real("geometry.radius_max", Dimension::length, 1.5, Range::positive(),
         "Spindle radius at mid-length (the belly).");
  r.real("geometry.radius_end", Dimension::length, 0.5, Range::positive(),
         "Spindle radius at the two fiber ends (tendons).");
  r.integer("fibers.count_x", 7, Range::at_least(2),
            "Fibers across the muscle in x; must be stride_across * Ex + 1.");
  r.integer("fibers.count_y", 7, Range::at_least(2),
            "Fibers across the muscle in y; must be stride_across * Ey + 1.");
  r.integer("fibers.elements", 1479, Range::at_least(1),
            "1D elements per fiber (nodes - 1); must be a multiple of volume.stride_along.");
  r.integer("volume.stride_across", 3, Range::at_least(1),
            "Fiber spacings per 3D element edge across the fibers (paper: 3).");
  r.integer("volume.stride_along", 3, Range::at_least(1),
            "Fiber elements per 3D element along the fibers (paper: 3).");
  r.records(
      "tissue.layers",
      "Passive layers around the muscle in x and y, inside out (e.g. fat, then skin); none by default.");
  r.string("tissue.layers[].name", std::nullopt, "Name of the layer (e.g. fat, skin).");
  r.real("tissue.layers[].thickness", Dimension::length, std::nullopt, Range::positive(),
         "Thickness of the layer.");
  r.integer("tissue.layers[].elements", 1, Range::at_least(1), "3D element layers across the thickness.");
  r.real("tissue.layers[].conductivity", Dimension::conductivity, 0.4, Range::positive(),
         "Isotropic conductivity of the layer (fat 0.4 mS/cm, skin about 1 mS/cm).");
  r.integer("parallel.px", 0, Range::at_least(0), "Ranks across x (0: chosen automatically).");
  r.integer("parallel.py", 0, Range::at_least(0), "Ranks across y (0: chosen automatically).");
  r.integer("parallel.pz", 0, Range::at_least(0),
            "Ranks along the fibers (0: chosen automatically, a divisor of the ranks per node).");
  r.integer("parallel.ranks_per_node", 0, Range::at_least(0),
            "Ranks per compute node for the decomposition rule (0: detected from MPI).");
}

MeshParameters MeshParameters::from(const ScenarioView& s) {
  MeshParameters p;
  p.geometry.shape = s.string("geometry.shape") == "spindle" ? Shape::spindle : Shape::cuboid;
  p.geometry.length = s.real("geometry.length");
  p.geometry.width = s.real("geometry.width");
  p.geometry.height = s.real("geometry.height");
  p.geometry.radius_max = s.real("geometry.radius_max");
  p.geometry.radius_end = s.real("geometry.radius_end");
  p.fibers_x = static_cast<int>(s.integer("fibers.count_x"));
  p.fibers_y = static_cast<int>(s.integer("fibers.count_y"));
  p.fiber_elements = static_cast<int>(s.integer("fibers.elements"));
  p.stride_across = static_cast<int>(s.integer("volume.stride_across"));
  p.stride_along = static_cast<int>(s.integer("volume.stride_along"));
  for (const char* key : {"fibers.count_x", "fibers.count_y"}) {
    const long n = s.integer(key);
    if ((n - 1) % p.stride_across != 0) {
      const long lo = (n - 1) / p.stride_across * p.stride_across + 1;
      s.fail(key,
             std::to_string(n) + " fibers do not fill whole 3D elements of " +
                 std::to_string(p.stride_across) + " fiber spacings",
             "volume.stride_across * E + 1, e.g. " + std::to_string(std::max(lo, 1L + p.stride_across)) +
                 " or " + std::to_string(lo + p.stride_across));
    }
  }
  if (p.fiber_elements % p.stride_along != 0) {
    s.fail("fibers.elements",
           std::to_string(p.fiber_elements) +
               " is not a multiple of volume.stride_along = " + std::to_string(p.stride_along),
           "a multiple of " + std::to_string(p.stride_along));
  }
  if (p.geometry.shape == Shape::spindle && p.geometry.radius_end > p.geometry.radius_max) {
    s.fail("geometry.radius_end", "the end radius exceeds the belly radius", "<= geometry.radius_max");
  }
  for (const auto& layer : s.records("tissue.layers")) {
    p.layers.push_back({layer.string("name"), layer.real("thickness"),
                        static_cast<int>(layer.integer("elements")), layer.real("conductivity")});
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
  m.elements_x = (p.fibers_x - 1) / p.stride_across;
  m.elements_y = (p.fibers_y - 1) / p.stride_across;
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
std::array<PetscInt, 4> axis_ownership(PetscInt fibers, PetscInt stride, PetscInt layers, int p, int r) {
  const auto [f0, fn] = even_part(static_cast<int>(fibers), p, r);
  const PetscInt c0 = (f0 + stride - 1) / stride;
  const PetscInt c1 = (f0 + fn + stride - 1) / stride;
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
  const auto x = axis_ownership(m.fibers_x, p.stride_across, m.layer_elements, d.px, ix);
  const auto y = axis_ownership(m.fibers_y, p.stride_across, m.layer_elements, d.py, iy);
  const auto z = axis_ownership(m.fiber_nodes, p.stride_along, 0, d.pz, iz);
  return {GridBox{x[0], y[0], z[0], x[1], y[1], z[1]}, GridBox{x[2], y[2], z[2], x[3], y[3], z[3]}};
}

// ---------------------------------------------------------------- construction

MuscleMesh::MuscleMesh(const MeshParameters& parameters, MPI_Comm comm)
    : parameters_(parameters), sizes_(MeshSizes::of(parameters)), geometry_(parameters.geometry) {
  int ranks = 0, rank = 0;
  MPI_Comm_size(comm, &ranks);
  MPI_Comm_rank(comm, &rank);
  const int per_node = parameters.ranks_per_node > 0 ? parameters.ranks_per_node : ranks_per_node(comm);
  decomposition_ = plan(parameters, ranks, per_node);
  const Decomposition& d = decomposition_;

  // PETSc numbers DMDA parts x fastest, z slowest, which would spread the pz ranks of a fiber
  // px*py ranks apart, i.e. over different nodes. Renumber so that consecutive ranks of `comm`
  // (one node under block placement) form whole fiber columns: rank r gets part
  // (ix, iy, iz) with iz = r % pz fastest, and its PETSc number ix + px (iy + py iz).
  const int iz = rank % d.pz, ix = (rank / d.pz) % d.px, iy = rank / (d.pz * d.px);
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
  set_fiber_coordinates();
  set_volume_coordinates();
}

MuscleMesh::~MuscleMesh() {
  fiber_dm_.reset();
  volume_dm_.reset();
  if (comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

std::array<double, 3> MuscleMesh::volume_axis(PetscInt a, PetscInt muscle_elements) const {
  const PetscInt L = sizes_.layer_elements;
  const PetscInt m = a - L;
  const double h = 2.0 / static_cast<double>(muscle_elements);
  if (m >= 0 && m <= muscle_elements) return {-1.0 + h * static_cast<double>(m), 0.0, 0.0};
  const bool low = m < 0;
  const PetscInt depth = low ? -m : m - muscle_elements;  // 1..L
  double t = 0.0;
  PetscInt left = depth;
  for (const auto& layer : parameters_.layers) {
    const PetscInt take = std::min<PetscInt>(left, layer.elements);
    t += layer.thickness * static_cast<double>(take) / layer.elements;
    left -= take;
    if (left == 0) break;
  }
  return {low ? -1.0 : 1.0, h * static_cast<double>(depth), t};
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
  const PetscInt ex = std::min(i / s, sizes_.elements_x - 1);
  const PetscInt ey = std::min(j / s, sizes_.elements_y - 1);
  const PetscInt ez = std::min(k / sz, sizes_.elements_z - 1);
  element[0] = ex + sizes_.layer_elements;
  element[1] = ey + sizes_.layer_elements;
  element[2] = ez;
  ref[0] = static_cast<double>(i - s * ex) / s;
  ref[1] = static_cast<double>(j - s * ey) / s;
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
  const double hx = 2.0 / static_cast<double>(sizes_.fibers_x - 1);
  const double hy = 2.0 / static_cast<double>(sizes_.fibers_y - 1);
  const double hz = parameters_.geometry.length / static_cast<double>(sizes_.fiber_nodes - 1);
  set_dmda_coordinates(fiber_dm_, [&](PetscInt i, PetscInt j, PetscInt k) {
    return geometry_.muscle_point(-1.0 + hx * i, -1.0 + hy * j, hz * k);
  });
}

void MuscleMesh::set_volume_coordinates() {
  const double hz = parameters_.geometry.length / static_cast<double>(sizes_.elements_z);
  set_dmda_coordinates(volume_dm_, [&](PetscInt i, PetscInt j, PetscInt k) {
    const auto ax = volume_axis(i, sizes_.elements_x);
    const auto ay = volume_axis(j, sizes_.elements_y);
    return geometry_.layer_point(ax[0], ay[0], ax[1], ay[1], ax[2], ay[2], hz * k);
  });
}

}  // namespace muscle_emg
