#include "muscle_emg/motor/motor_units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <tuple>

#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

void MotorUnitParameters::declare(ParameterRegistry& r) {
  r.boolean("motor_units.enabled", false,
            "Drive the fibers by a motor-unit pool (recruitment or firing files) instead of the fiber "
            "layer's own stimuli.");
  MotorUnitPoolParameters::declare(r);
  FuglevandParameters::declare(r);
  r.records("motor_units.excitation",
            "Excitation E(t) as (time, level) points, linear in between, constant outside; two points at one "
            "time make a step.");
  r.real("motor_units.excitation[].time", Dimension::time, std::nullopt, Range::non_negative(3.6e6),
         "Time of the point; at most 1 h, the longest simulation.end_time.");
  r.real("motor_units.excitation[].level", Dimension::fraction, std::nullopt, Range::between(0.0, 10.0),
         "Excitation in % of the maximal excitation E_max (100 %: every MU at its peak rate).");
  r.choice("motor_units.firings.source", {"recruitment", "csv", "table"}, "recruitment",
           "Where firings come from: Fuglevand recruitment under motor_units.excitation, a CSV of (mu, "
           "time), or an opendihu MU_firing_times table.");
  r.string(
      "motor_units.firings.file", std::string(""),
      "The CSV (source csv: lines mu,time with 0-based MU and ms) or the opendihu 0/1 table (source table).");
  r.real("motor_units.firings.table_interval", Dimension::time, 10.0, Range::between(1e-3, 3.6e6),
         "Time per row of a firing table (opendihu: 1/stimulation_frequency, 10 ms at its usual 100 Hz); 1 "
         "us (a firing per splitting step at most) to 1 h.");
  r.real("motor_units.firings.table_start", Dimension::time, 0.0, Range::non_negative(3.6e6),
         "Rows before this time are skipped (opendihu: setSpecificStatesCallEnableBegin); at most 1 h.");
  r.boolean(
      "motor_units.firings.table_repeat", true,
      "Wrap the table's rows modulo their count, as opendihu does; false: no firings after the last row.");
  InnervationParameters::declare(r);
  StimulusProtocol::declare(r, "motor_units.stimulus.", "at each junction of the firing MU's fibers");
}

MotorUnitParameters MotorUnitParameters::from(const ScenarioView& s) {
  MotorUnitParameters p;
  p.enabled = s.boolean("motor_units.enabled");
  p.pool = MotorUnitPoolParameters::from(s);
  p.recruitment = FuglevandParameters::from(s);
  const auto points = s.records("motor_units.excitation");
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double t = points[k].real("time");
    if (!p.excitation.empty() && t < p.excitation.back().time) {
      points[k].fail("time", "excitation points go back in time", "times in non-decreasing order");
    }
    p.excitation.push_back({t, points[k].real("level")});
  }
  const std::string source = s.string("motor_units.firings.source");
  p.source = source == "csv"     ? FiringSource::csv
             : source == "table" ? FiringSource::table
                                 : FiringSource::recruitment;
  p.firing_file = s.string("motor_units.firings.file");
  p.table_interval = s.real("motor_units.firings.table_interval");
  p.table_start = s.real("motor_units.firings.table_start");
  p.table_repeat = s.boolean("motor_units.firings.table_repeat");
  if (p.source != FiringSource::recruitment && p.firing_file.empty()) {
    s.fail("motor_units.firings.file", "no file for firings.source " + source, "the path of the firing file");
  }
  if (p.enabled && p.source == FiringSource::csv) {  // read once before the run, to find its errors
    s.check_file_content("motor_units.firings.file", [&] {
      read_firing_csv(p.firing_file, p.pool.count, std::numeric_limits<double>::infinity());
    });
  } else if (p.enabled && p.source == FiringSource::table) {
    s.check_file_content("motor_units.firings.file", [&] { FiringTable::read(p.firing_file); });
  }
  if (p.enabled && !p.pool.fiber_distribution_file.empty()) {
    s.check_file_content("motor_units.fiber_distribution",
                         [&] { check_fiber_distribution(p.pool.fiber_distribution_file, p.pool.count); });
  }
  if (p.enabled && p.source == FiringSource::recruitment && p.excitation.empty()) {
    s.fail(
        "motor_units.excitation", "no excitation profile: no MU would ever fire",
        "a list of {time, level} points, e.g. a ramp [{time: 0 ms, level: 0 %}, {time: 1 s, level: 50 %}]");
  }
  p.innervation = InnervationParameters::from(s);
  p.stimulus = StimulusProtocol::from(s, "motor_units.stimulus.");
  return p;
}

