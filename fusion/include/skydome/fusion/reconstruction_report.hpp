#pragma once
// What `skydome run` tells about a segment (OUT/report.json): a plain record, serialised by
// ReportJson (reconstruction.hpp). docs/pipeline.md lists the keys.
#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace skydome {

/// The sun by SPA at the segment's origin and time.
struct SunReport {
  std::string time_utc;
  double zenith_deg = 0;
  double azimuth_deg = 0;
  Eigen::Vector3d direction_enu = Eigen::Vector3d::UnitZ();
};

/// One channel of the chosen model: its parameters (named) and their standard deviations.
struct ModelChannelReport {
  std::vector<std::string> names;   ///< e.g. Lz, a, b, c, d, e
  std::vector<double> values;
  std::vector<double> standard_deviations;  ///< same order; 0 where unknown
  /// Row-major covariance of `values` (names.size()^2), empty when not computed.
  std::vector<double> covariance;
  bool covariance_ok = false;
  double rms_relative = 0;  ///< weighted RMS of (model - observed) / observed on the fit samples
  int sample_count = 0;
  int iterations = 0;
  bool converged = false;
  double final_cost = 0;
  std::string start_name;
};

/// One candidate of the model selection (skydome/model_selection.hpp) and its score.
struct ModelCandidateReport {
  std::string name;  ///< "uniform", "cie:N", "perez", "perez+veil"
  int parameter_count = 0;
  int heldout_count = 0;
  double heldout_rms_relative = 0;
  double bic = 0;
};

/// Fused masks: the open sky the geometry saw and how much of it clipped; when most of it did, the
/// model is raised to meet the clipped pixels' stored values (skydome/sky/clipped_sky.hpp) and the
/// dome is a lower bound (`lifted`).
struct ClippedSkyReport {
  bool checked = false;  ///< false: colour masks, no geometry to say where the sky clipped
  long long open_sky_pixels = 0;
  long long clipped_pixels = 0;
  double clipped_share = 0;
  int samples = 0;
  Eigen::Vector3d below_share = Eigen::Vector3d::Zero();  ///< per channel, before any lift
  Eigen::Vector3d lift = Eigen::Vector3d::Ones();         ///< per channel, the factor applied
  bool lifted = false;
  /// Only a model that stands for all of the sky (scored on all sky samples: overcast, too
  /// little blue) is bounded by its clipped pixels; a blue-sky model lies below bright clouds.
  std::string note;
};

/// Every guard that acted on the way to the model (issue 6), so that no clamp is silent: report.json
/// `model.guards`.
struct ModelGuardReport {
  /// The Perez fit's samples closer to the horizon than perez.hpp's guard (evaluated at the guard).
  int horizon_guard_samples = 0;
  /// Sky-row pixels of the dome where the chosen model is evaluated at the horizon guard (0 for a
  /// model without a gradation term: uniform, Moon and Spencer's overcast, CIE types with a = 0).
  long long horizon_guard_pixels = 0;
  /// The chosen Perez fit's shape parameters at a box bound, per channel R, G, B.
  std::array<std::vector<std::string>, 3> parameters_at_bound;
  /// The chosen Perez fit's indicatrix points below the positivity floor (the penalty active).
  std::array<int, 3> positivity_penalty_points{};
  /// Negative and non-finite values met on the dome grid's sky rows by any model the selection
  /// chose, before anything made them positive; a model that has any is refused (`refused`), so
  /// the dome never holds them.
  long long negative_model_values = 0;
  long long negative_model_pixels = 0;
  long long non_finite_model_values = 0;
  double most_negative_model_value = 0;
  /// One line per refused model: its name and what it met.
  std::vector<std::string> refused;
  ClippedSkyReport clipped_sky;
};

