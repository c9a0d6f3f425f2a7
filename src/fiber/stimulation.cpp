#include "muscle_emg/fiber/stimulation.hpp"

#include <algorithm>
#include <cmath>

#include "muscle_emg/scenario/scenario.hpp"
#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

void StimulusProtocol::declare(ParameterRegistry& r, const std::string& prefix, const std::string& what) {
  const StimulusProtocol d;
  r.choice(prefix + "kind", {"current", "clamp"}, "current",
           "What the stimulus does " + what + ": a current pulse of `amplitude`, or Vm clamped at `value`.");
  r.real(prefix + "amplitude", Dimension::current_density, d.amplitude, Range::between(-1e6, 1e6),
         "Current pulse density over `length` (positive depolarizes; the default is 2.6 times the threshold "
         "of the model's default fiber, at any element size).");
  r.real(prefix + "value", Dimension::voltage, 20.0, Range::between(-200, 200),
         "Clamp potential (opendihu: 20 mV).");
  r.real(prefix + "duration", Dimension::time, d.duration, Range::between(1e-6, 1e6),
         "Duration of the pulse or clamp (a clamp without it lasts 0.01 ms, as in opendihu).");
  r.real(prefix + "length", Dimension::length, d.length, Range::between(1e-6, 1e3),
         "Length of fiber stimulated, centred " + what +
             " (each node gets the covered fraction of its element share: the same charge at any element "
             "size; a clamp holds the nodes it covers at least half).");
}

StimulusProtocol StimulusProtocol::from(const ScenarioView& s, const std::string& prefix) {
  StimulusProtocol p;
  const bool clamp = s.string(prefix + "kind") == "clamp";
  p.kind = clamp ? Kind::clamp : Kind::current;
  p.amplitude = clamp ? s.real(prefix + "value") : s.real(prefix + "amplitude");
  p.duration = clamp && !s.given(prefix + "duration") ? 0.01 : s.real(prefix + "duration");
  p.length = s.real(prefix + "length");
  return p;
}

StimulusFootprint StimulusFootprint::of(double centre, double length, double h, PetscInt fiber_nodes) {
  MUSCLE_EMG_VERIFY(fiber_nodes >= 1 && h > 0 && length > 0, "StimulusFootprint: bad fiber or length");
  const double fiber = h * static_cast<double>(fiber_nodes - 1);
  const double span = std::min(length, fiber);
  const double lo = std::clamp(centre - 0.5 * span, 0.0, fiber - span);
  const double hi = lo + span;
  StimulusFootprint f;
  if (fiber_nodes == 1) {
    f.weight = {1.0};
    return f;
  }
  // Node k's control volume: [(k - 1/2) h, (k + 1/2) h] cut to the fiber.
  const auto first = std::max<PetscInt>(0, static_cast<PetscInt>(std::floor(lo / h + 0.5)) - 1);
  const auto last = std::min<PetscInt>(fiber_nodes - 1, static_cast<PetscInt>(std::ceil(hi / h - 0.5)) + 1);
  for (PetscInt k = first; k <= last; ++k) {
    const double a = std::max(0.0, (static_cast<double>(k) - 0.5) * h);
    const double b = std::min(fiber, (static_cast<double>(k) + 0.5) * h);
    const double covered = std::min(b, hi) - std::max(a, lo);
    const double w = covered / (b - a);
    if (w <= 1e-9) {  // not covered (or only by rounding at a shared edge)
      if (f.weight.empty()) continue;
      break;
    }
    if (f.weight.empty()) f.first = k;
    f.weight.push_back(std::min(1.0, w));
  }
  if (f.weight.empty()) {  // a zero-length interval on an edge: the nearest node
    f.first = std::clamp<PetscInt>(static_cast<PetscInt>(std::llround(centre / h)), 0, fiber_nodes - 1);
    f.weight = {1.0};
  }
  return f;
}

