#pragma once
// A truth-free measure of the seams of an aggregated dome (paper section 3.3: the veil correction
// lowers the discontinuities between areas that come from different images): how much the images
// disagree where two or more of them observe the same dome pixel. docs/dome_aggregation.md,
// "Seams", defines it.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "skydome/sky/dome_aggregation.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace skydome {

struct SeamOptions {
  /// Pixels whose centre lies within `sun_exclusion_deg` of this direction are left out (the
  /// circumsolar sky changes by orders of magnitude there). Zero: no cap.
  Eigen::Vector3d sun_dir_enu = Eigen::Vector3d::Zero();
  double sun_exclusion_deg = 3.0;
  /// Throws InputError on a non-finite direction or a radius outside [0, 180].
  void Check() const;
};

struct SeamMeasure {
  /// sqrt( sum_p sum_i W_ip |M_ip - M_p|^2 / |M_p|^2  /  sum_p W_p ) over the compared pixels p
  /// (two or more images, |M_p| > 0): M_ip image i's weighted mean in pixel p, W_ip its summed
  /// weight, M_p and W_p those of all images together, |.| the norm over R, G, B. 0 when every
  /// image agrees; for two images of weights w1, w2 and values L1, L2 it is
  /// sqrt(w1 w2) / (w1 + w2) |L1 - L2| / |M|. Meaningless (0) when `pixels` is 0.
  double rms_relative = 0.0;
  /// Upper-hemisphere pixels compared (columns 0 .. W-2: the south meridian once).
  std::size_t pixels = 0;
  /// Their solid angle (sr), by DomeGrid::PixelSolidAngleSr (the meridian's two halves as one).
  double solid_angle_sr = 0.0;
  /// Images added.
  int images = 0;
};

/// Per pixel over the images added: the summed weight, the summed weight x radiance, and the sum
/// over images of |S_i|^2 / W_i (S_i image i's weighted sum), which gives sum_i W_i |M_i - M|^2
/// without keeping the images apart. Images added in the same order give the same bits.
class DomeSeamAccumulator {
 public:
  /// Throws InputError on a bad grid.
  explicit DomeSeamAccumulator(const DomeGrid& grid);
  /// One image's accumulation. Throws InputError if its grid differs.
  void AddImage(const DomeAccumulator& image);
  SeamMeasure Measure(const SeamOptions& options = {}) const;
  const DomeGrid& grid() const { return grid_; }

 private:
  DomeGrid grid_;
  std::vector<double> weight_;        // W_p, W per row 0 .. (H - 1) / 2 (columns 0 .. W-2 used)
  std::vector<double> weighted_rgb_;  // S_p, 3 per pixel
  std::vector<double> square_;        // sum_i |S_ip|^2 / W_ip
  std::vector<int> images_;           // images with W_ip > 0
  int image_count_ = 0;
};

}  // namespace skydome
