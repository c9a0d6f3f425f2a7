#pragma once
/// @file
/// The two structured grids of a muscle and their aligned distribution over the ranks.
///
/// - The fiber grid: Fx x Fy fibers of Nz nodes each; fiber (i, j) is the line of nodes
///   (i, j, 0..Nz-1). One PETSc DMDA (dof 1: every fiber state is a Vec of its own, struct of
///   arrays). Local storage order is i fastest, then j, then k: a z-slice of all local fibers
///   is contiguous.
/// - The 3D mesh: the fiber grid sampled with stride s across and s_z along
///   (Fx = s Ex + 1, Nz = s_z Ez + 1), plus passive tissue layers (fat, skin) outside the
///   muscle in x and y: Vx = Ex + 1 + 2 L nodes, L = the layers' element count. A DMDA with a
///   box stencil (hexahedra need the corner ghosts).
///
/// Ownership is aligned: fibers (and fiber nodes along z) are split evenly over the parts; a
/// part owns the 3D muscle nodes on its fibers' mesh lines (node a where fiber s a is its own),
/// so every fiber node's 3D element has its nodes among the rank's owned or ghost 3D nodes.
/// Layer nodes go to the first and last ranks of each direction. No rank holds a global array.

#include <petscdmda.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "muscle_emg/mesh/decomposition.hpp"
#include "muscle_emg/mesh/geometry.hpp"
#include "muscle_emg/mesh/mesh_file.hpp"
#include "muscle_emg/util/error.hpp"
#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

/// A passive tissue layer around the muscle (sigma_i = 0 there).
struct TissueLayer {
  std::string name;
  double thickness = 0.1;     ///< [cm]
  int elements = 1;           ///< 3D element layers across the thickness
  double conductivity = 0.4;  ///< isotropic [mS/cm]
};

struct MeshParameters {
  GeometryParameters geometry;
  int fibers_x = 7, fibers_y = 7;    ///< fibers across the muscle
  int fiber_elements = 48;           ///< 1D elements per fiber (Nz - 1)
  int stride_across = 3;             ///< fibers per 3D element edge across (s)
  int stride_along = 3;              ///< fiber elements per 3D element along (s_z)
  std::vector<TissueLayer> layers;   ///< inside out
  Decomposition requested{0, 0, 0};  ///< 0 = choose automatically
  int ranks_per_node = 0;            ///< 0 = detect from the MPI shared-memory split
  MeshFileHeader file;               ///< geometry.shape: file: the mesh file's header
  SourceLocation file_location;      ///< where the scenario names the file (for errors)
  /// The grid of this rank's fiber columns, read and checked by MuscleMesh::validate with a
  /// decomposition (shared, not copied, by the MuscleMesh built for it); null until then.
  std::shared_ptr<const GeometryBlock> file_columns;

  static void declare(ParameterRegistry& registry);
  /// Collective on `comm` for geometry.shape: file (one rank reads the file's header and
  /// broadcasts it); MPI_COMM_SELF: this rank reads it itself.
  static MeshParameters from(const ScenarioView& scenario, MPI_Comm comm = MPI_COMM_SELF);
};

/// Owned node range of a rank in a structured grid (global indices).
struct GridBox {
  PetscInt xs = 0, ys = 0, zs = 0;
  PetscInt nx = 0, ny = 0, nz = 0;
  PetscInt count() const { return nx * ny * nz; }
};

/// Global sizes, computable without creating any PETSc object (for --dry-run --ranks N), in
/// 64 bits whatever PETSc's index width (a grid too large for PETSc is refused by
/// MeshParameters::from). An axis with one fiber has one 3D element across the muscle, the
/// fiber along its middle.
struct MeshSizes {
  std::int64_t fibers_x, fibers_y, fiber_nodes;     ///< fiber grid: Fx, Fy, Nz
  std::int64_t elements_x, elements_y, elements_z;  ///< 3D muscle elements Ex, Ey, Ez
  std::int64_t layer_elements;                      ///< L, on each side in x and y
  std::int64_t volume_x, volume_y, volume_z;        ///< 3D nodes Vx, Vy, Vz
  std::int64_t fiber_grid_nodes() const { return fibers_x * fibers_y * fiber_nodes; }
  std::int64_t volume_nodes() const { return volume_x * volume_y * volume_z; }
  static MeshSizes of(const MeshParameters& p);
};

/// Collective. Sets every owned node's coordinates of the 3D DMDA `dm` to position(i, j, k) [cm]
/// (global node indices) and refreshes its ghosted copy.
void set_dmda_coordinates(DM dm, const std::function<Point3(PetscInt, PetscInt, PetscInt)>& position);

/// Logical coordinate and layer depth of 3D node index `a` along x (or y, with the muscle's
/// element count Ey): {X clamped to [-1, 1], overshoot, depth [cm]}. No PETSc objects.
std::array<double, 3> volume_axis(const MeshParameters& p, const MeshSizes& sizes, PetscInt a,
                                  PetscInt muscle_elements);

