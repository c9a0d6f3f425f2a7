#pragma once
/// @file
/// All scenario keys of the application: each component declares its own; this collects them.

#include "muscle_emg/scenario/parameter_registry.hpp"

namespace muscle_emg {

/// The registry of every key muscle-emg reads (immutable, built on first use).
const ParameterRegistry& scenario_registry();

}  // namespace muscle_emg
