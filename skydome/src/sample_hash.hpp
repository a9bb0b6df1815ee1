#pragma once
// A seeded hash of a sky sample's content (direction bits and source id), internal to skydome/src:
// what the dome subsampling ranks by and the model selection holds back by, so that neither depends
// on the order of the input.
#include <bit>
#include <cstdint>

#include "skydome/sky/sky_sample.hpp"

namespace skydome::detail {

/// SplitMix64's finaliser (Steele, Lea and Flood 2014): a bijective 64-bit mix.
inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

inline std::uint64_t SampleContentHash(const SkySample& s, std::uint64_t seed) {
  std::uint64_t h = SplitMix64(seed);
  for (int i = 0; i < 3; ++i) h = SplitMix64(h ^ std::bit_cast<std::uint64_t>(s.dir_enu[i]));
  return SplitMix64(h ^ s.source_id);
}

}  // namespace skydome::detail
