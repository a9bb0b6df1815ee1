// FillHolesFromModel: the observed mean where the dome was seen, the model in the holes, and a
// smooth transition across the edge of the observed sky (docs/dome_aggregation.md).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "dome_aggregation_distance.hpp"
#include "skydome/core/error.hpp"
#include "skydome/sky/dome_aggregation.hpp"

namespace skydome {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// The upper-hemisphere rows: 0 .. LastSkyRow (the horizon row of an odd H included).
int LastSkyRow(const DomeGrid& g) { return (g.height_px - 1) / 2; }

// The first bad value of a row, as the message names it.
struct BadModelValue {
  int x = -1;
  Eigen::Vector3d d;
  Eigen::Vector3d v;
};

// Observed by the share of each pixel's own solid angle the splats cover: unlike a share of the
// median weight, it does not depend on the pixel's latitude (the lat-long pixels shrink as
// cos(elevation)) nor on how many images overlap elsewhere on the dome.
std::vector<char> CoveredMask(const DomeAccumulator& acc, const std::vector<double>& weights, double min_share) {
  const DomeGrid& g = acc.grid();
  std::vector<char> observed(weights.size(), 0);
  for (int y = 0; y <= LastSkyRow(g); ++y) {
    // Columns 0 and W-1 each stand for half a pixel but report the pair's summed weight: an
    // inner column's solid angle is the whole pixel's.
    const double pixel_sr = g.PixelSolidAngleSr(1, y);
    for (int x = 0; x < g.width_px; ++x) {
      const std::size_t i = std::size_t(y) * g.width_px + x;
      observed[i] = weights[i] > 0 && weights[i] >= min_share * pixel_sr;
    }
  }
  return observed;
}

// Observed: summed weight above min_relative_coverage x the median of the positive sky weights,
// or, with min_covered_share set, CoveredMask.
std::vector<char> ObservedMask(const DomeAccumulator& acc, const HoleFillingOptions& o) {
  const DomeGrid& g = acc.grid();
  const int last = LastSkyRow(g);
  std::vector<double> weights;
  std::vector<double> positive;
  weights.reserve(std::size_t(last + 1) * g.width_px);
  for (int y = 0; y <= last; ++y) {
    for (int x = 0; x < g.width_px; ++x) {
      weights.push_back(acc.WeightAt(x, y));
      if (weights.back() > 0) positive.push_back(weights.back());
    }
  }
  std::vector<char> observed(weights.size(), 0);
  if (positive.empty()) return observed;
  if (o.min_covered_share > 0) return CoveredMask(acc, weights, o.min_covered_share);
  const auto mid = positive.begin() + positive.size() / 2;
  std::nth_element(positive.begin(), mid, positive.end());
  const double threshold = o.min_relative_coverage * *mid;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    observed[i] = weights[i] > 0 && weights[i] > threshold;
  }
  return observed;
}

// The signed angular distance to the edge of the observed sky: > 0 inside, < 0 in the holes. The
// pixel centres on either side of the edge are about one pixel apart; taking half a row step off
// each side puts the edge half-way, so the transition is symmetric about it.
double SignedEdgeDistance(double angle_rad, bool observed, double row_step_rad) {
  const double d = angle_rad - 0.5 * std::min(angle_rad, row_step_rad);
  return observed ? d : -d;
}

