// The model selection (skydome/model_selection.hpp: uniform, the CIE skies, Perez by a held-back
// BIC) on the segment's samples; Perez is offered only with enough blue sky. If the selection
// cannot run (no reliable sample), the CIE overcast sky by its scale on every sample, else uniform.
#include "skydome/fusion/sky_model_choice.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "skydome/core/error.hpp"
#include "skydome/sky/cie_standard_skies.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/dome_subsampling.hpp"
#include "skydome/sky/fits_side_by_side.hpp"
#include "skydome/sky/model_guards.hpp"
#include "skydome/sky/model_selection.hpp"
#include "skydome/sky/perez_fit.hpp"
#include "skydome/sky/perez_sky_radiance.hpp"
#include "skydome/sky/scale_fit.hpp"

namespace skydome {

int PerezMinFitSamples(const ReconstructOptions& options) {
  // The cells' cap bounds what min_fit_cells cells can hold: at 4 samples per cell (fast) 12 cells
  // give 48, so a bar of 60 would ask fast for 15 cells where balanced needs 12.
  if (!options.perez_samples_within_cells_cap) return options.min_fit_samples;
  return std::min(options.min_fit_samples, options.min_fit_cells * options.fit_max_per_cell);
}

int FitMaxPerCell(const ReconstructOptions& options, int covered_cells) {
  if (options.fit_sparse_samples <= 0 || covered_cells <= 0) return options.fit_max_per_cell;
  const int wanted = (options.fit_sparse_samples + covered_cells - 1) / covered_cells;
  const int top = std::max(options.fit_max_per_cell, ReconstructOptions::kSparseSkyMaxPerCell);
  return std::clamp(wanted, options.fit_max_per_cell, top);
}

int CoveredDomeCells(const std::vector<SkySample>& samples) {
  const DomeSubsamplingOptions cells;
  std::set<int> seen;
  for (const SkySample& s : samples) {
    const int cell = DomeCellIndex(s.dir_enu, cells);
    if (cell >= 0) seen.insert(cell);
  }
  return static_cast<int>(seen.size());
}

int PerImageMaxPerCell(const ReconstructOptions& options) {
  return options.fit_sparse_samples > 0 ? std::max(options.fit_max_per_cell, ReconstructOptions::kSparseSkyMaxPerCell)
                                        : options.fit_max_per_cell;
}

namespace {

PerezGradationGuard GradationGuard(const ReconstructOptions& options) {
  return options.perez_a_box ? PerezGradationGuard::kABox : PerezGradationGuard::kZenithFloor;
}

std::vector<PerezStart> StartsFor(const ReconstructOptions& options) {
  if (options.fit_all_starts) return {};  // the fit's defaults: all 16
  std::vector<PerezStart> starts;
  for (const PerezStart& s : DefaultPerezStarts()) {
    if (s.name == "default-clear" || s.name == "cie-11" || s.name == "cie-12" ||
        s.name == "cie-13") {
      starts.push_back(s);
    }
  }
  return starts;
}

// The report's parameters are those of the fit on all samples; with bags, the radiance is the
// bags' mean (ModelReport::fit_bags says how many).
ChosenSkyModel PerezModel(const PerezFitResult& fit, const std::vector<PerezFitResult>& bags, ModelReport report) {
  report.name = "perez";
  report.description = "Perez all-weather sky, one per channel (Lz a b c d e), fitted on blue sky";
  report.fit_text = fit.Report();
  for (const std::string& w : fit.Warnings()) report.warnings.push_back(w);
  report.guards.horizon_guard_samples = fit.horizon_guard_samples;
  for (int c = 0; c < 3; ++c) {
    const PerezChannelFit& f = fit.channels[c];
    report.guards.parameters_at_bound[c] = f.parameters_at_bound;
    report.guards.positivity_penalty_points[c] = f.positivity_penalty_points;
    ModelChannelReport& out = report.channels[c];
    out.names = {"Lz", "a", "b", "c", "d", "e"};
    out.values = {f.lz, f.k.a, f.k.b, f.k.c, f.k.d, f.k.e};
    const Eigen::Matrix<double, 6, 1> sd = f.StandardDeviations();
    out.standard_deviations.assign(sd.data(), sd.data() + 6);
    out.covariance.clear();  // a refit's report starts from the previous one's
    out.covariance_ok = f.covariance_ok;
    if (f.covariance_ok) {
      for (int r = 0; r < 6; ++r) {
        for (int k = 0; k < 6; ++k) out.covariance.push_back(f.covariance(r, k));
      }
    }
    out.rms_relative = f.rms_relative;
    out.sample_count = f.sample_count;
    out.iterations = f.iterations;
    out.converged = f.converged;
    out.final_cost = f.final_cost;
    out.start_name = f.start_name;
  }
  report.fit_bags = static_cast<int>(bags.size());
  std::vector<PerezFitResult> fits{fit};
  fits.insert(fits.end(), bags.begin(), bags.end());
  if (!bags.empty())
    return {PerezBagSkyRadiance(bags), std::move(report), fits};
  return {PerezSkyRadiance(fit), std::move(report), fits};
}

ChosenSkyModel ScaledModel(const ScaleFitResult& fit, bool overcast, ModelReport report) {
  report.name = overcast ? "cie_overcast" : "uniform";
  report.description = overcast
                           ? "CIE traditional overcast sky (Moon and Spencer), L = Lz (1 + 2 cos "
                             "theta) / 3, scale fitted per channel"
                           : "uniform sky, scale (weighted mean) per channel";
  for (int c = 0; c < 3; ++c) {
    ModelChannelReport& out = report.channels[c];
    out.names = {"Lz"};
    out.values = {fit.scale[c]};
    out.standard_deviations = {fit.standard_error[c]};
    out.covariance = {fit.standard_error[c] * fit.standard_error[c]};
    out.covariance_ok = true;
    out.rms_relative = fit.rms_relative[c];
    out.sample_count = fit.sample_count;
    out.converged = true;
    out.start_name = "closed form";
  }
  const Eigen::Vector3d scale = fit.scale;
  SkyModelRgb radiance = [scale, overcast](const Eigen::Vector3d& d) -> Eigen::Vector3d {
    if (d.z() < 0) return Eigen::Vector3d::Zero();
    return overcast ? Eigen::Vector3d(scale * CieOvercastRelative(d)) : scale;
  };
  return {std::move(radiance), std::move(report), {}};
}

// A selected uniform or CIE sky: its radiance is the SkyModel's, its report the scale fit's.
ChosenSkyModel SelectedScaleModel(const SkyModel& model, const ScaleFitResult& fit, const Eigen::Vector3d& sun,
                                  ModelReport report) {
  ChosenSkyModel chosen = ScaledModel(fit, false, std::move(report));
  chosen.report.name = model.Name();
  chosen.report.description = model.Describe() + ", scale fitted per channel";
  chosen.radiance = [model, sun](const Eigen::Vector3d& d) { return model.RadianceRgb(d, sun); };
  return chosen;
}

void CopyCandidates(const ModelSelectionResult& selection, ModelReport& report) {
  report.scored_on = selection.scored_on;
  for (const CandidateScore& c : selection.scores) {
    report.candidates.push_back({c.name, c.parameter_count, c.heldout_count, c.heldout_rms_relative, c.bic});
  }
}

bool ScaleIsUsable(const ScaleFitResult& fit) {
  return fit.scale.allFinite() && (fit.scale.array() > 0).all() && fit.standard_error.allFinite();
}

// With no reliable sample at all (every image has the sun in its front hemisphere), every sample
// stands in. True when it did.
bool StandInIfNoneReliable(std::vector<SkySample>& samples) {
  if (samples.empty() || std::any_of(samples.begin(), samples.end(), [](const SkySample& s) { return s.reliable; }))
    return false;
  for (SkySample& s : samples) s.reliable = true;
  return true;
}

std::vector<SkySample> ReliableOnly(const std::vector<SkySample>& samples) {
  std::vector<SkySample> out;
  std::copy_if(samples.begin(), samples.end(), std::back_inserter(out), [](const SkySample& s) { return s.reliable; });
  return out;
}

double BlueShare(const ModelChoiceInputs& in) {
  return in.sky_pixels > 0 ? static_cast<double>(in.blue_sky_pixels) / in.sky_pixels : 0.0;
}

// With reliable samples too few or too bunched to stand for the sky (fewer than `min_samples`, or
// in fewer than `min_cells` dome cells), every sample stands in as with none: a handful of pixels
// of the one camera with the sun behind it, at the edge of its sky, would set the scale of the
// whole dome against thousands from the others (development seed overcast 101, lidar alone: 4
// samples, the windows of a wall). Only under an overcast deck (the caller's test), which hides
// the sun: under a clear sky the others carry its glare. True when it did.
bool StandInIfFewReliable(std::vector<SkySample>& samples, int min_samples, int min_cells) {
  const std::vector<SkySample> reliable = ReliableOnly(samples);
  if (reliable.empty() || reliable.size() == samples.size()) return false;
  if (static_cast<int>(reliable.size()) >= min_samples && CoveredDomeCells(reliable) >= min_cells) return false;
  for (SkySample& s : samples) s.reliable = true;
  return true;
}

// The blue sky the fit takes where the reliable sliver is too thin: the other images' (with the
// sliver too where thin_blue_keep_reliable), all standing in, thinned as the fit thins the samples
// of images with none reliable (one even subsample, not the reliable and the rest apart): without
// the sliver, exactly the set of the no-reliable-image case.
std::vector<SkySample> PooledBlue(std::vector<SkySample> blue, const ReconstructOptions& options) {
  if (!options.thin_blue_keep_reliable) std::erase_if(blue, [](const SkySample& s) { return s.reliable; });
  for (SkySample& s : blue) s.reliable = true;
  DomeSubsamplingOptions cells;
  cells.max_per_cell = options.fit_max_per_cell;
  return SubsampleEvenlyOverDome(blue, cells);
}

// ReliableOnly(in.blue_fit_samples) too thin to carry the dome and the pool able to: the pool
// (ThinReliableBlueStandsIn says when); empty otherwise.
std::optional<std::vector<SkySample>> ThinBluePool(const ModelChoiceInputs& in, const ReconstructOptions& options) {
  if (!options.stand_in_thin_reliable_blue) return std::nullopt;
  const std::vector<SkySample>& blue = in.blue_fit_samples;
  const std::vector<SkySample> reliable = ReliableOnly(blue);
  if (reliable.empty() || reliable.size() == blue.size()) return std::nullopt;
  const int count = static_cast<int>(reliable.size());
  if (count >= options.min_fit_samples && CoveredDomeCells(reliable) >= options.thin_blue_min_cells) return std::nullopt;
  // Perez would not be offered on the pool either; under broken cloud the clouds are the sky.
  if (BlueShare(in) < std::max(options.min_blue_share, options.thin_blue_min_blue_share)) return std::nullopt;
  std::vector<SkySample> pool = PooledBlue(blue, options);
  if (static_cast<int>(pool.size()) < PerezMinFitSamples(options) || CoveredDomeCells(pool) < options.min_fit_cells)
    return std::nullopt;
  return pool;
}

// What the fit takes as blue sky: the inputs', every image's where none is reliable (said in
// `why` and `report`, as ChooseSkyModel says it) or where the reliable ones are too thin.
std::vector<SkySample> FitBlue(const ModelChoiceInputs& in, const ReconstructOptions& options,
                               ModelReport* report, std::ostringstream* why) {
  std::vector<SkySample> blue = in.blue_fit_samples;
  if (StandInIfNoneReliable(blue)) {
    if (why)
      *why << "no reliable image (the sun is in front of every camera that sees blue sky): "
              "the model is fitted on the blue sky of all images; ";
    if (report) report->warnings.push_back("no reliable image: the sky model is fitted on images with the sun in front");
    return blue;
  }
  std::optional<std::vector<SkySample>> pool = ThinBluePool(in, options);
  if (!pool) return blue;
  const std::vector<SkySample> reliable = ReliableOnly(blue);
  if (why)
    *why << "reliable blue sky too thin to carry the dome (" << reliable.size() << " fit samples in "
         << CoveredDomeCells(reliable) << " dome cells, need " << options.min_fit_samples << " in "
         << options.thin_blue_min_cells << "): the model is fitted on the blue sky of "
         << (options.thin_blue_keep_reliable ? "all images" : "the other images, as with no reliable one") << "; ";
  if (report)
    report->warnings.push_back("reliable blue sky too thin to carry the dome: the sky model is fitted on images with the sun in front");
  return std::move(*pool);
}

// The model selection on the segment's samples; empty when it cannot run or gives nothing usable
// (`why` says so).
std::optional<ChosenSkyModel> Selected(const std::vector<SkySample>& sky, const std::vector<SkySample>& blue,
                                       bool offer_perez, const ModelChoiceInputs& in,
                                       const ReconstructOptions& options, const ModelReport& report,
                                       std::ostringstream& why) {
  ModelSelectionOptions selection_options;
  selection_options.perez.starts = StartsFor(options);
  selection_options.perez.num_threads = std::max(1, options.threads);
  selection_options.perez.gradation_guard = GradationGuard(options);
  selection_options.min_blue_share = 0;  // the caller's gate has decided
  selection_options.try_perez = offer_perez;
  selection_options.cross_validate = options.selection_folds > 1;
  selection_options.min_split_heldout = options.selection_min_heldout;
  selection_options.holdout_by_cell = options.selection_by_cell;
  selection_options.perez_bags = options.fit_bags;
  selection_options.score_perez_bags = options.select_bags;
  selection_options.perez_bags_from_fit = options.fit_bags_from_fit;
  selection_options.parallel_fits = options.parallel_fits;
  try {
    // Without Perez, the scale models are scored on the blue sky (ModelSelectionOptions::
    // min_clear_scale_samples) where it is most of the sky: there it stands for the sky, and all
    // sky would hold the veiled images' glare; under broken cloud the clouds are the sky the model fills.
    const bool clear = offer_perez || (options.clear_without_perez &&
                                       report.blue_share >= options.clear_without_perez_min_blue_share);
    const ModelSelectionResult selection = SelectSkyModel(
        sky, clear ? blue : std::vector<SkySample>{}, in.sun_dir_enu, selection_options);
    std::optional<ChosenSkyModel> chosen;
    if (selection.perez && selection.perez->Usable()) {
      chosen = PerezModel(*selection.perez, selection.perez_bags, report);
    } else if (selection.scale && ScaleIsUsable(*selection.scale)) {
      ModelReport scaled = report;
      scaled.fit_samples = selection.scale->sample_count;
      scaled.fit_cells = CoveredDomeCells(selection.scored_on == "blue sky" ? blue : in.sky_fit_samples);
      chosen = SelectedScaleModel(selection.model, *selection.scale, in.sun_dir_enu, std::move(scaled));
    } else {
      why << "the selected model " << selection.chosen << " is not usable; ";
      return std::nullopt;
    }
    chosen->report.reason = why.str() + selection.reason;
    CopyCandidates(selection, chosen->report);
    return chosen;
  } catch (const InputError& e) {
    why << "no model selection: " << e.what() << "; ";
    return std::nullopt;
  }
}

// Whether the model's formula has a gradation term the horizon guard acts on.
bool HasGradation(const std::string& name) {
  if (name == "perez") return true;
  if (name.rfind("cie:", 0) != 0) return false;
  return CieGradationOfType(std::stoi(name.substr(4))).a != 0.0;
}

std::string DirectionText(const Eigen::Vector3d& d) {
  const ZenithAzimuth za = ZenithAzimuthFromEnu(d);
  std::ostringstream s;
  s.precision(4);
  constexpr double kRadToDeg = 180 / std::numbers::pi;
  s << "zenith " << za.zenith_rad * kRadToDeg << " deg, azimuth " << za.azimuth_rad * kRadToDeg << " deg";
  return s.str();
}

}  // namespace

bool ThinReliableBlueStandsIn(const ModelChoiceInputs& in, const ReconstructOptions& options) {
  return ThinBluePool(in, options).has_value();
}

bool PassesDomeGridCheck(const ChosenSkyModel& m, const DomeGrid& grid, ModelGuardReport& guards) {
  const ModelGridCheck check = CheckModelOnGrid(grid, m.radiance);
  guards.negative_model_values += check.negative_values;
  guards.negative_model_pixels += check.negative_pixels;
  guards.non_finite_model_values += check.non_finite_values;
  guards.most_negative_model_value = std::min(guards.most_negative_model_value, check.most_negative_value);
  if (check.Physical()) {
    guards.horizon_guard_pixels = HasGradation(m.report.name) ? check.horizon_guard_pixels : 0;
    return true;
  }
  std::ostringstream line;
  line << m.report.name << " refused: on the " << grid.width_px << " x " << grid.height_px << " dome grid it gives "
       << check.negative_values << " negative values (" << check.negative_pixels << " pixels";
  if (check.negative_values > 0)
    line << ", lowest " << check.most_negative_value << " at " << DirectionText(check.most_negative_dir_enu);
  line << ") and " << check.non_finite_values << " non-finite values";
  guards.refused.push_back(line.str());
  return false;
}

ChosenSkyModel ChooseSkyModel(const ModelChoiceInputs& in, const ReconstructOptions& options) {
  if (in.sky_fit_samples.empty()) throw ProcessingError("no sky sample in any image: no sky model");
  ModelReport report;
  report.blue_share = BlueShare(in);
  std::ostringstream why;
  const std::vector<SkySample> blue = FitBlue(in, options, &report, &why);
  std::vector<SkySample> sky = in.sky_fit_samples;
  if (StandInIfNoneReliable(sky) && why.str().empty())
    why << "no reliable image: the model is fitted on all sky samples; ";
  if (options.stand_in_few_reliable && in.overcast_regime &&
      StandInIfFewReliable(sky, options.min_fit_samples, options.min_fit_cells)) {
    why << "too few reliable sky samples (under " << options.min_fit_samples << " or in under "
        << options.min_fit_cells << " dome cells): the model is fitted on all sky samples; ";
  }
  const std::vector<SkySample> reliable_blue = ReliableOnly(blue);
  report.fit_samples = static_cast<int>(reliable_blue.size());
  report.fit_cells = CoveredDomeCells(reliable_blue);

  const int min_samples = PerezMinFitSamples(options);
  const bool enough = report.fit_samples >= min_samples && report.fit_cells >= options.min_fit_cells &&
                      report.blue_share >= options.min_blue_share;
  if (!enough) {
    why << "Perez not offered: " << report.fit_samples << " blue-sky fit samples (need "
        << min_samples << "), in " << report.fit_cells << " dome cells (need "
        << options.min_fit_cells << "), blue sky " << 100.0 * report.blue_share
        << " % of the sky pixels (need " << 100.0 * options.min_blue_share << " %); ";
  }
  // A model that is not finite and >= 0 on the dome grid is refused, not clamped: the scale
  // models (all >= 0) compete again without Perez; else the overcast fallback below.
  const DomeGrid grid = DomeGrid::FromHeight(options.dome_height_px);
  ModelGuardReport guards;
  bool perez_offered = enough;
  std::optional<ChosenSkyModel> chosen = Selected(sky, blue, perez_offered, in, options, report, why);
  while (chosen && !PassesDomeGridCheck(*chosen, grid, guards)) {
    why << guards.refused.back() << "; ";
    report.warnings.push_back(guards.refused.back());
    chosen.reset();
    if (perez_offered) {
      perez_offered = false;
      chosen = Selected(sky, blue, false, in, options, report, why);
    }
  }
  if (chosen) {
    const ModelGuardReport fit_guards = chosen->report.guards;
    chosen->report.guards = guards;
    chosen->report.guards.horizon_guard_samples = fit_guards.horizon_guard_samples;
    chosen->report.guards.parameters_at_bound = fit_guards.parameters_at_bound;
    chosen->report.guards.positivity_penalty_points = fit_guards.positivity_penalty_points;
    return std::move(*chosen);
  }
  report.guards = guards;

  // The overcast fallback, on every sky sample of every image (under an overcast sky no image
  // has the sun in view, so none is set apart).
  ScaleFitOptions scale_options;
  scale_options.reliable_only = false;
  report.fit_samples = static_cast<int>(in.sky_fit_samples.size());
  report.fit_cells = CoveredDomeCells(in.sky_fit_samples);
  try {
    const ScaleFitResult overcast = FitCieOvercastSkyScale(in.sky_fit_samples, scale_options);
    if (ScaleIsUsable(overcast)) {
      report.reason = why.str() + "CIE overcast sky scaled on " +
                      std::to_string(overcast.sample_count) + " sky samples";
      return ScaledModel(overcast, true, std::move(report));
    }
    why << "the CIE overcast scale is degenerate; ";
  } catch (const InputError& e) {
    why << "no CIE overcast scale: " << e.what() << "; ";
  }
  const ScaleFitResult uniform = FitUniformSkyScale(in.sky_fit_samples, scale_options);
  if (!ScaleIsUsable(uniform)) {
    // Not even a uniform sky: the sky pixels carry no light in some channel (black images whose
    // pixels the geometry alone took as sky). A dome of zeros would be no reconstruction.
    std::ostringstream message;
    message << "no usable sky model: the " << in.sky_fit_samples.size()
            << " sky samples have a mean radiance of (" << uniform.scale.transpose()
            << ") in R, G, B; a channel without light (black images?) gives no dome (" << why.str() << ")";
    throw ProcessingError(message.str());
  }
  report.reason = why.str() + "uniform sky";
  return ScaledModel(uniform, false, std::move(report));
}

namespace {

// The warm fit's iterations. The fit's tolerances (1e-15) stop it only where nothing moves, so a
// start at the optimum still takes its ~85 iterations (clear 101: 88 warm, 83 from cie-4); a
// round moves the samples by a few percent, and 20 iterations from the previous optimum land
// within the test's 0.2 % of the converged shape (test_sky_model_choice_warm.cpp).
constexpr int kWarmIterations = 20;

// One start, `previous`'s green shape (the channels' shapes differ little; one start is the
// saving), on `samples`. A bag's covariance is never reported: `covariance` false skips it.
PerezFitResult FitPerezWarm(const std::vector<SkySample>& samples, const PerezFitResult& previous,
                            const Eigen::Vector3d& sun, const ReconstructOptions& options, bool covariance) {
  PerezFitOptions fit;
  fit.compute_covariance = covariance;
  fit.max_iterations = kWarmIterations;
  fit.starts = {{"warm", previous.channels[1].k}};
  fit.num_threads = std::max(1, options.threads);
  fit.gradation_guard = GradationGuard(options);
  return FitPerezSky(samples, sun, fit);
}

// The report's lines from `previous`'s own fit dropped: the refit adds its own.
ModelReport WithoutFitWarnings(ModelReport report, const PerezFitResult& previous) {
  const std::vector<std::string> old = previous.Warnings();
  std::erase_if(report.warnings, [&](const std::string& w) { return std::find(old.begin(), old.end(), w) != old.end(); });
  return report;
}

}  // namespace

bool PassesWarmGridCheck(ChosenSkyModel& model, const ReconstructOptions& options) {
  const DomeGrid grid = DomeGrid::FromHeight(options.dome_height_px);
  ModelGuardReport guards;  // the grid's counts are this model's, the refusals the choice's
  guards.refused = model.report.guards.refused;
  if (!PassesDomeGridCheck(model, grid, guards)) return false;
  guards.horizon_guard_samples = model.report.guards.horizon_guard_samples;
  guards.parameters_at_bound = model.report.guards.parameters_at_bound;
  guards.positivity_penalty_points = model.report.guards.positivity_penalty_points;
  model.report.guards = guards;
  return true;
}

std::optional<ChosenSkyModel> RefitPerezWarm(const ChosenSkyModel& previous, const ModelChoiceInputs& in,
                                             const ReconstructOptions& options, bool check_grid) {
  if (previous.report.name != "perez" || previous.perez_fits.empty()) return std::nullopt;
  const std::vector<SkySample> reliable = ReliableOnly(FitBlue(in, options, nullptr, nullptr));
  const Eigen::Vector3d sun = in.sun_dir_enu.normalized();
  try {
    const int bag_count = static_cast<int>(previous.perez_fits.size()) - 1;
    std::vector<std::vector<SkySample>> dealt;
    if (bag_count > 1) {
      dealt = DealEvenlyOverDome(reliable, bag_count);
      const ModelSelectionOptions selection;
      // The bags' sizes first: the loop fitted the whole and the bags before a small one, then
      // gave up (the same nullopt, without the fits).
      for (const std::vector<SkySample>& bag : dealt) {
        if (static_cast<int>(bag.size()) < selection.min_perez_samples) return std::nullopt;
      }
    }
    // Fit k: 0 the whole, b + 1 bag b; side by side (each warm fit has one start, one thread).
    std::vector<PerezFitResult> fits(1 + dealt.size());
    const auto fit_one = [&](std::size_t k) {
      fits[k] = k == 0 ? FitPerezWarm(reliable, previous.perez_fits[0], sun, options, true)
                       : FitPerezWarm(dealt[k - 1], previous.perez_fits[k], sun, options, false);
    };
    ForEachFit(fits.size(), options.parallel_fits, fit_one);
    for (const PerezFitResult& f : fits) {
      if (!f.Usable()) return std::nullopt;
    }
    const PerezFitResult& fit = fits[0];
    const std::vector<PerezFitResult> bags(fits.begin() + 1, fits.end());
    ChosenSkyModel chosen = PerezModel(fit, bags, WithoutFitWarnings(previous.report, previous.perez_fits[0]));
    chosen.report.guards.refused = previous.report.guards.refused;
    if (check_grid && !PassesWarmGridCheck(chosen, options)) return std::nullopt;
    return chosen;
  } catch (const InputError&) {
    return std::nullopt;  // too few samples left above the horizon: the full choice says why
  }
}

}  // namespace skydome
