/* The binary contract between muscle-emg and a cell model's compiled kernel.
 *
 * Every cell model, shipped (generated from inputs/models/*.cellml at build time and linked in)
 * or a user's own (generated from their CellML file at start-up and compiled into a plugin that
 * is loaded with dlopen), is one CellKernelTable. A plugin exports
 *
 *   extern "C" const CellKernelTable* muscle_emg_cell_kernel(void);
 *
 * Plain C so that a plugin built by any C++ compiler of the same ABI loads; the version field
 * makes a stale cached plugin a clear error, not a crash.
 *
 * Units are the project's internal ones, after the generator's conversions: time ms, Vm mV,
 * membrane current density uA/cm^2 (positive depolarizes as a stimulus), Cm uF/cm^2. A model
 * whose CellML file uses other units (e.g. s, V) is converted by the generator.
 *
 * Storage is struct-of-arrays: states[s][i] is state s of cell i, for count cells.
 */
#ifndef MUSCLE_EMG_CELL_KERNEL_ABI_H
#define MUSCLE_EMG_CELL_KERNEL_ABI_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define MUSCLE_EMG_CELL_KERNEL_ABI 1

typedef struct CellKernelTable {
  int abi_version;         /* MUSCLE_EMG_CELL_KERNEL_ABI */
  const char* name;        /* e.g. "hodgkin_huxley_1952" (file stem of the CellML file) */
  const char* source_hash; /* hex SHA-256 of the CellML file's bytes and the generator options */

  int state_count;
  const char* const* state_names; /* CellML "component/variable", state_count entries */
  const char* const* state_units; /* CellML units names as written in the file */
  const double* initial_states;   /* the file's initial values, converted */

  /* Parameters: the CellML constants (variables with an initial value that are not states),
   * in a fixed order; the kernels read them from an array of parameter_count doubles. */
  int parameter_count;
  const char* const* parameter_names; /* "component/variable" */
  const char* const* parameter_units; /* CellML units names */
  const double* default_parameters;   /* the file's values */

  int vm_state;              /* index of the membrane potential among the states */
  int capacitance_parameter; /* index of Cm among the parameters, -1 when the model has none */
  int temperature_parameter; /* index of a temperature parameter, -1 when none (no heat block) */
  /* The model's own stimulus variable ("component/variable") that the project's stimulus
   * protocol replaces: the kernels take i_stim per cell in its place. */
  const char* stimulus_variable;

  /* One explicit Heun step of dt [ms] from time t [ms] for count cells, in place. i_stim
   * [uA/cm^2] per cell, held over the step, or NULL for none. Vectorized, branch-free. */
  void (*heun_step)(const double* parameters, double t, double dt, size_t count, double* const* states,
                    const double* i_stim);
  /* The right-hand side of one cell (reference accuracy, no fast-math): dydt [unit/ms]. */
  void (*rhs)(const double* parameters, double t, const double* y, double i_stim, double* dydt);
  /* Optional (NULL when absent): one named algebraic output of one cell, e.g. the active
   * stress for force.h5; output_names lists them, output_count their number. */
  int output_count;
  const char* const* output_names;
  void (*outputs)(const double* parameters, double t, size_t count, const double* const* states,
                  double* const* out);
} CellKernelTable;

typedef const CellKernelTable* (*CellKernelEntry)(void);

#ifdef __cplusplus
}
#endif

#endif