// 0 deep in the holes, 1 deep in the observed sky, C1-smooth in between (smoothstep over
// [-blend, +blend]; over [-blend, 0] with `holes_only`, so that every observed pixel gets 1).
double BlendWeight(double signed_rad, double blend_rad, bool holes_only = false) {
  if (blend_rad <= 0) return signed_rad > 0 ? 1.0 : 0.0;
  if (holes_only && signed_rad >= 0) return 1.0;
  const double width = holes_only ? blend_rad : 2 * blend_rad;
  const double u = std::clamp((signed_rad + blend_rad) / width, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

// The observed-to-model relation at an observed edge pixel, from its observed 3 x 3 neighbourhood
// (so that one noisy pixel does not set the correction of a whole fan of hole pixels).
struct EdgeCorrection {
  Eigen::Vector3d observed_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d model_sum = Eigen::Vector3d::Zero();
  int count = 0;
};

// Each pixel's nearest observed pixel and nearest hole: the two searches, side by side.
struct EdgeSeeds {
  detail::NearestSeeds to_observed;
  detail::NearestSeeds to_hole;
};

EdgeSeeds FindEdgeSeeds(const DomeGrid& g, const ModelOnDome& model, const std::vector<char>& observed) {
  std::vector<char> hole(observed.size());
  for (std::size_t i = 0; i < hole.size(); ++i) hole[i] = !observed[i];
  const int last = LastSkyRow(g);
  EdgeSeeds seeds;
  tbb::parallel_invoke(
      [&] { seeds.to_observed = detail::NearestSeedOnSphere(g, last, model.dirs_enu, observed); },
      [&] { seeds.to_hole = detail::NearestSeedOnSphere(g, last, model.dirs_enu, hole); });
  return seeds;
}

// kAdaptive: how far the model may pull each observed pixel, 1 (as kBoth) where the model agrees
// with the sky seen round it, 0 (as kOutside) where it does not. The ratio is taken over cells of
// about the blend width and their 8 neighbours, weighted by the summed weights, so that a few rim
// pixels (a wall's blur, a bloom's edge) do not decide it, while a sky the fit never saw (a
// cloudy sky at 3 x a blue-sky model) does.
std::vector<float> ModelAgreement(const DomeAccumulator& acc, const ModelOnDome& model, const Dome& mean,
                                  const std::vector<char>& observed, const HoleFillingOptions& o) {
  const DomeGrid& g = acc.grid();
  const int last = LastSkyRow(g), w = g.width_px;
  std::vector<float> a(observed.size(), 1.0f);
  if (o.blend == HoleFillingOptions::Blend::kOutside) std::fill(a.begin(), a.end(), 0.0f);
  if (o.blend != HoleFillingOptions::Blend::kAdaptive) return a;
  const int cell = std::max(1, int(std::lround(o.blend_width_deg * kDegToRad / g.RowStepRad())));
  const int cw = (w - 1 + cell - 1) / cell, ch = (last + 1 + cell - 1) / cell;  // columns 0 .. W-2
  std::vector<Eigen::Vector3d> sum_obs(std::size_t(cw) * ch, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> sum_model(sum_obs.size(), Eigen::Vector3d::Zero());
  for (int y = 0; y <= last; ++y) {
    for (int x = 0; x < w - 1; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (!observed[i]) continue;
      const double weight = acc.WeightAt(x, y);
      const std::size_t c = std::size_t(y / cell) * cw + x / cell;
      sum_obs[c] += weight * mean.At(x, y).cast<double>();
      sum_model[c] += weight * model.rgb[i];
    }
  }
  const double lo = std::log(o.model_agrees_within), hi = std::log(o.model_disagrees_beyond);
  std::vector<float> cell_agreement(sum_obs.size(), 1.0f);
  for (int cy = 0; cy < ch; ++cy) {
    for (int cx = 0; cx < cw; ++cx) {
      Eigen::Vector3d so = Eigen::Vector3d::Zero(), sm = Eigen::Vector3d::Zero();
      for (int dy = -1; dy <= 1; ++dy) {
        const int ny = cy + dy;
        if (ny < 0 || ny >= ch) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = (cx + dx + cw) % cw;  // the cells wrap round the meridian
          so += sum_obs[std::size_t(ny) * cw + nx];
          sm += sum_model[std::size_t(ny) * cw + nx];
        }
      }
      double off = 0;
      for (int k = 0; k < 3; ++k) {
        if (sm[k] > 0 && so[k] > 0) off = std::max(off, std::abs(std::log(so[k] / sm[k])));
        else if (sm[k] > 0 || so[k] > 0) off = hi;  // one of the two zero: as far off as it gets
      }
      cell_agreement[std::size_t(cy) * cw + cx] = float(std::clamp((hi - off) / (hi - lo), 0.0, 1.0));
    }
  }
  for (int y = 0; y <= last; ++y) {
    for (int x = 0; x < w; ++x) {
      const int xc = x == w - 1 ? 0 : x;  // column W-1 is column 0's meridian
      a[std::size_t(y) * w + x] = cell_agreement[std::size_t(y / cell) * cw + xc / cell];
    }
  }
  return a;
}

class Filler {
 public:
  Filler(const DomeAccumulator& acc, const ModelOnDome& model, const std::vector<char>& observed,
         const HoleFillingOptions& o)
      : g_(acc.grid()), mean_(acc.Mean()), model_(model), observed_(observed),
        blend_rad_(o.blend_width_deg * kDegToRad), row_step_rad_(g_.RowStepRad()),
        agreement_(ModelAgreement(acc, model, mean_, observed, o)) {}

  AggregatedDome Run(std::vector<float> coverage, const EdgeSeeds& seeds) {
    AggregatedDome out;
    out.dome = Dome(g_);
    out.coverage = std::move(coverage);
    const int last = LastSkyRow(g_);
    const detail::NearestSeeds& to_observed = seeds.to_observed;
    const detail::NearestSeeds& to_hole = seeds.to_hole;
    for (int y = 0; y <= last; ++y) {
      for (int x = 0; x < g_.width_px; ++x) {
        const std::size_t i = std::size_t(y) * g_.width_px + x;
        if (observed_[i]) {
          ++out.observed_pixels;
          out.dome.Set(x, y, ObservedValue(x, y, i, to_hole.angle_rad[i]));
        } else {
          ++out.filled_pixels;
          out.dome.Set(x, y, HoleValue(i, to_observed.seed[i], to_observed.angle_rad[i]));
        }
      }
      // Column W-1 is column 0's meridian: the same bits, whatever rounding did to either.
      out.dome.Set(g_.width_px - 1, y, out.dome.At(0, y));
    }
    return out;
  }

 private:
  Eigen::Vector3f ObservedValue(int x, int y, std::size_t i, double angle_to_hole_rad) const {
    const double a = agreement_[i];
    const Eigen::Vector3f observed = mean_.At(x, y);
    if (a <= 0) return observed;
    const double t = BlendWeight(SignedEdgeDistance(angle_to_hole_rad, true, row_step_rad_), blend_rad_);
    if (t >= 1) return observed;
    const Eigen::Vector3d& m = model_.rgb[i];
    if (a >= 1) return (m + t * (observed.cast<double>() - m)).cast<float>();
    // The pull towards the model, scaled by the agreement: observed - a (1 - t) (observed - m).
    return (observed.cast<double>() - a * (1 - t) * (observed.cast<double>() - m)).cast<float>();
  }

  Eigen::Vector3f HoleValue(std::size_t i, int seed, double angle_to_observed_rad) const {
    const Eigen::Vector3d& m = model_.rgb[i];
    if (seed < 0) return m.cast<float>();
    // The seed's agreement mixes the two ramps, so that each meets its observed side at the edge.
    const double a = agreement_[std::size_t(seed)];
    const double s = SignedEdgeDistance(angle_to_observed_rad, false, row_step_rad_);
    const double t = a * BlendWeight(s, blend_rad_) + (1 - a) * BlendWeight(s, blend_rad_, /*holes_only=*/true);
    if (t <= 0) return m.cast<float>();
    const EdgeCorrection e = CorrectionAt(std::size_t(seed));
    Eigen::Vector3d v;
    for (int c = 0; c < 3; ++c) {
      if (e.model_sum[c] > 0) {
        v[c] = m[c] * (1 + t * (e.observed_sum[c] / e.model_sum[c] - 1));  // the ratio, faded
      } else {
        v[c] = m[c] + t * e.observed_sum[c] / e.count;  // a zero model: the difference, faded
      }
    }
    return v.cast<float>();
  }

  EdgeCorrection CorrectionAt(std::size_t seed) const {
    const int w = g_.width_px;
    const int sx = int(seed % std::size_t(w));
    const int sy = int(seed / std::size_t(w));
    const int last = LastSkyRow(g_);
    EdgeCorrection e;
    for (int dy = -1; dy <= 1; ++dy) {
      const int y = sy + dy;
      if (y < 0 || y > last) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        int x = sx + dx;
        if (x < 0) x = w - 2;  // columns 0 and W-1 are one meridian
        if (x >= w) x = 1;
        const std::size_t j = std::size_t(y) * w + x;
        if (!observed_[j]) continue;
        e.observed_sum += mean_.At(x, y).cast<double>();
        e.model_sum += model_.rgb[j];
        ++e.count;
      }
    }
    return e;
  }

  const DomeGrid& g_;
  Dome mean_;
  const ModelOnDome& model_;
  const std::vector<char>& observed_;
  double blend_rad_;
  double row_step_rad_;
  std::vector<float> agreement_;  ///< per pixel: 1 the both-sided blend, 0 observed kept (ModelAgreement)
};

// Per channel, sum w M / sum w m over the observed pixels, w their solid angles (columns 0 and
// W-1 are one meridian: the last column is left out). 1 where nothing is observed or the model
// is zero there.
Eigen::Vector3d ObservedToModelRatio(const DomeAccumulator& acc, const ModelOnDome& model,
                                     const std::vector<char>& observed) {
  const DomeGrid& g = model.grid;
  const Dome mean = acc.Mean();
  Eigen::Vector3d observed_sum = Eigen::Vector3d::Zero(), model_sum = Eigen::Vector3d::Zero();
  for (int y = 0; y <= LastSkyRow(g); ++y) {
    const double w = g.PixelSolidAngleSr(1, y);
    for (int x = 0; x + 1 < g.width_px; ++x) {
      const std::size_t i = std::size_t(y) * g.width_px + x;
      if (!observed[i]) continue;
      observed_sum += w * mean.At(x, y).cast<double>();
      model_sum += w * model.rgb[i];
    }
  }
  Eigen::Vector3d ratio = Eigen::Vector3d::Ones();
  for (int c = 0; c < 3; ++c) {
    if (model_sum[c] > 0 && std::isfinite(observed_sum[c] / model_sum[c])) ratio[c] = observed_sum[c] / model_sum[c];
  }
  return ratio;
}

}  // namespace

