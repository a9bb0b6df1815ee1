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

Scores Measure(GeometrySources sources) {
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
    const SkyMask colour = ComputeImageColourMask(manifest, image, flat, SkyMaskOptions{}, &over, &radiance);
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

// Measured on this fixture (docs/geometry_masks.md): colour 41.9 % false sky; both 2.91 % false,
// 2.34 % missed (a building dropped from the city model stands within the lidar's reach with
// its upper floors unscanned: neither source knows them); city 5.2 % / 1.8 %; lidar 6.4 % /
// 3.6 %. The bounds leave room above those and keep the 10x of the issue for both.
TEST(GeometryMasksSynth, LidarAndCityTogetherCutFalseSkyTenfold) {
  const Scores s = Measure(GeometrySources::kBoth);
  ASSERT_GT(s.colour.evaluated, 500000u);
  EXPECT_GT(s.colour.FalseSkyRate(), 0.30);  // the paper's bright walls and windows
  EXPECT_LE(s.fused.FalseSkyRate(), 0.035);
  EXPECT_LE(s.fused.FalseSkyRate(), s.colour.FalseSkyRate() / 10.0);
  EXPECT_LE(s.fused.MissedSkyRate(), 0.04);
}

TEST(GeometryMasksSynth, CityModelAloneCutsFalseSkyFivefold) {
  const Scores s = Measure(GeometrySources::kCity);
  EXPECT_LE(s.fused.FalseSkyRate(), 0.065);
  EXPECT_LE(s.fused.FalseSkyRate(), s.colour.FalseSkyRate() / 5.0);
  EXPECT_LE(s.fused.MissedSkyRate(), 0.03);
}

TEST(GeometryMasksSynth, LidarAloneCutsFalseSkyButLeavesUnscannedWallsToColour) {
  const Scores s = Measure(GeometrySources::kLidar);
  EXPECT_LE(s.fused.FalseSkyRate(), 0.08);
  EXPECT_LE(s.fused.FalseSkyRate(), s.colour.FalseSkyRate() / 3.0);
  EXPECT_LE(s.fused.MissedSkyRate(), 0.07);
}

}  // namespace
}  // namespace skydome
