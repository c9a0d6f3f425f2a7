#pragma once
/// @file
/// The CellML code generator: one CellML 1.0/1.1 file in, one self-contained C++ source out that
/// defines a CellKernelTable (cell_kernel_abi.h) and its entry point
///
///   extern "C" const CellKernelTable* muscle_emg_cell_kernel(void);
///
/// (the name is options.entry_point). The source needs only cell_kernel_abi.h,
/// cell_kernel_math.hpp (include/muscle_emg/cell/) and the C++ standard library. Its hot part (heun_step,
/// outputs) is meant to be compiled with
/// ${MUSCLE_EMG_KERNEL_FLAGS}; its reference part (rhs) carries `#pragma GCC optimize` guards
/// that switch fast-math off for it, so one compile of the whole file keeps rhs at reference
/// accuracy. Defining MUSCLE_EMG_CELL_PART_KERNEL or MUSCLE_EMG_CELL_PART_REFERENCE before the
/// file compiles only that part (the shipped models compile the two parts as two translation
/// units with different flags). See docs/cell.md for the supported CellML subset.
///
/// Not collective; reads the file, throws InputError (located `FILE:LINE: element: what
/// (supported: ...)`) for anything the reader does not support, before returning any text.

#include <string>
#include <vector>

namespace muscle_emg {

struct CodegenOptions {
  /// The table's name; empty: the file's stem (e.g. "hodgkin_huxley_1952").
  std::string name;
  /// The membrane potential, "component/variable"; empty: detected (the only state with units
  /// of voltage, or the voltage state whose equation reads the stimulus variable).
  std::string vm;
  /// The model's own stimulus variable that the kernels' i_stim input replaces,
  /// "component/variable"; empty: detected (a current variable whose name contains "stim").
  std::string stimulus;
  /// Algebraic variables or states ("component/variable") the table's `outputs` computes (e.g.
  /// an active stress for force.h5), in the model's own units; empty: no outputs.
  std::vector<std::string> outputs;
  /// The name of the extern "C" function that returns the table.
  std::string entry_point = "muscle_emg_cell_kernel";
  /// Exponentials of arguments affine in one variable with commensurate slopes computed from one
  /// exp and its integer powers (HH: one exp instead of six); false: one exp per argument.
  bool merge_exponentials = true;
};

/// The generated C++ source of the CellML file at `cellml_path` (see the file comment).
std::string generate_cell_kernel_source(const std::string& cellml_path, const CodegenOptions& options);

/// Hex SHA-256 of the file's bytes and the options: the table's source_hash, and a cache key
/// for compiled plugins (changes whenever the file, the options or the generator changes).
std::string cellml_source_hash(const std::string& cellml_path, const CodegenOptions& options);

}  // namespace muscle_emg
