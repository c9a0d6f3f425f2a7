#include "muscle_emg/fiber/stimulation.hpp"

#include <algorithm>
#include <cmath>

#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

void StimuliParameters::declare(ParameterRegistry& r) {
  r.records("fiber.stimuli",
            "Stimuli applied to fiber nodes at given times (current pulses or voltage clamps).");
  r.integers("fiber.stimuli[].fibers", {}, Range::non_negative(65535),
             "Stimulated fibers as flattened (i, j) pairs, e.g. [3, 3, 0, 6]; empty: every fiber. Each index "
             "below fibers.count_x/count_y (at most 65,536).");
  r.reals("fiber.stimuli[].times", Dimension::time, {}, Range::non_negative(3.6e6),
          "Start times of the stimulus; at most 1 h, the longest simulation.end_time.");
  r.real("fiber.stimuli[].position", Dimension::fraction, 0.5, Range::between(0, 1),
         "Position along the fiber as a fraction of its nodes (0.5: the innervation zone in the middle).");
  r.integer("fiber.stimuli[].nodes", 1, Range::at_least(1, 1000001),
            "Consecutive fiber nodes stimulated, centred at position; at most a fiber's 10^6 + 1 nodes.");
  r.choice("fiber.stimuli[].kind", {"current", "clamp"}, "current",
           "current: a current pulse of `amplitude`; clamp: Vm held at `value`.");
  r.real("fiber.stimuli[].amplitude", Dimension::current_density, 400.0, Range::magnitude(1e5),
         "Current pulse density (positive depolarizes); at most 100 mA/cm^2 either way (250 times the "
         "default: Vm would leave any physiological range within one step).");
  r.real("fiber.stimuli[].value", Dimension::voltage, 20.0, Range::between(-200, 200),
         "Clamp potential (opendihu: 20 mV).");
  r.real("fiber.stimuli[].duration", Dimension::time, 0.1, Range::between(1e-6, 3.6e6),
         "Duration of the pulse or clamp (a clamp without it lasts 0.01 ms, as in opendihu); 1 ns to 1 h, "
         "the longest simulation.end_time.");
}

StimuliParameters StimuliParameters::from(const ScenarioView& s, PetscInt fibers_x, PetscInt fibers_y) {
  StimuliParameters p;
  for (const auto& item : s.records("fiber.stimuli")) {
    StimulusSpec spec;
    const std::vector<long> pairs = item.integers("fibers");
    if (pairs.size() % 2 != 0) item.fail("fibers", "an odd number of indices", "(i, j) pairs, flattened");
    for (std::size_t n = 0; n < pairs.size(); n += 2) {
      if (pairs[n] >= fibers_x || pairs[n + 1] >= fibers_y) {
        item.fail("fibers",
                  "fiber (" + std::to_string(pairs[n]) + ", " + std::to_string(pairs[n + 1]) +
                      ") is outside the grid",
                  "i < " + std::to_string(fibers_x) + ", j < " + std::to_string(fibers_y));
      }
      spec.fibers.push_back({static_cast<PetscInt>(pairs[n]), static_cast<PetscInt>(pairs[n + 1])});
    }
    spec.times = item.reals("times");
    if (spec.times.empty()) item.fail("times", "no start times", "a list of times, e.g. [0.1 ms]");
    spec.position = item.real("position");
    spec.nodes = static_cast<PetscInt>(item.integer("nodes"));
    const bool clamp = item.string("kind") == "clamp";
    spec.protocol.kind = clamp ? StimulusProtocol::Kind::clamp : StimulusProtocol::Kind::current;
    spec.protocol.amplitude = clamp ? item.real("value") : item.real("amplitude");
    spec.protocol.duration = clamp && !item.given("duration") ? 0.01 : item.real("duration");
    p.stimuli.push_back(std::move(spec));
  }
  return p;
}

Stimulation::Stimulation(const GridBox& box) : box_(box) {}

