#pragma once
/// @file
/// The fiber solve: 0D cells of a CellModel on every fiber node coupled by the 1D monodomain
/// diffusion along each fiber, by operator splitting of
///
///   dVm/dt = (sigma_eff d2Vm/dx2 - Am I_ion) / (Am Cm)
///
/// into the reaction (0D, Heun steps of dt_0D, with the stimuli) and the diffusion (1D, theta
/// steps of dt_1D, Monodomain1D):
/// - Strang (default, 2nd order): 0D over dt/2, 1D over dt, 0D over dt/2;
/// - Godunov (1st order): 0D over dt, 1D over dt;
/// with dt = dt_splitting. Each part sub-cycles with its own step; the step combination must
/// divide exactly (Strang: dt/2 = n0 dt_0D, dt = n1 dt_1D; Godunov: dt = n0 dt_0D = n1 dt_1D),
/// otherwise the scenario is rejected (a located InputError). Paper: 1.5 us, 1 us, 3 us.
///
/// Blow-up: after every splitting step each rank checks its nodes for NaN or |Vm| > 1000 mV (the
/// model's Vm state; a NaN in another state reaches Vm within a step or two) and
/// remembers the first; every `blowup_check_steps` steps (and at the end of advance_to) the
/// ranks agree, and all throw the same RuntimeError naming the time, fiber (i, j), node and a hint.
///
/// Firing record: every `blowup_check_steps` steps (30 us by default, far shorter than an action
/// potential above threshold, 0.4-1.5 ms) the ranks that own a fiber end note which of their
/// fibers have Vm above the model's firing threshold (CellModel::firing_threshold, rest + 50 mV) there. A
/// fiber has fired when both its ends have: an action potential travelled the whole fiber (a strong stimulus
/// alone raises Vm above the threshold under it, also in heat block; it does not reach the far end).
/// `firing()` combines the ranks at the end (for the warning that nothing fired); firing_record() and
/// restore_firing() carry it through a checkpoint.
///
/// States are the model's state_count() global Vecs of the fiber DM (struct of arrays), in the
/// model's order; the kernel advances all local nodes in one call.

#include <petscdm.h>

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "muscle_emg/cell/cell_model.hpp"
#include "muscle_emg/cell/cell_model_keys.hpp"
#include "muscle_emg/cell/cvode_cell_integrator.hpp"
#include "muscle_emg/fiber/monodomain_1d.hpp"
#include "muscle_emg/fiber/stimulation.hpp"
#include "muscle_emg/util/petsc.hpp"
#include "muscle_emg/util/phase_timer.hpp"

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

struct SplittingParameters {
  enum class Scheme { strang, godunov };
  Scheme scheme = Scheme::strang;
  double dt_0d = 0.0015;        ///< Heun step [ms]
  double dt_1d = 0.001;         ///< theta-scheme step [ms]
  double dt_splitting = 0.003;  ///< splitting step [ms]
  int blowup_check_steps = 10;  ///< splitting steps between collective blow-up checks

  /// Sub-steps per splitting step: {0D steps per reaction part, 1D steps per diffusion part}.
  /// Throws RuntimeError when they are not integers (from() has checked scenario input).
  std::array<long, 2> substeps() const;

  static void declare(ParameterRegistry& registry);
  /// Throws a located InputError for step combinations that do not divide exactly.
  static SplittingParameters from(const ScenarioView& scenario);
};

/// The number of times `step` fits in `span` when that is an integer (relative tolerance
/// 1e-9), else -1.
long integer_ratio(double span, double step);

/// Which fibers have fired so far (Vm passed the firing threshold, rest + 50 mV, at both ends of
/// the fiber).
struct FiringSummary {
  long fibers = 0;        ///< fibers of the grid
  long fired = 0;         ///< fibers whose both ends passed the threshold
  double first_time = 0;  ///< [ms] earliest noted crossing (+inf when none), to blowup_check_steps
};

/// The firing record of every fiber, for a checkpoint: `ends[i + fx j]` has bit 0 set when the
/// end k = 0 of fiber (i, j) passed the threshold, bit 1 when its end k = Nz - 1 did.
struct FiringRecord {
  std::vector<unsigned char> ends;
  double first_time = std::numeric_limits<double>::infinity();  ///< [ms], as FiringSummary
};

