#include "muscle_emg/motor/innervation_zone.hpp"

#include <algorithm>
#include <cmath>

#include "muscle_emg/motor/counter_random.hpp"
#include "muscle_emg/scenario/scenario.hpp"

namespace muscle_emg {

void InnervationParameters::declare(ParameterRegistry& r) {
  r.real("motor_units.innervation.centre", Dimension::fraction, 0.5, Range::between(0.0, 1.0),
         "Middle of the innervation zone along the fibers, as a fraction of their length (0.5: the centre).");
  r.real("motor_units.innervation.spread", Dimension::fraction, 0.1, Range::between(0.0, 1.0),
         "Width of the innervation zone: junctions scatter uniformly over this fraction of the fiber "
         "(opendihu: 10 %).");
}

InnervationParameters InnervationParameters::from(const ScenarioView& s) {
  InnervationParameters p;
  p.centre = s.real("motor_units.innervation.centre");
  p.spread = s.real("motor_units.innervation.spread");
  if (p.centre - 0.5 * p.spread < 0.0 || p.centre + 0.5 * p.spread > 1.0) {
    s.fail("motor_units.innervation.spread", "the innervation zone reaches beyond the fiber ends",
           "centre +/- spread/2 within [0, 1]");
  }
  return p;
}

double InnervationParameters::junction_fraction(std::uint64_t seed, PetscInt fiber) const {
  const double u = random_uniform(seed, RandomStream::junction, static_cast<std::uint64_t>(fiber), 0);
  return std::clamp(centre + spread * (u - 0.5), 0.0, 1.0);
}

PetscInt InnervationParameters::junction_node(std::uint64_t seed, PetscInt fiber,
                                              PetscInt fiber_nodes) const {
  const double k = std::round(junction_fraction(seed, fiber) * static_cast<double>(fiber_nodes - 1));
  return std::clamp<PetscInt>(static_cast<PetscInt>(k), 0, fiber_nodes - 1);
}

}  // namespace muscle_emg
