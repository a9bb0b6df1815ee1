// Presets, --masks and the options' checks.
#include <gtest/gtest.h>

#include <cmath>

#include <limits>

#include "skydome/core/error.hpp"
#include "skydome/fusion/reconstruct_options.hpp"

namespace skydome {
namespace {

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Presets, NamesRoundTripAndUnknownOnesListTheValidOnes) {
  for (Preset p : {Preset::kFast, Preset::kBalanced, Preset::kAccurate}) {
    EXPECT_EQ(ParsePreset(ToString(p)), p);
  }
  const std::string message = MessageOf([] { ParsePreset("quick"); });
  EXPECT_NE(message.find("--preset 'quick'"), std::string::npos) << message;
  EXPECT_NE(message.find("fast, balanced, accurate"), std::string::npos) << message;
}

TEST(Presets, DomeHeightsAreTheDocumentedOnes) {
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kFast).dome_height_px, 512);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kBalanced).dome_height_px, 512);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kAccurate).dome_height_px, 512);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kFast).fit_max_per_cell, 4);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kBalanced).fit_max_per_cell, 16);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kAccurate).fit_max_per_cell, 16);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kFast).pixel_stride_px, 1);
  EXPECT_TRUE(ReconstructOptions::FromPreset(Preset::kFast).fit_all_starts);
  EXPECT_EQ(ReconstructOptions{}.preset, Preset::kBalanced);
  for (Preset p : {Preset::kFast, Preset::kBalanced, Preset::kAccurate}) {
    EXPECT_NO_THROW(ReconstructOptions::FromPreset(p).Check());
  }
}

TEST(MaskSources, ColourAndFusedOnly) {
  EXPECT_EQ(ParseMaskSource("colour"), MaskSource::kColour);
  EXPECT_EQ(ParseMaskSource("fused"), MaskSource::kFused);
  const std::string message = MessageOf([] { ParseMaskSource("color"); });
  EXPECT_NE(message.find("colour, fused"), std::string::npos) << message;
}

TEST(MaskSources, DefaultIsFusedWhereGeometryIsGiven) {
  ReconstructOptions o;
  EXPECT_EQ(ResolvedMaskSource(o, true), MaskSource::kFused);
  EXPECT_EQ(ResolvedMaskSource(o, false), MaskSource::kColour);
  o.masks = MaskSource::kColour;
  EXPECT_EQ(ResolvedMaskSource(o, true), MaskSource::kColour);
}

TEST(ReconstructOptionsCheck, NamesTheBadField) {
  ReconstructOptions o;
  o.threads = -1;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--threads"), std::string::npos);
  o = {};
  o.dome_height_px = 4;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--dome-height"), std::string::npos);
  o = {};
  o.pixel_stride_px = 0;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--pixel-stride 0 is outside 1..64"), std::string::npos);
  o = {};
  o.min_blue_share = 1.5;
  EXPECT_THROW(o.Check(), InputError);
}

TEST(Presets, SavingsKnobsAreTheDocumentedOnes) {
  const ReconstructOptions fast = ReconstructOptions::FromPreset(Preset::kFast);
  const ReconstructOptions balanced = ReconstructOptions::FromPreset(Preset::kBalanced);
  const ReconstructOptions accurate = ReconstructOptions::FromPreset(Preset::kAccurate);
  EXPECT_EQ(fast.rays_per_pixel, 1);
  EXPECT_EQ(balanced.rays_per_pixel, 1);
  EXPECT_EQ(accurate.rays_per_pixel, 4);
  EXPECT_EQ(fast.coarse_step_px, 8);
  EXPECT_EQ(balanced.coarse_step_px, 4);
  EXPECT_EQ(accurate.coarse_step_px, 1);
  EXPECT_EQ(fast.lidar_voxel_m, 0.1);
  EXPECT_EQ(balanced.lidar_voxel_m, 0.05);
  EXPECT_EQ(accurate.lidar_voxel_m, 0.0);
  EXPECT_EQ(fast.image_downsample, kAutoImageDownsample);
  EXPECT_EQ(balanced.image_downsample, kAutoImageDownsample);
  EXPECT_EQ(accurate.image_downsample, 1);
  for (const ReconstructOptions& o : {fast, balanced, accurate}) {
    EXPECT_FALSE(o.cast_below_horizon);  // the savings are on in every preset
    EXPECT_FALSE(o.cast_skyless_images);
  }
}

TEST(Presets, EveryPresetKeepsTheMedianRuleAndScoresOneSplit) {
  for (Preset p : {Preset::kFast, Preset::kBalanced, Preset::kAccurate}) {
    const ReconstructOptions o = ReconstructOptions::FromPreset(p);
    EXPECT_EQ(o.min_covered_share, 0.0) << ToString(p);
    EXPECT_EQ(o.selection_folds, 1) << ToString(p);
    EXPECT_FALSE(o.selection_by_cell) << ToString(p);
  }
}

