// The simplest sky model the data supports: fit on a training share, BIC on the held-back rest.
#include "skydome/sky/model_selection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "skydome/core/error.hpp"
#include "skydome/sky/cie_standard_skies.hpp"
#include "skydome/sky/scale_fit.hpp"
#include "sample_hash.hpp"
#include "sky_sample_checks.hpp"

namespace skydome {
namespace {

// Held back by the sample's content, so the split does not depend on the input order. Salted, so
// it is not the hash the dome subsampling already ranked these samples by.
bool IsHeldBack(const SkySample& s, const ModelSelectionOptions& o) {
  constexpr std::uint64_t kHoldoutSalt = 0x486f6c644261636bULL;  // "HoldBack"
  return detail::SampleContentHash(s, o.seed ^ kHoldoutSalt) % static_cast<std::uint64_t>(o.holdout_every) == 0;
}

struct Split {
  std::vector<SkySample> train, test;
};

Split SplitSamples(const std::vector<SkySample>& samples, const ModelSelectionOptions& o,
                   const char* what) {
  Split split;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    detail::CheckSkySample(samples[i], i, what);
    if (!detail::IsUpperHemisphere(samples[i])) continue;
    (IsHeldBack(samples[i], o) ? split.test : split.train).push_back(samples[i]);
  }
  return split;
}

std::vector<SkySample> ReliableOnly(const std::vector<SkySample>& samples) {
  std::vector<SkySample> out;
  for (const SkySample& s : samples)
    if (s.reliable) out.push_back(s);
  return out;
}

std::vector<SkySample> Concatenate(const Split& split) {
  std::vector<SkySample> all = split.train;
  all.insert(all.end(), split.test.begin(), split.test.end());
  return all;
}

using Offsets = std::map<std::uint32_t, Eigen::Vector3d>;

// Residuals relative to the observation, with a floor so a black pixel stays usable, winsorised
// so an outlier (a cloud in the blue set) costs every candidate the same bounded amount.
CandidateScore Score(const std::string& name, int parameter_count, const SkyModelRgb& model,
                     const Offsets& offsets, const std::vector<SkySample>& test,
                     const Eigen::Vector3d& floor_rgb, double cap) {
  CandidateScore score;
  score.name = name;
  score.parameter_count = parameter_count;
  score.heldout_count = static_cast<int>(test.size());
  double sum_w = 0, sum_wr2 = 0;
  for (const SkySample& s : test) {
    Eigen::Vector3d predicted = model(s.dir_enu);
    if (auto it = offsets.find(s.source_id); it != offsets.end()) predicted += it->second;
    for (int c = 0; c < 3; ++c) {
      const double y = s.rgb[c];
      const double r = std::clamp((predicted[c] - y) / std::max(y, floor_rgb[c]), -cap, cap);
      sum_wr2 += s.weight * r * r;
    }
    sum_w += 3.0 * s.weight;
  }
  // A floor under the mean square: exact data must not make ln() -inf; below it, only the
  // parameter count decides, so a perfect fit by a simpler model wins.
  constexpr double kMeanSquareFloor = 1e-12;
  const double mean_square = sum_w > 0 ? sum_wr2 / sum_w : 0.0;
  score.heldout_rms_relative = std::sqrt(mean_square);
  const double n = 3.0 * static_cast<double>(test.size());
  score.bic = n * std::log(std::max(mean_square, kMeanSquareFloor)) +
              parameter_count * std::log(std::max(n, 1.0));
  return score;
}

Eigen::Vector3d ResidualFloor(const std::vector<SkySample>& test) {
  Eigen::Vector3d floor_rgb = Eigen::Vector3d::Constant(1e-12);
  if (test.empty()) return floor_rgb;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> v;
    v.reserve(test.size());
    for (const SkySample& s : test) v.push_back(s.rgb[c]);
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    floor_rgb[c] = std::max(1e-3 * v[v.size() / 2], 1e-12);
  }
  return floor_rgb;
}

