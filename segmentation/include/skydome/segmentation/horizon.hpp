#pragma once
// The horizon cut: no pixel whose ray points below the horizon is sky. Segmentation knows no
// camera: the caller gives each pixel's ray in the world frame (ENU, z up: CONTRACT.md) or its
// elevation directly.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace skydome {

/// Elevation in degrees above the horizontal plane of each world-frame ray (ENU: z up), any
/// length; a zero, non-finite ray or one whose `valid` flag is 0 (empty `valid`: all valid) gives
/// NaN, "no ray". Throws InputError if `valid` is neither empty nor of the rays' size.
std::vector<float> ElevationsDeg(std::span<const Eigen::Vector3f> rays_world,
                                 std::span<const std::uint8_t> valid = {});

/// 1 where the elevation is below `horizon_deg` or NaN, else 0.
std::vector<std::uint8_t> BelowHorizon(std::span<const float> elevation_deg, double horizon_deg);

}  // namespace skydome
