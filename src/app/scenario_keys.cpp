#include "muscle_emg/app/scenario_keys.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <cmath>

#include "muscle_emg/app/simulation.hpp"
#include "muscle_emg/cell/cell_model_keys.hpp"
#include "muscle_emg/io/grid_series.hpp"
#include "muscle_emg/mesh/muscle_mesh.hpp"
#include "muscle_emg/motor/motor_units.hpp"
#include "muscle_emg/volume/electrodes.hpp"
#include "muscle_emg/volume/extracellular_potential.hpp"

namespace muscle_emg {

const ParameterRegistry& scenario_registry() {
  static const ParameterRegistry registry = [] {
    ParameterRegistry r;
    RunParameters::declare(r);
    FiberOutputStride::declare(r);  // output.fiber_stride, output.node_stride (fibers.h5)
    MeshParameters::declare(r);
    declare_cell_keys(r);  // cell.model, cell.parameters, ..., the HH short names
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

namespace {

std::string duration_text(double ms) {
  if (ms >= 1e3) return fmt::format("{:g} s", ms / 1e3);
  if (ms >= 1.0) return fmt::format("{:g} ms", ms);
  return fmt::format("{:g} us", ms * 1e3);
}

}  // namespace

void check_run_lengths(const ScenarioView& s) {
  const double end = s.real("simulation.end_time");
  const double dt = s.real("fiber.dt_splitting");
  const double steps = std::ceil(end / dt - 1e-9);
  if (steps > max_splitting_steps) {
    s.fail("simulation.end_time",
           fmt::format("{} is {:.3g} splitting steps of {}", duration_text(end), steps, duration_text(dt)),
           fmt::format("at most {:.0e} steps per run: simulation.end_time <= {}", max_splitting_steps,
                       duration_text(max_splitting_steps * dt)));
  }
  // Output and 3D solves happen on splitting steps (at most one each per step); the time loop
  // counts their due times, so their number per run is bounded too (a 1e-300 ms interval
  // would spin it forever), as are the files' steps.
  struct Interval {
    const char* key;
    double max_count;
    const char* what;
  };
  for (const Interval& i : {Interval{"output.interval", max_output_steps, "output steps"},
                            Interval{"volume.dt", max_volume_solves, "phi_e solves"}}) {
    const double interval = s.real(i.key);
    if (interval == 0.0) continue;  // volume.dt 0: no full solves
    const double count = std::floor(end / interval);
    if (count > i.max_count) {
      s.fail(i.key, fmt::format("{:.3g} {} in simulation.end_time = {}", count, i.what, duration_text(end)),
             fmt::format("at most {:.0e} per run: >= {}", i.max_count, duration_text(end / i.max_count)));
    }
  }
  const double checkpoint = s.real("checkpoint.interval");
  if (checkpoint > 0 && end / checkpoint > max_checkpoints) {
    s.fail(
        "checkpoint.interval",
        fmt::format("{:.3g} checkpoints in simulation.end_time = {}", end / checkpoint, duration_text(end)),
        fmt::format("0, or at most {:.0e} per run: >= {}", max_checkpoints,
                    duration_text(end / max_checkpoints)));
  }
  // Firings are drawn for the whole run up front and kept on every rank: bound their count by
  // what the rates can give (recruitment: every MU at its peak rate; a table: a firing per row).
  if (s.boolean("motor_units.enabled")) {
    const std::string source = s.string("motor_units.firings.source");
    const double units = static_cast<double>(s.integer("motor_units.count"));
    const double per_unit = source == "recruitment" ? end * s.real("motor_units.recruitment.peak_rate") / 1e3
                            : source == "table"     ? end / s.real("motor_units.firings.table_interval")
                                                    : 0.0;
    if (units * per_unit > max_firings) {
      s.fail("simulation.end_time",
             fmt::format("{} MUs over {} may fire {:.3g} times", units, duration_text(end), units * per_unit),
             fmt::format("at most {:.0e} firings per run: a shorter run or fewer MUs", max_firings));
    }
  }
}

}  // namespace muscle_emg
