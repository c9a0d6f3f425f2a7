#pragma once
/// @file
/// Fiber directions from potential flow (the paper's construction): the Laplace problem
/// div(grad p) = 0 on the muscle elements, p = 0 on the fiber-end face z = 0, p = 1 on z = L,
/// no flux through the lateral surface; the fiber direction of a muscle element is
/// grad p / |grad p| at its centre. Passive tissue layers carry no fibers (direction 0).
/// In a cuboid p = z/L exactly (trilinear elements hold linear functions), so every
/// direction is the z axis; in a spindle the directions follow the curved surface.

#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/util/petsc.hpp"

namespace muscle_emg {

class PotentialFlow {
 public:
  /// Collective. Assembles and solves the Laplace problem (CG, GAMG, rtol 1e-12, options prefix flow_).
  explicit PotentialFlow(const MuscleMesh& mesh);

  /// The potential p on the 3D nodes (0 outside the muscle).
  Vec potential() const { return potential_; }
  /// Unit fiber direction of each owned 3D element (HexElements order), {0, 0, 0} in layers.
  const std::vector<Point3>& directions() const { return directions_; }
  /// The same as 3 values per element, for io::GridSeries::write_cell_field.
  std::vector<double> directions_flat() const;
  int iterations() const { return iterations_; }

 private:
  PetscVec potential_;
  std::vector<Point3> directions_;
  int iterations_ = 0;
};

}  // namespace muscle_emg