void HoleFillingOptions::Check() const {
  if (!std::isfinite(min_covered_share) || min_covered_share < 0) {
    throw InputError("HoleFillingOptions: min_covered_share must be finite and >= 0, got " +
                     std::to_string(min_covered_share));
  }
  if (!std::isfinite(min_relative_coverage) || min_relative_coverage < 0) {
    throw InputError("HoleFillingOptions: min_relative_coverage must be finite and >= 0, got " +
                     std::to_string(min_relative_coverage));
  }
  if (!std::isfinite(blend_width_deg) || blend_width_deg < 0 || blend_width_deg > 90) {
    throw InputError("HoleFillingOptions: blend_width_deg must be in [0, 90], got " +
                     std::to_string(blend_width_deg));
  }
  if (!(model_agrees_within > 1) || !(model_disagrees_beyond > model_agrees_within) ||
      !std::isfinite(model_disagrees_beyond)) {
    throw InputError("HoleFillingOptions: need 1 < model_agrees_within < model_disagrees_beyond, got " +
                     std::to_string(model_agrees_within) + " and " + std::to_string(model_disagrees_beyond));
  }
}

ModelOnDome EvaluateModelOnDome(const DomeGrid& g, const SkyModelRgb& model) {
  if (!model) throw InputError("FillHolesFromModel: the sky model is empty");
  g.Validate();
  const int last = LastSkyRow(g);
  const std::size_t w = std::size_t(g.width_px);
  ModelOnDome m;
  m.grid = g;
  m.dirs_enu.resize(std::size_t(last + 1) * w);
  m.rgb.resize(m.dirs_enu.size());
  std::vector<BadModelValue> bad(std::size_t(last + 1));
  tbb::parallel_for(0, last + 1, [&](int y) {
    for (int x = 0; x < g.width_px; ++x) {
      Eigen::Vector3d d = g.DirectionEnu(x, y);
      if (d.z() < 0) d.z() = 0;  // the horizon row of an odd H: rounding must not zero it
      const Eigen::Vector3d v = model(d);
      if (!v.allFinite() || (v.array() < 0).any()) {
        bad[std::size_t(y)] = {x, d, v};
        return;
      }
      m.dirs_enu[std::size_t(y) * w + x] = d;
      m.rgb[std::size_t(y) * w + x] = v;
    }
  });
  for (int y = 0; y <= last; ++y) {
    const BadModelValue& b = bad[std::size_t(y)];
    if (b.x < 0) continue;
    std::ostringstream msg;
    msg << "FillHolesFromModel: the sky model gives (" << b.v.transpose() << ") at pixel (" << b.x
        << ", " << y << "), ENU direction (" << b.d.transpose()
        << "); model values must be finite and >= 0";
    throw InputError(msg.str());
  }
  return m;
}

