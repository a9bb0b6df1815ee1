// DomeAccumulator: the bilinear splat of sky samples into the dome grid (paper section 3.1).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_aggregation.hpp"

namespace skydome {
namespace {

void CheckSample(const SkySample& s) {
  if (!s.dir_enu.allFinite() || s.dir_enu.squaredNorm() == 0) {
    throw InputError("DomeAccumulator::Add: the sample direction must be finite and non-zero");
  }
  if (!s.rgb.allFinite() || (s.rgb.array() < 0).any()) {
    throw InputError("DomeAccumulator::Add: the sample radiance must be finite and >= 0");
  }
  if (!std::isfinite(s.weight) || !(s.weight > 0)) {
    throw InputError("DomeAccumulator::Add: the sample weight must be finite and > 0, got " +
                     std::to_string(s.weight));
  }
}

}  // namespace

// The upper rows 0 .. (H - 1) / 2 only: Add never splats below them (a sample is held at the
// last sky row, whose lower neighbours then get a zero share), so the sums of the lower rows are
// zero and are not stored (half the memory to clear per image and per total).
DomeAccumulator::DomeAccumulator(const DomeGrid& grid) : grid_(grid) {
  grid_.Validate();
  const std::size_t stored = std::size_t((grid_.height_px - 1) / 2 + 1) * grid_.width_px;
  weight_.assign(stored, 0.0);
  weighted_rgb_.assign(3 * stored, 0.0);
}

void DomeAccumulator::Add(const SkySample& sample) {
  CheckSample(sample);
  if (sample.dir_enu.z() < 0) return;
  const int w = grid_.width_px;
  Eigen::Vector2d p = grid_.PixelFromDirectionEnu(sample.dir_enu);
  // As Dome::LookupEnu: a sample between the lowest sky row and the first ground row (even H)
  // goes wholly to the sky row, so that no weight of an upper-hemisphere sample is lost.
  const double last_sky_row = std::floor((grid_.height_px - 1) / 2.0);
  p.y() = std::min(p.y(), last_sky_row);
  const int x0 = std::min(int(std::floor(p.x())), w - 1);
  const int y0 = std::min(int(std::floor(p.y())), grid_.height_px - 1);
  const double fx = p.x() - x0;
  const double fy = p.y() - y0;
  // Column W-1 is column 0's meridian: its east neighbour is column 1 (the weight is 0 there
  // anyway, since x <= W-1).
  const int x1 = x0 + 1 < w ? x0 + 1 : 1;
  const int y1 = std::min(y0 + 1, grid_.height_px - 1);
  const double wt = sample.weight;
  const Eigen::Vector3d rgb = sample.rgb.cast<double>();
  const auto splat = [&](int x, int y, double share) {
    if (share == 0) return;
    const std::size_t i = std::size_t(y) * w + x;
    const double ws = wt * share;
    weight_[i] += ws;
    for (int c = 0; c < 3; ++c) weighted_rgb_[3 * i + c] += ws * rgb[c];
  };
  splat(x0, y0, (1 - fx) * (1 - fy));
  splat(x1, y0, fx * (1 - fy));
  splat(x0, y1, (1 - fx) * fy);
  splat(x1, y1, fx * fy);
  ++sample_count_;
}

void DomeAccumulator::Add(std::span<const SkySample> samples) {
  for (const SkySample& s : samples) Add(s);
}

void DomeAccumulator::Merge(const DomeAccumulator& other) {
  if (other.grid_.width_px != grid_.width_px || other.grid_.height_px != grid_.height_px) {
    throw InputError("DomeAccumulator::Merge: grid " + std::to_string(other.grid_.width_px) +
                     " x " + std::to_string(other.grid_.height_px) + " differs from " +
                     std::to_string(grid_.width_px) + " x " + std::to_string(grid_.height_px));
  }
  for (std::size_t i = 0; i < weight_.size(); ++i) weight_[i] += other.weight_[i];
  for (std::size_t i = 0; i < weighted_rgb_.size(); ++i) weighted_rgb_[i] += other.weighted_rgb_[i];
  sample_count_ += other.sample_count_;
}

void DomeAccumulator::MergeWhereUnseen(const DomeAccumulator& other) {
  if (other.grid_.width_px != grid_.width_px || other.grid_.height_px != grid_.height_px) {
    throw InputError("DomeAccumulator::MergeWhereUnseen: grid " + std::to_string(other.grid_.width_px) + " x " +
                     std::to_string(other.grid_.height_px) + " differs from " + std::to_string(grid_.width_px) +
                     " x " + std::to_string(grid_.height_px));
  }
  const std::size_t w = static_cast<std::size_t>(grid_.width_px);
  // Decided before any sum moves: the meridian's two columns read each other's weight.
  std::vector<std::uint8_t> seen(weight_.size(), 0);
  for (std::size_t i = 0; i < weight_.size(); ++i) {
    const std::size_t x = i % w, row = i - x;
    const bool edge = x == 0 || x + 1 == w;
    seen[i] = (edge ? weight_[row] + weight_[row + w - 1] : weight_[i]) > 0.0;
  }
  for (std::size_t i = 0; i < weight_.size(); ++i) {
    if (seen[i]) continue;
    weight_[i] += other.weight_[i];
    for (int c = 0; c < 3; ++c) weighted_rgb_[3 * i + c] += other.weighted_rgb_[3 * i + c];
  }
  sample_count_ += other.sample_count_;
}

// Columns 0 and W-1 hold the two halves of the south meridian's splats: both report their sum.
double DomeAccumulator::WeightAt(int x, int y) const {
  if (x < 0 || x >= grid_.width_px || y < 0 || y >= grid_.height_px) {
    throw InputError("DomeAccumulator::WeightAt: pixel (" + std::to_string(x) + ", " +
                     std::to_string(y) + ") is outside the grid");
  }
  const std::size_t row = std::size_t(y) * grid_.width_px;
  if (row >= weight_.size()) return 0.0;  // below the stored rows: nothing splatted there
  if (x == 0 || x == grid_.width_px - 1) return weight_[row] + weight_[row + grid_.width_px - 1];
  return weight_[row + x];
}

Eigen::Vector3d DomeAccumulator::WeightedSumAt(int x, int y) const {
  WeightAt(x, y);  // the range check
  const std::size_t row = std::size_t(y) * grid_.width_px;
  if (row >= weight_.size()) return Eigen::Vector3d::Zero();
  const auto at = [&](std::size_t i) {
    return Eigen::Vector3d(weighted_rgb_[3 * i], weighted_rgb_[3 * i + 1], weighted_rgb_[3 * i + 2]);
  };
  if (x == 0 || x == grid_.width_px - 1) return at(row) + at(row + grid_.width_px - 1);
  return at(row + x);
}

Dome DomeAccumulator::Mean() const {
  Dome dome(grid_);
  const int w = grid_.width_px;
  const int rows = static_cast<int>(weight_.size() / std::size_t(w));
  for (int y = 0; y < rows; ++y) {
    const std::size_t row = std::size_t(y) * w;
    for (int x = 0; x < w; ++x) {
      const std::size_t i = row + x;
      double weight = weight_[i];
      Eigen::Vector3d sum(weighted_rgb_[3 * i], weighted_rgb_[3 * i + 1], weighted_rgb_[3 * i + 2]);
      if (x == 0 || x == w - 1) {
        // The same sums in the same order on both edges, so that they hold the same bits.
        const std::size_t e = row + w - 1;
        weight = weight_[row] + weight_[e];
        for (int c = 0; c < 3; ++c) sum[c] = weighted_rgb_[3 * row + c] + weighted_rgb_[3 * e + c];
      }
      if (weight > 0) dome.Set(x, y, (sum / weight).cast<float>());
    }
  }
  return dome;
}

std::vector<float> DomeAccumulator::Coverage() const {
  std::vector<float> coverage(std::size_t(grid_.PixelCount()), 0.0f);
  const int rows = static_cast<int>(weight_.size() / std::size_t(grid_.width_px));
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < grid_.width_px; ++x) {
      coverage[std::size_t(y) * grid_.width_px + x] = static_cast<float>(WeightAt(x, y));
    }
  }
  return coverage;
}

}  // namespace skydome
