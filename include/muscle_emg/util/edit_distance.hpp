#pragma once
/// @file
/// Levenshtein distance, for "did you mean" hints on unknown names (scenario keys, cell-model
/// parameters and states).

#include <cstddef>
#include <string>

namespace muscle_emg {

/// The number of single-character insertions, deletions and substitutions from a to b.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace muscle_emg
