// The JSON object of `skydome eval --json` (docs/evaluation.md, "Output").
#include <nlohmann/json.hpp>
#include <string>

#include "skydome/fusion/evaluation.hpp"

namespace skydome {
namespace {

// Ordered: the contract's keys first, as a reader expects them.
using json = nlohmann::ordered_json;

json Optional(const std::optional<double>& value) {
  return value ? json(*value) : json(nullptr);
}

json Array3(const Eigen::Vector3d& v) { return json::array({v[0], v[1], v[2]}); }

json ConfusionJson(const MaskCounts& counts) {
  json confusion = json::object();
  for (int label = 0; label < kTruthLabelCount; ++label) {
    confusion[TruthLabelName(label)] = {{"truth_sky", TruthLabelIsSky(label)},
                                        {"taken_sky", counts.confusion[label][1]},
                                        {"taken_not_sky", counts.confusion[label][0]}};
  }
  return confusion;
}

// The shares (the contract's three first) and the counts behind them.
json MaskJson(const MaskCounts& counts) {
  const MaskRates rates = RatesOf(counts);
  return {{"error_rate", Optional(rates.error_rate)},
          {"false_sky", Optional(rates.false_sky)},
          {"missed_sky", Optional(rates.missed_sky)},
          {"false_sky_within_truth_not_sky", Optional(rates.false_sky_within_truth_not_sky)},
          {"missed_sky_within_truth_sky", Optional(rates.missed_sky_within_truth_sky)},
          {"pixels", counts.pixels},
          {"counted_pixels", counts.counted},
          {"truth_sky_pixels", counts.truth_sky},
          {"truth_not_sky_pixels", counts.truth_not_sky()},
          {"false_sky_pixels", counts.false_sky},
          {"missed_sky_pixels", counts.missed_sky},
          {"excluded_below_horizon", counts.below_horizon},
          {"excluded_overexposed", counts.overexposed}};
}

json ImageJson(const ImageMaskEvaluation& image) {
  json j = MaskJson(image.counts);
  j["file"] = image.file;
  j["truth_labels"] = image.truth_labels;
  j["result_mask"] = image.result_mask;
  j["confusion"] = ConfusionJson(image.counts);
  return j;
}

json PlaneJson(const PlaneIrradianceError& e) {
  return {{"rel_err", e.rel_err},
          {"rel_err_per_channel", Array3(e.rel_err_per_channel)},
          {"result", Array3(e.result)},
          {"truth", Array3(e.truth)}};
}

// The contract's five numbers (of the channel means) and each plane's detail.
json IrradianceJson(const IrradianceErrors& e) {
  return {{"horizontal_rel_err", e.horizontal.rel_err},
          {"north_rel_err", e.north.rel_err},
          {"east_rel_err", e.east.rel_err},
          {"south_rel_err", e.south.rel_err},
          {"west_rel_err", e.west.rel_err},
          {"planes",
           {{"horizontal", PlaneJson(e.horizontal)},
            {"north", PlaneJson(e.north)},
            {"east", PlaneJson(e.east)},
            {"south", PlaneJson(e.south)},
            {"west", PlaneJson(e.west)}}}};
}

json DomeJson(const std::optional<DomeEvaluation>& dome) {
  if (!dome) return nullptr;
  const DomeMeasures& m = dome->measures;
  json j = {{"file", dome->file.string()},
            {"grid", json::array({m.result_grid.width_px, m.result_grid.height_px})},
            {"resampled", m.resampled},
            {"rmse_rel_hemisphere", m.hemisphere.joint},
            {"rmse_rel_hemisphere_per_channel", Array3(m.hemisphere.per_channel)},
            {"hemisphere_solid_angle_sr", m.hemisphere.solid_angle_sr},
            {"rmse_rel_observed", nullptr},
            {"rmse_rel_observed_per_channel", nullptr},
            {"observed_solid_angle_sr", 0.0},
            {"irradiance", IrradianceJson(m.irradiance)}};
  if (m.observed) {
    j["rmse_rel_observed"] = m.observed->joint;
    j["rmse_rel_observed_per_channel"] = Array3(m.observed->per_channel);
    j["observed_solid_angle_sr"] = m.observed->solid_angle_sr;
  }
  return j;
}

// Per probe, per dome: radiance, standard error and the relative difference to the truth, red
// first as the paper's headline ("relative_difference"), then all three channels.
json LightJson(const LightEvaluation& light) {
  json probes = json::array();
  for (const LightProbeEvaluation& p : light.probes) {
    json domes = json::object();
    for (const LightDomeEvaluation& d : p.domes) {
      domes[d.dome] = {{"relative_difference", d.relative_difference_rgb.x()},
                       {"relative_difference_se", d.relative_difference_se_rgb.x()},
                       {"radiance_rgb", Array3(d.radiance_rgb)},
                       {"standard_error_rgb", Array3(d.standard_error_rgb)},
                       {"relative_difference_rgb", Array3(d.relative_difference_rgb)},
                       {"relative_difference_se_rgb", Array3(d.relative_difference_se_rgb)}};
    }
    probes.push_back({{"name", p.name},
                      {"sunlit", p.sunlit},
                      {"position_enu", Array3(p.position_enu)},
                      {"normal_enu", Array3(p.normal_enu)},
                      {"material", p.material},
                      {"shadow_caster", p.shadow_caster},
                      {"sun_part_rgb", Array3(p.sun_part_rgb)},
                      {"domes", domes}});
  }
  return {{"world", light.world},
          {"reference", "truth"},
          {"interreflections", light.interreflections},
          {"paths_per_probe", light.paths_per_probe},
          {"sun_exclusion_deg", light.sun_exclusion_deg},
          {"probes", probes}};
}

}  // namespace

std::string EvaluationToJson(const Evaluation& evaluation, int indent) {
  json j;
  j["mask"] = nullptr;
  j["dome"] = nullptr;
  j["irradiance"] = nullptr;
  if (evaluation.masks) j["mask"] = MaskJson(evaluation.masks->pooled);
  if (evaluation.corrected) {
    const DomeMeasures& m = evaluation.corrected->measures;
    j["dome"] = {{"rmse_rel_observed", m.observed ? json(m.observed->joint) : json(nullptr)},
                 {"rmse_rel_hemisphere", m.hemisphere.joint}};
    j["irradiance"] = IrradianceJson(m.irradiance);
    j["irradiance"].erase("planes");
  }
  j["domes"] = {{"corrected", DomeJson(evaluation.corrected)},
                {"model", DomeJson(evaluation.model)},
                {"uncorrected", DomeJson(evaluation.uncorrected)}};
  j["images"] = json::array();
  j["confusion"] = nullptr;
  if (evaluation.masks) {
    for (const ImageMaskEvaluation& image : evaluation.masks->images) {
      j["images"].push_back(ImageJson(image));
    }
    j["confusion"] = ConfusionJson(evaluation.masks->pooled);
  }
  // Truth-free, from the run's report.json (docs/dome_aggregation.md, "Seams").
  j["seams"] = nullptr;
  if (evaluation.seams) {
    const auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
    j["seams"] = {{"uncorrected", opt(evaluation.seams->uncorrected)},
                  {"corrected", opt(evaluation.seams->corrected)},
                  {"pixels", evaluation.seams->pixels},
                  {"solid_angle_sr", evaluation.seams->solid_angle_sr}};
  }
  // Paper section 4.2 (docs/light_simulation.md): null when it was not run.
  j["light"] = evaluation.light ? LightJson(*evaluation.light) : json(nullptr);
  j["warnings"] = evaluation.warnings;
  j["truth"] = evaluation.truth_dir.string();
  j["result"] = evaluation.result_dir.string();
  j["sun_exclusion_deg"] = evaluation.sun_exclusion_deg;
  j["sun_direction_enu"] = Array3(evaluation.sun_dir_enu);
  j["relative_to_truth"] = Array3(evaluation.relative_to_truth);
  return j.dump(indent);
}

}  // namespace skydome