struct ModelReport {
  /// "perez", "cie:N" (a CIE standard sky by the model selection), "uniform", or "cie_overcast"
  /// (Moon and Spencer's (1 + 2 cos theta) / 3) when the selection cannot run.
  std::string name;
  std::string description;
  /// Why this model (and not Perez, when not): one line.
  std::string reason;
  std::array<ModelChannelReport, 3> channels;  ///< R, G, B
  int fit_samples = 0;   ///< samples the model was fitted on (after subsampling)
  int fit_cells = 0;     ///< distinct subsampling cells they fall in
  int fit_per_cell = 0;  ///< the cap per cell the fit's samples were thinned to (FitMaxPerCell)
  /// Perez fits averaged into the model (ReconstructOptions::fit_bags); 0: the one fit whose
  /// parameters `channels` gives.
  int fit_bags = 0;
  /// Rounds of veil offsets and refit run (ReconstructOptions::veil_refits; fewer than asked when
  /// the offsets stopped moving or the fit took no affected sample), and the offsets the model
  /// was last fitted with, per image index.
  int veil_refits_run = 0;
  std::map<int, std::array<double, 3>> veil_refit_offsets;
  double blue_share = 0;  ///< blue-sky pixels / sky pixels over all images
  std::string fit_text;   ///< the fit's own human-readable report (PerezFitResult::Report)
  std::vector<std::string> warnings;  ///< the fit's (PerezFitResult::Warnings)
  /// Every model the selection tried, simplest first, and the samples they were scored on
  /// ("blue sky" or "all sky"); empty when the selection could not run (see reason).
  std::vector<ModelCandidateReport> candidates;
  std::string scored_on;
  ModelGuardReport guards;
};

struct VeilReport {
  bool applied = false;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();          ///< relative radiance, R G B
  Eigen::Vector3d standard_error = Eigen::Vector3d::Zero();  ///< same units
  int sample_count = 0;
  std::string note;  ///< why not applied, when not
  /// Corrected sample values (one per channel) that fell below zero and were read as zero: the
  /// offset is above the darkest sky of the image. Said in the image's warnings when > 0.
  long long clamped_values = 0;
  /// Channels whose mean offset came out negative (the blue sky darker than the model): a veil
  /// only adds light, so their applied offset is 0 (docs/pipeline.md, the veil stage).
  int negative_channels = 0;
};

/// The vertical smear measured in an image and taken out (VerticalSmearEstimate, docs/images.md).
struct SmearReport {
  bool estimated = false;  ///< false: --no-smear-correction, or no sky to measure it on
  bool applied = false;    ///< significant, so taken out before the masks' radiance is used
  double per_column_sum = 0;
  double standard_error = 0;
  int column_pairs = 0;
  long long clamped_values = 0;  ///< corrected values that fell below zero and were read as zero
};

struct ImageReport {
  std::string file;    ///< as the manifest writes it
  std::string camera;
  std::string mask_file;  ///< relative to OUT, e.g. masks/images/left_000.png; empty if skipped
  bool processed = false;  ///< false: skipped (unreadable), see warnings
  /// Sun not in the camera's front hemisphere (angle to the optical axis > 90 deg). For an
  /// equirectangular camera reliability is per direction and this is false.
  bool reliable = false;
  /// Gets the veil correction (the sun in front; every equirectangular image).
  bool affected = false;
  double sun_angle_to_axis_deg = 0;
  std::string time_utc;  ///< the image's own time (or the segment's)
  Eigen::Vector3d sun_direction_enu = Eigen::Vector3d::UnitZ();
  int width_px = 0;
  int height_px = 0;
  long long sky_pixels = 0;  ///< measured sky: blue sky plus cloud
  long long blue_sky_pixels = 0;
  long long cloud_pixels = 0;
  long long sky_not_measured_pixels = 0;  ///< fused masks: sky in the mask, radiance not used (bloom)
  long long overexposed_pixels = 0;
  long long below_horizon_pixels = 0;
  long long samples = 0;  ///< sky samples taken (every pixel_stride-th sky pixel)
  VeilReport veil;
  SmearReport smear;
  long long geometry_rays = 0;     ///< fused masks: rays cast for the geometry labels
  double geometry_cast_s = 0;       ///< and their casting time
  /// Fused masks: rays not cast, per saving (docs/performance.md), and whether the image was
  /// found to have no sky in view (then no rays and the colour mask).
  long long geometry_rays_skipped_below_horizon = 0;
  long long geometry_rays_skipped_no_sky_in_view = 0;
  long long geometry_rays_copied_coarse_to_fine = 0;
  long long geometry_rays_edge = 0;  ///< of geometry_rays, the edge rays' (GeometryLabelOptions::edge_rays)
  bool no_sky_in_view = false;
  std::vector<std::string> warnings;
};

