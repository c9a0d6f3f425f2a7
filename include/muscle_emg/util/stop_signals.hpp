#pragma once
/// @file
/// The signals that ask a run to stop: SIGTERM (scancel, a time limit, srun), SIGUSR1 (SLURM's
/// --signal, forwarded by mpirun), SIGHUP (a closed terminal, treated as SIGTERM) and SIGINT
/// (Ctrl-C). main() installs the handlers before anything else (before MPI and PETSc start, with
/// PETSc's own handler off), so that a signal at any moment only sets a flag: the run looks at it
/// where the ranks can agree (between start-up phases, every ~0.1 s in the time loop) and stops
/// with a checkpoint, or before its first step with a state that a restart starts afresh.
/// A second signal never cuts a checkpoint; a second SIGINT outside one stops at once.

#include <mpi.h>

#include <string>

namespace muscle_emg {

/// Installs the stop handlers (async-signal-safe: they set a flag). Not collective.
void install_stop_handlers();
/// Puts back the default actions (before MPI_Abort, whose SIGTERM from mpirun must end a rank).
void restore_default_handlers();
/// The first stop signal received by this process, 0 while none. Not collective.
int stop_signal_received();
/// While true, a second signal cannot end the process (a checkpoint or summary being written).
void set_stop_deferred(bool deferred);
/// "SIGTERM", "SIGUSR1", "SIGHUP", "SIGINT" (else "signal N").
std::string signal_name(int signal);

/// Fault injection for the tests (not collective): MUSCLE_EMG_FAULT=sigterm-at-PHASE (sigusr1-,
/// sighup-, sigint-) makes the last rank of `comm` send itself that signal here;
/// sigterm-twice-at-PHASE sends it twice. Phases: init (right after PetscInitialize), dry_run,
/// start, mesh, motor_units, fibers, emg, series, loop (the start-up phases of
/// Simulation::run), checkpoint (inside every checkpoint write). Documented in docs/checkpoint.md.
void inject_signal_faults(const std::string& phase, MPI_Comm comm);

/// Collective. inject_signal_faults(phase), then the stop signal any rank received (the largest
/// number when several), 0 when none.
int agree_on_stop(const std::string& phase, MPI_Comm comm);

/// RAII: defers a second signal for its lifetime (a checkpoint, a summary).
class StopDeferred {
 public:
  StopDeferred() { set_stop_deferred(true); }
  ~StopDeferred() { set_stop_deferred(false); }
  StopDeferred(const StopDeferred&) = delete;
  StopDeferred& operator=(const StopDeferred&) = delete;
};

}  // namespace muscle_emg