void StimuliParameters::declare(ParameterRegistry& r) {
  r.records("fiber.stimuli",
            "Stimuli applied to fibers at given times (current pulses or voltage clamps over a length of "
            "fiber).");
  r.integers("fiber.stimuli[].fibers", {}, Range::non_negative(65535),
             "Stimulated fibers as flattened (i, j) pairs, e.g. [3, 3, 0, 6]; empty: every fiber. Each index "
             "below fibers.count_x/count_y (at most 65,536).");
  r.reals("fiber.stimuli[].times", Dimension::time, {}, Range::non_negative(3.6e6),
          "Start times of the stimulus; at most 1 h, the longest simulation.end_time.");
  r.real("fiber.stimuli[].position", Dimension::fraction, 0.5, Range::between(0, 1),
         "Centre of the stimulus along the fiber as a fraction of its length (0.5: the innervation zone in "
         "the middle).");
  StimulusProtocol::declare(r, "fiber.stimuli[].", "at `position`");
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
    spec.protocol = StimulusProtocol::from(item, "");
    p.stimuli.push_back(std::move(spec));
  }
  return p;
}

Stimulation::Stimulation(const GridBox& box, PetscInt fiber_nodes, double element_length)
    : box_(box), fiber_nodes_(fiber_nodes), element_length_(element_length) {
  MUSCLE_EMG_VERIFY(fiber_nodes >= 1 && element_length > 0, "Stimulation: bad fiber node count or spacing");
}

int Stimulation::add_protocol(const StimulusProtocol& protocol) {
  MUSCLE_EMG_VERIFY(protocol.duration > 0 && protocol.length > 0,
                    "a stimulus protocol needs a positive duration and length");
  protocols_.push_back(protocol);
  return static_cast<int>(protocols_.size()) - 1;
}

bool Stimulation::owns(PetscInt i, PetscInt j, PetscInt k) const {
  return i >= box_.xs && i < box_.xs + box_.nx && j >= box_.ys && j < box_.ys + box_.ny && k >= box_.zs &&
         k < box_.zs + box_.nz;
}

bool Stimulation::schedule(PetscInt i, PetscInt j, PetscInt node_k, double start_time, int protocol,
                           double weight) {
  MUSCLE_EMG_VERIFY(protocol >= 0 && protocol < static_cast<int>(protocols_.size()),
                    "Stimulation::schedule: unknown protocol id " + std::to_string(protocol));
  if (!owns(i, j, node_k)) return false;
  const PetscInt node = (i - box_.xs) + box_.nx * ((j - box_.ys) + box_.ny * (node_k - box_.zs));
  const Event e{start_time, start_time + protocols_[static_cast<std::size_t>(protocol)].duration, node,
                protocol, weight};
  const auto at = std::upper_bound(waiting_.begin(), waiting_.end(), e,
                                   [](const Event& a, const Event& b) { return a.start < b.start; });
  waiting_.insert(at, e);
  return true;
}

StimulusFootprint Stimulation::footprint(double centre_node, int protocol) const {
  return StimulusFootprint::of(centre_node * element_length_,
                               protocols_.at(static_cast<std::size_t>(protocol)).length, element_length_,
                               fiber_nodes_);
}

std::size_t Stimulation::schedule_centred(PetscInt i, PetscInt j, double centre_node, double start_time,
                                          int protocol) {
  if (i < box_.xs || i >= box_.xs + box_.nx || j < box_.ys || j >= box_.ys + box_.ny) return 0;
  const StimulusFootprint f = footprint(centre_node, protocol);
  const bool clamp = protocols_[static_cast<std::size_t>(protocol)].kind == StimulusProtocol::Kind::clamp;
  const double most = *std::max_element(f.weight.begin(), f.weight.end());
  std::size_t n = 0;
  for (std::size_t m = 0; m < f.weight.size(); ++m) {
    // A clamp holds the nodes covered at least half, or else the most covered one.
    if (clamp && f.weight[m] < std::min(0.5, most)) continue;
    n += schedule(i, j, f.first + static_cast<PetscInt>(m), start_time, protocol, clamp ? 1.0 : f.weight[m]);
  }
  return n;
}

void Stimulation::schedule(const StimuliParameters& parameters) {
  for (const StimulusSpec& spec : parameters.stimuli) {
    const int id = add_protocol(spec.protocol);
    const double centre = spec.position * static_cast<double>(fiber_nodes_ - 1);
    auto each_fiber = [&](PetscInt i, PetscInt j) {
      for (double t : spec.times) schedule_centred(i, j, centre, t, id);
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
    i_stim[e.node] += e.weight * p.amplitude * overlap / span;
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
