#pragma once
// One observation of the sky: what the fit and the veil correction consume. skydome/ knows nothing
// of cameras: the fusion stage turns pixels (or lidar-free sky directions) into these samples.
#include <Eigen/Core>
#include <cstdint>

namespace skydome {

struct SkySample {
  /// View direction in the ENU world frame (east, north, up); need not be unit, must be non-zero.
  Eigen::Vector3d dir_enu = Eigen::Vector3d::UnitZ();
  /// Linear radiance, R G B.
  Eigen::Vector3f rgb = Eigen::Vector3f::Zero();
  /// Relative weight (> 0), e.g. the pixel's solid angle or a confidence; only ratios matter.
  float weight = 1.0f;
  /// Which image (or other source) the sample came from: the unit of the veil correction.
  std::uint32_t source_id = 0;
  /// False for samples from images with the sun in their front hemisphere (bloom, veil): the fit
  /// leaves them out by default.
  bool reliable = true;
};

}  // namespace skydome
