#pragma once
// Checks shared by the sky-sample consumers (internal to skydome/src).
#include <cmath>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/sky/sky_sample.hpp"

namespace skydome::detail {

inline void CheckSkySample(const SkySample& s, std::size_t index, const char* where) {
  if (!s.dir_enu.allFinite() || s.dir_enu.squaredNorm() == 0 || !s.rgb.allFinite() ||
      !std::isfinite(s.weight) || !(s.weight > 0)) {
    throw InputError(std::string(where) + ": sample " + std::to_string(index) +
                     " has a zero or non-finite direction, a non-finite value or a weight <= 0");
  }
}

/// Above the horizon or on it: the samples a sky model is fitted to.
inline bool IsUpperHemisphere(const SkySample& s) { return s.dir_enu.z() >= 0; }

}  // namespace skydome::detail
