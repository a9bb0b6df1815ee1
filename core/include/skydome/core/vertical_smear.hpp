#pragma once
// Vertical smear of a frame-transfer CCD (the paper's figure 3, a worn-out sensor): while the
// charge moves down the column, light keeps falling, so every pixel gains s times its column's
// total charge. The paper leaves it uncorrected ("hard to model and correct"); it is additive per
// column, so it can be measured from the image itself and taken out. docs/images.md, "Vertical
// smear".
#include <cstdint>
#include <span>

#include "skydome/core/linear_image.hpp"
#include "skydome/core/radiometry.hpp"

namespace skydome {

/// The smear of one image, in its processed pixels: a pixel's smear is `per_column_sum` times
/// its column's observed charge sum (the image's radiance times its flat-field, summed over the
/// column's rows). With smear s per full-size pixel and H rows, the observed sum is (1 + s H) times
/// the true one, so per_column_sum = s / (1 + s H) takes it out exactly.
struct VerticalSmearEstimate {
  double per_column_sum = 0;
  double standard_error = 0;
  /// Adjacent column pairs whose sky rows carried the estimate.
  int column_pairs = 0;
  /// per_column_sum > 0 and at least VerticalSmearOptions::min_significance standard errors from 0.
  bool significant = false;
};

struct VerticalSmearOptions {
  /// A smear is significant where it stands this many standard errors above 0: a clean sensor's
  /// estimate is noise, and a noise-sized correction would move a clean image for nothing.
  double min_significance = 3.5;
  /// A column pair counts with at least this many rows that are sky in both columns.
  int min_common_rows = 8;
  /// Columns with a clipped pixel are left out of the estimate (a clipped column's sum is only a
  /// lower bound); those with at least wide_clip_px clipped pixels (the sun) with their neighbours
  /// within clipped_column_margin_px, whose glare is not the smooth sky the estimate assumes.
  int wide_clip_px = 8;
  int clipped_column_margin_px = 32;
  /// The steps are taken less their mean over this many columns on either side (a high pass).
  int trend_half_width_px = 6;
  /// Only sky pixels at least this far from anything else count (the sky's edge mixes in what
  /// borders it).
  int sky_margin_px = 3;
};

/// Estimates the smear from the sky pixels (`sky`: one byte per pixel, non-zero where the pixel
/// is sky whose radiance is used). The sky is smooth across one column, the column sums are not
/// (a building's corner below the sky): the differences of adjacent sky pixels, averaged over
/// the rows inner sky in both (sky_margin_px from anything else), against the differences of
/// their columns' sums over the rows not sky in both, both high-passed across columns, by least
/// squares through 0 over the pairs and channels, once again without the pairs beyond 4 robust
/// standard deviations; the slope is then converted for the sky rows' own share of the smear.
/// `flat` may be null (a flat-field of 1) or must have the image's size.
VerticalSmearEstimate EstimateVerticalSmear(const LinearImage& radiance, const FlatField* flat,
                                            std::span<const std::uint8_t> sky,
                                            const VerticalSmearOptions& options = {});

/// Subtracts per_column_sum times each column's observed charge sum (in radiance, divided by the
/// pixel's flat-field) from every pixel, at least 0. A column with a clipped pixel gets the
/// smear of its observed sum, a lower bound of its true one. Returns the pixels clamped at 0.
long long RemoveVerticalSmear(LinearImage& radiance, const FlatField* flat, double per_column_sum);

}  // namespace skydome
