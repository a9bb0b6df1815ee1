// `skydome run`: one segment end to end (docs/pipeline.md); the stages live in fusion/.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_downsample.hpp"
#include "skydome/fusion/reconstruction.hpp"

namespace skydome::cli {
namespace {

struct RunArgs {
  std::string manifest;
  std::string out;
  std::string preset = "balanced";
  std::string masks;
  std::string geometry = "both";
  int threads = 0;
  bool no_read_ahead = false;
  bool image_batches = false;
  bool serial_fits = false;
  bool no_share_flat_fields = false;
  // Unset: the preset's value (docs/performance.md).
  std::optional<int> dome_height_px;
  std::optional<int> pixel_stride_px;
  std::optional<int> fit_max_per_cell;
  std::optional<int> fit_sparse_samples;
  std::string fit_starts;
  std::optional<int> selection_folds;
  std::optional<int> selection_min_heldout;
  std::optional<int> fit_bags;
  std::string fit_bags_start;
  std::optional<int> veil_refits;
  std::string veil_refit_fit;
  std::optional<bool> select_bags;
  std::optional<double> min_covered_share;
  std::optional<int> sky_edge_ramp_px;
  std::optional<double> overlap_scale;
  std::optional<double> min_blue_share;
  std::string fill_scale;
  std::string fill_blend;
  std::string selection_holdout;
  std::optional<int> rays_per_pixel;
  std::optional<int> coarse_step_px;
  std::optional<double> lidar_voxel_m;
  std::string image_downsample;
  bool cast_below_horizon = false;
  bool cast_skyless_images = false;
  bool discs_out_of_reach = false;
  bool no_unknown_growth = false;
  bool no_growth_bloom = false;
  bool growth_dim = false;
  bool no_growth_dim = false;
  bool no_margin_colour_sky = false;
  bool no_margin_colour_sky_city = false;
  bool no_growth_city = false;
  bool no_colour_sky_segment_share = false;
  std::optional<double> overcast_sky_max_spread;
  bool no_few_reliable_stand_in = false;
  std::optional<bool> thin_blue_stand_in;
  std::optional<int> thin_blue_min_cells;
  std::string thin_blue_fit;
  std::optional<double> thin_blue_min_share;
  bool pale_cloud = false;
  bool no_pale_cloud = false;
  std::optional<int> pale_cloud_depth_px;
  std::optional<double> pale_cloud_max_warmth;
  bool no_growth_pale = false;
  bool no_uncorrected_yield = false;
  bool no_clear_without_perez = false;
  bool perez_a_box = false;
  bool no_smear_correction = false;
  bool no_perez_samples_cap = false;
  std::optional<double> smear_min_z;
  std::optional<double> growth_dim_max_spread;
  std::optional<double> city_dark_max_spread;
  std::optional<double> fill_agrees_within;
  std::optional<double> fill_disagrees_beyond;
  bool no_growth_pale_band = false;
  bool no_dark_blue_lidar = false;
  bool no_sky_ring = false;
  bool sky_ring_no_margin = false;
  bool sky_ring_measured = false;
  std::optional<double> sky_ring_max_step;
  bool thin_dark_lines = false;
  bool no_thin_dark_lines = false;
  std::optional<double> thin_dark_min_contrast;
  bool no_margin_growth = false;
  bool no_margin_growth_bloom = false;
  bool sky_speckles = false;
  std::optional<int> sky_speckles_px;
  bool solid_edge = false;
  bool no_solid_edge = false;
  std::optional<int> solid_edge_depth;
  bool bloom_any_source = false;
  bool no_unobserved_city = false;
  std::optional<double> unobserved_city_allowance_m;
  bool no_unscanned_city_band = false;
  std::optional<double> unscanned_city_band_m;
  bool volume_hulls = false;
  bool no_volume_hulls = false;
  std::optional<double> volume_hull_tolerance_m;
  bool bloom_no_clipped_sky = false;
  bool sun_glare_colour_sky = false;
  bool no_sun_glare_colour_sky = false;
  bool sun_disc_must_clip = false;
  bool no_dark_blue_sky = false;
  bool exact_miss_rules = false;
  bool edge_rays = false;
  bool no_edge_rays = false;
};

// "auto" or an integer; the range is ReconstructOptions::Check's.
int ParseImageDownsample(const std::string& text) {
  if (text == "auto") return kAutoImageDownsample;
  std::size_t used = 0;
  int factor = -1;
  try {
    factor = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || used == 0 || factor == kAutoImageDownsample) {
    throw InputError("--image-downsample '" + text + "' is not auto or an integer in 1.." +
                     std::to_string(kMaxImageDownsample));
  }
  return factor;
}

// The knobs given on the command line over the preset's values.
void ApplyKnobs(const RunArgs& a, ReconstructOptions& o) {
  if (a.dome_height_px) o.dome_height_px = *a.dome_height_px;
  if (a.pixel_stride_px) o.pixel_stride_px = *a.pixel_stride_px;
  if (a.fit_max_per_cell) o.fit_max_per_cell = *a.fit_max_per_cell;
  if (a.fit_sparse_samples) o.fit_sparse_samples = *a.fit_sparse_samples;
  if (!a.fit_starts.empty()) {
    if (a.fit_starts != "all" && a.fit_starts != "clear") {
      throw InputError("--fit-starts '" + a.fit_starts + "' is not one of: all, clear");
    }
    o.fit_all_starts = a.fit_starts == "all";
  }
  if (a.selection_folds) o.selection_folds = *a.selection_folds;
  if (a.selection_min_heldout) o.selection_min_heldout = *a.selection_min_heldout;
  if (a.fit_bags) o.fit_bags = *a.fit_bags;
  if (!a.fit_bags_start.empty()) {
    if (a.fit_bags_start != "fit" && a.fit_bags_start != "starts") {
      throw InputError("--fit-bags-start '" + a.fit_bags_start + "' is not one of: fit, starts");
    }
    o.fit_bags_from_fit = a.fit_bags_start == "fit";
  }
  if (a.veil_refits) o.veil_refits = *a.veil_refits;
  if (!a.veil_refit_fit.empty()) {
    if (a.veil_refit_fit != "warm" && a.veil_refit_fit != "full") {
      throw InputError("--veil-refit-fit '" + a.veil_refit_fit + "' is not one of: warm, full");
    }
    o.veil_refit_warm = a.veil_refit_fit == "warm";
  }
  if (a.select_bags) o.select_bags = *a.select_bags;
  if (a.min_covered_share) o.min_covered_share = *a.min_covered_share;
  if (a.sky_edge_ramp_px) o.sky_edge_ramp_px = *a.sky_edge_ramp_px;
  if (a.overlap_scale) o.overlap_scale = *a.overlap_scale;
  if (a.min_blue_share) o.min_blue_share = *a.min_blue_share;
  if (!a.fill_scale.empty()) {
    if (a.fill_scale != "observed" && a.fill_scale != "none") {
      throw InputError("--fill-scale '" + a.fill_scale + "' is not one of: observed, none");
    }
    o.fill_scale_to_observed = a.fill_scale == "observed";
  }
  if (!a.fill_blend.empty()) o.fill_blend = ParseFillBlend(a.fill_blend);
  if (!a.selection_holdout.empty()) {
    if (a.selection_holdout != "sample" && a.selection_holdout != "cell") {
      throw InputError("--selection-holdout '" + a.selection_holdout + "' is not one of: sample, cell");
    }
    o.selection_by_cell = a.selection_holdout == "cell";
  }
  if (a.rays_per_pixel) o.rays_per_pixel = *a.rays_per_pixel;
  if (a.coarse_step_px) o.coarse_step_px = *a.coarse_step_px;
  if (a.lidar_voxel_m) o.lidar_voxel_m = *a.lidar_voxel_m;
  if (!a.image_downsample.empty()) o.image_downsample = ParseImageDownsample(a.image_downsample);
  if (a.cast_below_horizon) o.cast_below_horizon = true;
  if (a.cast_skyless_images) o.cast_skyless_images = true;
  if (a.discs_out_of_reach) o.discs_out_of_reach = true;
  if (a.no_unknown_growth) o.unknown_growth = false;
  if (a.no_growth_bloom) o.unknown_growth_bloom = false;
  if (a.growth_dim) o.unknown_growth_dim = true;
  if (a.no_growth_dim) o.unknown_growth_dim = false;
  if (a.growth_dim_max_spread) o.unknown_growth_dim_max_spread = *a.growth_dim_max_spread;
  if (a.city_dark_max_spread) o.city_dark_max_spread = *a.city_dark_max_spread;
  if (a.fill_agrees_within) o.fill_agrees_within = *a.fill_agrees_within;
  if (a.fill_disagrees_beyond) o.fill_disagrees_beyond = *a.fill_disagrees_beyond;
  if (a.no_margin_colour_sky) o.margin_colour_sky = false;
  if (a.no_margin_colour_sky_city) o.margin_colour_sky_city = false;
  if (a.no_growth_city) o.growth_city = false;
  if (a.no_colour_sky_segment_share) o.colour_sky_segment_share = false;
  if (a.overcast_sky_max_spread) o.colour_sky_max_spread = *a.overcast_sky_max_spread;
  if (a.no_few_reliable_stand_in) o.stand_in_few_reliable = false;
  if (a.thin_blue_stand_in) o.stand_in_thin_reliable_blue = *a.thin_blue_stand_in;
  if (a.thin_blue_min_cells) o.thin_blue_min_cells = *a.thin_blue_min_cells;
  if (a.thin_blue_min_share) o.thin_blue_min_blue_share = *a.thin_blue_min_share;
  if (!a.thin_blue_fit.empty()) {
    if (a.thin_blue_fit != "pool" && a.thin_blue_fit != "others") {
      throw InputError("--thin-blue-fit '" + a.thin_blue_fit + "' is not one of: pool, others");
    }
    o.thin_blue_keep_reliable = a.thin_blue_fit == "pool";
  }
  if (a.pale_cloud) o.pale_cloud = true;
  if (a.no_pale_cloud) o.pale_cloud = false;
  if (a.pale_cloud_depth_px) o.pale_cloud_depth_px = *a.pale_cloud_depth_px;
  if (a.pale_cloud_max_warmth) o.pale_cloud_max_warmth = *a.pale_cloud_max_warmth;
  if (a.no_growth_pale) o.growth_pale = false;
  if (a.no_uncorrected_yield) o.uncorrected_images_yield = false;
  if (a.no_clear_without_perez) o.clear_without_perez = false;
  if (a.perez_a_box) o.perez_a_box = true;
  if (a.no_smear_correction) o.smear_correction = false;
  if (a.no_perez_samples_cap) o.perez_samples_within_cells_cap = false;
  if (a.smear_min_z) o.smear_min_significance = *a.smear_min_z;
  if (a.no_growth_pale_band) o.growth_pale_band = false;
  if (a.no_dark_blue_lidar) o.dark_blue_with_lidar = false;
  if (a.no_sky_ring) o.sky_ring = false;
  if (a.sky_ring_no_margin) o.sky_ring_margin = false;
  if (a.sky_ring_measured) o.sky_ring_measured = true;
  if (a.sky_ring_max_step) o.sky_ring_max_step = *a.sky_ring_max_step;
  if (a.thin_dark_lines) o.thin_dark_lines = true;
  if (a.no_thin_dark_lines) o.thin_dark_lines = false;
  if (a.thin_dark_min_contrast) o.thin_dark_min_contrast = *a.thin_dark_min_contrast;
  if (a.no_margin_growth) o.margin_growth = false;
  if (a.no_margin_growth_bloom) o.margin_growth_bloom = false;
  if (a.sky_speckles) o.sky_speckles = true;
  if (a.sky_speckles_px) o.sky_speckles_max_px = *a.sky_speckles_px;
  if (a.solid_edge) o.solid_edge_growth = true;
  if (a.no_solid_edge) o.solid_edge_growth = false;
  if (a.solid_edge_depth) o.solid_edge_max_depth_px = *a.solid_edge_depth;
  if (a.bloom_any_source) o.city_bloom_needs_source = false;
  if (a.no_unobserved_city) o.unobserved_with_city = false;
  if (a.unobserved_city_allowance_m) o.unobserved_city_allowance_m = *a.unobserved_city_allowance_m;
  if (a.no_unscanned_city_band) o.unscanned_city_band = false;
  if (a.unscanned_city_band_m) o.unscanned_city_band_m = *a.unscanned_city_band_m;
  if (a.volume_hulls) o.volume_hulls = true;
  if (a.no_volume_hulls) o.volume_hulls = false;
  if (a.volume_hull_tolerance_m) o.volume_hull_tolerance_m = *a.volume_hull_tolerance_m;
  if (a.bloom_no_clipped_sky) o.city_bloom_clipped_sky = false;
  if (a.sun_glare_colour_sky) o.city_sun_glare_colour_sky = true;
  if (a.no_sun_glare_colour_sky) o.city_sun_glare_colour_sky = false;
  if (a.sun_disc_must_clip) o.city_sun_disc_must_clip = true;
  if (a.no_dark_blue_sky) o.city_dark_blue_sky = false;
  if (a.exact_miss_rules) o.coarse_miss_rules = false;
  if (a.edge_rays) o.edge_rays = true;
  if (a.no_edge_rays) o.edge_rays = false;
}

void Run(const RunArgs& a) {
  ReconstructOptions options = ReconstructOptions::FromPreset(ParsePreset(a.preset));
  // Unset: the run resolves the contract's default (fused where the manifest lists geometry).
  if (!a.masks.empty()) options.masks = ParseMaskSource(a.masks);
  options.geometry = ParseGeometrySources(a.geometry, "--geometry");
  options.threads = a.threads;
  options.read_ahead = !a.no_read_ahead;
  options.image_pipeline = !a.image_batches;
  options.parallel_fits = !a.serial_fits;
  options.share_flat_fields = !a.no_share_flat_fields;
  ApplyKnobs(a, options);
  options.Check();
  const auto progress = [](const std::string& line) { std::cerr << line << "\n"; };
  Reconstruction rec = ReconstructSegment(a.manifest, options, progress);
  WriteReconstruction(a.out, rec, progress);
  if (!rec.ok()) throw ProcessingError(rec.report.failure + " (report: " + a.out + "/report.json)");
  std::cout << "wrote " << a.out << "/dome.exr (" << rec.report.dome_width_px << " x "
            << rec.report.dome_height_px << "), sky model " << rec.report.model.name << "; "
            << a.out << "/report.json\n";
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Reconstruct the sky dome of a segment: dome.exr, coverage.exr, report.json, masks/");
  cmd->add_option("segment", args->manifest, "The segment manifest (segment.json)")->required();
  cmd->add_option("-o,--out", args->out, "Output folder (created; same-named entries replaced)")
      ->required();
  cmd->add_option("--preset", args->preset, "fast, balanced (default) or accurate");
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores); outputs do not depend on it");
  cmd->add_flag("--no-read-ahead", args->no_read_ahead,
                "Scheduling (same outputs): load the geometry first, then the flat-fields and images, instead of "
                "reading them beside the load");
  cmd->add_flag("--image-batches", args->image_batches,
                "Scheduling (same outputs): the images in batches of --threads, each waiting for its slowest, "
                "instead of a pipeline");
  cmd->add_flag("--serial-fits", args->serial_fits,
                "Scheduling (same outputs): the Perez bags' fits one after the other instead of side by side");
  cmd->add_flag("--no-share-flat-fields", args->no_share_flat_fields,
                "Same outputs: decode each camera's flat-field file even where another camera's holds the same bytes");
  cmd->add_option("--masks", args->masks,
                  "colour (the colour tests alone) or fused (with geometry; default where the "
                  "manifest lists geometry)");
  cmd->add_option("--geometry", args->geometry,
                  "with fused masks: lidar (point clouds), city (meshes) or both (default)")
      ->check(CLI::IsMember({"lidar", "city", "both"}));
  cmd->add_option("--dome-height", args->dome_height_px,
                  "Dome height, px (width 2 x height), 8..8192; default 512");
  cmd->add_option("--pixel-stride", args->pixel_stride_px,
                  "Every N-th pixel in x and y is a sky sample, 1..64 (balanced 1)");
  cmd->add_option("--fit-per-cell", args->fit_max_per_cell,
                  "Fit samples kept per equal-area dome cell (512 cells), 1..4096 (balanced 16)");
  cmd->add_option("--fit-sparse-samples", args->fit_sparse_samples,
                  "Where the sky covers few dome cells, raise --fit-per-cell (to at most 16) until the fit can hold "
                  "this many samples; 0..65536, 0 = off (fast 1024, balanced and accurate 0)");
  cmd->add_option("--fit-starts", args->fit_starts,
                  "Perez starts: all (16) or clear (4: default-clear, CIE 11-13); balanced all");
  cmd->add_option("--selection-folds", args->selection_folds,
                  "Model selection scored on 1 split (a quarter of the fit samples held back) or "
                  "on 4 folds (every sample held back once); balanced 1");
  cmd->add_option("--selection-min-heldout", args->selection_min_heldout,
                  "With 1 split, take the 4 folds where the split would hold back fewer than N "
                  "samples, 0..100000 (0: never; every preset 50)");
  cmd->add_option("--fit-bags", args->fit_bags,
                  "The Perez sky as the mean of N fits on disjoint even subsamples of its samples, "
                  "1..16 (1: one fit on all; balanced 4)");
  cmd->add_option("--fit-bags-start", args->fit_bags_start,
                  "Where the bags' fits start: from the fit on all the samples (fit) or from the "
                  "--fit-starts (starts, the default)");
  cmd->add_option("--veil-refits", args->veil_refits,
                  "Where the fit takes the veiled images' samples (no reliable image): rounds of their "
                  "veil offsets and the model fitted again without them, 0..16 (0: fit then offset; balanced and accurate 3)");
  cmd->add_option("--veil-refit-fit", args->veil_refit_fit,
                  "The veil rounds after the first refit the chosen Perez sky from its own parameters "
                  "(warm, balanced) or redo the whole model choice (full, accurate)");
  cmd->add_option("--select-bags", args->select_bags,
                  "The model selection scores Perez as the mean of --fit-bags fits on its training "
                  "share, as the dome uses it (true/false; default false)");
  cmd->add_option("--selection-holdout", args->selection_holdout,
                  "Model selection holds back single samples (sample, default) or whole dome "
                  "cells (cell)");
  cmd->add_option("--min-covered-share", args->min_covered_share,
                  "A dome pixel is observed when the images cover at least this share of its solid "
                  "angle, else filled from the model; 0..1, 0 = the older rule (5 % of the median "
                  "weight, the default)");
  cmd->add_option("--sky-edge-ramp", args->sky_edge_ramp_px,
                  "The sky pixels' weight in the dome ramps up over this many pixels from the edge "
                  "of each image's sky (d / (N + 1) at distance d <= N), full beyond; 0..16, 0 = off");
  cmd->add_option("--min-blue-share", args->min_blue_share,
                  "Perez is offered only where blue sky is at least this share of the sky pixels (else the sky is taken as "
                  "overcast); 0..1 (default 0.1)");
  cmd->add_flag("--no-perez-samples-cap", args->no_perez_samples_cap,
                "Perez needs 60 reliable blue-sky fit samples whatever --fit-per-cell (default: at most what 12 cells hold "
                "at --fit-per-cell each, 48 for fast)");
  cmd->add_flag("--no-smear-correction", args->no_smear_correction,
                "Leave each image's vertical smear in (default: measured on its sky and taken out where it stands 4 "
                "standard errors above 0; docs/images.md)");
  cmd->add_option("--smear-min-z", args->smear_min_z,
                  "The vertical smear is taken out where it stands at least this many standard errors above 0 (1..100, "
                  "default 3.5)");
  cmd->add_flag("--perez-a-box", args->perez_a_box,
                "Keep the Perez fit's a >= -1 as a box, the fit of sessions 1 to 18 (default: the zenith's gradation "
                "1 + a exp(b) >= 0.139, which allows the a < -1 of published clear skies; docs/perez_fit.md)");
  cmd->add_flag("--no-clear-without-perez", args->no_clear_without_perez,
                "Where Perez is not offered (too few blue-sky samples or cells), score the scale models on all sky as "
                "under a deck (default: on the blue sky, with their veil twins, where it is at least half of the sky pixels)");
  cmd->add_option("--overlap-scale", args->overlap_scale,
                  "Where images overlap and disagree, an image this much (relative) further from the "
                  "sky model than the nearest one counts half; 0..1, 0 = the plain weighted mean");
  cmd->add_flag("--no-uncorrected-yield", args->no_uncorrected_yield,
                "An affected image whose veil could not be estimated (too little blue sky of its own) adds its sky to "
                "the dome like any other (default: only where no reliable or corrected image sees the sky)");
  cmd->add_option("--fill-scale", args->fill_scale,
                  "The model that fills the dome's holes: scaled per channel to the observed sky's "
                  "mean (observed) or as fitted (none)");
  cmd->add_option("--fill-blend", args->fill_blend,
                  "Where the observed sky and the filling model are blended at its edge: on both "
                  "sides (both), in the holes only (outside: every observed pixel its observed "
                  "mean), or on both sides only where the model agrees with the sky seen round the "
                  "pixel (adaptive, the default)");
  cmd->add_option("--fill-agree-within", args->fill_agrees_within,
                  "--fill-blend adaptive: the model agrees where every channel's observed-to-model ratio round the pixel "
                  "lies within [1/A, A] (default 1.05)");
  cmd->add_option("--fill-disagree-beyond", args->fill_disagrees_beyond,
                  "--fill-blend adaptive: the model disagrees where a channel's ratio lies beyond [1/B, B] (default 1.15; "
                  "1 < A < B)");
  cmd->add_option("--rays-per-pixel", args->rays_per_pixel,
                  "Fused masks: sub-pixel rays per pixel, 1, 4 or 9 (balanced 1)");
  cmd->add_option("--coarse-step", args->coarse_step_px,
                  "Fused masks: cast every N-th pixel, then refine near label boundaries; "
                  "1..32, 1 = every pixel (balanced 4)");
  cmd->add_option("--lidar-voxel", args->lidar_voxel_m,
                  "Fused masks: lidar thinned to one point per voxel of this edge, metres, before "
                  "the discs are made; 0..1, 0 = every point (fast 0.1, balanced 0.05, accurate 0)");
  cmd->add_option("--image-downsample", args->image_downsample,
                  "Process every image at 1/N of its size (one pixel of each N x N block; masks written "
                  "at full size); 1..8, or auto: per camera, about two processed pixels per dome "
                  "row (fast and balanced auto, accurate 1)");
  cmd->add_flag("--cast-below-horizon", args->cast_below_horizon,
                "Fused masks: cast the pixels below the horizon too (off: no rays for them)");
  cmd->add_flag("--cast-skyless-images", args->cast_skyless_images,
                "Fused masks: cast images with no sky in view too (off: none for them)");
  cmd->add_flag("--discs-out-of-reach", args->discs_out_of_reach,
                "Fused masks: make discs for the lidar points below every cast ray's reach too "
                "(off: the ground and lower floors below the cameras get none)");
  cmd->add_flag("--no-unknown-growth", args->no_unknown_growth,
                "Fused masks: leave the pixels the geometry cannot tell to the colour alone (off: "
                "those plausibly sky and joined smoothly to the geometry's open sky are sky)");
  cmd->add_flag("--no-growth-bloom", args->no_growth_bloom,
                "Fused masks with lidar: keep the bloom out of the sky grown into the unknown (off: "
                "bloom joined smoothly to the open sky is sky not measured)");
  cmd->add_flag("--growth-dim", args->growth_dim,
                "Fused masks with lidar: the sky grown into the unknown takes dim smooth sky too, down to half "
                "the image's open sky where its 3x3 neighbourhood is smooth (the default; off: the 0.7 floor)");
  cmd->add_flag("--no-growth-dim", args->no_growth_dim, "Fused masks with lidar: the sky grown into the unknown keeps the 0.7 brightness floor "
                "(no dim smooth sky; the default takes it)");
  cmd->add_option("--growth-dim-max-spread", args->growth_dim_max_spread,
                  "Fused masks with lidar: the dim smooth sky's bar, the 3x3 spread (max - min) / max of its brightest "
                  "channel at most this; 0..1 (default 0.07)");
  cmd->add_option("--city-dark-max-spread", args->city_dark_max_spread,
                  "Fused masks with the city model alone: a pixel eq. 1 called dark is sky under the model's open sky "
                  "only where its 3x3 spread (max - min) / max of the brightest channel is at most this, or two thirds of its "
                  "7 x 7 window vote sky; 0..1, 0 = off (default 0.07)");
  cmd->add_flag("--pale-cloud", args->pale_cloud,
                "Fused masks with lidar: under open sky, a bright pixel that failed eq. 1's ratio is sky where "
                "it passes the warmth bar (a pale sunlit cloud), whatever its ratio, --pale-cloud-depth-px inside the "
                "open sky (the default; off: the ratio at most 0)");
  cmd->add_flag("--no-pale-cloud", args->no_pale_cloud, "Fused masks with lidar: under open sky a bright pixel that failed eq. 1's ratio stays out "
                "unless its ratio is at most 0 (no pale sunlit cloud; the default takes it)");
  cmd->add_option("--pale-cloud-depth-px", args->pale_cloud_depth_px,
                  "Fused masks with lidar, --pale-cloud: only this many pixels or more inside the open sky "
                  "(a lit wall the discs missed lies at its edge); 0..1024, 0 = every depth (default 10)");
  cmd->add_option("--pale-cloud-max-warmth", args->pale_cloud_max_warmth,
                  "Fused masks with lidar: that deep inside the open sky, the warmth bar (R - B) / max in place of "
                  "0.15 (sunlit cloud reaches 0.20); -1..1 (default 0.20)");
  cmd->add_flag("--no-growth-pale", args->no_growth_pale,
                "Fused masks with lidar and a city model: the sky grown into the unknown keeps eq. 1's ratio "
                "(off: a pale failure of the ratio joined smoothly to the open sky is sky)");
  cmd->add_flag("--no-growth-pale-band", args->no_growth_pale_band,
                "Fused masks with lidar and a city model: the sky grown into the unknown does not cross the open "
                "sky's band where the pale overturn does not act (default: pale cloud there joined smoothly to "
                "the deep open sky is sky)");
  cmd->add_flag("--no-dark-blue-lidar", args->no_dark_blue_lidar,
                "Fused masks with lidar: blue sky under the open sky's brightness share stays out (default: "
                "blue, at least 0.2 of the open sky, in a component of 1 % of the image: sky not measured)");
  cmd->add_flag("--no-sky-ring", args->no_sky_ring,
                "Fused masks with lidar and a city model: the bloom ring under the unknown and the margin stays "
                "as the colour said (default: the ring of a clipped blob whose surround the fused mask calls sky, "
                "85 % of the pixels beyond it that the geometry leaves to the colour, is sky not measured)");
  cmd->add_flag("--sky-ring-no-margin", args->sky_ring_no_margin,
                "Fused masks with lidar and a city model: the ring rule (--no-sky-ring) leaves the safety margin out");
  cmd->add_option("--sky-ring-max-step", args->sky_ring_max_step,
                  "Fused masks with lidar and a city model: the ring rule's largest step between two ring pixels, "
                  "share of the larger brightest channel; 0..1, 0 = any (default 0.3)");
  auto* thin_dark = cmd->add_flag("--thin-dark-lines", args->thin_dark_lines,
                                  "Fused masks: sky the rules made against the colour stays as the colour said on a thin "
                                  "dark line, darker than the sky on both sides (a cable or mast neither source holds; "
                                  "the default)");
  cmd->add_flag("--no-thin-dark-lines", args->no_thin_dark_lines,
                "Fused masks: the thin dark line rule off (sky the rules made on a cable or mast stays sky)")
      ->excludes(thin_dark);
  cmd->add_option("--thin-dark-contrast", args->thin_dark_min_contrast,
                  "Fused masks: the thin dark line rule's contrast against the darker side, 0..1 exclusive "
                  "(default 0.25)");
  cmd->add_flag("--no-margin-growth", args->no_margin_growth,
                "Fused masks with lidar and a city model: the safety margin's colour failures stay not sky "
                "(default: those that pass the plausibility and join the fused sky through steps of at most "
                "5 % are sky not measured)");
  cmd->add_flag("--no-margin-growth-bloom", args->no_margin_growth_bloom,
                "Fused masks with lidar and a city model: the margin growth (--no-margin-growth) leaves the bloom out");
  cmd->add_flag("--sky-speckles", args->sky_speckles,
                "Fused masks with lidar and a city model: 8-connected islands of at most --sky-speckles-px refused "
                "pixels that the fused sky encloses are sky not measured (default: off)");
  cmd->add_option("--sky-speckles-px", args->sky_speckles_px,
                  "Fused masks with lidar and a city model: the largest island the speckle rule takes, pixels; "
                  "1..1024 (default 4)");
  auto* solid_edge = cmd->add_flag("--solid-edge", args->solid_edge,
                                   "Fused masks with lidar and a city model: the bloom at most --solid-edge-depth px "
                                   "inside a building's silhouette that is like the sky beside it and joins the fused "
                                   "sky through steps of at most 5 % is sky not measured (the default; kept for scripts)");
  cmd->add_flag("--no-solid-edge", args->no_solid_edge,
                "Fused masks with lidar and a city model: the building's silhouette stays not sky to its edge")
      ->excludes(solid_edge);
  cmd->add_option("--solid-edge-depth", args->solid_edge_depth,
                  "Fused masks with lidar and a city model: how far inside the silhouette --solid-edge reaches, "
                  "pixels; 0..255 (default 8)");
  cmd->add_flag("--sky-ring-measured", args->sky_ring_measured,
                "Fused masks with lidar and a city model: the ring rule's pixels are measured sky (cloud), in the "
                "fit and the dome (default: sky not measured)");
  cmd->add_flag("--no-margin-colour-sky", args->no_margin_colour_sky,
                "Fused masks with lidar: the safety margin is not sky, whatever the colour says (default: "
                "the colour's sky in the margin is sky not measured, in the mask and out of the fit)");
  cmd->add_flag("--no-margin-colour-sky-city", args->no_margin_colour_sky_city,
                "Fused masks with the city model alone: its safety margin is not sky, whatever the colour says "
                "(default: the colour's sky there is sky not measured, as with lidar)");
  cmd->add_flag("--no-growth-city", args->no_growth_city,
                "Fused masks with the city model alone: no sky grown into the unknown (default: grown from the "
                "open sky the city-alone checks took, as with lidar; the measured growth only, not the bloom)");
  cmd->add_option("--overcast-sky-max-spread", args->overcast_sky_max_spread,
                  "Fused masks, overcast regime: where the geometry lets the colour decide, its sky is not sky where the "
                  "3x3 spread (max - min) / max of the brightest channel among its sky is above this; 0..1, 0 = off (default 0.15)");
  cmd->add_flag("--no-colour-sky-segment-share", args->no_colour_sky_segment_share,
                "Fused masks, overcast regime: keep the colour's sky where the geometry lets the colour decide "
                "(unknown, foliage, margin) however far below the segment's sky (default: below "
                "open_sky_min_segment_share of it, 0.2, it is not sky: a wall under the deck)");
  cmd->add_flag("--no-few-reliable-stand-in", args->no_few_reliable_stand_in,
                "Overcast regime: fit the all-sky models (CIE, uniform) on the reliable images' sky samples however "
                "few (default: with fewer than 60 of them or in fewer than 12 dome cells every image's samples "
                "stand in)");
  cmd->add_option("--thin-blue-stand-in", args->thin_blue_stand_in,
                  "Where the reliable images' blue sky is too thin for the dome (under 60 fit samples or in under "
                  "--thin-blue-min-cells dome cells) and all images' blue sky is not, fit on every image's blue sky as "
                  "with no reliable image (true/false; default true)");
  cmd->add_option("--thin-blue-min-cells", args->thin_blue_min_cells,
                  "With --thin-blue-stand-in: the reliable blue sky is too thin in fewer than this many of the 512 "
                  "dome cells, 1..512 (default 64, an eighth of the hemisphere)");
  cmd->add_option("--thin-blue-fit", args->thin_blue_fit,
                  "With --thin-blue-stand-in: fit on the other images' blue sky alone, as with no reliable image "
                  "(others, default) or on every image's with the reliable sliver (pool)");
  cmd->add_option("--thin-blue-min-share", args->thin_blue_min_share,
                  "With --thin-blue-stand-in: only where blue sky is at least this share of the sky pixels, 0..1 "
                  "(default 0.5: under broken cloud the clouds are the sky the model fills)");
  cmd->add_flag("--bloom-any-source", args->bloom_any_source,
                "Fused masks, city model alone: take the bloom under the model's open sky around any "
                "clipped pixel (off: only around the sun's glare, what the model calls solid, and clipped sky)");
  cmd->add_flag("--no-unobserved-city", args->no_unobserved_city,
                "Fused masks, lidar and city model: take the model's empty ground in the scanner's "
                "shadow as observed (off: it is not; models drop buildings)");
  cmd->add_option("--unobserved-city-allowance-m", args->unobserved_city_allowance_m,
                  "Fused masks, lidar and city model: a building the model dropped is taken as at most "
                  "this many metres taller than the tallest one the two sources know nearby; 0..200 "
                  "(default 20)");
  cmd->add_flag("--no-unscanned-city-band", args->no_unscanned_city_band,
                "Fused masks, lidar and city model: let the model's height vouch for a miss beside its walls "
                "over a scan that stands out of the model and whose top the scanner did not see (off: "
                "unknown up to the model's height plus --unscanned-city-band-m; a balcony the model lacks)");
  cmd->add_option("--unscanned-city-band-m", args->unscanned_city_band_m,
                  "Fused masks, lidar and city model: how far above the model's height such a miss stays "
                  "unknown; 0..20 (default 1)");
  cmd->add_flag("--volume-hulls", args->volume_hulls,
                "Fused masks with lidar: a miss is inside a scanned wall only where it passes through the "
                "wall's points (their hull in each 1 m cell), not beside them (off: anywhere in the cell; "
                "closes a sky slit between two facades); the default since session 16");
  cmd->add_flag("--no-volume-hulls", args->no_volume_hulls,
                "Fused masks with lidar: the volume rule on the walls' whole 1 m cells (the default before "
                "session 16)");
  cmd->add_option("--volume-hull-tolerance-m", args->volume_hull_tolerance_m,
                  "With --volume-hulls: how near a wall's hull a miss still counts as inside it; 0..1 "
                  "(default 0.1)");
  cmd->add_flag("--bloom-no-clipped-sky", args->bloom_no_clipped_sky,
                "Fused masks, city model alone: do not take the bloom around a clipped blob surrounded by "
                "sky (session 9's rule: only around the sun's glare and what the model calls solid)");
  cmd->add_flag("--sun-glare-colour-sky", args->sun_glare_colour_sky,
                "Fused masks, city model alone: the sun explains a clipped blob's bloom only where the colour's "
                "own sky surrounds the blob (a wall the model lacks, the sun behind it, glints in a refused wall)");
  cmd->add_flag("--no-sun-glare-colour-sky", args->no_sun_glare_colour_sky,
                "Fused masks, city model alone: every clipped blob within the glare angle of the sun explains "
                "its bloom (session 9's rule)");
  cmd->add_flag("--sun-disc-must-clip", args->sun_disc_must_clip,
                "Fused masks, city model alone: the sun explains no glare in an image where its disc lies "
                "under the model's open sky unclipped (something the model lacks hides it)");
  cmd->add_flag("--no-dark-blue-sky", args->no_dark_blue_sky,
                "Fused masks, city model alone: do not take the dark blue sky beside a bright cloud that "
                "only the brightness share refused (session 10's rule)");
  cmd->add_flag("--exact-miss-rules", args->exact_miss_rules,
                "Fused masks: decide the wall march and trust rules of every all-miss pixel "
                "(off: coarse-to-fine with --coarse-step)");
  cmd->add_flag("--edge-rays", args->edge_rays,
                "Fused masks, --rays-per-pixel 1: cast the 4 sub-rays again at the pixels where the centre "
                "rays' solidity changes, and label those pixels as 4 rays would (balanced's default)");
  cmd->add_flag("--no-edge-rays", args->no_edge_rays,
                "Fused masks: one ray per pixel decides every pixel, edges included (fast's and accurate's default)");
  cmd->callback([args] { Run(*args); });
}

}  // namespace skydome::cli
