#pragma once
/// @file
/// Counter-based random numbers: every draw is a pure function of (seed, stream, index,
/// counter), so a result never depends on the order in which ranks consume draws, nor on the
/// number of ranks. The mixing function is SplitMix64's finalizer (Steele, Lea & Flood 2014,
/// "Fast splittable pseudorandom number generators"), applied to the four words in turn;
/// SplitMix64 as a sequential generator (a Weyl counter fed to this finalizer) passes
/// BigCrush; here the counter is the key itself.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace muscle_emg {

/// What a draw is for: separate streams keep the pool, the spike trains and the junctions
/// independent even for equal indices.
enum class RandomStream : std::uint64_t {
  territory_centre = 1,
  fiber_assignment = 2,
  firing = 3,
  junction = 4,
};

/// SplitMix64's output function: a bijection of 64-bit words with good avalanche.
constexpr std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// 64 random bits as a pure function of the key.
constexpr std::uint64_t random_bits(std::uint64_t seed, RandomStream stream, std::uint64_t index,
                                    std::uint64_t counter) {
  std::uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ static_cast<std::uint64_t>(stream));
  h = splitmix64(h ^ index);
  return splitmix64(h ^ counter);
}

/// Uniform in [0, 1) with 53 random bits.
constexpr double random_uniform(std::uint64_t seed, RandomStream stream, std::uint64_t index,
                                std::uint64_t counter) {
  return static_cast<double>(random_bits(seed, stream, index, counter) >> 11) * 0x1.0p-53;
}

/// Standard normal by Box-Muller from the two uniforms at `counter` and `counter + 1`
/// (the caller advances its counter by 2).
inline double random_normal(std::uint64_t seed, RandomStream stream, std::uint64_t index,
                            std::uint64_t counter) {
  const double u1 = 1.0 - random_uniform(seed, stream, index, counter);  // (0, 1]
  const double u2 = random_uniform(seed, stream, index, counter + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace muscle_emg
