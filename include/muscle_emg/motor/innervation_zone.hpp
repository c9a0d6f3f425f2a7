#pragma once
/// @file
/// Neuromuscular junctions: each fiber is innervated at one node, at a fraction
///   s_f = centre + spread (u_f - 1/2),  u_f uniform in [0, 1) from (seed, fiber number),
/// of its length in node index (the node k = round(s_f (Nz - 1)), clamped to the fiber), so the
/// junctions of a muscle scatter uniformly over the central `spread` of the fibers (opendihu:
/// the central 10 %). A pure function of (seed, natural fiber number): identical on any ranks.

#include <petscsys.h>

#include <cstdint>

namespace muscle_emg {

class ParameterRegistry;
class ScenarioView;

struct InnervationParameters {
  double centre = 0.5;  ///< middle of the innervation zone, fraction of the fiber (node index)
  double spread = 0.1;  ///< width of the zone, fraction of the fiber

  static void declare(ParameterRegistry& registry);
  static InnervationParameters from(const ScenarioView& scenario);

  /// The junction's position s_f in [0, 1] along fiber `fiber` (natural number i + Fx j).
  double junction_fraction(std::uint64_t seed, PetscInt fiber) const;
  /// The junction node k of that fiber, of `fiber_nodes` nodes.
  PetscInt junction_node(std::uint64_t seed, PetscInt fiber, PetscInt fiber_nodes) const;
};

}  // namespace muscle_emg