// docs/performance.md, "Bagged Perez fits, session 13": accurate alone averages its Perez fits.
TEST(Presets, AccurateAloneBagsItsPerezFit) {
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kFast).fit_bags, 1);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kBalanced).fit_bags, 4);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kAccurate).fit_bags, 4);
}

// docs/performance.md, "Edge rays, session 14": balanced alone casts 1 ray per pixel with 4 at
// the edges; fast casts 1 everywhere, accurate 4.
TEST(Presets, BalancedAloneCastsEdgeRays) {
  EXPECT_FALSE(ReconstructOptions::FromPreset(Preset::kFast).edge_rays);
  EXPECT_TRUE(ReconstructOptions::FromPreset(Preset::kBalanced).edge_rays);
  EXPECT_FALSE(ReconstructOptions::FromPreset(Preset::kAccurate).edge_rays);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kBalanced).rays_per_pixel, 1);
}

// docs/performance.md, "The veil and the model fitted together, session 14", "Cheap veil
// rounds, session 15" and "Fast takes balanced's aggregation, session 18": every preset fits
// the veil and the model together, fast and balanced with the warm-started rounds.
TEST(Presets, EveryPresetFitsTheVeilAndTheModelTogether) {
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kFast).veil_refits, 3);
  EXPECT_TRUE(ReconstructOptions::FromPreset(Preset::kFast).veil_refit_warm);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kBalanced).veil_refits, 3);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kAccurate).veil_refits, 3);
  EXPECT_TRUE(ReconstructOptions::FromPreset(Preset::kBalanced).veil_refit_warm);
  EXPECT_FALSE(ReconstructOptions::FromPreset(Preset::kAccurate).veil_refit_warm);
  EXPECT_FALSE(ReconstructOptions{}.veil_refit_warm);
}

TEST(ReconstructOptionsCheck, PaleCloudMaxWarmthListsItsRange) {
  ReconstructOptions o;
  for (double bad : {-1.5, 1.5}) {
    o.pale_cloud_max_warmth = bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("--pale-cloud-max-warmth"), std::string::npos);
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("outside -1..1"), std::string::npos);
  }
  for (double ok : {-1.0, 0.2, 1.0}) {
    o.pale_cloud_max_warmth = ok;
    EXPECT_NO_THROW(o.Check());
  }
}

TEST(ReconstructOptionsCheck, VeilRefitsListItsRange) {
  ReconstructOptions o;
  for (int bad : {-1, 17}) {
    o.veil_refits = bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("--veil-refits " + std::to_string(bad) + " is outside 0..16"),
              std::string::npos);
  }
  for (int ok : {0, 16}) {
    o.veil_refits = ok;
    EXPECT_NO_THROW(o.Check());
  }
}

TEST(ReconstructOptionsCheck, SelectionFoldsAndCoveredShareListTheValidValues) {
  ReconstructOptions o;
  o.selection_folds = 2;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--selection-folds 2 is not one of: 1, 4"), std::string::npos);
  o.selection_folds = 4;
  EXPECT_NO_THROW(o.Check());
  o = {};
  for (int bad : {0, 17}) {
    o.fit_bags = bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("--fit-bags " + std::to_string(bad) + " is outside 1..16"),
              std::string::npos);
  }
  o = {};
  for (double bad : {-0.01, 1.01, std::numeric_limits<double>::quiet_NaN()}) {
    o.min_covered_share = bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("min_covered_share"), std::string::npos) << bad;
  }
  for (double ok : {0.0, 0.5, 1.0}) {
    o.min_covered_share = ok;
    EXPECT_NO_THROW(o.Check());
  }
}

// The overlap weighting in every preset (docs/performance.md, "The overlaps weighed by the
// model, session 12", fast since session 18); the edge ramp an option in every preset.
TEST(Presets, EveryPresetWeighsTheOverlaps) {
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kFast).overlap_scale, 0.05);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kBalanced).overlap_scale, 0.05);
  EXPECT_EQ(ReconstructOptions::FromPreset(Preset::kAccurate).overlap_scale, 0.05);
  for (Preset p : {Preset::kFast, Preset::kBalanced, Preset::kAccurate}) {
    EXPECT_EQ(ReconstructOptions::FromPreset(p).sky_edge_ramp_px, 0) << ToString(p);
  }
}

TEST(ReconstructOptionsCheck, OverlapScaleAndEdgeRampListTheirRanges) {
  ReconstructOptions o;
  for (double bad : {-0.01, 1.01, std::numeric_limits<double>::quiet_NaN()}) {
    o.overlap_scale = bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("--overlap-scale"), std::string::npos) << bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("0..1"), std::string::npos) << bad;
  }
  for (double ok : {0.0, 0.05, 1.0}) {
    o.overlap_scale = ok;
    EXPECT_NO_THROW(o.Check());
  }
  o = {};
  for (int bad : {-1, 17}) {
    o.sky_edge_ramp_px = bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("--sky-edge-ramp " + std::to_string(bad) + " is outside 0..16"),
              std::string::npos);
  }
  o.sky_edge_ramp_px = 16;
  EXPECT_NO_THROW(o.Check());
  o = {};
  for (double bad : {0.5, 101.0, std::nan("")}) {
    o.smear_min_significance = bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("--smear-min-z"), std::string::npos) << bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("1..100"), std::string::npos) << bad;
  }
  o.smear_min_significance = 3.5;
  EXPECT_NO_THROW(o.Check());
}