SkyModelRgb AsFunction(const SkyModel& model, const Eigen::Vector3d& sun) {
  return [model, sun](const Eigen::Vector3d& d) { return model.RadianceRgb(d, sun); };
}

ScaleFitResult FitScale(int cie_type, const std::vector<SkySample>& samples, const Eigen::Vector3d& sun) {
  const ScaleFitOptions reliable;
  if (cie_type == 0) return FitUniformSkyScale(samples, reliable);
  const SkyModel shape = SkyModel::Cie(cie_type);
  const auto relative = [&](const Eigen::Vector3d& d) { return shape.RadianceRgb(d, sun)[0]; };
  return FitSkyScale(samples, relative, reliable);
}

SkyModel ScaledSky(int cie_type, const ScaleFitResult& fit) {
  return cie_type == 0 ? SkyModel::Uniform(fit.scale) : SkyModel::Cie(cie_type, fit.scale);
}

SkyModel FitScaleModel(int cie_type, const std::vector<SkySample>& samples, const Eigen::Vector3d& sun) {
  return ScaledSky(cie_type, FitScale(cie_type, samples, sun));
}

SkyModel SkyModelFromPerez(const PerezFitResult& fit) {
  std::array<PerezCoefficients<double>, 3> k{};
  Eigen::Vector3d lz;
  for (int c = 0; c < 3; ++c) {
    k[c] = fit.channels[c].k;
    lz[c] = fit.channels[c].lz;
  }
  return SkyModel::PerezRgb(k, lz);
}

std::vector<std::uint32_t> AffectedSources(const std::vector<SkySample>& samples) {
  std::set<std::uint32_t> ids;
  for (const SkySample& s : samples)
    if (!s.reliable) ids.insert(s.source_id);
  return {ids.begin(), ids.end()};
}

bool HasReliable(const std::vector<SkySample>& samples) {
  return std::any_of(samples.begin(), samples.end(), [](const SkySample& s) { return s.reliable; });
}

std::string Describe(const std::vector<CandidateScore>& scores) {
  std::string out;
  char line[160];
  for (const CandidateScore& s : scores) {
    std::snprintf(line, sizeof line, "%s%s: k=%d held-back rms=%.4g BIC=%.2f", out.empty() ? "" : "; ",
                  s.name.c_str(), s.parameter_count, s.heldout_rms_relative, s.bic);
    out += line;
  }
  return out;
}

// The best of a set of scores: lowest BIC, ties to the earlier (simpler) candidate.
std::size_t BestIndex(const std::vector<CandidateScore>& scores) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < scores.size(); ++i)
    if (scores[i].bic < scores[best].bic) best = i;
  return best;
}

}  // namespace

void ModelSelectionOptions::Check() const {
  if (holdout_every < 2) throw InputError("ModelSelectionOptions.holdout_every must be >= 2");
  if (min_perez_samples < 6) throw InputError("ModelSelectionOptions.min_perez_samples must be >= 6");
  if (!(min_blue_share >= 0 && min_blue_share <= 1))
    throw InputError("ModelSelectionOptions.min_blue_share must be in [0, 1]");
  if (!(residual_cap > 0) || !std::isfinite(residual_cap))
    throw InputError("ModelSelectionOptions.residual_cap must be finite and > 0");
}