struct StageTiming {
  std::string stage;
  double ms = 0;
};

/// The geometry of fused masks (docs/geometry_masks.md).
struct GeometryReport {
  std::string sources;             ///< "lidar", "city", "both"; empty: no fused masks
  long long points = 0, triangles = 0;
  long long points_read = 0;  ///< lidar points in the sources; `points` after the thinning
  long long points_unreached = 0;  ///< of `points`, out of every cast ray's reach: no disc made
  double load_s = 0;               ///< reading, discs, BVH
  long long rays = 0;              ///< over all images
  double cast_s = 0;               ///< casting time summed over images
  /// Rays not cast over all images, per saving; images with no sky in view.
  long long rays_skipped_below_horizon = 0;
  long long rays_skipped_no_sky_in_view = 0;
  long long rays_copied_coarse_to_fine = 0;
  long long rays_edge = 0;  ///< of `rays`, the edge rays' (GeometryLabelOptions::edge_rays)
  int images_no_sky_in_view = 0;
};

/// The knobs the run used (the preset's, with the command line's over them).
struct KnobsReport {
  int dome_height_px = 0;
  int pixel_stride_px = 1;
  int fit_max_per_cell = 0;
  bool fit_all_starts = true;
  int rays_per_pixel = 0;
  int coarse_step_px = 1;
  bool cast_below_horizon = false;
  bool cast_skyless_images = false;
  bool coarse_miss_rules = true;
  double lidar_voxel_m = 0;
  std::string image_downsample = "1";                      ///< "auto" or the factor asked for
  std::map<std::string, int> image_downsample_by_camera;  ///< the factor each camera got
  bool discs_out_of_reach = false;
  bool edge_rays = false;
  bool unknown_growth = true;
  bool unknown_growth_bloom = true;
  bool unknown_growth_dim = true;
  double unknown_growth_dim_max_spread = 0.07;
  int fit_sparse_samples = 0;
  double city_dark_max_spread = 0.07;
  bool margin_colour_sky = true;
  bool margin_colour_sky_city = true;
  bool growth_city = true;
  bool colour_sky_segment_share = true;
  double colour_sky_max_spread = 0.15;
  bool few_reliable_stand_in = true;
  bool thin_blue_stand_in = true;
  int thin_blue_min_cells = 64;
  bool thin_blue_keep_reliable = false;
  double thin_blue_min_blue_share = 0.5;
  bool pale_cloud = true;
  int pale_cloud_depth_px = 10;
  double pale_cloud_max_warmth = 0.20;
  bool growth_pale = true;
  bool growth_pale_band = true;
  bool dark_blue_with_lidar = true;
  bool sky_ring = true;
  bool sky_ring_margin = true;
  bool sky_ring_measured = false;
  double sky_ring_max_step = 0.3;
  bool thin_dark_lines = true;
  double thin_dark_min_contrast = 0.25;
  bool margin_growth = true;
  bool margin_growth_bloom = true;
  bool sky_speckles = false;
  int sky_speckles_max_px = 4;
  bool solid_edge_growth = true;
  int solid_edge_max_depth_px = 8;
  bool city_bloom_needs_source = true;
  bool unobserved_with_city = true;
  double unobserved_city_allowance_m = 20;
  bool unscanned_city_band = true;
  double unscanned_city_band_m = 1;
  bool volume_hulls = true;
  double volume_hull_tolerance_m = 0.1;
  bool city_bloom_clipped_sky = true;
  bool city_sun_glare_colour_sky = false;
  bool city_sun_disc_must_clip = false;
  bool city_dark_blue_sky = true;
  int selection_folds = 1;
  int selection_min_heldout = 0;
  bool selection_by_cell = false;
  int fit_bags = 1;
  std::string fit_bags_start = "starts";  ///< fit or starts (ReconstructOptions::fit_bags_from_fit)
  int veil_refits = 0;
  bool veil_refit_warm = false;
  bool select_bags = false;
  double min_covered_share = 0;
  bool fill_scale_to_observed = false;
  std::string fill_blend = "both";
  double fill_agrees_within = 1.05;
  double fill_disagrees_beyond = 1.15;
  int sky_edge_ramp_px = 0;
  double overlap_scale = 0;
  bool uncorrected_images_yield = true;
  bool clear_without_perez = true;
  bool perez_a_box = false;
  bool smear_correction = true;
  double smear_min_significance = 3.5;
  bool perez_samples_within_cells_cap = true;
};

