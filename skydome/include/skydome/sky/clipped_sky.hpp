#pragma once
// Clipped open sky as censored observations (issue 5): where the geometry sees open sky but the
// pixel clipped, the sky is at least as bright as what was stored. When most of the open sky
// clipped (an overcast deck brighter than the exposure allows), the model that the unclipped rest
// gives can lie far below every clipped direction; it is then raised to meet those lower bounds,
// and the run says that its dome is a lower bound.
#include <Eigen/Core>
#include <span>

#include "skydome/sky/sky_radiance_function.hpp"
#include "skydome/sky/sky_sample.hpp"

namespace skydome {

struct ClippedSkyOptions {
  /// Act only when at least this share of the open-sky pixels clipped. With less, the unclipped
  /// sky pins the model better than the bounds do: the overcast sample segment, half of its open
  /// sky clipped on the sun's side, gets a dome 33 % dark unraised and 57 % bright raised (a
  /// uniform factor cannot mend a model whose shape is wrong); overcast seed 21, 97 % clipped, goes
  /// from 92 % dark to 25 % dark (docs/geometry_masks.md, "Clipped open sky").
  double min_clipped_share = 0.9;
  /// The model is raised until it meets the lower bound at this share of the clipped samples
  /// (not all: a few clipped pixels may be geometry mistakes, a sunlit edge taken for sky).
  double met_share = 0.9;
  /// Fewer clipped samples than this: nothing is concluded.
  int min_samples = 20;

  /// Throws InputError naming the field when a value is out of range.
  void Check() const;
};

struct ClippedSkyCheck {
  long long open_sky_pixels = 0;     ///< pixels the geometry sees as open sky, above the horizon
  long long clipped_pixels = 0;      ///< of those, overexposed
  double clipped_share = 0;          ///< clipped / open sky (0 when no open sky)
  int samples = 0;                   ///< clipped samples compared with the model
  /// Per channel R, G, B: the share of the samples where the model lies below the stored value.
  Eigen::Vector3d below_share = Eigen::Vector3d::Zero();
  /// Per channel: the factor (>= 1) that makes the model meet the bound at `met_share` of them.
  Eigen::Vector3d lift = Eigen::Vector3d::Ones();
  bool lifted = false;  ///< some channel raised: the dome is a lower bound
};

/// Compares `model` with the clipped samples (`rgb` = the stored, clipped radiance: a lower bound
/// per channel) and says how far it must be raised. Samples with a non-finite value or direction
/// are an InputError; a model that gives zero or less where a bound is positive needs an infinite
/// lift and is a ProcessingError.
ClippedSkyCheck CheckAgainstClippedSky(const SkyModelRgb& model, std::span<const SkySample> clipped,
                                       long long open_sky_pixels, long long clipped_pixels,
                                       const ClippedSkyOptions& options = {});

/// `model` times `scale` per channel.
SkyModelRgb ScaledSkyModel(SkyModelRgb model, const Eigen::Vector3d& scale);

}  // namespace skydome