/// Position [cm] of 3D node (i, j, k) of the mesh of `p` (what MuscleMesh sets as its
/// coordinates), computed without PETSc objects (for checks in --dry-run). Not collective.
Point3 volume_node_position(const MeshParameters& p, const MeshSizes& sizes, PetscInt i, PetscInt j,
                            PetscInt k);

/// Collective. Ranks per compute node (the fewest on any node), from MPI's shared-memory split.
int ranks_per_node(MPI_Comm comm);

class MuscleMesh {
 public:
  /// Collective on `comm`. Builds both DMDAs with their coordinates, on a renumbered copy of
  /// `comm` (see comm()), split as `decomposition` (plan() of the ranks of `comm`). A mesh file
  /// (geometry.shape: file) is read here, each rank its own hyperslab (see read_seconds()).
  MuscleMesh(const MeshParameters& parameters, const Decomposition& decomposition, MPI_Comm comm);
  /// Collective. As above, planning the decomposition for the ranks of `comm` itself.
  MuscleMesh(const MeshParameters& parameters, MPI_Comm comm);
  ~MuscleMesh();
  MuscleMesh(const MuscleMesh&) = delete;
  MuscleMesh& operator=(const MuscleMesh&) = delete;

  /// The decomposition `p` would get on `ranks` ranks (no PETSc objects; for --dry-run).
  static Decomposition plan(const MeshParameters& p, int ranks, int ranks_per_node);
  /// Collective. Checks what can be checked of the mesh before the run writes anything: a mesh
  /// file's contents. Without `d` (--dry-run for another rank count) the whole grid in slabs
  /// (check_mesh_file); with `d`, the decomposition of `comm`'s ranks the MuscleMesh will be
  /// built with, each rank reads and checks the columns it will own (read_checked_columns) and
  /// keeps them in p.file_columns, so the file is read once. Throws a located InputError.
  /// Nothing for built-in shapes.
  static void validate(MeshParameters& p, MPI_Comm comm, const Decomposition* d = nullptr);
  /// Owned boxes of rank (ix, iy, iz) of decomposition `d`: {fiber box, 3D box}.
  static std::array<GridBox, 2> boxes(const MeshParameters& p, const Decomposition& d, int ix, int iy,
                                      int iz);

  /// The communicator of both DMs: the ranks of `comm` renumbered so that consecutive ranks
  /// hold whole fiber columns (the pz parts of a fiber), which block placement keeps on one
  /// node. Create every Vec, Mat and KSP that meets the DMs' vectors on this communicator.
  MPI_Comm comm() const { return comm_; }
  const MeshSizes& sizes() const { return sizes_; }
  const Decomposition& decomposition() const { return decomposition_; }
  const Geometry& geometry() const { return geometry_; }
  const MeshParameters& parameters() const { return parameters_; }
  /// Wall time of reading the mesh file on this rank [s] (0 for built-in shapes).
  double read_seconds() const { return read_seconds_; }
  /// Bytes of coordinates this rank read from the mesh file (its hyperslab; 0 for built-in
  /// shapes): the grid columns of its fibers plus a 3D element on each side, over the whole length.
  std::int64_t file_bytes_read() const {
    return columns_ ? static_cast<std::int64_t>(sizeof(double) * columns_->xyz.size()) : 0;
  }

  /// Position [cm] of fiber node (i, j, k) for any k of an owned fiber column (i, j in the
  /// owned fiber box; not collective).
  Point3 fiber_point(PetscInt i, PetscInt j, PetscInt k) const;

  DM fiber_dm() const { return fiber_dm_; }
  DM volume_dm() const { return volume_dm_; }
  const GridBox& fiber_box() const { return fiber_box_; }
  const GridBox& volume_box() const { return volume_box_; }

  /// Tissue of 3D element (ex, ey) (x/y element indices; all z alike): 0 muscle, k >= 1 the
  /// k-th passive layer of `parameters().layers`.
  int element_tissue(PetscInt ex, PetscInt ey) const;

  /// The 3D element that holds fiber node (i, j, k) and the node's reference coordinates
  /// in it (each in [0, 1]): fiber nodes sit on or between 3D mesh lines by construction.
  void locate_fiber_node(PetscInt i, PetscInt j, PetscInt k, PetscInt element[3], double ref[3]) const;

  /// Logical coordinates and layer depth of 3D node index `a` along x (or y, with Ey):
  /// {X clamped to [-1,1], overshoot, depth [cm]}.
  std::array<double, 3> volume_axis(PetscInt a, PetscInt muscle_elements) const;

 private:
  void set_fiber_coordinates();
  void set_volume_coordinates();
  void read_file_columns();
  Point3 file_volume_point(PetscInt a, PetscInt b, PetscInt c) const;

  MPI_Comm comm_ = MPI_COMM_NULL;
  MeshParameters parameters_;
  MeshSizes sizes_;
  Geometry geometry_;
  Decomposition decomposition_;
  PetscDm fiber_dm_;
  PetscDm volume_dm_;
  GridBox fiber_box_;
  GridBox volume_box_;
  std::shared_ptr<const GeometryBlock>
      columns_;  ///< mesh file: the grid of the owned fiber columns (with margins)
  double read_seconds_ = 0.0;
};

}  // namespace muscle_emg
