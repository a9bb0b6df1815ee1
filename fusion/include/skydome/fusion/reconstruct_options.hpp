#pragma once
// The knobs of one segment's reconstruction (`skydome run`), as presets and as a plain struct.
// docs/performance.md lists what each preset sets, what each knob saves and what it costs in
// accuracy (measured by scripts/measure-presets).
#include <optional>
#include <string>

#include "skydome/core/camera_intrinsics.hpp"
#include "skydome/fusion/geometry_scene.hpp"
#include "skydome/sky/dome_aggregation.hpp"
#include <vector>

namespace skydome {

/// Where the per-image sky labels come from (CONTRACT.md `--masks`).
enum class MaskSource {
  kColour,  ///< the paper's colour tests alone (segmentation/)
  kFused,   ///< colour and geometry; not built yet: falls back to kColour with a warning
};

/// "colour", "fused".
std::string ToString(MaskSource source);
/// The inverse; throws InputError naming `--masks` and listing the valid values for any other.
MaskSource ParseMaskSource(const std::string& text);

enum class Preset { kFast, kBalanced, kAccurate };

/// Where the hole filling blends the observed sky and the model.
using FillBlend = HoleFillingOptions::Blend;
std::string ToString(FillBlend blend);
/// "both", "outside", "adaptive"; InputError naming --fill-blend otherwise.
FillBlend ParseFillBlend(const std::string& text);

/// ReconstructOptions::image_downsample: a factor per camera from its focal length and the dome.
inline constexpr int kAutoImageDownsample = 0;
/// Auto: processed pixels per dome row kept at the image's centre. The dev seeds' 640 x 480
/// cameras (fx 320) have 1.96 at full size on a 512-row dome, and halving them (0.98) cost up
/// to 1.5x accurate's dome error; the full segment's (fx 1024) at 1/3 (2.09) kept it within
/// 2 % (docs/performance.md, "Images at 1/F of their size").
inline constexpr double kProcessedPixelsPerDomeRow = 2.0;

/// "fast", "balanced", "accurate".
std::string ToString(Preset preset);
/// The inverse; throws InputError naming `--preset` and listing the valid values for any other.
Preset ParsePreset(const std::string& text);

/// balanced's and accurate's --overlap-scale (docs/performance.md, "The overlaps weighed by the
/// model, session 12": 0.02, 0.05 and 0.1 measured on the development seeds).
inline constexpr double kPresetOverlapScale = 0.05;

/// accurate's --fit-bags (docs/performance.md, "Bagged Perez fits, session 13": 2, 4 and 8
/// measured on the development seeds): 4 bags of accurate's 16 samples per cell hold 4 per cell
/// each, the density of fast's fit. balanced keeps one fit (the bags double the fit stage).
inline constexpr int kPresetFitBags = 4;
/// Accurate's rounds of the veil offsets and the model fitted in turn (ReconstructOptions::
/// veil_refits; docs/performance.md, "The veil and the model fitted together, session 14").
inline constexpr int kPresetVeilRefits = 3;

/// The widest edge ramp of --sky-edge-ramp, px.
inline constexpr int kMaxSkyEdgeRampPx = 16;

struct ReconstructOptions {
  /// The preset these values came from (reported). Default balanced.
  Preset preset = Preset::kBalanced;
  /// Worker threads for the per-image stage and the fit; 0 (default): all cores. The outputs do
  /// not depend on it.
  int threads = 0;
  /// Scheduling only: the outputs are the same bytes either way (docs/performance.md, "Session
  /// 18"). read_ahead: the cameras' flat-fields and the first images (within
  /// kReadAheadBudgetBytes) are read beside the geometry load, whose tree build and BVH commit
  /// leave a core idle. Default true (`--no-read-ahead`).
  bool read_ahead = true;
  /// image_pipeline: the images (and the veil pass) run `threads` at a time, the next started as
  /// soon as one is done, their accumulators merged in image order; false: in batches of
  /// `threads`, each batch waiting for its slowest image, as before. Default true
  /// (`--image-batches`).
  bool image_pipeline = true;
  /// parallel_fits: the bags' Perez fits (and the fit on all samples beside them) run side by
  /// side, each fit's starts inside the same threads; false: one fit after the other. Default
  /// true (`--serial-fits`).
  bool parallel_fits = true;
  /// Cameras whose flat-field files hold the same bytes share one decode (the cameras naming the
  /// same file always do): the same values, one EXR decode instead of several. Default true
  /// (`--no-share-flat-fields`).
  bool share_flat_fields = true;
  /// Unset (default): the contract's default, fused where the manifest lists geometry, colour
  /// otherwise (ResolvedMaskSource).
  std::optional<MaskSource> masks;
  /// With fused masks: which geometry sources make them (`--geometry`). Default both.
  GeometrySources geometry = GeometrySources::kBoth;
  /// Height of the dome grid, px (width 2 x height). 512 in every preset: coarser domes lose the
  /// clouds' detail (docs/performance.md, "Presets").
  int dome_height_px = 512;
  /// Every pixel_stride_px-th pixel in x and y becomes a sky sample (its weight is the solid angle
  /// of the stride x stride block). 1 in every preset (fast 2 until session 18). Masks are always full size.
  int pixel_stride_px = 1;
  /// Even subsampling of the fit's samples over the dome: at most this many per equal-area cell
  /// (512 cells). balanced 16 (fast 4, accurate 16).
  int fit_max_per_cell = 16;
  /// Where the sky covers few dome cells, the cap per cell rises until the fit can hold this many
  /// samples, to at most kSparseSkyMaxPerCell (balanced's 16): fast's 4 a cell leave a street
  /// canyon's 30 cells 120 samples, and its Perez sky, fitted on them, misses the hemisphere by
  /// three times balanced's (dev canyon 104: 36.5 against 12.0 %). The fit costs in proportion to
  /// its samples, so a sparse sky costs little more. 0 = off (balanced, accurate); fast 1024: a
  /// sky under 256 cells (half the dome) gets more than 4 a cell, under 64 cells 16
  /// (`--fit-sparse-samples`, 0..65536; docs/performance.md, "A canyon's few cells, session 20").
  int fit_sparse_samples = 0;
  static constexpr int kSparseSkyMaxPerCell = 16;
  /// Perez starts: all 16 (the CIE skies and a clear one) when true, else only "default-clear"
  /// and the CIE clear skies 11-13. true in every preset (fast false until session 18).
  bool fit_all_starts = true;
  /// The model selection's held-back scoring (ModelSelectionOptions): over this many folds,
  /// every fit sample held back once (1: one split, a quarter held back; else 4, the selection's
  /// holdout_every). 1 or 4. balanced 1 (fast 1, accurate 1).
  int selection_folds = 1;
  /// With one split, the selection takes the 4 folds anyway where the split would hold back
  /// fewer than this many scored samples (ModelSelectionOptions::min_split_heldout): a clipped
  /// deck or a narrow canyon. 0: never. 0..100000. Every preset 50.
  int selection_min_heldout = 50;
  /// The chosen Perez sky as the mean of this many fits on disjoint even subsamples of its
  /// samples (ModelSelectionOptions::perez_bags; docs/perez_fit.md, "Bagged fits"). 1: one fit
  /// on all of them. 1..16. balanced and accurate kPresetFitBags, fast 1.
  int fit_bags = 1;
  /// The bags start from the fit on all the samples (ModelSelectionOptions::perez_bags_from_fit)
  /// instead of the 16 starts. Default false.
  bool fit_bags_from_fit = false;
  /// Where the fit stands in the affected images' samples (no reliable image), rounds of their
  /// veil offsets against the model and the model again on the samples less them
  /// (RefitWithoutVeil, skydome/sky/veil_refit.hpp), so that the model does not keep their veil.
  /// 0 (fit-then-offset) .. 16. every preset kPresetVeilRefits (fast 0 until session 18).
  int veil_refits = 0;
  /// The rounds after the first choice refit only the chosen Perez sky, warm-started from the
  /// previous round's parameters (one start; each bag from its own), instead of the whole model
  /// choice (RefitPerezWarm, sky_model_choice.hpp): the offsets move the samples a little, the
  /// choice hardly, and the full choice costs the fit stage again per round. A first choice
  /// other than Perez, or a warm fit that fails its checks, takes the full choice. fast and
  /// balanced true; accurate false (the full rounds); docs/performance.md, "Cheap veil rounds".
  bool veil_refit_warm = false;
  /// The model selection scores Perez as the mean of `fit_bags` fits dealt from its training
  /// share, as the dome will use it (ModelSelectionOptions::score_perez_bags). Default false.
  bool select_bags = false;
  /// Hold back whole dome cells rather than single samples (ModelSelectionOptions::holdout_by_cell).
  /// Default false in every preset.
  bool selection_by_cell = false;