namespace {

FiringTimes make_firing_times(const MotorUnitParameters& p, const FuglevandRecruitment& recruitment,
                              double end_time) {
  const int n = p.pool.count;
  switch (p.source) {
    case FiringSource::csv:
      return read_firing_csv(p.firing_file, n, end_time);
    case FiringSource::table:
      return FiringTable::read(p.firing_file)
          .firing_times(n, p.table_interval, p.table_start, end_time, p.table_repeat);
    case FiringSource::recruitment:
      break;
  }
  return recruitment.firing_times(ExcitationProfile(p.excitation), end_time, p.pool.seed);
}

}  // namespace

MotorUnits::MotorUnits(const MotorUnitParameters& parameters, const FiberColumns& columns, double end_time,
                       MPI_Comm comm)
    : parameters_(parameters),
      pool_(parameters.pool, columns, comm),
      recruitment_(parameters.recruitment, parameters.pool.count),
      firing_times_(make_firing_times(parameters, recruitment_, end_time)) {
  const FiberColumns& c = pool_.columns();
  junction_.assign(static_cast<std::size_t>(c.local_count()), 0);
  fibers_of_mu_.assign(static_cast<std::size_t>(pool_.count()), {});
  for (PetscInt j = c.box.ys; j < c.box.ys + c.box.ny && c.local_count() > 0; ++j) {
    for (PetscInt i = c.box.xs; i < c.box.xs + c.box.nx; ++i) {
      const PetscInt k =
          parameters_.innervation.junction_node(parameters_.pool.seed, c.natural_index(i, j), c.fiber_nodes);
      junction_[static_cast<std::size_t>(c.local_index(i, j))] = k;
      const int mu = pool_.motor_unit_of(i, j);
      const auto [first, last] = stimulated_nodes(k);
      const bool owns_some = first < c.box.zs + c.box.nz && last >= c.box.zs;
      if (mu >= 0 && owns_some) fibers_of_mu_[static_cast<std::size_t>(mu)].push_back({i, j, k});
    }
  }
}

std::array<PetscInt, 2> MotorUnits::stimulated_nodes(PetscInt k) const {
  const double h = columns().element_length;
  const StimulusFootprint f = StimulusFootprint::of(static_cast<double>(k) * h, parameters_.stimulus.length,
                                                    h, columns().fiber_nodes);
  return {f.first, f.last()};
}

std::vector<StimulationEvent> MotorUnits::events_between(double t0, double t1) const {
  std::vector<StimulationEvent> events;
  for (std::size_t m = 0; m < fibers_of_mu_.size(); ++m) {
    if (fibers_of_mu_[m].empty()) continue;
    const std::vector<double>& times = firing_times_[m];
    for (auto t = std::lower_bound(times.begin(), times.end(), t0); t != times.end() && *t < t1; ++t) {
      for (const LocalFiber& f : fibers_of_mu_[m]) events.push_back({f.i, f.j, f.k, static_cast<int>(m), *t});
    }
  }
  std::sort(events.begin(), events.end(), [](const StimulationEvent& a, const StimulationEvent& b) {
    return std::tie(a.time, a.mu, a.j, a.i) < std::tie(b.time, b.mu, b.j, b.i);
  });
  return events;
}

MotorUnits::Census MotorUnits::census() const {
  Census c;
  c.units = pool_.count();
  for (int m = 0; m < c.units; ++m) {
    const bool fibers = pool_.fiber_counts()[static_cast<std::size_t>(m)] > 0;
    const bool fires = !firing_times_[static_cast<std::size_t>(m)].empty();
    c.with_fibers += fibers;
    c.firing += fires;
    c.firing_with_fibers += fibers && fires;
    if (!fibers) c.without_fibers.push_back(m);
  }
  return c;
}

std::vector<std::string> MotorUnits::census_report() const {
  const Census c = census();
  const char* why =
      parameters_.source == FiringSource::recruitment ? "the excitation recruits" : "the firing file fires";
  std::vector<std::string> lines{
      fmt::format("motor units: {} MUs, {} with fibers; {} {} ({} of them with fibers)", c.units,
                  c.with_fibers, why, c.firing, c.firing_with_fibers)};
  if (!c.without_fibers.empty()) {
    std::string list;
    for (std::size_t n = 0; n < c.without_fibers.size() && n < 20; ++n)
      list += (n ? ", " : "") + std::to_string(c.without_fibers[n]);
    if (c.without_fibers.size() > 20) list += ", ...";
    lines.push_back(fmt::format(
        "warning: {} of {} motor units have no fiber (MU {}): {} fibers are too few for the territories of "
        "{} units; their firings stimulate nothing and add no EMG (motor_units.h5: fiber_count 0; plots draw "
        "them grey). More fibers (fibers.count_x/count_y) or fewer units (motor_units.count) give each unit "
        "fibers.",
        c.without_fibers.size(), c.units, list, columns().fibers_x * columns().fibers_y, c.units));
  }
  return lines;
}

}  // namespace muscle_emg
