// Where images overlap and disagree, the ones nearer the model count more (dome_aggregation.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/sky/dome_aggregation.hpp"

namespace skydome {
namespace {

void CheckParts(std::span<const DomeAccumulator* const> parts, const ModelOnDome& model, double scale) {
  if (!std::isfinite(scale) || !(scale > 0)) {
    throw InputError("DomeAccumulator::MergeNearModel: scale " + std::to_string(scale) + " must be finite and > 0");
  }
  for (const DomeAccumulator* p : parts) {
    if (p == nullptr) throw InputError("DomeAccumulator::MergeNearModel: a null part");
    if (p->grid().width_px != model.grid.width_px || p->grid().height_px != model.grid.height_px) {
      throw InputError("DomeAccumulator::MergeNearModel: a part's grid differs from the model's");
    }
  }
}

}  // namespace

DomeAccumulator DomeAccumulator::MergeNearModel(std::span<const DomeAccumulator* const> parts,
                                                const ModelOnDome& model, double scale) {
  CheckParts(parts, model, scale);
  DomeAccumulator out(model.grid);
  if (model.rgb.size() != out.weight_.size()) {
    throw InputError("DomeAccumulator::MergeNearModel: the model has " + std::to_string(model.rgb.size()) +
                     " values for " + std::to_string(out.weight_.size()) + " sky pixels");
  }
  for (const DomeAccumulator* p : parts) {
    for (std::size_t i = 0; i < out.weight_.size(); ++i) out.weight_[i] += p->weight_[i];
    out.sample_count_ += p->sample_count_;
  }
  const int w = model.grid.width_px;
  const int rows = static_cast<int>(out.weight_.size() / std::size_t(w));
  std::vector<double> r(parts.size());
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (!(out.weight_[i] > 0)) continue;
      // The departures and the mean of the whole pixel: the two edge columns as their sum, so
      // both halves of the south meridian get the same mean.
      const double model_sum = model.rgb[i].sum();
      double r_min = HUGE_VAL;
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const double wk = parts[k]->WeightAt(x, y);
        r[k] = wk > 0 ? std::abs(parts[k]->WeightedSumAt(x, y).sum() / wk / model_sum - 1.0) : HUGE_VAL;
        r_min = std::min(r_min, r[k]);
      }
      const bool weigh = model_sum > 0 && std::isfinite(r_min);
      double fw = 0;
      Eigen::Vector3d fs = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const double wk = parts[k]->WeightAt(x, y);
        if (!(wk > 0)) continue;
        const double u = weigh ? (r[k] - r_min) / scale : 0.0;
        const double f = 1.0 / (1.0 + u * u);
        fw += f * wk;
        fs += f * parts[k]->WeightedSumAt(x, y);
      }
      const Eigen::Vector3d mean = fs / fw;
      for (int c = 0; c < 3; ++c) out.weighted_rgb_[3 * i + c] = out.weight_[i] * mean[c];
    }
  }
  return out;
}

}  // namespace skydome
