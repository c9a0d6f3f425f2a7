#pragma once
/// @file
/// The cell models shipped with muscle-emg (inputs/models/*.cellml, generated and compiled at
/// build time by muscle-emg-cellml-codegen): hodgkin_huxley_1952, shorten_2007 (fast twitch),
/// shorten_2007_slow_twitch. See docs/cell.md for their origin, roles and stable Heun steps.
///
/// Not collective; the tables are static (they live as long as the program).

#include <string>
#include <vector>

#include "muscle_emg/cell/cell_kernel_abi.h"

namespace muscle_emg {

/// The shipped model called `name`, or nullptr when there is none of that name.
const CellKernelTable* shipped_cell_kernel(const std::string& name);

/// The names of the shipped models, in the order they are listed in src/cell/CMakeLists.txt.
std::vector<std::string> shipped_cell_kernel_names();

/// The Heun step [ms] that docs/cell.md documents as stable and accurate for the shipped model
/// `name` (shorten_2007 0.25 us, shorten_2007_slow_twitch 0.5 us: below their stability limits
/// of 0.4 and 0.75 us), or 0 when there is none (a user's CellML file).
double documented_heun_step(const std::string& name);

}  // namespace muscle_emg
