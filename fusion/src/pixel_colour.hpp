#pragma once
// Internal to fusion/: the colour measures the fusion's rules read from one pixel of the
// processed radiance, white-balanced so that grey is grey whatever the camera.
#include <algorithm>
#include <array>
#include <cstddef>

#include "skydome/core/linear_image.hpp"

namespace skydome::fusion_internal {

/// The pixel's white-balanced radiance, negatives (noise) read as 0.
inline std::array<double, 3> Balanced(const LinearImage& image, std::size_t i, const std::array<double, 3>& wb) {
  const float* p = &image.rgb[3 * i];
  return {std::max(0.0, double{p[0]}) * wb[0], std::max(0.0, double{p[1]}) * wb[1],
          std::max(0.0, double{p[2]}) * wb[2]};
}

inline double Brightest(const std::array<double, 3>& c) { return std::max({c[0], c[1], c[2]}); }

/// Blue share B / (R + G + B); 1/3 for black.
inline double BlueShare(const std::array<double, 3>& c) {
  const double sum = c[0] + c[1] + c[2];
  return sum > 0 ? c[2] / sum : 1.0 / 3.0;
}

/// (R - B) / max: how warm the pixel is, 0 for a grey one, whatever its noise.
inline double Warmth(const std::array<double, 3>& c) {
  const double hi = Brightest(c);
  return hi > 0 ? (c[0] - c[2]) / hi : 0.0;
}

}  // namespace skydome::fusion_internal