class OperatorSplitting {
 public:
  /// Collective. `fiber_dm` (see Monodomain1D) and `stimulation` must outlive this object. All
  /// nodes start at the cell's rest state, time 0. `timer` (may be nullptr) receives the phases
  /// "0D" and "1D". `integrator`: the model's Heun kernel (default) or CVODE per cell over each
  /// 0D step (cell.integrator: cvode; accurate, and some 1000 times dearer: small runs only).
  OperatorSplitting(DM fiber_dm, const CellModel& cell, const MonodomainParameters& diffusion,
                    const SplittingParameters& splitting, Stimulation& stimulation,
                    PhaseTimer* timer = nullptr, const CellIntegratorParameters& integrator = {});

  /// Collective. One splitting step from time() to time() + dt_splitting.
  void step();
  /// Collective. Steps until time() reaches `t` [ms] (rounded to whole steps), then checks for a
  /// blow-up. Throws RuntimeError on a blow-up.
  void advance_to(double t);
  /// Collective. Throws RuntimeError when any rank has seen a blow-up.
  void check_blowup();
  /// Collective. The fibers that fired so far, over all ranks (each fiber counted once, also
  /// when it is split along z).
  FiringSummary firing() const;
  /// Collective. The firing record of all fibers (the same on every rank).
  FiringRecord firing_record() const;
  /// Not collective. Continues the firing record of a checkpoint: each rank takes its own fiber
  /// ends from `record` (which must hold every fiber of the grid, as firing_record() made it).
  void restore_firing(const FiringRecord& record);

  double time() const { return static_cast<double>(steps_) * splitting_.dt_splitting; }  ///< [ms]
  /// Continues from a checkpoint: `steps` splitting steps taken (the states are restored by
  /// the caller into state(0..state_count - 1)). Not collective.
  void resume_at(long steps) { steps_ = steps; }
  long steps() const { return steps_; }
  /// The states as global Vecs of the fiber DM, in the model's order (cell().state_name(index)).
  Vec state(int index) const { return states_[static_cast<std::size_t>(index)]; }
  int state_count() const { return static_cast<int>(states_.size()); }
  /// All states (state(0), state(1), ...).
  std::vector<Vec> state_vecs() const {
    std::vector<Vec> v;
    for (const auto& s : states_) v.push_back(s);
    return v;
  }
  Vec vm() const { return states_[static_cast<std::size_t>(cell_.vm_state())]; }
  const CellModel& cell() const { return cell_; }
  const Monodomain1D& diffusion() const { return diffusion_; }
  const SplittingParameters& parameters() const { return splitting_; }
  /// "; the cell model M is stable and accurate at fiber.dt_0d <= S (docs/cell.md)[, this run's is
  /// larger]" for a shipped model with a documented Heun step, else "": for blow-up messages.
  std::string stable_step_hint() const;
  /// Bytes this rank keeps per fiber node for states and the 1D solver.
  double bytes_per_node() const;

 private:
  void react(double t0, long substeps);
  void diffuse(double t0);
  void detect_blowup_locally(bool note_firing = false);
  [[noreturn]] void throw_blowup(int owner);

  DM dm_;
  CellModel cell_;
  std::unique_ptr<CvodeCellIntegrator> cvode_;  // cell.integrator: cvode, else null
  SplittingParameters splitting_;
  Monodomain1D diffusion_;
  Stimulation& stimulation_;
  PhaseTimer* timer_;
  std::array<long, 2> substeps_;
  std::vector<PetscVec> states_;
  std::vector<double> stimulus_current_;
  PetscInt nodes_ = 0;
  long steps_ = 0;
  // First local blow-up: time [ms], local node, Vm there.
  double blowup_time_ = std::numeric_limits<double>::infinity();
  PetscInt blowup_node_ = -1;
  double blowup_value_ = 0.0;
  int blowup_state_ = 0;  // the state that blew up (Vm, or another that turned NaN)
  // Firing record: per local fiber column at k = 0 (first half) and k = Nz - 1 (second half),
  // and the first time noted on this rank.
  double firing_threshold_ = 0.0;
  bool owns_first_slice_ = false, owns_last_slice_ = false;
  std::vector<unsigned char> fired_;
  double first_firing_ = std::numeric_limits<double>::infinity();
};

}  // namespace muscle_emg
