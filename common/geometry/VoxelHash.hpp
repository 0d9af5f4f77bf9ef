#pragma once
// The hash of a voxel key, for open-addressing tables indexed by the TOP bits of the hash (h >> (64 - log2
// of the table size)): the classic spatial hash primes (Teschner et al. 2003), then a Fibonacci multiply so
// that the top bits depend on every input bit.
#include <cstdint>

#include "common/geometry/VoxelKey.hpp"

namespace thermolio::geometry {

// Knuth's multiplicative (Fibonacci) hashing: 2^64 / golden ratio. The top bits of the product mix all the
// bits of `value`, so consecutive values spread over a table indexed by the top bits.
inline constexpr uint64_t fibonacci_mix(uint64_t value) { return value * 0x9E3779B97F4A7C15ULL; }

inline constexpr uint64_t voxel_hash(const VoxelKey& key) {
  const uint64_t h = (static_cast<uint64_t>(static_cast<uint32_t>(key.x)) * 73856093ULL) ^
                     (static_cast<uint64_t>(static_cast<uint32_t>(key.y)) * 19349669ULL) ^
                     (static_cast<uint64_t>(static_cast<uint32_t>(key.z)) * 83492791ULL);
  return fibonacci_mix(h);
}

}  // namespace thermolio::geometry
