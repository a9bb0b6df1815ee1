// Fused masks on the synthetic fixture (build/fixtures/clear_small, seed 1, never used for
// tuning): false sky well below the colour masks', over the pixels above the true horizon and
// not overexposed. Bounds from docs/geometry_masks.md's measurements, with room.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "skydome/core/camera.hpp"
#include "skydome/fusion/geometry_image_mask.hpp"
#include "skydome/fusion/geometry_mask_eval.hpp"

namespace skydome {
namespace {

const std::filesystem::path kSegment = std::filesystem::path(SKYDOME_BINARY_DIR) / "fixtures" / "clear_small";

struct Scores {
  MaskScore colour, fused;
  std::size_t rays = 0;
};

// The colour masks as provisional before the tuning on main (0551db0), close to the paper's
// thresholds (docs/colour_masks.md): the baseline the "10x less false sky" speaks of.
SkyMaskOptions PaperLikeColour() {
  SkyMaskOptions o;
  o.sky.c_b = 0.2;
  o.sky.c_min_fraction = 0.04;
  o.sky.grey_noise_fraction = 0.004;
  o.bloom_radius_px = 4;
  o.morphology.opening_radius_px = 1;
  o.morphology.min_component_fraction = 0.0005;
  o.morphology.closing_radius_px = 0;
  return o;
}

Scores Measure(GeometrySources sources, const SkyMaskOptions& colour_options = PaperLikeColour()) {
  const SegmentManifest manifest = LoadSegmentManifest(kSegment / "segment.json");
  const std::vector<SyntheticTruthImage> truth = ReadSyntheticTruth(kSegment);
  EXPECT_EQ(truth.size(), manifest.images.size());
  SegmentGeometryOptions go;
  go.sources = sources;
  go.required = true;
  const SegmentGeometry geometry = LoadSegmentGeometry(manifest, go);
  std::map<std::string, FlatField> flats;
  for (const auto& [name, cam] : manifest.cameras) {
    if (!cam.flat_field.empty()) flats.emplace(name, LoadFlatField(cam.flat_field));
  }
  Scores s;
  for (std::size_t k = 0; k < manifest.images.size(); ++k) {
    const ImageEntry& image = manifest.images[k];
    const CameraSpec& spec = manifest.cameras.at(image.camera);
    const FlatField* flat = flats.count(image.camera) ? &flats.at(image.camera) : nullptr;
    std::vector<std::uint8_t> over;
    LinearImage radiance;
    const SkyMask colour = ComputeImageColourMask(manifest, image, flat, colour_options, &over, &radiance);
    std::vector<std::uint8_t> eval = AboveHorizon(spec, truth[k].true_pose);
    for (std::size_t i = 0; i < eval.size(); ++i) eval[i] = eval[i] && !over[i];
    const std::vector<std::uint8_t> sky =
        ReadLabelPng(truth[k].labels_sky, spec.intrinsics.width_px, spec.intrinsics.height_px);
    const FusedImageMask fused = ComputeFusedImageMask(colour, &radiance, geometry, spec, image);
    s.colour += ScoreSkyMask(colour.labels, sky, eval);
    s.fused += ScoreSkyMask(fused.mask.labels, sky, eval);
    s.rays += fused.geometry.rays_cast;
  }
  std::printf("%s: colour false %.4f%% missed %.4f%%, fused false %.4f%% missed %.4f%% (%zu evaluated, %zu rays)\n",
              ToString(sources).c_str(), 100 * s.colour.FalseSkyRate(), 100 * s.colour.MissedSkyRate(),
              100 * s.fused.FalseSkyRate(), 100 * s.fused.MissedSkyRate(), s.fused.evaluated, s.rays);
  return s;
}

// Measured on this fixture with the paper-like colour masks and the fusion of 2026-12-18
// (docs/geometry_masks.md: the unscanned-top and unobserved rules, the colour plausibility):
// colour 8.33 % false sky, 0.86 % missed; both 0.17 % / 2.43 %; city 0.21 % / 2.00 %; lidar
// 0.62 % / 3.67 %. Before (2026-12-14): both 0.36 % / 2.43 %, city 0.41 % / 2.0 %, lidar
// 0.93 % / 3.7 %. The bounds leave about a third of room.
TEST(GeometryMasksSynth, LidarAndCityTogetherCutFalseSkyTenfold) {
  const Scores s = Measure(GeometrySources::kBoth);
  ASSERT_GT(s.colour.evaluated, 500000u);
  EXPECT_GT(s.colour.FalseSkyRate(), 0.05);  // the paper's bright walls and windows
  EXPECT_LE(s.fused.FalseSkyRate(), 0.0025);
  EXPECT_LE(s.fused.FalseSkyRate(), s.colour.FalseSkyRate() / 10.0);
  EXPECT_LE(s.fused.MissedSkyRate(), 0.03);
}

TEST(GeometryMasksSynth, CityModelAloneCutsFalseSkyTenfold) {
  // Session 16's margin and growth with the model alone (the margin's blue sky only): 0.2186 ->
  // 0.2245 % false, 1.83 -> 0.95 % missed; the margin's cloud too gave 0.321 % false here.
  const Scores s = Measure(GeometrySources::kCity);
  EXPECT_LE(s.fused.FalseSkyRate(), 0.003);
  EXPECT_LE(s.fused.FalseSkyRate(), s.colour.FalseSkyRate() / 10.0);
  EXPECT_LE(s.fused.MissedSkyRate(), 0.015);
}

TEST(GeometryMasksSynth, LidarAloneCutsFalseSkyButLeavesUnscannedWallsToColour) {
  const Scores s = Measure(GeometrySources::kLidar);
  EXPECT_LE(s.fused.FalseSkyRate(), 0.008);
  EXPECT_LE(s.fused.FalseSkyRate(), s.colour.FalseSkyRate() / 10.0);
  EXPECT_LE(s.fused.MissedSkyRate(), 0.045);
}

// With main's tuned colour masks (c_min at 30 % of full scale: a brightness rank that rejects
// walls and misses darker sky) the colour baseline has almost no false sky and misses 8.3 %;
// fused, the geometry's open sky gives back half of that, and the colour plausibility keeps out
// most of what neither source knows (a dropped building's lit walls, the crane): measured
// 0.16 % false, 4.09 % missed (both), 0.39 % / 3.66 % (city). Before (2026-12-14): 0.46 % /
// 4.05 % and 0.69 % / 3.66 %. With the city-only checks (2026-12-18 night; main before them:
// 0.072 % / 2.41 %): city 0.012 % / 2.80 %, both 0.028 % / 2.85 %.
TEST(GeometryMasksSynth, WithTheTunedColourMasksFusionGivesBackMissedSky) {
  const Scores both = Measure(GeometrySources::kBoth, SkyMaskOptions{});
  EXPECT_LE(both.colour.FalseSkyRate(), 0.001);
  EXPECT_LE(both.fused.MissedSkyRate(), 0.6 * both.colour.MissedSkyRate());
  EXPECT_LE(both.fused.FalseSkyRate(), 0.0022);
  const Scores city = Measure(GeometrySources::kCity, SkyMaskOptions{});
  EXPECT_LE(city.fused.MissedSkyRate(), 0.6 * city.colour.MissedSkyRate());
  EXPECT_LE(city.fused.FalseSkyRate(), 0.005);
}

}  // namespace
}  // namespace skydome
