#pragma once
/// @file
/// Does a stimulus make a fiber of the model fire? One straight test fiber with the scenario's
/// cell model, diffusion and splitting steps, solved by the production OperatorSplitting on
/// PETSC_COMM_SELF (not collective: every rank may call it, each gets the same answer).
///
/// Fired: Vm exceeds the model's firing threshold (CellModel::firing_threshold, rest + 50 mV) a
/// quarter of the fiber away from the stimulus on each side that has that much fiber (both sides
/// for a stimulus in the middle, one for a stimulus at an end, whose threshold is lower: its end
/// node has neighbours on one side only), i.e. an action potential started under the stimulus and
/// travelled a quarter of the fiber. Used before a run to warn about stimuli that cannot excite
/// and about a membrane that nothing excites (for a model with a temperature parameter: heat
/// block, with the highest temperature at which it fires), and by the tests for the
/// strength-length relation.

#include <string>
#include <vector>

#include "muscle_emg/cell/cell_model.hpp"
#include "muscle_emg/fiber/monodomain_1d.hpp"
#include "muscle_emg/fiber/operator_splitting.hpp"
#include "muscle_emg/fiber/stimulation.hpp"

namespace muscle_emg {

struct TestFiber {
  double element_length = 0.01;  ///< h [cm]
  double length = 1.0;           ///< [cm]
  double window = 8.0;           ///< [ms] simulated after the stimulus starts
  double position = 0.5;         ///< of the stimulus along the fiber, fraction of its length
};

/// Not collective. True when `protocol`, applied at t = 0 at `fiber.position` of the test fiber,
/// makes it fire (see the file comment).
bool fiber_fires(const CellModel& cell, const MonodomainParameters& diffusion,
                 const SplittingParameters& splitting, const StimulusProtocol& protocol,
                 const TestFiber& fiber);

/// Not collective. The smallest current amplitude [uA/cm^2] of `protocol` (its kind must be
/// current) that makes the test fiber fire, to relative `tolerance`, by bisection up to
/// `max_amplitude`; +inf when even that does not.
double fiber_threshold(const CellModel& cell, const MonodomainParameters& diffusion,
                       const SplittingParameters& splitting, StimulusProtocol protocol,
                       const TestFiber& fiber, double tolerance = 0.01, double max_amplitude = 1e5);

/// The fiber model the stimuli of a scenario act on, for the checks before and after a run.
struct ExcitabilitySetup {
  CellModel cell;
  MonodomainParameters diffusion;
  SplittingParameters splitting;
  double element_length = 0;  ///< h [cm] of the fibers
  double fiber_length = 0;    ///< [cm]
  /// The scenario key of the model's temperature, for the heat-block warning (cell.temperature
  /// for Hodgkin-Huxley, cell.parameters.<name> for others).
  std::string temperature_key = "cell.temperature";
};

/// A stimulus protocol of the scenario and where it acts.
struct TriedStimulus {
  std::string key;  ///< e.g. "fiber.stimuli[0]", "motor_units.stimulus"
  StimulusProtocol protocol;
  double position = 0.5;  ///< along the fiber, fraction of its length
};

/// Not collective (every rank computes the same; print on one). Before the run: each stimulus is
/// tried on a test fiber of the model and element size (fiber_fires); one that does not fire gets
/// "warning: KEY: ... does not fire ... (threshold X)", and when not even a strong pulse fires,
/// one unexcitable_warning() instead (steps that blow up on the test fiber: no warning, the run
/// reports them). Costs one test fiber per protocol (about 0.1 s with HH); a few more when one
/// fails. Empty when every stimulus fires.
std::vector<std::string> stimulus_warnings(const ExcitabilitySetup& setup,
                                           const std::vector<TriedStimulus>& tried);

/// Not collective. Empty when a strong pulse (2000 uA/cm^2, 0.5 ms, 1 mm: ten times the default
/// stimulus's charge) fires the test fiber; else "warning: ..." saying that nothing excites this
/// membrane: for a model with a temperature parameter, heat block at that temperature, with the
/// highest temperature (from the model's default, to 0.5 degC) at which the strong pulse fires.
std::string unexcitable_warning(const ExcitabilitySetup& setup);

}  // namespace muscle_emg
