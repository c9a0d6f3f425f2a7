#include "muscle_emg/app/scenario_keys.hpp"

#include "muscle_emg/app/simulation.hpp"
#include "muscle_emg/cell/hodgkin_huxley_1952.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/motor/motor_units.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"

namespace muscle_emg {

const ParameterRegistry& scenario_registry() {
  static const ParameterRegistry registry = [] {
    ParameterRegistry r;
    RunParameters::declare(r);
    MeshParameters::declare(r);
    HodgkinHuxleyParameters::declare(r);
    MonodomainParameters::declare(r);
    SplittingParameters::declare(r);
    StimuliParameters::declare(r);
    ProbeParameters::declare(r);
    VolumeParameters::declare(r);
    ElectrodeParameters::declare(r);
    MotorUnitParameters::declare(r);
    return r;
  }();
  return registry;
}

}  // namespace muscle_emg
