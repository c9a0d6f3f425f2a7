#include "muscle_emg/app/emg_phase.hpp"

#include <mpi.h>

#include <fmt/format.h>
#include <cmath>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

bool EmgPhase::needed(const VolumeParameters& volume, const ElectrodeParameters& electrodes) {
  return volume.dt > 0.0 || electrodes.size() > 0;
}

EmgPhase::EmgPhase(const MuscleMesh& mesh, const VolumeParameters& volume,
                   const ElectrodeParameters& electrode_parameters, const std::string& dir, double dt)
    : flow(mesh),
      potential(mesh, volume, flow.directions()),
      to_volume(mesh),
      electrodes(mesh, electrode_parameters),
      comm_(mesh.comm()),
      sample_stride_(std::max(1L, std::lround(electrode_parameters.interval / dt))),
      solve_ratio_(volume.dt > 0.0 ? volume.dt / dt : 0.0),
      interval_(static_cast<double>(sample_stride_) * dt) {
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), volume_vm.out()));
  MUSCLE_EMG_PETSC(VecSet(volume_vm, 0.0));
  if (electrodes.size() > 0) {
    leads_ = std::make_unique<LeadFields>(mesh, electrodes, potential, to_volume, electrode_parameters.rtol);
    file_ = std::make_unique<EmgFile>(dir + "/emg.h5", electrodes, mesh.comm());
  }
}

bool EmgPhase::advance(long n, Vec fiber_vm, double time) {
  const bool sample = sample_due(n), solve = solve_due(n);
  if (solve) {
    to_volume.map(fiber_vm, volume_vm);
    potential.solve(volume_vm);
    while (solve_step(next_solve_) <= n) ++next_solve_;
  }
  if (sample) {
    const double start = MPI_Wtime();
    // After a full solve the mapped Vm is at hand; otherwise the lead fields map it.
    const std::vector<double> values = solve ? leads_->sample_volume(volume_vm) : leads_->sample(fiber_vm);
    sample_seconds_ += MPI_Wtime() - start;
    ++samples_;
    file_->record(time, values);
  }
  return solve;
}

void EmgPhase::resume_at(long n) {
  next_solve_ = 0;
  while (solve_ratio_ > 0.0 && solve_step(next_solve_) <= n) ++next_solve_;
}

std::string EmgPhase::describe() const {
  std::string text = fmt::format("3D: potential flow in {} CG iterations; ", flow.iterations());
  if (leads_) {
    text += fmt::format(
        "{} electrodes sampled every {:g} ms ({:g} kHz) from lead fields ({} GMRES iterations, "
        "{:.3g} s, {:.3g} s per electrode); ",
        electrodes.size(), interval_, 1.0 / interval_, leads_->setup_iterations(), leads_->setup_seconds(),
        leads_->setup_seconds() / static_cast<double>(electrodes.size()));
  } else {
    text += "no electrodes (no emg.h5); ";
  }
  text += full_solves() ? fmt::format("a full phi_e solve every {:g} ms for volume.h5",
                                      solve_ratio_ * (interval_ / static_cast<double>(sample_stride_)))
                        : std::string("no full phi_e solves (volume.dt 0)");
  return text;
}

void EmgPhase::flush() {
  if (file_) file_->flush();
}

void EmgPhase::close() {
  if (file_) file_->close();
}

nlohmann::json EmgPhase::summary() const {
  double costs[2] = {leads_ ? leads_->setup_seconds() : 0.0, sample_seconds_};
  MPI_Allreduce(MPI_IN_PLACE, costs, 2, MPI_DOUBLE, MPI_MAX, comm_);
  const auto E = static_cast<double>(electrodes.size());
  nlohmann::json s;
  s["electrodes"] = electrodes.size();
  s["sample_interval_ms"] = leads_ ? interval_ : 0.0;
  s["sampling_rate_hz"] = leads_ ? 1e3 / interval_ : 0.0;
  s["samples"] = samples_;
  s["full_solves"] = potential.solves();
  s["lead_field"] = {{"seconds", costs[0]},
                     {"seconds_per_electrode", E > 0 ? costs[0] / E : 0.0},
                     {"gmres_iterations", leads_ ? leads_->setup_iterations() : 0L}};
  s["sampling"] = {{"seconds", costs[1]},
                   {"seconds_per_sample", samples_ > 0 ? costs[1] / static_cast<double>(samples_) : 0.0}};
  return s;
}

}  // namespace muscle_emg
