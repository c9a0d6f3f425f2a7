#include "muscle_emg/app/emg_phase.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <cmath>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

bool EmgPhase::needed(const VolumeParameters& volume, const ElectrodeParameters& electrodes) {
  return volume.dt > 0.0 || electrodes.size() > 0;
}

EmgPhase::EmgPhase(const MuscleMesh& mesh, const VolumeParameters& volume,
                   const ElectrodeParameters& electrode_parameters, const std::string& dir, double dt,
                   long resume_samples)
    : start_(MPI_Wtime()),
      flow(mesh),
      potential(mesh, volume, flow.directions()),
      to_volume(mesh),
      electrodes(mesh, electrode_parameters),
      comm_(mesh.comm()),
      full_solves_(volume.dt > 0.0),
      sample_stride_(std::max(1L, std::lround(electrode_parameters.interval / dt))),
      interval_(static_cast<double>(sample_stride_) * dt),
      volume_dt_(volume.dt) {
  MUSCLE_EMG_PETSC(DMCreateGlobalVector(mesh.volume_dm(), volume_vm.out()));
  MUSCLE_EMG_PETSC(VecSet(volume_vm, 0.0));
  if (electrodes.size() > 0) {
    leads_ = std::make_unique<LeadFields>(mesh, electrodes, potential, to_volume, electrode_parameters.rtol,
                                          LineSourceConductivity::of(volume));
    file_ = std::make_unique<EmgFile>(dir + "/emg.h5", electrodes, mesh.comm(), resume_samples);
    samples_ = std::max(0L, resume_samples);
  }
  setup_seconds_ = MPI_Wtime() - start_;
}

void EmgPhase::solve_phi_e(Vec fiber_vm) {
  const double start = MPI_Wtime();
  to_volume.map(fiber_vm, volume_vm);
  potential.solve(volume_vm);
  solve_seconds_ += MPI_Wtime() - start;
}

void EmgPhase::enable_per_unit(std::vector<int> bucket, int units, double rest) {
  if (!leads_) return;
  leads_->enable_per_unit(std::move(bucket), units + 1);
  rest_ = rest;
}

void EmgPhase::sample(Vec fiber_vm, double time) {
  MUSCLE_EMG_VERIFY(leads_ != nullptr, "an electrode sample without electrodes");
  const double start = MPI_Wtime();
  const std::size_t E = leads_->size();
  partial_.resize(partial_.size() + E);
  leads_->sample_partial(fiber_vm, partial_.data() + partial_.size() - E);
  if (leads_->buckets() > 0) {
    const std::size_t B = static_cast<std::size_t>(leads_->buckets()) * E;
    unit_partial_.resize(unit_partial_.size() + B);
    leads_->sample_per_unit_partial(fiber_vm, rest_, unit_partial_.data() + unit_partial_.size() - B);
  }
  times_.push_back(time);
  ++samples_;
  sample_seconds_ += MPI_Wtime() - start;
  if (times_.size() >= block) write_buffer();
}

void EmgPhase::write_buffer() {
  if (!file_ || times_.empty()) return;
  const double start = MPI_Wtime();
  MPI_Allreduce(MPI_IN_PLACE, partial_.data(), static_cast<int>(partial_.size()), MPI_DOUBLE, MPI_SUM, comm_);
  file_->record_rows(times_, partial_);
  if (leads_->buckets() > 0) {
    MPI_Allreduce(MPI_IN_PLACE, unit_partial_.data(), static_cast<int>(unit_partial_.size()), MPI_DOUBLE,
                  MPI_SUM, comm_);
    file_->record_per_unit_rows(times_.size(), leads_->buckets(), unit_partial_);
    unit_partial_.clear();
  }
  times_.clear();
  partial_.clear();
  write_seconds_ += MPI_Wtime() - start;
}

std::string EmgPhase::describe() const {
  std::string text = fmt::format("3D: potential flow in {} CG iterations; ", flow.iterations());
  if (leads_) {
    text += fmt::format(
        "{} electrodes sampled every {:g} ms ({:.3g} kHz) from lead fields ({} GMRES iterations, {:.3g} s, "
        "{:.3g} s per electrode); ",
        electrodes.size(), interval_, 1.0 / interval_, leads_->setup_iterations(), leads_->setup_seconds(),
        leads_->setup_seconds() / static_cast<double>(electrodes.size()));
    text += leads_->describe_near_field();
    if (leads_->buckets() > 0)
      text +=
          fmt::format("each of {} motor units' own signal recorded (electrodes.per_unit, /per_unit/phi_e); ",
                      leads_->buckets() - 1);
  } else {
    text += "no electrodes (no emg.h5); ";
  }
  text += full_solves_ ? fmt::format("a full phi_e solve every {:g} ms for volume.h5", volume_dt_)
                       : std::string("no full phi_e solves (volume.dt 0)");
  return text;
}

void EmgPhase::flush() {
  write_buffer();
  if (file_) file_->flush();
}

void EmgPhase::close() {
  write_buffer();
  if (file_) file_->close();
}

nlohmann::json EmgPhase::summary() const {
  double costs[5] = {leads_ ? leads_->setup_seconds() : 0.0, sample_seconds_, write_seconds_, setup_seconds_,
                     solve_seconds_};
  MPI_Allreduce(MPI_IN_PLACE, costs, 5, MPI_DOUBLE, MPI_MAX, comm_);
  const auto E = static_cast<double>(electrodes.size());
  const double samples = static_cast<double>(std::max(samples_, 1L));
  nlohmann::json s;
  s["electrodes"] = electrodes.size();
  s["sample_interval_ms"] = leads_ ? interval_ : 0.0;
  s["sampling_rate_hz"] = leads_ ? 1e3 / interval_ : 0.0;
  s["samples"] = samples_;
  s["full_solves"] = potential.solves();
  s["full_solve_seconds"] = costs[4];
  s["full_solve_gmres_iterations"] = potential.total_iterations();
  s["setup_seconds"] = costs[3];
  s["lead_field"] = {{"seconds", costs[0]},
                     {"seconds_per_electrode", E > 0 ? costs[0] / E : 0.0},
                     {"gmres_iterations", leads_ ? leads_->setup_iterations() : 0L}};
  s["needle_near_field"] = leads_ ? leads_->near_field_summary() : nlohmann::json::array();
  s["sampling"] = {{"seconds", costs[1]},
                   {"seconds_per_sample", costs[1] / samples},
                   {"reduce_and_write_seconds", costs[2]},
                   {"reduce_and_write_seconds_per_sample", costs[2] / samples}};
  return s;
}

}  // namespace muscle_emg
