#pragma once
/// @file
/// EMG electrodes: where phi_e is recorded.
///   - needles: points at physical positions [cm] inside the mesh (intramuscular EMG);
///   - grids: rows x columns on a lateral surface face of the 3D mesh (HD-EMG), rows along
///     the fibers (z), columns across, at a given spacing around a centre, turned by an
///     orientation angle. A grid point is given by its two in-face coordinates (for faces
///     y-/y+: x and z; for x-/x+: y and z) and sits on the mesh's outer surface there (the
///     curved surface of a spindle included).
/// Each electrode is located once (Newton inversion of the trilinear map of the element
/// that holds it) by the rank owning that element, and sampled there by trilinear
/// interpolation. Electrodes are numbered needles first, then grids in order, row-major.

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

  static void declare(ParameterRegistry& registry);
  /// A grid without `centre` sits at the middle of its face (z = geometry.length / 2).
  static ElectrodeParameters from(const ScenarioView& scenario);
};

class Electrodes {
 public:
  /// Collective. Locates every electrode; throws InputError naming an electrode that lies
  /// outside the mesh.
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
