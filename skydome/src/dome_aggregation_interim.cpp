// INTERIM, pipeline branch only: a minimal DomeAccumulator so that fusion/ builds and runs until
// the real implementation (branch `aggregate`) lands on main. Delete this file at that merge.
#include <algorithm>
#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_aggregation.hpp"

namespace skydome {

DomeAccumulator::DomeAccumulator(const DomeGrid& grid) : grid_(grid) {
  grid_.Validate();
  weight_.assign(grid_.PixelCount(), 0.0);
  weighted_rgb_.assign(3 * static_cast<std::size_t>(grid_.PixelCount()), 0.0);
}

void DomeAccumulator::Add(const SkySample& s) {
  if (!s.dir_enu.allFinite() || s.dir_enu.norm() == 0) throw InputError("DomeAccumulator: bad direction");
  if (!s.rgb.allFinite() || (s.rgb.array() < 0).any()) throw InputError("DomeAccumulator: bad radiance");
  if (!std::isfinite(s.weight) || !(s.weight > 0)) throw InputError("DomeAccumulator: bad weight");
  if (s.dir_enu.z() < 0) return;
  const Eigen::Vector2d p = grid_.PixelFromDirectionEnu(s.dir_enu);
  const int W = grid_.width_px, H = grid_.height_px;
  const int x0 = std::min(static_cast<int>(std::floor(p.x())), W - 2);
  const int y0 = std::min(static_cast<int>(std::floor(p.y())), H - 2);
  const double fx = p.x() - x0, fy = p.y() - y0;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const double w = s.weight * (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
      if (w <= 0) continue;
      const std::size_t i = static_cast<std::size_t>(y0 + dy) * W + (x0 + dx);
      weight_[i] += w;
      for (int c = 0; c < 3; ++c) weighted_rgb_[3 * i + c] += w * s.rgb[c];
    }
  }
  ++sample_count_;
}

void DomeAccumulator::Add(std::span<const SkySample> samples) {
  for (const SkySample& s : samples) Add(s);
}

void DomeAccumulator::Merge(const DomeAccumulator& other) {
  if (other.grid_.width_px != grid_.width_px || other.grid_.height_px != grid_.height_px) {
    throw InputError("DomeAccumulator::Merge: grids differ");
  }
  for (std::size_t i = 0; i < weight_.size(); ++i) weight_[i] += other.weight_[i];
  for (std::size_t i = 0; i < weighted_rgb_.size(); ++i) weighted_rgb_[i] += other.weighted_rgb_[i];
  sample_count_ += other.sample_count_;
}

double DomeAccumulator::WeightAt(int x, int y) const {
  return weight_[static_cast<std::size_t>(y) * grid_.width_px + x];
}

Dome DomeAccumulator::Mean() const {
  Dome d(grid_);
  for (std::size_t i = 0; i < weight_.size(); ++i) {
    if (weight_[i] > 0) {
      for (int c = 0; c < 3; ++c) d.rgb[3 * i + c] = static_cast<float>(weighted_rgb_[3 * i + c] / weight_[i]);
    }
  }
  return d;
}

std::vector<float> DomeAccumulator::Coverage() const {
  return std::vector<float>(weight_.begin(), weight_.end());
}

void HoleFillingOptions::Check() const {}

AggregatedDome FillHolesFromModel(const DomeAccumulator& acc, const SkyModelRgb& model,
                                  const HoleFillingOptions& options) {
  AggregatedDome out;
  out.dome = acc.Mean();
  out.coverage = acc.Coverage();
  std::vector<float> observed;
  for (float w : out.coverage) if (w > 0) observed.push_back(w);
  double median = 0;
  if (!observed.empty()) {
    std::nth_element(observed.begin(), observed.begin() + observed.size() / 2, observed.end());
    median = observed[observed.size() / 2];
  }
  const DomeGrid& g = acc.grid();
  for (int y = 0; y < g.height_px; ++y) {
    if (g.LatitudeRad(y) < 0) continue;
    for (int x = 0; x < g.width_px; ++x) {
      const double w = acc.WeightAt(x, y);
      if (w > options.min_relative_coverage * median && w > 0) {
        ++out.observed_pixels;
        continue;
      }
      out.dome.Set(x, y, model(g.DirectionEnu(x, y)).cast<float>());
      ++out.filled_pixels;
    }
  }
  return out;
}

}  // namespace skydome