/// The process's own resources when the report is written (getrusage: peak resident memory and
/// CPU time so far, all threads).
struct ResourcesReport {
  double peak_rss_mb = 0;
  double cpu_user_s = 0;
  double cpu_system_s = 0;
};

/// The seam measure of one aggregation (skydome/sky/dome_seams.hpp, docs/dome_aggregation.md).
struct SeamReport {
  bool measured = false;  ///< false: no pixel is seen by two images
  double rms_relative = 0;
  long long pixels = 0;
  double solid_angle_sr = 0;
  int images = 0;
};

/// The seams of the uncorrected and of the veil-corrected aggregation; `computed` false when
/// no dome was made.
struct SeamsReport {
  bool computed = false;
  double sun_exclusion_deg = 0;
  SeamReport uncorrected;
  SeamReport corrected;
};

/// Which threshold set eq. 1 of the colour masks used for the segment (docs/colour_masks.md,
/// "Sky regimes").
struct ColourRegimeReport {
  std::string name;    ///< "clear" or "overcast"; empty: not decided (no image read)
  std::string reason;  ///< one line: the blue-sky share against the switch
  double c_b = 0;
  double c_min_fraction = 0;
  double grey_noise_fraction = 0;
  /// Blue-light pixels / lit pixels over all images (segmentation/sky_regime.hpp).
  double blue_share = 0;
  double overcast_below = 0;  ///< the switch: overcast when blue_share is below it
};

struct ReconstructionReport {
  std::string version;  ///< skydome's version
  std::string segment;  ///< the manifest's name
  std::string manifest; ///< its path
  std::string preset;
  int threads = 0;  ///< threads used (0 given resolves to the cores' count)
  std::string masks_requested;
  std::string masks_used;
  ColourRegimeReport colour_regime;
  int dome_width_px = 0;
  int dome_height_px = 0;
  int pixel_stride_px = 1;
  /// "ok" or "failed"; with "failed", `failure` says why and no dome is written.
  std::string status = "ok";
  std::string failure;
  SunReport sun;
  ModelReport model;
  std::vector<ImageReport> images;
  long long observed_dome_pixels = 0;  ///< upper-hemisphere pixels observed (not filled)
  long long filled_dome_pixels = 0;    ///< filled from the model
  Eigen::Vector3d fill_scale = Eigen::Vector3d::Ones();  ///< R, G, B factor of the filling model
  GeometryReport geometry;
  KnobsReport knobs;
  ResourcesReport resources;
  SeamsReport seams;
  std::vector<StageTiming> timings;
  std::vector<std::string> warnings;  ///< the manifest's and the run's
  std::vector<std::string> outputs;   ///< files written, relative to OUT
};

}  // namespace skydome