ModelSelectionResult SelectSkyModel(const std::vector<SkySample>& sky,
                                    const std::vector<SkySample>& blue,
                                    const Eigen::Vector3d& sun_dir_enu,
                                    const ModelSelectionOptions& options) {
  options.Check();
  if (!sun_dir_enu.allFinite() || sun_dir_enu.squaredNorm() == 0)
    throw InputError("SelectSkyModel: the sun direction must be finite and non-zero");
  const Eigen::Vector3d sun = sun_dir_enu.normalized();
  const Split sky_split = SplitSamples(sky, options, "SelectSkyModel (sky)");
  const Split blue_split = SplitSamples(blue, options, "SelectSkyModel (blue)");
  if (!HasReliable(sky_split.train) && !HasReliable(blue_split.train))
    throw InputError("SelectSkyModel: no reliable sky sample above the horizon");

  ModelSelectionResult result;
  const std::vector<SkySample> blue_train_reliable = ReliableOnly(blue_split.train);
  const double sky_count = static_cast<double>(sky_split.train.size() + sky_split.test.size());
  const double blue_count = static_cast<double>(blue_split.train.size() + blue_split.test.size());
  const bool clear_enough = options.try_perez &&
                            static_cast<int>(blue_train_reliable.size()) >= options.min_perez_samples &&
                            blue_count >= options.min_blue_share * sky_count && !blue_split.test.empty();
  const Split& scored = clear_enough ? blue_split : sky_split;
  result.scored_on = clear_enough ? "blue sky" : "all sky";
  if (!clear_enough) {
    result.reason = "no Perez fit: " + std::to_string(blue_train_reliable.size()) +
                    " reliable blue-sky training samples, blue share " +
                    std::to_string(sky_count > 0 ? blue_count / sky_count : 0.0) +
                    " (overcast or too little blue sky); ";
  }
  const std::vector<SkySample> scale_train = ReliableOnly(scored.train);
  if (scale_train.empty() || scored.test.empty())
    throw InputError("SelectSkyModel: too few samples to hold some back (" +
                     std::to_string(scored.train.size() + scored.test.size()) + ")");
  const Eigen::Vector3d floor_rgb = ResidualFloor(scored.test);
  const Offsets no_offsets;

  std::vector<int> scale_types{0};
  if (options.try_cie)
    for (int t = 1; t <= kCieSkyTypeCount; ++t) scale_types.push_back(t);
  for (int t : scale_types) {
    const SkyModel m = FitScaleModel(t, scale_train, sun);
    result.scores.push_back(Score(m.Name(), 3, AsFunction(m, sun), no_offsets, scored.test,
                                  floor_rgb, options.residual_cap));
  }
  std::optional<PerezFitResult> perez_train;
  if (clear_enough) {
    perez_train = FitPerezSky(blue_train_reliable, sun, options.perez);
    const SkyModelRgb f = [&](const Eigen::Vector3d& d) { return perez_train->RadianceEnu(d); };
    const int k = options.perez.shared_shape ? 8 : 18;
    result.scores.push_back(Score("perez", k, f, no_offsets, scored.test, floor_rgb, options.residual_cap));
    const std::vector<std::uint32_t> affected = AffectedSources(blue_split.train);
    if (options.try_perez_veil && !affected.empty()) {
      const VeilCorrectionResult veil = CorrectVeil(blue_split.train, *perez_train, affected);
      Offsets offsets;
      for (const VeilOffset& v : veil.offsets) offsets[v.source_id] = v.offset;
      result.scores.push_back(Score("perez+veil", k + 3 * static_cast<int>(offsets.size()), f, offsets,
                                    scored.test, floor_rgb, options.residual_cap));
    }
  }

  const CandidateScore& best = result.scores[BestIndex(result.scores)];
  result.chosen = best.name;
  result.reason += "chose " + best.name + " (lowest BIC on " + std::to_string(best.heldout_count) +
                   " held-back " + result.scored_on + " samples): " + Describe(result.scores);
  if (best.name == "perez" || best.name == "perez+veil") {
    result.perez = FitPerezSky(ReliableOnly(Concatenate(blue_split)), sun, options.perez);
    result.model = SkyModelFromPerez(*result.perez);
    result.veil_chosen = best.name == "perez+veil";
  } else {
    const int type = best.name == "uniform" ? 0 : std::stoi(best.name.substr(4));
    result.scale = FitScale(type, ReliableOnly(Concatenate(scored)), sun);
    result.model = ScaledSky(type, *result.scale);
  }
  return result;
}

}  // namespace skydome