std::vector<AggregatedDome> FillHolesFromModel(const std::vector<const DomeAccumulator*>& accumulators,
                                               const ModelOnDome& model,
                                               const HoleFillingOptions& options) {
  options.Check();
  const std::size_t n = accumulators.size();
  std::vector<std::vector<char>> observed(n);
  for (std::size_t k = 0; k < n; ++k) {
    const DomeGrid& g = accumulators[k]->grid();
    if (g.width_px != model.grid.width_px || g.height_px != model.grid.height_px) {
      throw InputError("FillHolesFromModel: accumulator grid " + std::to_string(g.width_px) + " x " +
                       std::to_string(g.height_px) + " differs from the model's " +
                       std::to_string(model.grid.width_px) + " x " + std::to_string(model.grid.height_px));
    }
    observed[k] = ObservedMask(*accumulators[k], options);
  }
  // The searches depend on the observed pixels alone: once per distinct set.
  std::vector<std::size_t> seeds_of(n);
  std::vector<std::size_t> distinct;
  for (std::size_t k = 0; k < n; ++k) {
    seeds_of[k] = k;
    for (std::size_t f : distinct) {
      if (observed[f] == observed[k]) {
        seeds_of[k] = f;
        break;
      }
    }
    if (seeds_of[k] == k) distinct.push_back(k);
  }
  std::vector<EdgeSeeds> seeds(n);
  tbb::parallel_for(std::size_t{0}, distinct.size(), [&](std::size_t j) {
    const std::size_t k = distinct[j];
    seeds[k] = FindEdgeSeeds(model.grid, model, observed[k]);
  });
  std::vector<Eigen::Vector3d> scale(n, Eigen::Vector3d::Ones());
  std::vector<ModelOnDome> scaled(n);
  if (options.scale_model_to_observed) {
    for (std::size_t k = 0; k < n; ++k) {
      scale[k] = ObservedToModelRatio(*accumulators[k], model, observed[k]);
      scaled[k] = model;
      for (Eigen::Vector3d& v : scaled[k].rgb) v = v.cwiseProduct(scale[k]);
    }
  }
  std::vector<AggregatedDome> out(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) {
    Filler filler(*accumulators[k], options.scale_model_to_observed ? scaled[k] : model, observed[k], options);
    out[k] = filler.Run(accumulators[k]->Coverage(), seeds[seeds_of[k]]);
    out[k].fill_scale = scale[k];
  });
  return out;
}

AggregatedDome FillHolesFromModel(const DomeAccumulator& accumulator, const SkyModelRgb& model,
                                  const HoleFillingOptions& options) {
  options.Check();
  const ModelOnDome on_dome = EvaluateModelOnDome(accumulator.grid(), model);
  return std::move(FillHolesFromModel({&accumulator}, on_dome, options).front());
}

Dome ModelDome(const ModelOnDome& model, const SkyModelRgb& radiance) {
  const DomeGrid& g = model.grid;
  Dome dome(g);
  const int last = LastSkyRow(g);
  tbb::parallel_for(0, g.height_px, [&](int y) {
    if (g.LatitudeRad(y) < 0) return;
    for (int x = 0; x < g.width_px; ++x) {
      const Eigen::Vector3d d = g.DirectionEnu(x, y);
      const std::size_t i = std::size_t(y) * g.width_px + x;
      // Where EvaluateModelOnDome kept the direction as it is, its value is this one's.
      const bool same = y <= last && d == model.dirs_enu[i];
      dome.Set(x, y, (same ? model.rgb[i] : radiance(d)).cast<float>());
    }
  });
  return dome;
}

}  // namespace skydome
