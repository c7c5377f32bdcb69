#pragma once
// A stable 64-bit mix of a seed and a stream/frame number (splitmix64): every derived
// random stream of the project (per frame, per step, per object) is seeded through it.
#include <cstdint>

namespace activemap::slam {

constexpr uint64_t mix_seed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace activemap::slam
