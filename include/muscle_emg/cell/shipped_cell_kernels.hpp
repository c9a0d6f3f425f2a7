#pragma once
/// @file
/// The cell models built into muscle-emg, by name (`cell.model: NAME`). Today the hand-written
/// Hodgkin-Huxley 1952 kernel; the kernels generated from inputs/models/*.cellml at build time
/// join this list (the generator registers them here). Static tables, never freed.

#include <string>
#include <vector>

#include "muscle_emg/cell/cell_kernel_abi.h"

namespace muscle_emg {

/// The kernel named `name`, or nullptr when none is built in.
const CellKernelTable* shipped_cell_kernel(const std::string& name);
/// The names of the built-in kernels, in a fixed order (for messages and docs).
std::vector<std::string> shipped_cell_kernel_names();

}  // namespace muscle_emg
