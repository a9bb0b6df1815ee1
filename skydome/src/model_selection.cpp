// The simplest sky model the data supports: fit on a training share, BIC on the held-back rest.
#include "skydome/sky/model_selection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "skydome/core/error.hpp"
#include "skydome/sky/cie_standard_skies.hpp"
#include "skydome/sky/dome_subsampling.hpp"
#include "skydome/sky/fits_side_by_side.hpp"
#include "skydome/sky/perez_sky_radiance.hpp"
#include "skydome/sky/scale_fit.hpp"
#include "sample_hash.hpp"
#include "sky_sample_checks.hpp"

namespace skydome {
namespace {

// Held back by the sample's content (or its dome cell's index), so the split does not depend on
// the input order. Salted, so it is not the hash the dome subsampling already ranked these
// samples by.
bool IsHeldBack(const SkySample& s, const ModelSelectionOptions& o, bool by_cell, int fold) {
  constexpr std::uint64_t kHoldoutSalt = 0x486f6c644261636bULL;  // "HoldBack"
  const auto every = static_cast<std::uint64_t>(o.holdout_every);
  const auto residue = static_cast<std::uint64_t>(fold);
  if (by_cell) {
    const auto cell = static_cast<std::uint64_t>(DomeCellIndex(s.dir_enu, DomeSubsamplingOptions{}));
    return detail::SplitMix64(detail::SplitMix64(o.seed ^ kHoldoutSalt) ^ cell) % every == residue;
  }
  return detail::SampleContentHash(s, o.seed ^ kHoldoutSalt) % every == residue;
}

struct Split {
  std::vector<SkySample> train, test;
};

bool HasReliable(const std::vector<SkySample>& samples) {
  return std::any_of(samples.begin(), samples.end(), [](const SkySample& s) { return s.reliable; });
}

// `samples` are checked and above the horizon already (UpperHemisphere).
Split SplitSamples(const std::vector<SkySample>& samples, const ModelSelectionOptions& o, bool by_cell, int fold) {
  Split split;
  for (const SkySample& s : samples) (IsHeldBack(s, o, by_cell, fold) ? split.test : split.train).push_back(s);
  return split;
}

std::vector<SkySample> ReliableOnly(const std::vector<SkySample>& samples) {
  std::vector<SkySample> out;
  for (const SkySample& s : samples)
    if (s.reliable) out.push_back(s);
  return out;
}

using Offsets = std::map<std::uint32_t, Eigen::Vector3d>;

// The held-back residuals of one candidate, summed over the splits it was scored on.
struct Tally {
  double sum_w = 0, sum_wr2 = 0;
  int count = 0;
};

// Residuals relative to the observation, with a floor so a black pixel stays usable, winsorised
// so an outlier (a cloud in the blue set) costs every candidate the same bounded amount.
void Accumulate(const SkyModelRgb& model, const Offsets& offsets, const std::vector<SkySample>& test,
                const Eigen::Vector3d& floor_rgb, double cap, Tally& tally) {
  for (const SkySample& s : test) {
    Eigen::Vector3d predicted = model(s.dir_enu);
    if (auto it = offsets.find(s.source_id); it != offsets.end()) predicted += it->second;
    for (int c = 0; c < 3; ++c) {
      const double y = s.rgb[c];
      const double r = std::clamp((predicted[c] - y) / std::max(y, floor_rgb[c]), -cap, cap);
      tally.sum_wr2 += s.weight * r * r;
    }
    tally.sum_w += 3.0 * s.weight;
  }
  tally.count += static_cast<int>(test.size());
}

CandidateScore Finish(const std::string& name, int parameter_count, const Tally& tally) {
  CandidateScore score;
  score.name = name;
  score.parameter_count = parameter_count;
  score.heldout_count = tally.count;
  // A floor under the mean square: exact data must not make ln() -inf; below it, only the
  // parameter count decides, so a perfect fit by a simpler model wins.
  constexpr double kMeanSquareFloor = 1e-12;
  const double mean_square = tally.sum_w > 0 ? tally.sum_wr2 / tally.sum_w : 0.0;
  score.heldout_rms_relative = std::sqrt(mean_square);
  const double n = 3.0 * static_cast<double>(tally.count);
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

// The candidates in the order tried, with their parameter counts and held-back residuals.
struct Candidates {
  std::vector<std::string> names;
  std::vector<int> parameter_counts;
  std::vector<Tally> tallies;
  Tally& At(std::size_t i, const std::string& name, int parameter_count) {
    if (i == names.size()) {
      names.push_back(name);
      parameter_counts.push_back(parameter_count);
      tallies.emplace_back();
    }
    return tallies[i];
  }
};

// What every split of one selection shares.
struct SelectionSetup {
  Eigen::Vector3d sun;
  bool perez = false;  ///< clear enough: Perez is a candidate, scored on blue sky
  bool clear = false;  ///< scored on blue sky (with Perez or, too few samples for it, without)
  std::vector<std::uint32_t> affected;  ///< veil candidates when not empty
  Eigen::Vector3d floor_rgb;
};

// The bags' fit options: the selection's, or started from `whole`'s channel shapes
// (ModelSelectionOptions::perez_bags_from_fit), the best of them after the screening to the end.
PerezFitOptions BagFitOptions(const ModelSelectionOptions& o, const PerezFitResult* whole) {
  PerezFitOptions fit = o.perez;
  if (!o.perez_bags_from_fit || whole == nullptr) return fit;
  static const char* kNames[3] = {"fit-R", "fit-G", "fit-B"};
  fit.starts.clear();
  for (int c = 0; c < 3; ++c) fit.starts.push_back({kNames[c], whole->channels[c].k});
  fit.finalists = 1;
  return fit;
}

// The chosen Perez sky's bags (ModelSelectionOptions::perez_bags): empty, with `why` said,
// when a bag is too small or its fit not finite. `whole` (may be null): the fit on all the samples.
std::vector<PerezFitResult> FitPerezBags(const std::vector<SkySample>& reliable_blue, const Eigen::Vector3d& sun,
                                         const ModelSelectionOptions& o, std::string& why,
                                         const PerezFitResult* whole = nullptr) {
  const std::vector<std::vector<SkySample>> bags = DealEvenlyOverDome(reliable_blue, o.perez_bags);
  // Every bag's size checked before any is fitted: the deal leaves bags one sample apart per
  // cell, so a last bag just under the minimum would otherwise cost the fits of all the others.
  for (const std::vector<SkySample>& bag : bags) {
    if (static_cast<int>(bag.size()) < o.min_perez_samples) {
      why = "; not bagged: a bag of " + std::to_string(bag.size()) + " samples (need " +
            std::to_string(o.min_perez_samples) + ")";
      return {};
    }
  }
  const PerezFitOptions bag_options = BagFitOptions(o, whole);
  std::vector<PerezFitResult> fits(bags.size());
  ForEachFit(bags.size(), o.parallel_fits, [&](std::size_t b) { fits[b] = FitPerezSky(bags[b], sun, bag_options); });
  for (const PerezFitResult& fit : fits) {
    if (!fit.Usable()) {
      why = "; not bagged: a bag's fit is not finite";
      return {};
    }
  }
  const auto [fewest, most] = std::minmax_element(
      bags.begin(), bags.end(), [](const auto& l, const auto& r) { return l.size() < r.size(); });
  why = "; the model is the mean of " + std::to_string(fits.size()) + " Perez fits on disjoint even subsamples of " +
        std::to_string(fewest->size()) + " to " + std::to_string(most->size()) + " samples";
  return fits;
}

// Every candidate fitted on the split's training share and tallied on its held-back share.
void ScoreSplit(const Split& scored, const Split& blue, const SelectionSetup& setup,
                const ModelSelectionOptions& o, Candidates& out) {
  std::size_t i = 0;
  const auto add = [&](const std::string& name, int k, const SkyModelRgb& f, const Offsets& offsets) {
    Accumulate(f, offsets, scored.test, setup.floor_rgb, o.residual_cap, out.At(i++, name, k));
  };
  // The veil stage corrects the affected images against whichever model is chosen, so each
  // candidate is also scored as it will be used: with the affected images' offsets.
  const auto add_with_veil = [&](const std::string& name, int k, const SkyModelRgb& f) {
    add(name, k, f, {});
    if (setup.affected.empty()) return;
    Offsets offsets;
    for (const VeilOffset& v : CorrectVeil(blue.train, f, setup.affected).offsets) offsets[v.source_id] = v.offset;
    add(name + "+veil", k + 3 * static_cast<int>(setup.affected.size()), f, offsets);
  };
  const std::vector<SkySample> scale_train = ReliableOnly(scored.train);
  std::vector<int> scale_types{0};
  if (o.try_cie)
    for (int t = 1; t <= kCieSkyTypeCount; ++t) scale_types.push_back(t);
  for (int t : scale_types) {
    const SkyModel m = FitScaleModel(t, scale_train, setup.sun);
    add_with_veil(m.Name(), 3, AsFunction(m, setup.sun));
  }
  if (!setup.perez) return;
  const int perez_k = o.perez.shared_shape ? 8 : 18;
  const std::vector<SkySample> perez_train = ReliableOnly(blue.train);
  if (o.score_perez_bags && o.perez_bags > 1) {
    std::string why;
    const std::vector<PerezFitResult> bags = FitPerezBags(perez_train, setup.sun, o, why);
    if (!bags.empty()) {
      add_with_veil("perez", perez_k, PerezBagSkyRadiance(bags));
      return;
    }
  }
  const PerezFitResult fit = FitPerezSky(perez_train, setup.sun, o.perez);
  add_with_veil("perez", perez_k, PerezSkyRadiance(fit));
}

std::vector<SkySample> UpperHemisphere(const std::vector<SkySample>& samples, const char* what) {
  std::vector<SkySample> out;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    detail::CheckSkySample(samples[i], i, what);
    if (detail::IsUpperHemisphere(samples[i])) out.push_back(samples[i]);
  }
  return out;
}

}  // namespace

Eigen::Vector3d PerezBagRadiance(const std::vector<PerezFitResult>& fits, const Eigen::Vector3d& dir_enu) {
  return PerezBagSkyRadiance(fits)(dir_enu);
}

void ModelSelectionOptions::Check() const {
  if (perez_bags < 1) throw InputError("ModelSelectionOptions.perez_bags must be >= 1");
  if (holdout_every < 2) throw InputError("ModelSelectionOptions.holdout_every must be >= 2");
  if (min_perez_samples < 6) throw InputError("ModelSelectionOptions.min_perez_samples must be >= 6");
  if (min_clear_scale_samples < 0) throw InputError("ModelSelectionOptions.min_clear_scale_samples must be >= 0");
  if (min_split_heldout < 0) throw InputError("ModelSelectionOptions.min_split_heldout must be >= 0");
  if (!(min_blue_share >= 0 && min_blue_share <= 1))
    throw InputError("ModelSelectionOptions.min_blue_share must be in [0, 1]");
  if (!(residual_cap > 0) || !std::isfinite(residual_cap))
    throw InputError("ModelSelectionOptions.residual_cap must be finite and > 0");
}

ModelSelectionResult SelectSkyModel(const std::vector<SkySample>& sky_in,
                                    const std::vector<SkySample>& blue_in,
                                    const Eigen::Vector3d& sun_dir_enu,
                                    const ModelSelectionOptions& options) {
  options.Check();
  if (!sun_dir_enu.allFinite() || sun_dir_enu.squaredNorm() == 0)
    throw InputError("SelectSkyModel: the sun direction must be finite and non-zero");
  const std::vector<SkySample> sky = UpperHemisphere(sky_in, "SelectSkyModel (sky)");
  const std::vector<SkySample> blue = UpperHemisphere(blue_in, "SelectSkyModel (blue)");
  if (!HasReliable(sky) && !HasReliable(blue))
    throw InputError("SelectSkyModel: no reliable sky sample above the horizon");

  ModelSelectionResult result;
  SelectionSetup setup;
  setup.sun = sun_dir_enu.normalized();
  const std::size_t blue_reliable = ReliableOnly(blue).size();
  const double training_share = 1.0 - 1.0 / options.holdout_every;
  const bool blue_share_ok = !blue.empty() && blue.size() >= options.min_blue_share * sky.size();
  setup.perez = options.try_perez && blue_reliable * training_share >= options.min_perez_samples && blue_share_ok;
  setup.clear = setup.perez || (blue_share_ok && options.min_clear_scale_samples > 0 &&
                                blue_reliable * training_share >= options.min_clear_scale_samples);
  const std::vector<SkySample>& scored_set = setup.clear ? blue : sky;
  result.scored_on = setup.clear ? "blue sky" : "all sky";
  if (!setup.perez) {
    result.reason = "no Perez fit: " + std::to_string(blue_reliable) + " reliable blue-sky samples, blue share " +
                    std::to_string(sky.empty() ? 0.0 : double(blue.size()) / double(sky.size())) +
                    (setup.clear ? " (the scale models on the blue sky); " : " (overcast or too little blue sky); ");
  }
  if (setup.clear && options.try_perez_veil) setup.affected = AffectedSources(blue);
  setup.floor_rgb = ResidualFloor(scored_set);

  // Held back by dome cell where the cells allow it, else by sample; every fold once when
  // cross-validating, else the first.
  const bool few_held_back =
      static_cast<double>(scored_set.size()) / options.holdout_every < options.min_split_heldout;
  const int folds = options.cross_validate || few_held_back ? options.holdout_every : 1;
  const auto usable = [&](const Split& scored, const Split& blue_split) {
    return HasReliable(scored.train) && !scored.test.empty() &&
           (!setup.perez || static_cast<int>(ReliableOnly(blue_split.train).size()) >= options.min_perez_samples);
  };
  const auto score_folds = [&](bool by_cell, Candidates& candidates) {
    int used = 0;
    for (int fold = 0; fold < folds; ++fold) {
      const Split scored = SplitSamples(scored_set, options, by_cell, fold);
      const Split blue_split = setup.clear ? scored : SplitSamples(blue, options, by_cell, fold);
      if (!usable(scored, blue_split)) continue;
      ScoreSplit(scored, blue_split, setup, options, candidates);
      ++used;
    }
    return used;
  };
  Candidates candidates;
  bool by_cell = options.holdout_by_cell;
  int folds_used = score_folds(by_cell, candidates);
  if (folds_used == 0 && by_cell) {
    by_cell = false;
    folds_used = score_folds(by_cell, candidates);
  }
  if (folds_used == 0)
    throw InputError("SelectSkyModel: too few samples to hold some back (" + std::to_string(scored_set.size()) + ")");
  for (std::size_t i = 0; i < candidates.names.size(); ++i)
    result.scores.push_back(Finish(candidates.names[i], candidates.parameter_counts[i], candidates.tallies[i]));

  const CandidateScore& best = result.scores[BestIndex(result.scores)];
  result.chosen = best.name;
  result.reason += "chose " + best.name + " (lowest BIC on " + std::to_string(best.heldout_count) +
                   " held-back " + result.scored_on + " samples, " + std::to_string(folds_used) +
                   (folds_used == 1 ? " split" : " folds") + (by_cell ? " by dome cell" : " by sample") +
                   "): " + Describe(result.scores);
  const std::string veil_suffix = "+veil";
  result.veil_chosen = best.name.ends_with(veil_suffix);
  const std::string family = result.veil_chosen ? best.name.substr(0, best.name.size() - veil_suffix.size()) : best.name;
  if (family == "perez") {
    const std::vector<SkySample> reliable_blue = ReliableOnly(blue);
    std::string why;
    const bool bags = options.perez_bags > 1;
    if (bags && !options.perez_bags_from_fit && options.parallel_fits) {
      // The bags do not start from the whole fit: both side by side.
      ForEachFit(2, true, [&](std::size_t k) {
        if (k == 0) result.perez = FitPerezSky(reliable_blue, setup.sun, options.perez);
        else result.perez_bags = FitPerezBags(reliable_blue, setup.sun, options, why);
      });
    } else {
      result.perez = FitPerezSky(reliable_blue, setup.sun, options.perez);
      if (bags) result.perez_bags = FitPerezBags(reliable_blue, setup.sun, options, why, &*result.perez);
    }
    result.model = SkyModelFromPerez(*result.perez);
    result.reason += why;
  } else {
    const int type = family == "uniform" ? 0 : std::stoi(family.substr(4));
    result.scale = FitScale(type, ReliableOnly(scored_set), setup.sun);
    result.model = ScaledSky(type, *result.scale);
  }
  return result;
}

}  // namespace skydome
