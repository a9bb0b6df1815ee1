// report.json: the run's report as JSON (docs/pipeline.md lists the keys).
#include <cmath>
#include <nlohmann/json.hpp>

#include "skydome/fusion/reconstruction.hpp"

namespace skydome {
namespace {

using json = nlohmann::ordered_json;

// JSON has no NaN or infinity: such a number is written as null.
json Number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json Vec(const Eigen::Vector3d& v) { return json::array({Number(v.x()), Number(v.y()), Number(v.z())}); }

json Numbers(const std::vector<double>& values) {
  json a = json::array();
  for (double v : values) a.push_back(Number(v));
  return a;
}

json ChannelJson(const ModelChannelReport& c) {
  json parameters = json::object();
  json sd = json::object();
  for (std::size_t i = 0; i < c.names.size(); ++i) {
    parameters[c.names[i]] = Number(c.values.at(i));
    sd[c.names[i]] = Number(i < c.standard_deviations.size() ? c.standard_deviations[i] : 0.0);
  }
  return {{"parameters", parameters},
          {"standard_deviations", sd},
          {"covariance", Numbers(c.covariance)},
          {"covariance_ok", c.covariance_ok},
          {"rms_relative", Number(c.rms_relative)},
          {"sample_count", c.sample_count},
          {"iterations", c.iterations},
          {"converged", c.converged},
          {"final_cost", Number(c.final_cost)},
          {"start", c.start_name}};
}

// Per image index, the veil offset (R, G, B) the model was last fitted with.
json VeilRefitOffsetsJson(const ModelReport& m) {
  json out = json::array();
  for (const auto& [image, rgb] : m.veil_refit_offsets) {
    out.push_back({{"image", image}, {"offset", {Number(rgb[0]), Number(rgb[1]), Number(rgb[2])}}});
  }
  return out;
}

json CandidatesJson(const ModelReport& m) {
  json out = json::array();
  for (const ModelCandidateReport& c : m.candidates) {
    out.push_back({{"name", c.name},
                   {"parameters", c.parameter_count},
                   {"heldout_samples", c.heldout_count},
                   {"heldout_rms_relative", Number(c.heldout_rms_relative)},
                   {"bic", Number(c.bic)}});
  }
  return out;
}

json ClippedSkyJson(const ClippedSkyReport& c) {
  return {{"checked", c.checked},
          {"open_sky_pixels", c.open_sky_pixels},
          {"clipped_pixels", c.clipped_pixels},
          {"clipped_share", Number(c.clipped_share)},
          {"samples", c.samples},
          {"below_share", Vec(c.below_share)},
          {"lift", Vec(c.lift)},
          {"lifted", c.lifted},
          {"note", c.note}};
}

json GuardsJson(const ModelGuardReport& g) {
  const char* names[3] = {"R", "G", "B"};
  json at_bound = json::object();
  json penalty = json::object();
  for (int c = 0; c < 3; ++c) {
    at_bound[names[c]] = g.parameters_at_bound[c];
    penalty[names[c]] = g.positivity_penalty_points[c];
  }
  return {{"horizon_guard_samples", g.horizon_guard_samples},
          {"horizon_guard_pixels", g.horizon_guard_pixels},
          {"parameters_at_bound", at_bound},
          {"positivity_penalty_points", penalty},
          {"negative_model_values", g.negative_model_values},
          {"negative_model_pixels", g.negative_model_pixels},
          {"non_finite_model_values", g.non_finite_model_values},
          {"most_negative_model_value", Number(g.most_negative_model_value)},
          {"refused", g.refused},
          {"clipped_sky", ClippedSkyJson(g.clipped_sky)}};
}

json ModelJson(const ModelReport& m) {
  json channels = json::object();
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) channels[names[c]] = ChannelJson(m.channels[c]);
  std::vector<std::string> parameter_names = m.channels[0].names;
  return {{"name", m.name},
          {"description", m.description},
          {"reason", m.reason},
          {"parameter_names", parameter_names},
          {"channels", channels},
          {"fit_samples", m.fit_samples},
          {"fit_per_cell", m.fit_per_cell},
          {"fit_cells", m.fit_cells},
          {"fit_bags", m.fit_bags},
          {"veil_refits", m.veil_refits_run},
          {"veil_refit_offsets", VeilRefitOffsetsJson(m)},
          {"blue_share", Number(m.blue_share)},
          {"fit_report", m.fit_text},
          {"warnings", m.warnings},
          {"selection", {{"scored_on", m.scored_on}, {"candidates", CandidatesJson(m)}}},
          {"guards", GuardsJson(m.guards)}};
}

json ImageJson(const ImageReport& r) {
  return {{"file", r.file},
          {"camera", r.camera},
          {"processed", r.processed},
          {"mask", r.mask_file},
          {"reliable", r.reliable},
          {"affected", r.affected},
          {"sun_angle_to_axis_deg", Number(r.sun_angle_to_axis_deg)},
          {"time_utc", r.time_utc},
          {"sun_direction_enu", Vec(r.sun_direction_enu)},
          {"width", r.width_px},
          {"height", r.height_px},
          {"sky_pixels", r.sky_pixels},
          {"blue_sky_pixels", r.blue_sky_pixels},
          {"geometry_rays", r.geometry_rays},
          {"geometry_rays_saved",
           {{"below_horizon", r.geometry_rays_skipped_below_horizon},
            {"no_sky_in_view", r.geometry_rays_skipped_no_sky_in_view},
            {"coarse_to_fine", r.geometry_rays_copied_coarse_to_fine}}},
          {"geometry_rays_edge", r.geometry_rays_edge},
          {"no_sky_in_view", r.no_sky_in_view},
          {"cloud_pixels", r.cloud_pixels},
          {"sky_not_measured_pixels", r.sky_not_measured_pixels},
          {"overexposed_pixels", r.overexposed_pixels},
          {"below_horizon_pixels", r.below_horizon_pixels},
          {"samples", r.samples},
          {"veil",
           {{"applied", r.veil.applied},
            {"offset", Vec(r.veil.offset)},
            {"standard_error", Vec(r.veil.standard_error)},
            {"sample_count", r.veil.sample_count},
            {"note", r.veil.note},
            {"clamped_values", r.veil.clamped_values},
            {"negative_channels", r.veil.negative_channels}}},
          {"smear",
           {{"estimated", r.smear.estimated},
            {"applied", r.smear.applied},
            {"per_column_sum", Number(r.smear.per_column_sum)},
            {"standard_error", Number(r.smear.standard_error)},
            {"column_pairs", r.smear.column_pairs},
            {"clamped_values", r.smear.clamped_values}}},
          {"warnings", r.warnings}};
}

json SeamJson(const SeamReport& s) {
  if (!s.measured) return nullptr;
  return {{"rms_relative", Number(s.rms_relative)},
          {"pixels", s.pixels},
          {"solid_angle_sr", Number(s.solid_angle_sr)},
          {"images", s.images}};
}

json SeamsJson(const SeamsReport& s) {
  if (!s.computed) return nullptr;
  return {{"definition",
           "sqrt(sum_p sum_i W_ip |M_ip - M_p|^2 / |M_p|^2 / sum_p W_p) over the dome pixels p that "
           "two or more images observe, out of the sun cap (docs/dome_aggregation.md, Seams)"},
          {"sun_exclusion_deg", Number(s.sun_exclusion_deg)},
          {"uncorrected", SeamJson(s.uncorrected)},
          {"corrected", SeamJson(s.corrected)}};
}

json RegimeJson(const ColourRegimeReport& r) {
  if (r.name.empty()) return nullptr;
  return {{"name", r.name},
          {"reason", r.reason},
          {"c_b", Number(r.c_b)},
          {"c_min_fraction", Number(r.c_min_fraction)},
          {"grey_noise_fraction", Number(r.grey_noise_fraction)},
          {"blue_share", Number(r.blue_share)},
          {"overcast_below", Number(r.overcast_below)}};
}

}  // namespace

