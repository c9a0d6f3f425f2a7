#pragma once
/// @file
/// The px x py x pz split of the structured grids over the ranks, by the paper's rules
/// (Maier et al. 2019, sec. 4.1): pz divides the ranks per node, so that every fiber's ranks
/// share one node, and the three subdivisions are as similar as possible.

#include <array>
#include <string>

namespace muscle_emg {

struct Decomposition {
  int px = 1, py = 1, pz = 1;
  int ranks() const { return px * py * pz; }
  std::string text() const;

  /// Chooses px*py*pz == ranks with pz | ranks_per_node, px <= max_x, py <= max_y,
  /// pz <= max_z (parts per direction that still give every rank work), minimizing
  /// max(p)/min(p) (ties: fewer cuts along the fibers, then px <= py, as the paper's 7 x 8 x 8).
  /// Throws RuntimeError when no split fits (too many ranks for the grid).
  static Decomposition choose(int ranks, int ranks_per_node, int max_x, int max_y, int max_z);
};

/// Splits n items into p contiguous parts as evenly as possible (sizes differ by at most 1;
/// larger parts first).
std::array<int, 2> even_part(int n, int p, int part);  // {first, count}

}  // namespace muscle_emg
