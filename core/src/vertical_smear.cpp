// Vertical smear: measured from the sky's steps across columns, taken out per column.
#include "skydome/core/vertical_smear.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

float FlatAt(const FlatField* flat, std::size_t pixel, int c) { return flat ? flat->rgb[pixel * 3 + c] : 1.0f; }

// The pixel's charge up to the image's constant: radiance times flat-field.
double Charge(const LinearImage& radiance, const FlatField* flat, std::size_t pixel, int c) {
  return double(radiance.rgb[pixel * 3 + c]) * FlatAt(flat, pixel, c);
}

void CheckSizes(const LinearImage& radiance, const FlatField* flat) {
  if (flat && (flat->width_px != radiance.width_px || flat->height_px != radiance.height_px)) {
    throw InputError("vertical smear: the flat-field is " + std::to_string(flat->width_px) + " x " +
                     std::to_string(flat->height_px) + ", the image " + std::to_string(radiance.width_px) + " x " +
                     std::to_string(radiance.height_px));
  }
}

// Per channel and column, the observed charge: radiance times flat-field, over every row.
std::array<std::vector<double>, 3> ColumnCharge(const LinearImage& radiance, const FlatField* flat) {
  std::array<std::vector<double>, 3> sums;
  for (auto& s : sums) s.assign(radiance.width_px, 0.0);
  for (int y = 0; y < radiance.height_px; ++y) {
    for (int x = 0; x < radiance.width_px; ++x) {
      const std::size_t p = radiance.PixelIndex(x, y);
      for (int c = 0; c < 3; ++c) sums[c][x] += Charge(radiance, flat, p, c);
    }
  }
  return sums;
}

// Columns with a clipped pixel are left out of the estimate (their sum is a lower bound); those with
// many (the sun, its glare, its own smear) with their neighbours within the margin, whose glare is
// not the smooth sky the estimate assumes.
std::vector<bool> ExcludedColumns(const LinearImage& radiance, const VerticalSmearOptions& o) {
  const int w = radiance.width_px;
  std::vector<int> clipped(w, 0);
  std::vector<bool> excluded(w, false);
  for (int y = 0; y < radiance.height_px; ++y) {
    for (int x = 0; x < w; ++x) clipped[x] += radiance.saturated[radiance.PixelIndex(x, y)] != 0;
  }
  for (int x = 0; x < w; ++x) {
    if (clipped[x] == 0) continue;
    const int margin = clipped[x] >= o.wide_clip_px ? o.clipped_column_margin_px : 0;
    for (int k = std::max(0, x - margin); k <= std::min(w - 1, x + margin); ++k) excluded[k] = true;
  }
  return excluded;
}

// One column pair in one channel: the mean step over its rows inner sky in both columns, the sums'
// step over its rows not sky in both (both in units of the channel's mean sky charge), the count of
// the former rows and of the rows sky in both.
struct Step {
  double sky_step = 0, sum_step = 0, rows = 0, sky_rows = 0;
  int column = 0, channel = 0;
};

// Each step less the mean of its channel's steps within half_width columns on either side (at
// least 4 of them): what varies smoothly across columns, the sky's gradient, vignetting, the sun's
// glare, moves the sky and the column sums alike and would pass for smear; a building's corner
// below the sky steps the column sum in one column, and only the smear follows it there.
std::vector<Step> HighPassed(const std::vector<Step>& steps, int half_width) {
  std::vector<Step> out;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    double sky = 0, sum = 0;
    int n = 0;
    const auto take = [&](std::size_t j) {
      if (steps[j].channel != steps[i].channel) return;
      sky += steps[j].sky_step;
      sum += steps[j].sum_step;
      ++n;
    };
    // The steps are in column order: the neighbours are the run around i.
    for (std::size_t j = i; j-- > 0 && steps[i].column - steps[j].column <= half_width;) take(j);
    for (std::size_t j = i + 1; j < steps.size() && steps[j].column - steps[i].column <= half_width; ++j) take(j);
    if (n < 4) continue;
    Step s = steps[i];
    s.sky_step -= sky / n;
    s.sum_step -= sum / n;
    out.push_back(s);
  }
  return out;
}

