#pragma once
/// @file
/// The extracellular potential of the bidomain model's quasi-static volume conductor:
///   div((sigma_i + sigma_e) grad phi_e) = -div(sigma_i grad Vm)   in Omega (muscle + layers),
///   insulated outer boundary ((sigma_i + sigma_e) grad phi_e + sigma_i grad Vm) . n = 0.
/// Trilinear hexahedra on the curved 3D mesh (2x2x2 Gauss, isoparametric map). Weak form:
/// A phi_e = -B Vm with A = K(sigma_i + sigma_e), B = K(sigma_i), K(T)_ab = int grad N_a . T grad N_b.
/// Tensors are transversely isotropic about the element's fiber direction d (potential flow):
/// sigma = across I + (along - across) d d^T; sigma_i = 0 and sigma_e = the layer's isotropic
/// conductivity in passive tissue layers. Both matrices are assembled once; A's constant null
/// space and the zero-volume-mean reference are handled by PureNeumannSolver.

#include <memory>
#include <vector>

#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/volume/pure_neumann_solver.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

/// The scenario's `volume.*` keys of the 3D solve.
struct VolumeParameters {
  double dt = 0.5;                ///< interval between full 3D solves [ms]; 0: none (signals only)
  double sigma_i_along = 8.93;    ///< intracellular conductivity along the fibers [mS/cm]
  double sigma_i_across = 0.893;  ///< ... across the fibers [mS/cm]
  double sigma_e_along = 6.7;     ///< extracellular conductivity along the fibers [mS/cm]
  double sigma_e_across = 6.7;    ///< ... across the fibers [mS/cm]
  KrylovParameters solver;        ///< GMRES + AMG, options under prefix "phie_"

  static void declare(ParameterRegistry& registry);
  static VolumeParameters from(const ScenarioView& scenario);
};

class ExtracellularPotential {
 public:
  /// Collective. Assembles A and B on mesh.volume_dm() with the fiber `directions` of the
  /// owned elements (HexElements order; ignored in passive layers) and sets up the solver.
  ExtracellularPotential(const MuscleMesh& mesh, const VolumeParameters& parameters,
                         const std::vector<Point3>& directions);

  /// Collective. Solves for phi_e [mV] given Vm [mV] on the 3D nodes (a global Vec of
  /// volume_dm()), starting from the previous phi_e. Returns the GMRES iteration count.
  int solve(Vec vm);

  /// The latest phi_e [mV] (zero volume mean), a global Vec of volume_dm(). The next solve
  /// starts from it: with the counters below, the time-varying state of this class.
  Vec phi_e() const { return phi_e_; }
  /// B = K(sigma_i), the right-hand side's operator (the lead fields compose with it).
  Mat intracellular_matrix() const { return B_; }
  const PureNeumannSolver& solver() const { return *solver_; }
  PureNeumannSolver& solver() { return *solver_; }
  long total_iterations() const { return total_iterations_; }
  long solves() const { return solves_; }

 private:
  PetscMat B_;
  std::unique_ptr<PureNeumannSolver> solver_;
  PetscVec phi_e_, rhs_;
  long total_iterations_ = 0, solves_ = 0;
};

}  // namespace muscle_emg