int Stimulation::add_protocol(const StimulusProtocol& protocol) {
  MUSCLE_EMG_VERIFY(protocol.duration > 0, "a stimulus protocol needs a positive duration");
  protocols_.push_back(protocol);
  return static_cast<int>(protocols_.size()) - 1;
}

bool Stimulation::owns(PetscInt i, PetscInt j, PetscInt k) const {
  return i >= box_.xs && i < box_.xs + box_.nx && j >= box_.ys && j < box_.ys + box_.ny && k >= box_.zs &&
         k < box_.zs + box_.nz;
}

bool Stimulation::schedule(PetscInt i, PetscInt j, PetscInt node_k, double start_time, int protocol) {
  MUSCLE_EMG_VERIFY(protocol >= 0 && protocol < static_cast<int>(protocols_.size()),
                    "Stimulation::schedule: unknown protocol id " + std::to_string(protocol));
  if (!owns(i, j, node_k)) return false;
  const PetscInt node = (i - box_.xs) + box_.nx * ((j - box_.ys) + box_.ny * (node_k - box_.zs));
  const Event e{start_time, start_time + protocols_[static_cast<std::size_t>(protocol)].duration, node,
                protocol};
  const auto at = std::upper_bound(waiting_.begin(), waiting_.end(), e,
                                   [](const Event& a, const Event& b) { return a.start < b.start; });
  waiting_.insert(at, e);
  return true;
}

void Stimulation::schedule(const StimuliParameters& parameters, PetscInt fiber_nodes) {
  for (const StimulusSpec& spec : parameters.stimuli) {
    const int id = add_protocol(spec.protocol);
    const auto centre =
        static_cast<PetscInt>(std::llround(spec.position * static_cast<double>(fiber_nodes - 1)));
    const PetscInt first = std::clamp<PetscInt>(centre - (spec.nodes - 1) / 2, 0,
                                                std::max<PetscInt>(0, fiber_nodes - spec.nodes));
    const PetscInt last = std::min(fiber_nodes, first + spec.nodes);
    auto each_fiber = [&](PetscInt i, PetscInt j) {
      for (double t : spec.times)
        for (PetscInt k = first; k < last; ++k) schedule(i, j, k, t, id);
    };
    if (spec.fibers.empty()) {
      for (PetscInt j = box_.ys; j < box_.ys + box_.ny; ++j)
        for (PetscInt i = box_.xs; i < box_.xs + box_.nx; ++i) each_fiber(i, j);
    } else {
      for (const auto& f : spec.fibers) each_fiber(f[0], f[1]);
    }
  }
}

void Stimulation::activate(double t0, double t1) {
  while (!waiting_.empty() && waiting_.front().start < t1) {
    active_.push_back(waiting_.front());
    waiting_.pop_front();
  }
  std::erase_if(active_, [t0](const Event& e) { return e.end <= t0; });
}

bool Stimulation::current(double t0, double t1, double* i_stim) {
  for (PetscInt n : touched_) i_stim[n] = 0.0;
  touched_.clear();
  activate(t0, t1);
  const double span = t1 - t0;
  for (const Event& e : active_) {
    const StimulusProtocol& p = protocols_[static_cast<std::size_t>(e.protocol)];
    if (p.kind != StimulusProtocol::Kind::current) continue;
    const double overlap = std::min(t1, e.end) - std::max(t0, e.start);
    if (overlap <= 0) continue;
    i_stim[e.node] += p.amplitude * overlap / span;
    touched_.push_back(e.node);
  }
  return !touched_.empty();
}

bool Stimulation::clamp(double t0, double t1, double* vm) {
  activate(t0, t1);
  bool any = false;
  for (const Event& e : active_) {
    const StimulusProtocol& p = protocols_[static_cast<std::size_t>(e.protocol)];
    if (p.kind != StimulusProtocol::Kind::clamp || e.start >= t1 || e.end <= t0) continue;
    vm[e.node] = p.amplitude;
    any = true;
  }
  return any;
}

}  // namespace muscle_emg