int DistinctColumns(const std::vector<Step>& steps) {
  int n = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) n += i == 0 || steps[i].column != steps[i - 1].column;
  return n;
}

struct Fit {
  double slope = 0, standard_error = 0;
};

Fit FitThroughZero(const std::vector<Step>& steps) {
  double sxy = 0, sxx = 0;
  for (const Step& s : steps) {
    sxy += s.rows * s.sky_step * s.sum_step;
    sxx += s.rows * s.sum_step * s.sum_step;
  }
  Fit f;
  if (!(sxx > 0) || steps.size() < 3) return f;
  f.slope = sxy / sxx;
  double rr = 0;
  for (const Step& s : steps) rr += s.rows * std::pow(s.sky_step - f.slope * s.sum_step, 2);
  f.standard_error = std::sqrt(rr / double(steps.size() - 1) / sxx);
  return f;
}

// The steps whose residual, scaled by sqrt(rows) (the mean of more rows is less noisy), lies within
// 4 robust standard deviations (1.4826 times the median absolute residual).
std::vector<Step> WithoutOutliers(const std::vector<Step>& steps, double slope) {
  std::vector<double> z;
  for (const Step& s : steps) z.push_back(std::abs(s.sky_step - slope * s.sum_step) * std::sqrt(s.rows));
  std::vector<double> sorted = z;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = 4.0 * 1.4826 * sorted[sorted.size() / 2];
  std::vector<Step> kept;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (z[i] <= limit) kept.push_back(steps[i]);
  }
  return kept;
}

std::array<double, 3> MeanSkyCharge(const LinearImage& radiance, const FlatField* flat,
                                    std::span<const std::uint8_t> sky) {
  std::array<double, 3> mean{0, 0, 0};
  double n = 0;
  for (std::size_t p = 0; p < radiance.PixelCount(); ++p) {
    if (!sky[p]) continue;
    for (int c = 0; c < 3; ++c) mean[c] += Charge(radiance, flat, p, c);
    n += 1;
  }
  for (double& m : mean) m = n > 0 ? m / n : 0;
  return mean;
}

// The sky pixels at least `margin_px` from anything else: a pixel at the sky's edge mixes in the
// building beside it, and a column with more building has both a lower sum and more such pixels,
// which would pass for smear.
std::vector<std::uint8_t> InnerSky(std::span<const std::uint8_t> sky, int width, int height, int margin_px) {
  cv::Mat mask(height, width, CV_8U);
  for (std::size_t p = 0; p < sky.size(); ++p) mask.data[p] = sky[p] ? 255 : 0;
  cv::Mat inner;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {2 * margin_px + 1, 2 * margin_px + 1});
  cv::erode(mask, inner, kernel, {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
  std::vector<std::uint8_t> out(sky.size());
  for (std::size_t p = 0; p < sky.size(); ++p) out[p] = inner.data[p] != 0;
  return out;
}

}  // namespace