std::string ReportJson(const ReconstructionReport& r) {
  json images = json::array();
  for (const ImageReport& image : r.images) images.push_back(ImageJson(image));
  json timings = json::object();
  double total = 0;
  for (const StageTiming& t : r.timings) {
    timings[t.stage] = Number(t.ms);
    total += t.ms;
  }
  timings["total"] = Number(total);
  json root = {{"version", r.version},
               {"status", r.status},
               {"failure", r.failure},
               {"segment", r.segment},
               {"manifest", r.manifest},
               {"preset", r.preset},
               {"threads", r.threads},
               {"masks", {{"requested", r.masks_requested},
                          {"used", r.masks_used},
                          {"colour_regime", RegimeJson(r.colour_regime)}}},
               {"geometry",
                {{"sources", r.geometry.sources},
                 {"points", r.geometry.points},
                 {"points_read", r.geometry.points_read},
                 {"points_unreached", r.geometry.points_unreached},
                 {"triangles", r.geometry.triangles},
                 {"load_s", Number(r.geometry.load_s)},
                 {"rays", r.geometry.rays},
                 {"cast_s", Number(r.geometry.cast_s)},
                 {"mrays_per_s", Number(r.geometry.cast_s > 0 ? r.geometry.rays / r.geometry.cast_s / 1e6 : 0.0)},
                 // Casting and loading against the run's stage times (casting is summed over
                 // images that may run in parallel: an upper bound of its wall-time share).
                 {"share_of_run", Number(total > 0 ? 1000.0 * (r.geometry.cast_s + r.geometry.load_s) / total : 0.0)},
                 // Rays not cast, per saving (docs/performance.md).
                 {"rays_saved",
                  {{"below_horizon", r.geometry.rays_skipped_below_horizon},
                   {"no_sky_in_view", r.geometry.rays_skipped_no_sky_in_view},
                   {"coarse_to_fine", r.geometry.rays_copied_coarse_to_fine}}},
                 // Of `rays`, the edge rays (docs/performance.md, "Edge rays").
                 {"rays_edge", r.geometry.rays_edge},
                 {"images_no_sky_in_view", r.geometry.images_no_sky_in_view}}},
               {"knobs",
                {{"dome_height", r.knobs.dome_height_px},
                 {"pixel_stride", r.knobs.pixel_stride_px},
                 {"fit_per_cell", r.knobs.fit_max_per_cell},
                 {"fit_sparse_samples", r.knobs.fit_sparse_samples},
                 {"fit_starts", r.knobs.fit_all_starts ? "all" : "clear"},
                 {"selection_folds", r.knobs.selection_folds},
                 {"selection_min_heldout", r.knobs.selection_min_heldout},
                 {"fit_bags", r.knobs.fit_bags},
                 {"fit_bags_start", r.knobs.fit_bags_start},
                 {"veil_refits", r.knobs.veil_refits},
                 {"veil_refit_fit", r.knobs.veil_refit_warm ? "warm" : "full"},
                 {"select_bags", r.knobs.select_bags},
                 {"selection_holdout", r.knobs.selection_by_cell ? "cell" : "sample"},
                 {"min_covered_share", Number(r.knobs.min_covered_share)},
                 {"fill_scale", r.knobs.fill_scale_to_observed ? "observed" : "none"},
                 {"fill_blend", r.knobs.fill_blend},
                 {"fill_agrees_within", Number(r.knobs.fill_agrees_within)},
                 {"fill_disagrees_beyond", Number(r.knobs.fill_disagrees_beyond)},
                 {"sky_edge_ramp", r.knobs.sky_edge_ramp_px},
                 {"overlap_scale", Number(r.knobs.overlap_scale)},
                 {"uncorrected_images_yield", r.knobs.uncorrected_images_yield},
                 {"clear_without_perez", r.knobs.clear_without_perez},
                 {"perez_gradation_guard", r.knobs.perez_a_box ? "a-box" : "zenith-floor"},
                 {"smear_correction", r.knobs.smear_correction},
                 {"perez_samples_within_cells_cap", r.knobs.perez_samples_within_cells_cap},
                 {"smear_min_z", Number(r.knobs.smear_min_significance)},
                 {"rays_per_pixel", r.knobs.rays_per_pixel},
                 {"coarse_step", r.knobs.coarse_step_px},
                 {"cast_below_horizon", r.knobs.cast_below_horizon},
                 {"cast_skyless_images", r.knobs.cast_skyless_images},
                 {"discs_out_of_reach", r.knobs.discs_out_of_reach},
                 {"unknown_growth", r.knobs.unknown_growth},
                 {"unknown_growth_bloom", r.knobs.unknown_growth_bloom},
                 {"unknown_growth_dim", r.knobs.unknown_growth_dim},
                 {"unknown_growth_dim_max_spread", Number(r.knobs.unknown_growth_dim_max_spread)},
                 {"city_dark_max_spread", Number(r.knobs.city_dark_max_spread)},
                 {"margin_colour_sky", r.knobs.margin_colour_sky},
                 {"margin_colour_sky_city", r.knobs.margin_colour_sky_city},
                 {"growth_city", r.knobs.growth_city},
                 {"colour_sky_segment_share", r.knobs.colour_sky_segment_share},
                 {"colour_sky_max_spread", Number(r.knobs.colour_sky_max_spread)},
                 {"few_reliable_stand_in", r.knobs.few_reliable_stand_in},
                 {"thin_blue_stand_in", r.knobs.thin_blue_stand_in},
                 {"thin_blue_min_cells", r.knobs.thin_blue_min_cells},
                 {"thin_blue_fit", r.knobs.thin_blue_keep_reliable ? "pool" : "others"},
                 {"thin_blue_min_share", Number(r.knobs.thin_blue_min_blue_share)},
                 {"pale_cloud", r.knobs.pale_cloud},
                 {"pale_cloud_depth_px", r.knobs.pale_cloud_depth_px},
                 {"pale_cloud_max_warmth", r.knobs.pale_cloud_max_warmth},
                 {"growth_pale", r.knobs.growth_pale},
                 {"growth_pale_band", r.knobs.growth_pale_band},
                 {"dark_blue_with_lidar", r.knobs.dark_blue_with_lidar},
                 {"sky_ring", r.knobs.sky_ring},
                 {"sky_ring_margin", r.knobs.sky_ring_margin},
                 {"sky_ring_measured", r.knobs.sky_ring_measured},
                 {"sky_ring_max_step", Number(r.knobs.sky_ring_max_step)},
                 {"thin_dark_lines", r.knobs.thin_dark_lines},
                 {"thin_dark_min_contrast", Number(r.knobs.thin_dark_min_contrast)},
                 {"margin_growth", r.knobs.margin_growth},
                 {"margin_growth_bloom", r.knobs.margin_growth_bloom},
                 {"sky_speckles", r.knobs.sky_speckles},
                 {"sky_speckles_max_px", r.knobs.sky_speckles_max_px},
                 {"solid_edge_growth", r.knobs.solid_edge_growth},
                 {"solid_edge_max_depth_px", r.knobs.solid_edge_max_depth_px},
                 {"city_bloom_needs_source", r.knobs.city_bloom_needs_source},
                 {"unobserved_with_city", r.knobs.unobserved_with_city},
                 {"unobserved_city_allowance_m", Number(r.knobs.unobserved_city_allowance_m)},
                 {"unscanned_city_band", r.knobs.unscanned_city_band},
                 {"unscanned_city_band_m", Number(r.knobs.unscanned_city_band_m)},
                 {"volume_hulls", r.knobs.volume_hulls},
                 {"volume_hull_tolerance_m", Number(r.knobs.volume_hull_tolerance_m)},
                 {"city_bloom_clipped_sky", r.knobs.city_bloom_clipped_sky},
                 {"city_sun_glare_colour_sky", r.knobs.city_sun_glare_colour_sky},
                 {"city_sun_disc_must_clip", r.knobs.city_sun_disc_must_clip},
                 {"city_dark_blue_sky", r.knobs.city_dark_blue_sky},
                 {"coarse_miss_rules", r.knobs.coarse_miss_rules},
                 {"edge_rays", r.knobs.edge_rays},
                 {"lidar_voxel_m", Number(r.knobs.lidar_voxel_m)},
                 {"image_downsample", r.knobs.image_downsample},
                 {"image_downsample_by_camera", r.knobs.image_downsample_by_camera}}},
               {"resources",
                {{"peak_rss_mb", Number(r.resources.peak_rss_mb)},
                 {"cpu_user_s", Number(r.resources.cpu_user_s)},
                 {"cpu_system_s", Number(r.resources.cpu_system_s)},
                 {"measured", "getrusage(RUSAGE_SELF) when report.json is written"}}},
               {"dome", {{"width", r.dome_width_px},
                         {"height", r.dome_height_px},
                         {"observed_pixels", r.observed_dome_pixels},
                         {"filled_pixels", r.filled_dome_pixels},
                         {"fill_scale", Vec(r.fill_scale)}}},
               {"seams", SeamsJson(r.seams)},
               {"pixel_stride", r.pixel_stride_px},
               {"sun",
                {{"time_utc", r.sun.time_utc},
                 {"zenith_deg", Number(r.sun.zenith_deg)},
                 {"azimuth_deg", Number(r.sun.azimuth_deg)},
                 {"direction_enu", Vec(r.sun.direction_enu)},
                 {"algorithm", "NREL SPA at the manifest's origin and time"}}},
               {"units", "relative radiance: DN / (white_balance * exposure_s * gain * flat_field)"},
               {"model", r.model.name.empty() ? json(nullptr) : ModelJson(r.model)},
               {"images", images},
               {"timings_ms", timings},
               {"warnings", r.warnings},
               {"outputs", r.outputs}};
  return root.dump(2) + "\n";
}

}  // namespace skydome
