#include "muscle_emg/mesh/decomposition.hpp"

#include <algorithm>
#include <tuple>

#include "muscle_emg/util/error.hpp"

namespace muscle_emg {

std::string Decomposition::text() const {
  return std::to_string(px) + " x " + std::to_string(py) + " x " + std::to_string(pz);
}

std::array<int, 2> even_part(int n, int p, int part) {
  const int base = n / p;
  const int extra = n % p;
  const int first = part * base + std::min(part, extra);
  return {first, base + (part < extra ? 1 : 0)};
}

Decomposition Decomposition::choose(int ranks, int ranks_per_node, int max_x, int max_y, int max_z) {
  MUSCLE_EMG_VERIFY(ranks >= 1 && ranks_per_node >= 1, "bad rank counts");
  bool found = false;
  Decomposition best;
  std::tuple<double, int, int> best_key{};
  for (int pz = 1; pz <= ranks; ++pz) {
    if (ranks % pz || ranks_per_node % pz || pz > max_z) continue;
    const int rest = ranks / pz;
    for (int px = 1; px <= rest; ++px) {
      if (rest % px) continue;
      const int py = rest / px;
      if (px > max_x || py > max_y) continue;
      const double hi = std::max({px, py, pz});
      const double lo = std::min({px, py, pz});
      const std::tuple<double, int, int> key{hi / lo, pz, px - py};
      if (!found || key < best_key) {
        found = true;
        best_key = key;
        best = {px, py, pz};
      }
    }
  }
  if (!found) {
    throw RuntimeError("cannot split the grid over " + std::to_string(ranks) + " ranks: at most " +
                       std::to_string(max_x) + " x " + std::to_string(max_y) + " x " + std::to_string(max_z) +
                       " parts fit, with the cuts along the fibers a divisor of " +
                       std::to_string(ranks_per_node) + " ranks per node (use fewer ranks or more fibers)");
  }
  return best;
}

}  // namespace muscle_emg
