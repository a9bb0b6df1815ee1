#pragma once
// A fitted Perez sky (PerezFitResult) evaluated in many directions: what does not depend on the
// direction (the sun's zenith angle, each channel's normalisation f(0, theta_sun), cos gamma
// shared by the channels) computed once. PerezFitResult::RadianceEnu is this, made per call:
// the same values to the bit (the same operations in the same order).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "skydome/sky/perez.hpp"

namespace skydome {

struct PerezFitResult;

class PerezSkyRadiance {
 public:
  explicit PerezSkyRadiance(const PerezFitResult& fit);
  /// As PerezFitResult::RadianceEnu: InputError on a non-finite or zero direction, zero below
  /// the horizon.
  Eigen::Vector3d operator()(const Eigen::Vector3d& dir_enu) const;

 private:
  Eigen::Vector3d sun_;
  std::array<PerezCoefficients<double>, 3> k_;
  std::array<double, 3> lz_{}, normaliser_{};
};

/// The mean of bags' fits (as PerezBagRadiance, model_selection.hpp): summed in the fits' order,
/// divided by their count. InputError when there is no fit.
class PerezBagSkyRadiance {
 public:
  explicit PerezBagSkyRadiance(const std::vector<PerezFitResult>& fits);
  Eigen::Vector3d operator()(const Eigen::Vector3d& dir_enu) const;

 private:
  std::vector<PerezSkyRadiance> fits_;
};

}  // namespace skydome