VerticalSmearEstimate EstimateVerticalSmear(const LinearImage& radiance, const FlatField* flat,
                                            std::span<const std::uint8_t> sky,
                                            const VerticalSmearOptions& options) {
  CheckSizes(radiance, flat);
  if (sky.size() != radiance.PixelCount()) {
    throw InputError("vertical smear: the sky mask has " + std::to_string(sky.size()) + " pixels, the image " +
                     std::to_string(radiance.PixelCount()));
  }
  VerticalSmearEstimate out;
  const std::vector<std::uint8_t> inner = InnerSky(sky, radiance.width_px, radiance.height_px, options.sky_margin_px);
  const std::array<double, 3> scale = MeanSkyCharge(radiance, flat, inner);
  if (!(std::min({scale[0], scale[1], scale[2]}) > 0)) return out;
  const std::vector<bool> excluded = ExcludedColumns(radiance, options);
  std::vector<Step> steps;
  for (int x = 1; x < radiance.width_px; ++x) {
    if (excluded[x] || excluded[x - 1]) continue;
    // The sky step over the rows inner sky in both columns; the sums' step over the rows that are
    // not sky in both. The rows sky in both carry the sky's own structure across columns (and
    // their noise), which the sky step shares; the rest, a building's corner, steps the sum alone.
    std::array<double, 3> step{0, 0, 0}, solid_step{0, 0, 0};
    int rows = 0, sky_rows = 0;
    for (int y = 0; y < radiance.height_px; ++y) {
      const std::size_t p = radiance.PixelIndex(x, y), q = radiance.PixelIndex(x - 1, y);
      const bool both_sky = sky[p] && sky[q];
      if (!both_sky) {
        for (int c = 0; c < 3; ++c) solid_step[c] += Charge(radiance, flat, p, c) - Charge(radiance, flat, q, c);
      }
      sky_rows += both_sky;
      if (!inner[p] || !inner[q]) continue;  // inner implies sky
      for (int c = 0; c < 3; ++c) step[c] += Charge(radiance, flat, p, c) - Charge(radiance, flat, q, c);
      ++rows;
    }
    if (rows < options.min_common_rows) continue;
    for (int c = 0; c < 3; ++c) {
      steps.push_back({step[c] / rows / scale[c], solid_step[c] / scale[c], double(rows), double(sky_rows), x, c});
    }
  }
  steps = HighPassed(steps, options.trend_half_width_px);
  if (steps.size() < 3) return out;
  const Fit first = FitThroughZero(steps);
  const std::vector<Step> kept = WithoutOutliers(steps, first.slope);
  const Fit fit = FitThroughZero(kept);
  // The sky step is s' times the whole sums' step: the solid rows' plus n_sky times the sky step
  // (the smear's step on each sky row), so the slope k on the solid rows' step is s' / (1 - s'
  // n_sky): s' = k / (1 + k n_sky), n_sky the pairs' mean count of rows sky in both.
  double rows = 0, weight = 0;
  for (const Step& st : kept) {
    rows += st.rows * st.sky_rows;
    weight += st.rows;
  }
  const double n = weight > 0 ? rows / weight : 0;
  const double shrink = 1.0 / std::max(1e-12, 1.0 + fit.slope * n);
  out.per_column_sum = fit.slope * shrink;
  out.standard_error = fit.standard_error * shrink * shrink;  // d s' / d k = 1 / (1 + k n)^2
  out.column_pairs = DistinctColumns(kept);
  out.significant = std::isfinite(out.per_column_sum) && out.per_column_sum > 0 &&
                    out.per_column_sum >= options.min_significance * out.standard_error;
  return out;
}

long long RemoveVerticalSmear(LinearImage& radiance, const FlatField* flat, double per_column_sum) {
  CheckSizes(radiance, flat);
  if (!std::isfinite(per_column_sum) || per_column_sum < 0) {
    throw InputError("vertical smear: the coefficient must be finite and >= 0");
  }
  const auto sums = ColumnCharge(radiance, flat);
  long long clamped = 0;
  for (int y = 0; y < radiance.height_px; ++y) {
    for (int x = 0; x < radiance.width_px; ++x) {
      const std::size_t p = radiance.PixelIndex(x, y);
      for (int c = 0; c < 3; ++c) {
        float& v = radiance.rgb[p * 3 + c];
        const double corrected = double(v) - per_column_sum * sums[c][x] / FlatAt(flat, p, c);
        if (corrected < 0) ++clamped;
        v = static_cast<float>(std::max(0.0, corrected));
      }
    }
  }
  return clamped;
}

}  // namespace skydome
