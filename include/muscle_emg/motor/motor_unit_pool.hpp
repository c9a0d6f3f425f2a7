#pragma once
/// @file
/// The motor-unit pool: n motor units (MUs) with exponentially distributed sizes, and the MU
/// of every fiber, assigned by overlapping spatial territories in the cross-section.
///
/// Model (all in the logical cross-section (X, Y) in [-1, 1]^2, where fibers are uniform):
///  - Sizes: MU m = 0..n-1 gets the share p_m = b^m / sum_k b^k of the fibers, b = R^(1/(n-1))
///    for a largest/smallest ratio R, or opendihu's basis b directly. MU 0 is the smallest.
///  - Territories: a disc per MU, area = overlap * 4 * p_m (so on average `overlap`
///    territories cover a point), centre from the R2 low-discrepancy sequence (Roberts 2018,
///    the 2D analogue of the golden ratio) shifted by a seeded offset, anywhere in the
///    cross-section (a territory may reach beyond the surface: its fibers are those inside).
///  - Assignment: fiber f draws its MU among the MUs whose territory covers it, with
///    probability w_m / sum of the covering w; the weights w are fitted (iterative
///    proportional fitting) so that each MU's expected fiber count is p_m times the fiber
///    count. A fiber that no territory covers draws among the first territories that cover
///    it when all are enlarged by a factor 1.25, 1.25^2, ...
///
/// Reproducibility: the centres, the draw of each fiber (a counter-based hash of (seed, fiber
/// number)) and the weights (fitted from sums over fibers that are accumulated in 2^-40
/// fixed point, so MPI reductions are exact and independent of the rank count) make the pool
/// identical on any number of ranks. Each rank computes the MU of its own fibers only; the MU
/// table (n centres, radii, sizes) is small and replicated.
///
/// Alternatively the assignment is read from an opendihu `MU_fibre_distribution_*.txt` file
/// (see firing_table_import.hpp); the territories are then reported as each MU's centroid
/// and the largest distance of its fibers from it.

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "muscle_emg/motor/fiber_columns.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

struct MotorUnitPoolParameters {
  int count = 100;                      ///< number of MUs n
  std::uint64_t seed = 1;               ///< seed of every random draw of the motor layer
  double size_ratio = 10.0;             ///< R: fibers of the largest / the smallest MU
  double size_basis = 0.0;              ///< b > 0: opendihu's basis (size of MU m ~ b^m), replaces R
  double territory_overlap = 6.0;       ///< sum of territory areas / cross-section area
  std::string fiber_distribution_file;  ///< opendihu MU_fibre_distribution file ("" = territories)

  static void declare(ParameterRegistry& registry);
  static MotorUnitPoolParameters from(const ScenarioView& scenario);
};

/// A territory in logical cross-section coordinates.
struct MotorUnitTerritory {
  double x = 0.0, y = 0.0;  ///< centre (X, Y) in [-1, 1]^2
  double radius = 0.0;      ///< in logical units (the cross-section is 2 wide)
};

class MotorUnitPool {
 public:
  /// Collective on `comm`: builds the MU table and the MUs of the local fibers.
  MotorUnitPool(const MotorUnitPoolParameters& parameters, const FiberColumns& columns, MPI_Comm comm);

  int count() const { return static_cast<int>(share_.size()); }
  /// Target share p_m of the fibers (sums to 1); from a distribution file, the realized share.
  double share(int m) const { return share_[static_cast<std::size_t>(m)]; }
  const std::vector<double>& shares() const { return share_; }
  const std::vector<MotorUnitTerritory>& territories() const { return territories_; }
  /// Realized fibers per MU over the whole muscle (replicated).
  const std::vector<std::int64_t>& fiber_counts() const { return fiber_counts_; }
  /// Expected fibers per MU under the fitted weights (replicated; 0 from a file).
  const std::vector<double>& expected_counts() const { return expected_counts_; }
  /// Fibers that no territory covers (they draw among the territories that, enlarged by the
  /// least power of 1.25, cover them).
  std::int64_t uncovered_fibers() const { return uncovered_; }
  int fit_iterations() const { return fit_iterations_; }

  const FiberColumns& columns() const { return columns_; }
  /// MU of local fiber (i, j) (owned columns only); -1 when a distribution file leaves it out.
  int motor_unit_of(PetscInt i, PetscInt j) const {
    return local_mu_[static_cast<std::size_t>(columns_.local_index(i, j))];
  }
  /// MUs of the local columns, i fastest.
  const std::vector<int>& local_motor_units() const { return local_mu_; }

  /// Relative sizes b^m / b^0 of `parameters` (exposed for tests and docs).
  static std::vector<double> relative_sizes(const MotorUnitPoolParameters& parameters);

 private:
  void place_territories(const MotorUnitPoolParameters& p);
  void assign_by_territories(const MotorUnitPoolParameters& p);
  void describe_assignment();  // fiber counts (and, from a file, shares and territories)

  MPI_Comm comm_;
  FiberColumns columns_;
  std::vector<double> share_;
  std::vector<MotorUnitTerritory> territories_;
  std::vector<std::int64_t> fiber_counts_;
  std::vector<double> expected_counts_;
  std::vector<int> local_mu_;
  std::int64_t uncovered_ = 0;
  int fit_iterations_ = 0;
};

}  // namespace muscle_emg