TEST(Presets, SessionNineteensGuardsAreOnInEveryPreset) {
  for (Preset p : {Preset::kFast, Preset::kBalanced, Preset::kAccurate}) {
    const ReconstructOptions o = ReconstructOptions::FromPreset(p);
    EXPECT_TRUE(o.smear_correction);
    EXPECT_EQ(o.smear_min_significance, 3.5);
    EXPECT_FALSE(o.perez_a_box);
    EXPECT_TRUE(o.perez_samples_within_cells_cap);
  }
}

TEST(ReconstructOptionsCheck, KnobsOutOfRangeListTheValidValues) {
  ReconstructOptions o;
  o.rays_per_pixel = 2;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--rays-per-pixel 2 is not one of: 1, 4, 9"), std::string::npos);
  o = {};
  o.coarse_step_px = 0;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--coarse-step 0 is outside 1..32"), std::string::npos);
  o.coarse_step_px = 33;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--coarse-step 33"), std::string::npos);
  o = {};
  o.fit_max_per_cell = 0;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--fit-per-cell 0 is outside 1..4096"), std::string::npos);
  o = {};
  o.fit_sparse_samples = -1;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--fit-sparse-samples -1 is outside 0..65536"), std::string::npos);
  o.fit_sparse_samples = 65537;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--fit-sparse-samples 65537"), std::string::npos);
  o = {};
  EXPECT_EQ(o.fill_agrees_within, 1.05);
  EXPECT_EQ(o.fill_disagrees_beyond, 1.15);
  o.fill_agrees_within = 1.0;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("need 1 < A < B"), std::string::npos);
  o.fill_agrees_within = 1.2;  // above B
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--fill-disagree-beyond"), std::string::npos);
  o = {};
  o.unknown_growth_dim_max_spread = 1.5;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--growth-dim-max-spread must be in [0, 1]"), std::string::npos);
  o.unknown_growth_dim_max_spread = std::nan("");
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--growth-dim-max-spread"), std::string::npos);
  o = {};
  o.pixel_stride_px = 65;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--pixel-stride 65"), std::string::npos);
  for (int ok : {1, 4, 9}) {
    o = {};
    o.rays_per_pixel = ok;
    EXPECT_NO_THROW(o.Check());
  }
  o = {};
  o.coarse_step_px = 32;
  EXPECT_NO_THROW(o.Check());
  o = {};
  o.lidar_voxel_m = 1.5;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--lidar-voxel 1.5 is outside 0..1 m"), std::string::npos);
  o.lidar_voxel_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--lidar-voxel nan"), std::string::npos);
  o.lidar_voxel_m = -0.01;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("outside 0..1 m"), std::string::npos);
  for (double ok : {0.0, 0.05, 1.0}) {
    o.lidar_voxel_m = ok;
    EXPECT_NO_THROW(o.Check());
  }
  o = {};
  EXPECT_TRUE(o.unobserved_with_city);
  EXPECT_EQ(o.unobserved_city_allowance_m, 20.0);
  o.unobserved_city_allowance_m = -1;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--unobserved-city-allowance-m -1 is outside 0..200 m"),
            std::string::npos);
  o.unobserved_city_allowance_m = std::numeric_limits<double>::infinity();
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--unobserved-city-allowance-m inf"), std::string::npos);
  for (double ok : {0.0, 2.0, 200.0}) {
    o.unobserved_city_allowance_m = ok;
    EXPECT_NO_THROW(o.Check());
  }
  o = {};
  EXPECT_TRUE(o.unscanned_city_band);  // on by default since session 12
  EXPECT_EQ(o.unscanned_city_band_m, 1.0);
  o.unscanned_city_band_m = -0.5;
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--unscanned-city-band-m -0.5 is outside 0..20 m"), std::string::npos);
  o.unscanned_city_band_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(MessageOf([&] { o.Check(); }).find("--unscanned-city-band-m nan"), std::string::npos);
  for (double ok : {0.0, 1.0, 20.0}) {
    o.unscanned_city_band_m = ok;
    EXPECT_NO_THROW(o.Check());
  }
  o = {};
  EXPECT_TRUE(o.volume_hulls);  // session 15, on by default since session 16
  EXPECT_EQ(o.volume_hull_tolerance_m, 0.1);
  for (double bad : {-0.01, 1.01, std::numeric_limits<double>::quiet_NaN()}) {
    o.volume_hull_tolerance_m = bad;
    EXPECT_NE(MessageOf([&] { o.Check(); }).find("--volume-hull-tolerance-m"), std::string::npos) << bad;
  }
  for (double ok : {0.0, 0.1, 1.0}) {
    o.volume_hull_tolerance_m = ok;
    EXPECT_NO_THROW(o.Check());
  }
}

}  // namespace
}  // namespace skydome