  // What the geometry labels of fused masks cast (docs/performance.md: each saving has a switch
  // so that what it saves and costs can be measured).
  /// Sub-pixel rays per pixel: 1, 4 or 9 (GeometryLabelOptions::rays_per_pixel). balanced 1
  /// (fast 1, accurate 4).
  int rays_per_pixel = 1;
  /// Coarse-to-fine casting: every coarse_step_px-th pixel in x and y first, then only the
  /// blocks whose corners disagree at full resolution; 1 casts every pixel. 1..32. balanced 4
  /// (fast 8, accurate 1).
  int coarse_step_px = 4;
  /// With coarse_step_px > 1, the label rules of the pixels whose rays all missed (the wall
  /// march, the trust rules) are decided on the same coarse grid first, pixel by pixel only
  /// where a block's corners disagree (GeometryLabelOptions::coarse_miss_rules). Default true;
  /// accurate casts every pixel, so it decides every one.
  bool coarse_miss_rules = true;
  /// With rays_per_pixel 1, cast the 4 sub-rays again at the pixels of a solidity boundary and
  /// label them by those (GeometryLabelOptions::edge_rays; docs/performance.md, "Edge rays").
  /// balanced true (fast and accurate false: accurate casts 4 everywhere).
  bool edge_rays = false;
  /// Cast the pixels below the horizon too (they are never sky; default false: no rays for them).
  bool cast_below_horizon = false;
  /// Cast images with no sky in view too: no pixel at or above the horizon, or the camera inside
  /// the geometry (default false: such an image gets its colour mask and no rays).
  bool cast_skyless_images = false;
  /// Make discs for the lidar points no cast ray can reach too (MaskRaysReach; default false: the
  /// ground and lower floors below the cameras get none). Implied by cast_below_horizon.
  bool discs_out_of_reach = false;
  /// Fused masks: unknown pixels that are plausibly sky and join the geometry's open sky
  /// smoothly are sky (FusionOptions::unknown_growth; docs/geometry_masks.md, "Sky grown into
  /// the unknown"). Default true in every preset; false leaves the unknown to the colour alone.
  bool unknown_growth = true;
  /// The growth takes the bloom too (as sky not measured) where there is lidar, alone or with a
  /// city model (FusionOptions::unknown_growth_bloom; docs/geometry_masks.md, "Sky grown into the
  /// unknown"). The growth does not run with the city model alone. Default true; false keeps the
  /// bloom out everywhere.
  bool unknown_growth_bloom = true;
  /// The growth takes dim smooth sky too: candidates below the brightness floor, down to half the
  /// image's open sky, whose 3x3 neighbourhood is smooth (FusionOptions::unknown_growth_dim;
  /// docs/geometry_masks.md, "Dim smooth sky and the margin's sky"). Default true since session 13
  /// (`--no-growth-dim` turns it off).
  bool unknown_growth_dim = true;
  /// How smooth that dim sky must be: the 3x3 spread (max - min) / max of its brightest channel
  /// at most this (FusionOptions::unknown_growth_dim_max_spread). 0 .. 1, default 0.07 since
  /// session 20 (`--growth-dim-max-spread`; docs/geometry_masks.md, "The dim sky's smoothness bar,
  /// session 20").
  double unknown_growth_dim_max_spread = 0.07;
  /// City model alone: a pixel eq. 1 called dark is overturned under the model's open sky only
  /// where its 3x3 spread is at most this (FusionOptions::CityOnly::dark_max_spread); 0 = off, 0..1,
  /// default 0.07 (`--city-dark-max-spread`).
  double city_dark_max_spread = 0.07;
  /// Fused masks with lidar: the colour's sky in the safety margin is sky not measured instead of
  /// not sky (FusionOptions::margin_colour_sky_not_measured; docs/geometry_masks.md, "The
  /// colour's sky in the margin"). Default true (`--no-margin-colour-sky` turns it off).
  bool margin_colour_sky = true;
  /// The same with the city model alone (FusionOptions::CityOnly::margin_colour_sky;
  /// docs/geometry_masks.md, "The city model's margin, session 16"). Default true
  /// (`--no-margin-colour-sky-city` turns it off).
  bool margin_colour_sky_city = true;
  /// Fused masks with the city model alone: the measured growth into the unknown
  /// (FusionOptions::CityOnly::unknown_growth). Default true (`--no-growth-city` turns it off).
  bool growth_city = true;
  /// Fused masks, overcast regime: the colour's sky where the geometry lets the colour decide
  /// (unknown, foliage, margin) is not sky far below the segment's sky
  /// (FusionOptions::colour_sky_min_segment_share; docs/geometry_masks.md, "Walls under an
  /// overcast deck"). Default true (`--no-colour-sky-segment-share` turns it off).
  bool colour_sky_segment_share = true;
  /// ... and there, the colour's sky is not sky where its 3x3 spread is above this
  /// (FusionOptions::colour_sky_max_spread; docs/geometry_masks.md, "Textured walls under an
  /// overcast deck"). 0 (off) .. 1; default 0.15 (`--overcast-sky-max-spread`).
  double colour_sky_max_spread = 0.15;
  /// Fused masks with lidar: under open sky, a bright pixel that failed eq. 1's ratio is sky where
  /// it passes the warmth bar, whatever its ratio (FusionOptions::open_sky_pale_ratio_failures;
  /// docs/geometry_masks.md, "Pale sunlit cloud"). Default true since session 13, at least
  /// pale_cloud_depth_px inside the open sky (`--no-pale-cloud` turns it off).
  bool pale_cloud = true;
  /// ... only this many pixels or more inside the open sky (FusionOptions::open_sky_pale_min_depth_px;
  /// docs/geometry_masks.md, "Switches on 48 development segments"); 0..1024, 0 = every depth.
  int pale_cloud_depth_px = 10;
  /// ... and there the warmth bar, in place of the open sky's 0.15 (FusionOptions::
  /// open_sky_pale_max_warmth; docs/geometry_masks.md, "Warm sunlit cloud, session 14"); -1..1.
  double pale_cloud_max_warmth = 0.20;
  /// Fused masks with lidar and a city model: the sky grown into the unknown takes the pale
  /// failures of eq. 1's ratio too (FusionOptions::unknown_growth_pale). Default true.
  bool growth_pale = true;
  /// ... and across the open sky's band where the pale overturn does not act, from the deep open
  /// sky (FusionOptions::unknown_growth_pale_band). Default true.
  bool growth_pale_band = true;
  /// Fused masks with lidar: dark blue sky between bright clouds, sky not measured
  /// (FusionOptions::dark_blue_with_lidar). Default true.
  bool dark_blue_with_lidar = true;
  /// Fused masks with lidar: the bloom ring under the unknown of a clipped blob the fused sky
  /// surrounds is sky not measured (FusionOptions::sky_ring); with `sky_ring_margin` under the
  /// margin too; `sky_ring_measured` measures it instead. Defaults true, true, false (session 16).
  bool sky_ring = true;
  bool sky_ring_margin = true;
  bool sky_ring_measured = false;
  /// ... each step through the ring at most this share of the larger brightest channel (0: any).
  double sky_ring_max_step = 0.3;
  /// Fused masks: sky the rules made against the colour goes back to the colour's verdict on a
  /// thin dark line (a cable or mast 1-3 px wide that neither source holds), darker than the sky
  /// on both sides by `thin_dark_min_contrast` (FusionOptions::thin_dark_lines). Default true
  /// (session 17: the development segments' summed false sky -20 %, missed +0.3 %, the domes
  /// of 20 run end to end within 0.001 points or better; docs/geometry_masks.md, "Thin dark
  /// lines in the sky, session 17").
  bool thin_dark_lines = true;
  double thin_dark_min_contrast = 0.25;
  /// Fused masks with lidar and a city model: the margin's colour failures that are plausibly sky
  /// and join the fused sky through smooth steps are sky not measured (FusionOptions::margin_growth;
  /// with `margin_growth_bloom` its bloom too), and the speckles of at most `sky_speckles_max_px`
  /// pixels the fused sky encloses (FusionOptions::sky_speckles). Session 17; defaults true, true,
  /// false, 4.
  bool margin_growth = true;
  bool margin_growth_bloom = true;
  bool sky_speckles = false;
  int sky_speckles_max_px = 4;
  /// Fused masks with lidar and a city model: the band at most `solid_edge_max_depth_px` inside a
  /// building's silhouette that the colour calls sky or bloom, plausibly sky and joined to the
  /// fused sky through smooth steps, is sky not measured (FusionOptions::solid_edge_growth; the
  /// discs' and the model's overhang past the real roofline). Session 18; defaults true, 8 (48
  /// development segments end to end: missed sky 40.32 -> 35.28 summed, false 0.906 -> 0.948, every
  /// dome byte-identical; docs/geometry_masks.md, "The silhouette's overhang, session 18").
  bool solid_edge_growth = true;
  int solid_edge_max_depth_px = 8;
  /// Fused masks, city model alone: the bloom under the model's open sky only around a glare the
  /// data explains (FusionOptions::CityOnly::bloom_needs_source). Default true; false takes it all.
  bool city_bloom_needs_source = true;
  /// Fused masks with lidar and a city model: the unobserved rule runs with the model too, so the
  /// model's empty ground in the scanner's shadow is not taken as observed
  /// (GeometryLabelOptions::lidar_unobserved_with_city; docs/geometry_masks.md, "Ground neither
  /// source saw"). Default true in every preset (false before session 10).
  bool unobserved_with_city = true;
  /// Its bound: metres above the tallest known building within the scanner's range
  /// (GeometryLabelOptions::lidar_unobserved_city_allowance_m). 0..200, default 20.
  double unobserved_city_allowance_m = 20.0;
  /// Fused masks with lidar and a city model: a miss beside a modelled building, over a scan that
  /// stands out of the model's envelope and whose top the scanner did not see, is unknown up to the
  /// model's height plus unscanned_city_band_m (GeometryLabelOptions::lidar_unscanned_city_band;
  /// docs/geometry_masks.md, "Both sources: the model's envelope over an unscanned top"). Default
  /// true (`--no-unscanned-city-band`; false before session 12).
  bool unscanned_city_band = true;
  /// Its band, metres above the model's height (`--unscanned-city-band-m`). 0..20, default 1.
  double unscanned_city_band_m = 1.0;
  /// Fused masks with lidar: the volume rule on the walls' hulls (GeometryLabelOptions::
  /// lidar_volume_hulls; docs/geometry_masks.md, "A sky slit between two facades, session 15"):
  /// a miss is inside a scanned wall only where it passes through the wall's points, not beside
  /// them in the same 1 m cell. Default true since session 16, with the thin reliable blue
  /// sky's stand-in (`--no-volume-hulls` turns it off; GeometryLabelOptions' own default, and
  /// so the mask bench's, stays off).
  bool volume_hulls = true;
  /// How near a wall's hull a miss still counts as inside it, metres (`--volume-hull-tolerance-m`).
  /// 0..1, default 0.1.
  double volume_hull_tolerance_m = 0.1;
  /// With it, the bloom around a clipped blob surrounded by sky is taken too
  /// (FusionOptions::CityOnly::bloom_sky_surround). Default true; false: session 9's rule.
  bool city_bloom_clipped_sky = true;
  /// With it, the sun explains a clipped blob's bloom only where the colour's own sky surrounds
  /// the blob (FusionOptions::CityOnly::sun_glare_colour_sky; docs/geometry_masks.md, "City model
  /// alone: the sun's glare needs the sun in sight"). `--[no-]sun-glare-colour-sky`.
  bool city_sun_glare_colour_sky = false;
  /// With it, the sun explains no glare in an image where its disc lies under the model's open
  /// sky unclipped (FusionOptions::CityOnly::sun_disc_must_clip). `--sun-disc-must-clip`.
  bool city_sun_disc_must_clip = false;
  /// Fused masks, city model alone: the dark blue sky beside a bright cloud, refused for its
  /// brightness alone, is taken where it is deep blue and one large region
  /// (FusionOptions::CityOnly::dark_blue_sky; docs/geometry_masks.md, "City model alone: dark
  /// blue sky"). Default true; false: session 10's rule.
  bool city_dark_blue_sky = true;
  /// Lidar thinned to one point per voxel of this edge, metres, before the discs are made
  /// (SegmentGeometryOptions::lidar_voxel_m); 0 keeps every point. 0..1. balanced 0.05 (fast 0.1,
  /// accurate 0).
  double lidar_voxel_m = 0.0;
  /// Every image processed at 1/F of its size (one picked pixel per F x F block, the camera's
  /// intrinsics scaled: image_downsample.hpp): masks, rays, samples and the veil pass all cost about 1/F^2.
  /// The masks are written back at the image's size. 1..8, or kAutoImageDownsample: per camera
  /// the largest F that keeps kProcessedPixelsPerDomeRow processed pixels per dome row at the
  /// image's centre (ImageDownsampleFor). balanced auto (fast auto, accurate 1).
  int image_downsample = kAutoImageDownsample;
  /// The Perez fit is made only with at least this many blue-sky samples of reliable images
  /// after subsampling (the model has 6 parameters per channel). Default 60.
  int min_fit_samples = 60;
  /// ... in at least this many distinct subsampling cells (of 512): the fit needs samples spread
  /// over the dome. Default 12.
  int min_fit_cells = 12;
  /// ... and the samples' bar at most what min_fit_cells cells hold at fit_max_per_cell each (true,
  /// every preset; `--no-perez-samples-cap` keeps 60 whatever the cap): at 4 per cell, 60 samples
  /// asked fast for 15 cells where balanced needs 12 (docs/model_selection.md, session 19).
  bool perez_samples_within_cells_cap = true;
  /// In the overcast colour regime the all-sky models (CIE, uniform) are fitted on every image's
  /// sky samples, not only the reliable ones, when the reliable sky samples are fewer than
  /// min_fit_samples or lie in fewer than min_fit_cells cells (as they are with none): a few
  /// pixels of one camera do not stand for the sky, and the deck hides the sun whose glare sets
  /// the others apart (docs/geometry_masks.md, "Walls under an overcast deck"). Default true
  /// (`--no-few-reliable-stand-in` turns it off: only with no reliable sample at all).
  bool stand_in_few_reliable = true;
  /// Where the reliable images' blue sky is too thin to carry the dome (under min_fit_samples fit
  /// samples or in under thin_blue_min_cells dome cells) and every image's blue sky together is
  /// not (min_fit_samples in min_fit_cells cells), the fit takes every image's blue sky as it
  /// does with no reliable image (the same even subsampling, the veil rounds of veil_refits;
  /// the sliver still enters the dome, uncorrected, as any reliable image's sky):
  /// one camera's sliver of sky behind the sun must not set the model of the whole dome
  /// (docs/model_selection.md, "Reliable blue sky too thin for the dome"). true in every preset
  /// (`--thin-blue-stand-in false`).
  bool stand_in_thin_reliable_blue = true;
  /// ... where the reliable blue sky lies in fewer than this many dome cells (of 512, an eighth
  /// of the hemisphere): 64. Perez's own bar (min_fit_cells, 12) mended only the 108 street;
  /// the reliable cameras of the 105 and 106 streets see 22-59 cells, and a Perez or CIE sky
  /// fitted there extrapolates badly (docs/model_selection.md). `--thin-blue-min-cells`, 1..512.
  int thin_blue_min_cells = 64;
  /// ... and the pool keeps the reliable sliver (true, `--thin-blue-fit pool`) or is the other
  /// images' blue sky alone (false, `others`, the default: exactly the fit with no reliable
  /// image; on the development segments its hemisphere is the better, docs/model_selection.md).
  bool thin_blue_keep_reliable = false;
  /// ... and only where blue sky is at least this share of the sky pixels: under broken cloud the
  /// clouds are the sky the model fills (the half-share bar of clear_without_perez; cloudy 105,
  /// blue 13 %, got worse with the pool). 0..1, default 0.5. `--thin-blue-min-share`.
  double thin_blue_min_blue_share = 0.5;
  /// ... and only when blue sky is at least this share of all sky pixels (else the sky is taken
  /// as overcast). Default 0.1.
  double min_blue_share = 0.1;
  /// Where Perez is not offered (too few samples or cells) and blue sky is at least
  /// clear_without_perez_min_blue_share of the sky pixels, the scale models (uniform, CIE) are
  /// still scored on the blue sky with their veil twins, not on all sky as under a deck
  /// (ModelSelectionOptions::min_clear_scale_samples). true in every preset
  /// (`--no-clear-without-perez`); docs/model_selection.md, "A clear sky too small for Perez".
  bool clear_without_perez = true;
  double clear_without_perez_min_blue_share = 0.5;
  /// The Perez fit keeps a >= -1 as a box (true, `--perez-a-box`, sessions 1 to 18) instead of
  /// the zenith gradation's floor 1 + a exp(b) >= 0.139 (false, every preset; PerezGradationGuard).
  bool perez_a_box = false;
  /// Each image's vertical smear measured on its sky and taken out where significant (true in
  /// every preset; `--no-smear-correction`; docs/images.md, "Vertical smear").
  bool smear_correction = true;
  /// ... where it stands at least this many standard errors above 0 (`--smear-min-z`, 1..100).
  double smear_min_significance = 3.5;
  /// The veil offset of an affected image is estimated and applied only with at least this many
  /// blue-sky samples in it (the mean of a few pixels is noise). Default 50.
  int min_veil_samples = 50;
  /// A dome pixel counts as observed when the images' samples cover at least this share of its
  /// solid angle (HoleFillingOptions::min_covered_share); below, it is filled from the model like
  /// a hole. 0..1; 0 (default, every preset) is the older rule, 5 % of the median weight. 0.25
  /// took accurate past fast on 3 more of the 23 development segments but gained nothing on the
  /// held-out seeds (docs/performance.md, "Accurate against the others, session 9").
  double min_covered_share = 0.0;
  /// The sky samples' weight in the dome (not in the fit nor the veil) ramps up over this many
  /// pixels of the processed image from the edge of each image's measured sky: d / (N + 1) at
  /// chessboard distance d <= N from the nearest pixel not measured sky, full beyond
  /// (SkyEdgeWeights). 0 (off) .. kMaxSkyEdgeRampPx.
  int sky_edge_ramp_px = 0;
  /// Where several images see a dome pixel and disagree, the images further from the fitted
  /// model than the nearest one weigh less (DomeAccumulator::MergeNearModel): this is the
  /// relative departure beyond the nearest image's at which an image's weight is halved. 0 (off:
  /// the plain weighted mean) .. 1. every preset kPresetOverlapScale (fast 0 until session 18).
  double overlap_scale = 0.0;
  /// An affected image whose veil could not be estimated (fewer than the veil's minimum of blue-sky
  /// samples of its own) adds its sky only to the dome pixels that no reliable or corrected image
  /// sees (DomeAccumulator::MergeWhereUnseen): its unknown veil does not lift a measured sky. true
  /// in every preset (`--no-uncorrected-yield`); docs/dome_aggregation.md, "Uncorrected images yield".
  bool uncorrected_images_yield = true;
  /// Hole filling: width of the blend at the edge of the observed sky, deg. Default 5.
  double blend_width_deg = 5.0;
  /// Hole filling: the model scaled per channel to the observed sky's mean before it fills the
  /// holes (HoleFillingOptions::scale_model_to_observed; `--fill-scale observed|none`).
  bool fill_scale_to_observed = false;
  /// Hole filling: where the observed sky and the model are blended at the edge of the observed
  /// sky (HoleFillingOptions::Blend; `--fill-blend both|outside|adaptive`). kBoth pulls the
  /// observed band within blend_width_deg of a hole towards the model, which under a cloudy sky is
  /// far off where the fit never saw the sky (the sky the fused masks add is labelled cloud, never
  /// fitted: cloudy 25, 105, 108); kOutside never does; kAdaptive (default, every preset since
  /// session 18) only where the model agrees with the sky seen round the pixel. The band also hides
  /// bad rim observations (glare, veils: worn-sensor 104 and 107 lose 1.5-2.4 points with
  /// kAdaptive), but with session 18's masks kAdaptive wins on the development seeds (observed
  /// mean 3.77 -> 3.21 %; docs/dome_aggregation.md, "Where the model is off").
  FillBlend fill_blend = FillBlend::kAdaptive;
  /// kAdaptive's agreement: the model agrees where every channel's observed-to-model ratio round
  /// the pixel lies within [1/a, a] and disagrees beyond [1/b, b] (HoleFillingOptions::
  /// model_agrees_within, model_disagrees_beyond; `--fill-agree-within a`, `--fill-disagree-beyond
  /// b`, 1 < a < b). 1.05 and 1.15 since session 20 (1.25 and 1.5 before): a clear Perez sky is
  /// 11-18 % bright 0-5 deg above the horizon, which "agreed", and the band pulled the measured
  /// horizon (accurate to 0.2 % in the images) 5 % bright; full segment, balanced, observed 0.98 ->
  /// 0.54 % (docs/dome_aggregation.md, "The agreement's bars, session 20").
  double fill_agrees_within = 1.05;
  double fill_disagrees_beyond = 1.15;

  /// The options of a preset (threads and masks at their defaults).
  static ReconstructOptions FromPreset(Preset preset);

  /// Throws InputError naming the field (as its command-line option where it has one).
  void Check() const;
};

/// The factor of `camera`: options.image_downsample, or with kAutoImageDownsample the largest that
/// keeps kProcessedPixelsPerDomeRow pixels per dome row (rows of pi / dome_height_px rad) at the
/// image's centre. Equirectangular cameras get 1 (image_downsample.hpp).
int ImageDownsampleFor(const CameraIntrinsics& camera, const ReconstructOptions& options);

/// "auto" or the factor.
std::string ImageDownsampleText(int image_downsample);

/// `options.masks`, or its default for a manifest with (`has_geometry`) or without geometry.
MaskSource ResolvedMaskSource(const ReconstructOptions& options, bool has_geometry);

}  // namespace skydome
