// DomeSeamAccumulator: the images' disagreement where they overlap (docs/dome_aggregation.md).
#include "skydome/sky/dome_seams.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {

void SeamOptions::Check() const {
  if (!sun_dir_enu.allFinite()) throw InputError("SeamOptions: sun_dir_enu must be finite");
  if (!std::isfinite(sun_exclusion_deg) || sun_exclusion_deg < 0 || sun_exclusion_deg > 180) {
    throw InputError("SeamOptions: sun_exclusion_deg = " + std::to_string(sun_exclusion_deg) +
                     " must be in [0, 180]");
  }
}

DomeSeamAccumulator::DomeSeamAccumulator(const DomeGrid& grid) : grid_(grid) {
  grid_.Validate();
  // The rows with an upper-hemisphere share, 0 .. (H - 1) / 2: the only ones AddImage and
  // Measure look at.
  const std::size_t n = std::size_t((grid_.height_px - 1) / 2 + 1) * grid_.width_px;
  weight_.assign(n, 0.0);
  weighted_rgb_.assign(3 * n, 0.0);
  square_.assign(n, 0.0);
  images_.assign(n, 0);
}

void DomeSeamAccumulator::AddImage(const DomeAccumulator& image) {
  if (image.grid().width_px != grid_.width_px || image.grid().height_px != grid_.height_px) {
    throw InputError("DomeSeamAccumulator::AddImage: grid " + std::to_string(image.grid().width_px) +
                     " x " + std::to_string(image.grid().height_px) + " differs from " +
                     std::to_string(grid_.width_px) + " x " + std::to_string(grid_.height_px));
  }
  // Columns 0 .. W-2: WeightAt already reports the south meridian's two halves together.
  for (int y = 0; y < grid_.height_px; ++y) {
    if (grid_.UpperHemisphereShare(y) == 0) continue;
    for (int x = 0; x + 1 < grid_.width_px; ++x) {
      const double w = image.WeightAt(x, y);
      if (!(w > 0)) continue;
      const Eigen::Vector3d s = image.WeightedSumAt(x, y);
      const std::size_t i = std::size_t(y) * grid_.width_px + x;
      weight_[i] += w;
      for (int c = 0; c < 3; ++c) weighted_rgb_[3 * i + c] += s[c];
      square_[i] += s.squaredNorm() / w;
      ++images_[i];
    }
  }
  ++image_count_;
}

SeamMeasure DomeSeamAccumulator::Measure(const SeamOptions& options) const {
  options.Check();
  const bool cap = options.sun_dir_enu.squaredNorm() > 0;
  const Eigen::Vector3d sun = cap ? options.sun_dir_enu.normalized() : Eigen::Vector3d::Zero();
  const double cos_cap = std::cos(options.sun_exclusion_deg * std::numbers::pi / 180.0);
  SeamMeasure m;
  m.images = image_count_;
  double numerator = 0.0;
  double denominator = 0.0;
  for (int y = 0; y < grid_.height_px; ++y) {
    const double share = grid_.UpperHemisphereShare(y);
    if (share == 0) continue;
    for (int x = 0; x + 1 < grid_.width_px; ++x) {
      const std::size_t i = std::size_t(y) * grid_.width_px + x;
      if (images_[i] < 2) continue;
      const Eigen::Vector3d s(weighted_rgb_[3 * i], weighted_rgb_[3 * i + 1], weighted_rgb_[3 * i + 2]);
      const double s2 = s.squaredNorm();
      if (!(s2 > 0)) continue;
      if (cap && grid_.DirectionEnu(x, y).dot(sun) > cos_cap) continue;
      const double w = weight_[i];
      // sum_i W_i |M_i - M|^2 = sum_i |S_i|^2 / W_i - |S|^2 / W; relative to |M|^2 = |S|^2 / W^2.
      const double spread = std::max(0.0, square_[i] - s2 / w);
      numerator += spread * w * w / s2;
      denominator += w;
      ++m.pixels;
      // Column 0 stands for the meridian: both of its halves.
      const double sr = grid_.PixelSolidAngleSr(x, y) * (x == 0 ? 2.0 : 1.0);
      m.solid_angle_sr += sr * share;
    }
  }
  if (m.pixels > 0) m.rms_relative = std::sqrt(numerator / denominator);
  return m;
}

}  // namespace skydome
