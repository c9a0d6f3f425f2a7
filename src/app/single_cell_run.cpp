#include "muscle_emg/app/single_cell_run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "muscle_emg/app/scenario_keys.hpp"
#include "muscle_emg/app/simulation.hpp"
#include "muscle_emg/cell/single_cell.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

namespace {

// The sample interval: 0.01 ms on whole Heun steps, at least one step.
double sample_interval(double dt) { return dt * std::max(1.0, std::floor(0.01 / dt + 1e-9)); }

void write_csv(const std::string& path, const CellModel& model, const CellTrace& trace) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << "t";
    for (int s = 0; s < model.state_count(); ++s) out << ',' << model.state_name(s);
    out << '\n';
    for (std::size_t k = 0; k < trace.times.size(); ++k) {
      out << fmt::format("{:.10g}", trace.times[k]);
      for (const double v : trace.states[k]) out << fmt::format(",{:.17g}", v);
      out << '\n';
    }
    out.flush();
    if (!out) throw RuntimeError("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

// scripts/plot_cell.py DIR, with Debian's python3 (numpy, matplotlib); a missing python is a note.
void plot(const std::string& dir) {
#ifdef MUSCLE_EMG_SCRIPTS_DIR
  const std::string script = std::string(MUSCLE_EMG_SCRIPTS_DIR) + "/plot_cell.py";
  const std::string python = "/usr/bin/python3";
  std::error_code ec;
  if (!std::filesystem::exists(python, ec) || !std::filesystem::exists(script, ec)) {
    std::cout << "single cell: no plot (" << python << " or " << script << " missing)\n";
    return;
  }
  const std::string command = python + " '" + script + "' '" + dir + "'";
  if (std::system(command.c_str()) != 0) std::cout << "single cell: no plot (" << command << " failed)\n";
#else
  (void)dir;
#endif
}

}  // namespace

int run_single_cell(const CommandLine& cl, MPI_Comm comm) {
  const Scenario scenario = Scenario::from_file(cl.scenario_file, cl.overrides, scenario_registry());
  const MeshParameters mesh = MeshParameters::from(scenario, comm);
  const FiberModelParameters fiber = FiberModelParameters::from(scenario, mesh);
  const RunParameters run = RunParameters::from(scenario, fiber.cell);
  const std::string dir = cl.output_dir.empty() ? run.directory : cl.output_dir;
  CellPulse pulse;
  pulse.amplitude = 0.0;
  if (!fiber.stimuli.stimuli.empty() && !fiber.stimuli.stimuli[0].times.empty()) {
    const StimulusProtocol& p = fiber.stimuli.stimuli[0].protocol;
    pulse.clamp = p.kind == StimulusProtocol::Kind::clamp;
    pulse.start = fiber.stimuli.stimuli[0].times[0];
    pulse.duration = p.duration;
    pulse.amplitude = p.amplitude;
  }
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int failed = 0;
  std::string message;
  if (rank == 0) {
    try {
      const double dt = fiber.splitting.dt_0d;
      const double t0 = MPI_Wtime();
      const CellTrace trace =
          solve_single_cell(fiber.cell, fiber.integrator, pulse, run.end_time, dt, sample_interval(dt));
      const double seconds = MPI_Wtime() - t0;
      std::filesystem::create_directories(dir);
      write_csv(dir + "/cell.csv", fiber.cell, trace);
      const bool cvode = fiber.integrator.kind == CellIntegratorParameters::Kind::cvode;
      double peak = -INFINITY;
      for (const auto& y : trace.states)
        peak = std::max(peak, y[static_cast<std::size_t>(fiber.cell.vm_state())]);
      std::cout << fmt::format(
          "single cell: {} ({} states), {}, {:g} ms in {:.3g} s; Vm from {:.6g} mV, peak {:.6g} mV; "
          "{}/cell.csv\n",
          fiber.cell.name(), fiber.cell.state_count(),
          cvode ? fmt::format("CVODE BDF rtol {:g} atol {:g}", fiber.integrator.rtol, fiber.integrator.atol)
                : fmt::format("Heun dt {:g} us", 1e3 * dt),
          run.end_time, seconds, fiber.cell.rest_vm(), peak, dir);
      std::cout.flush();
      plot(dir);
    } catch (const RuntimeError& e) {
      failed = 1;
      message = e.what();
    }
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, comm);
  if (failed) throw CollectiveError(rank == 0 ? message : "single cell: rank 0 failed");
  return 0;
}

}  // namespace muscle_emg
