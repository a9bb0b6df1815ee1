#pragma once
// The fallback when no blue sky is seen (overcast): the shape is fixed (uniform, or the CIE overcast
// sky) and only its scale is fitted, per channel, in closed form:
//   minimise sum_i w_i (s m_i - y_i)^2  =>  s = sum w m y / sum w m^2,
// m_i the shape's relative radiance at sample i (1 at the zenith), y_i the observed value.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "skydome/sky/sky_sample.hpp"

namespace skydome {

struct ScaleFitOptions {
  /// Leave out the samples flagged unreliable. Default true.
  bool reliable_only = true;
};

struct ScaleFitResult {
  /// The fitted scale per channel: the zenith radiance of the fitted sky.
  Eigen::Vector3d scale = Eigen::Vector3d::Zero();
  /// Its standard error sqrt(sigma^2 / sum w m^2), sigma^2 = sum w r^2 / (n - 1), the weights
  /// normalised to mean 1 (zero for a single sample).
  Eigen::Vector3d standard_error = Eigen::Vector3d::Zero();
  /// Weighted RMS of (s m - y) / s per channel.
  Eigen::Vector3d rms_relative = Eigen::Vector3d::Zero();
  int sample_count = 0;
};

/// Relative radiance of a fixed sky shape for an ENU direction (1 at the zenith).
using RelativeSkyShape = std::function<double(const Eigen::Vector3d& dir_enu)>;

/// Closed-form weighted least squares scale of `shape`. Samples below the horizon are left out.
/// Throws InputError if no sample is left, or on a non-finite value or a weight <= 0.
ScaleFitResult FitSkyScale(const std::vector<SkySample>& samples, const RelativeSkyShape& shape,
                           const ScaleFitOptions& options = {});

/// The uniform sky: the scale is the weighted mean.
ScaleFitResult FitUniformSkyScale(const std::vector<SkySample>& samples,
                                  const ScaleFitOptions& options = {});

/// The traditional CIE overcast sky (Moon and Spencer 1942): L / Lz = (1 + 2 cos theta) / 3.
double CieOvercastRelative(const Eigen::Vector3d& dir_enu);
ScaleFitResult FitCieOvercastSkyScale(const std::vector<SkySample>& samples,
                                      const ScaleFitOptions& options = {});

}  // namespace skydome
