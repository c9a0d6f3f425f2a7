#pragma once
/// @file
/// The motor layer assembled: the pool (which MU each local fiber belongs to), the firing
/// times of every MU over the simulated span (from Fuglevand recruitment under the scenario's
/// excitation profile, or from a CSV or an opendihu firing table), the junction node of every
/// local fiber, and from these the stimulation events of the local fibers: every firing of a
/// MU stimulates all its fibers at their junctions.
///
/// Everything is a pure function of the scenario and the seed: the same on any number of
/// ranks. Replicated (small): the MU table and all firing times. Local: per owned fiber column.

#include <mpi.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "muscle_emg/fiber/stimulation.hpp"
#include "muscle_emg/motor/firing_table_import.hpp"
#include "muscle_emg/motor/fuglevand_recruitment.hpp"
#include "muscle_emg/motor/innervation_zone.hpp"
#include "muscle_emg/motor/motor_unit_pool.hpp"

namespace muscle_emg {

enum class FiringSource { recruitment, csv, table };

struct MotorUnitParameters {
  bool enabled = false;
  MotorUnitPoolParameters pool;
  FuglevandParameters recruitment;
  std::vector<ExcitationProfile::Point> excitation;  ///< (time [ms], fraction of E_max)
  FiringSource source = FiringSource::recruitment;
  std::string firing_file;       ///< CSV (source csv) or MU_firing_times file (source table)
  double table_interval = 10.0;  ///< [ms] time per row of a firing table (opendihu: 1 / 100 Hz)
  double table_start = 0.0;      ///< [ms] rows before this time are skipped
  bool table_repeat = true;      ///< rows wrap modulo their count (opendihu)
  InnervationParameters innervation;
  StimulusProtocol stimulus;  ///< what one firing does at each of its fibers' junction (fiber layer)

  static void declare(ParameterRegistry& registry);
  static MotorUnitParameters from(const ScenarioView& scenario);
};

/// One stimulation: fiber (i, j) at its junction node k, because MU `mu` fires at `time`.
struct StimulationEvent {
  PetscInt i = 0, j = 0, k = 0;
  int mu = 0;
  double time = 0.0;  ///< [ms]
  bool operator==(const StimulationEvent&) const = default;
};

class MotorUnits {
 public:
  /// Collective on `comm`. `end_time` [ms]: firings are generated over [0, end_time).
  MotorUnits(const MotorUnitParameters& parameters, const FiberColumns& columns, double end_time,
             MPI_Comm comm);

  const MotorUnitParameters& parameters() const { return parameters_; }
  const MotorUnitPool& pool() const { return pool_; }
  const FuglevandRecruitment& recruitment() const { return recruitment_; }
  const FiberColumns& columns() const { return pool_.columns(); }
  /// Firing times [ms] of every MU, sorted (replicated).
  const FiringTimes& firing_times() const { return firing_times_; }
  /// Junction node of owned fiber (i, j).
  PetscInt junction_node(PetscInt i, PetscInt j) const {
    return junction_[static_cast<std::size_t>(columns().local_index(i, j))];
  }
  /// Junction nodes of the local columns, i fastest.
  const std::vector<PetscInt>& local_junction_nodes() const { return junction_; }
  /// The fiber nodes {first, last} a firing stimulates around junction node k: the footprint of
  /// `stimulus.length` centred at k, shifted to stay on the fiber (StimulusFootprint).
  std::array<PetscInt, 2> stimulated_nodes(PetscInt k) const;

  /// The stimulations in [t0, t1) of the local fibers of which this rank owns a stimulated node
  /// (with a stimulus.length below one element: the junction node, so each event is on exactly one rank),
  /// sorted by time, then MU, then j, then i. Not collective.
  std::vector<StimulationEvent> events_between(double t0, double t1) const;

  /// Which units can produce EMG: those with fibers, those that fire in the run (the
  /// excitation recruits them, or the firing file lists them), and both (replicated).
  struct Census {
    int units = 0, with_fibers = 0, firing = 0, firing_with_fibers = 0;
    std::vector<int> without_fibers;  ///< units with no fiber: their firings stimulate nothing
  };
  Census census() const;
  /// The census as lines for run.log; a "warning:" line when units have no fiber.
  std::vector<std::string> census_report() const;

 private:
  struct LocalFiber {
    PetscInt i, j, k;
  };
  MotorUnitParameters parameters_;
  MotorUnitPool pool_;
  FuglevandRecruitment recruitment_;
  FiringTimes firing_times_;
  std::vector<PetscInt> junction_;
  std::vector<std::vector<LocalFiber>> fibers_of_mu_;  // local fibers with an owned stimulated node
};

}  // namespace muscle_emg
