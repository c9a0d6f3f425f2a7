#pragma once
/// @file
/// EMG electrodes: where phi_e is recorded.
///   - needles: points at physical positions [cm] inside the mesh (intramuscular EMG);
///   - grids: rows x columns on a lateral surface face of the 3D mesh (HD-EMG), rows along
///     the fibers (z), columns across, at a given spacing around a centre, turned by an
///     orientation angle. A grid point is given by its two in-face coordinates (for faces
///     y-/y+: x and z; for x-/x+: y and z) and sits on the mesh's outer surface there (the
///     curved surface of a spindle included).
/// Each electrode is located once, without PETSc objects (locate_electrodes: the node
/// positions of the mesh parameters, the z slab of the point, Newton inversion of the
/// trilinear map of the element that holds it), so that the scenario check of --dry-run finds
/// a needle outside the mesh or a grid too wide for its face; the rank owning that element
/// samples it by trilinear interpolation. Electrodes are numbered needles first, then grids
/// in order, row-major.

#include <functional>
#include <string>
#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

struct ElectrodeParameters {
  struct Needle {
    std::string name;
    Point3 position{};  ///< [cm]
  };
  struct Grid {
    std::string name;
    std::string face = "y+";     ///< x-, x+, y-, y+
    int rows = 8, columns = 8;   ///< rows along the fibers, columns across
    double spacing = 0.4;        ///< centre-to-centre distance [cm]
    double centre_across = 0.0;  ///< in-face coordinate across the fibers [cm]
    double centre_along = 0.0;   ///< z of the grid centre [cm]
    double orientation = 0.0;    ///< rotation in the face, degrees (0: rows along z)
    bool bipolar = true;         ///< also record differences of neighbouring rows
  };
  std::vector<Needle> needles;
  std::vector<Grid> grids;
  double interval = 0.05;  ///< time between electrode samples [ms] (a multiple of the splitting step)
  double rtol = 1e-8;      ///< relative tolerance of the lead-field solves
  /// Radius R of the needles' near-field line-source correction, in lateral 3D element sizes
  /// (NeedleNearField); 0: off (needles sampled from the 3D mesh alone).
  double near_field = 3.0;
  /// Record each motor unit's own signal beside the total (LeadFields::sample_per_unit_partial).
  bool per_unit = false;

  std::size_t size() const;
  static void declare(ParameterRegistry& registry);
  /// A grid without `centre` sits at the middle of its face (z = geometry.length / 2).
  /// Locates every electrode on the mesh of the scenario's mesh keys (locate_electrodes) and
  /// fails at the needle's position or the grid's key when one lies outside the mesh.
  static ElectrodeParameters from(const ScenarioView& scenario);
};

/// Where an electrode sits in the 3D mesh.
struct ElectrodeSite {
  std::string label;      ///< "needle tip", "grid top[2,3]"
  Point3 target{};        ///< needle: the position; grid: the in-face coordinates (normal component 0) [cm]
  int face = -1;          ///< -1 for a needle, else 2 * normal axis + side (0: x-, 1: x+, 2: y-, 3: y+)
  bool found = false;     ///< false when the point lies outside the mesh (or beyond its face)
  PetscInt element[3]{};  ///< global element indices
  Point3 reference{};     ///< reference coordinates in the element, each in [0, 1]
  Point3 position{};      ///< [cm]
};

/// Locates every electrode of `p` on the 3D mesh of `mesh` from the node positions alone (no
/// PETSc objects, not collective; the same on every rank). Cost per electrode: the elements
/// of its z slab (needles) or of the slab's row on its face (grids), not the whole mesh.
/// With `node` (the 3D node positions, e.g. from a mesh file) and `owned` (the elements this
/// rank may evaluate), only those elements are searched: the caller reduces over ranks.
std::vector<ElectrodeSite> locate_electrodes(
    const MeshParameters& mesh, const ElectrodeParameters& p,
    const std::function<Point3(PetscInt, PetscInt, PetscInt)>& node = {}, const GridBox* owned = nullptr);

class Electrodes {
 public:
  /// Collective. Locates every electrode (locate_electrodes); throws InputError naming an
  /// electrode that lies outside the mesh.
  Electrodes(const MuscleMesh& mesh, const ElectrodeParameters& parameters);

  std::size_t size() const { return positions_.size(); }
  /// Positions [cm] of all electrodes (identical on every rank).
  const std::vector<Point3>& positions() const { return positions_; }
  /// Label of electrode n, e.g. "needle tip" or "grid ext[2,3]".
  const std::string& label(std::size_t n) const { return labels_[n]; }
  const ElectrodeParameters& parameters() const { return parameters_; }
  /// Index of grid g's first electrode (its electrodes follow row-major).
  std::size_t grid_offset(std::size_t g) const { return grid_offsets_[g]; }

  /// Collective. phi_e (a global Vec of volume_dm()) at every electrode, on every rank.
  std::vector<double> sample(Vec phi_e) const;
  /// Collective. Sets the global Vec `e` of volume_dm() to electrode n's interpolation
  /// weights (e . phi = the sampled value; 8 nonzeros summing to 1).
  void interpolation_vector(std::size_t n, Vec e) const;

 private:
  struct Located {
    PetscInt element[3];
    Point3 reference;
  };
  const MuscleMesh& mesh_;
  ElectrodeParameters parameters_;
  std::vector<Point3> positions_;
  std::vector<std::string> labels_;
  std::vector<std::size_t> grid_offsets_;
  std::vector<std::pair<std::size_t, Located>> owned_;  // electrode index, where
  PetscVec local_;
};

}  // namespace muscle_emg
