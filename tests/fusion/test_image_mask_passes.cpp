// The second pass of a run whose colour regime turned out overcast fuses the first pass's
// geometry labels again instead of casting again: its mask must be the one a fresh cast gives
// with the overcast colour set (an independent computation of the same thing).
#include <gtest/gtest.h>

#include <cmath>

#include "fusion/geometry_test_scenes.hpp"
#include "lidar/ray_test_shapes.hpp"
#include "skydome/fusion/image_mask.hpp"
#include "skydome/segmentation/horizon.hpp"
#include "skydome/segmentation/sky_regime.hpp"

namespace skydome {
namespace {

constexpr int kW = 160, kH = 120;
constexpr double kF = 80.0;

struct Scene {
  CameraSpec spec;
  ImageEntry image;
  LinearImage radiance{kW, kH};
  std::vector<Eigen::Vector3d> rays_camera;
  std::vector<Eigen::Vector3f> rays_world;
  std::vector<std::uint8_t> valid;
  std::vector<float> elevation;
  SegmentGeometry geometry;

  Scene() {
    spec.name = "front";
    spec.intrinsics.model = CameraModel::kPinhole;
    spec.intrinsics.width_px = kW;
    spec.intrinsics.height_px = kH;
    spec.intrinsics.fx_px = spec.intrinsics.fy_px = kF;
    spec.intrinsics.cx_px = (kW - 1) / 2.0;
    spec.intrinsics.cy_px = (kH - 1) / 2.0;
    spec.bit_depth = 16;
    image.file = "front.png";
    image.camera = "front";
    image.pose = test::LookingNorth({0, -200, 1.5});
    image.exposure_s = 1.0;
    const Camera camera = Camera::Create(spec.intrinsics, "front");
    camera.UnprojectImage(rays_camera, valid);
    rays_world.resize(rays_camera.size());
    for (std::size_t i = 0; i < rays_camera.size(); ++i) {
      rays_world[i] = image.pose.WorldFromCameraDirection(rays_camera[i]).cast<float>();
    }
    elevation = ElevationsDeg(rays_world, valid);
    // A slightly warm white deck above (eq. 1's ratio +1: the clear set refuses it, the overcast
    // set takes it), dark below the horizon, in DN-scale relative radiance (16-bit full scale).
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const float e = elevation[radiance.PixelIndex(x, y)];
        const float grey = e > 0 ? 40000.0f + 8000.0f * std::sin(0.1f * x) * std::sin(0.13f * y) : 3000.0f;
        radiance.At(x, y, 0) = grey * 1.02f;
        radiance.At(x, y, 1) = grey;
        radiance.At(x, y, 2) = grey * 0.97f;
      }
    }
    // A scanned wall and a modelled box 215 m and more away: solid hits, and misses the data
    // cannot vouch for (beyond the lidar's range), where the colour decides.
    SegmentGeometryOptions so;
    so.sources = GeometrySources::kBoth;
    geometry = MakeSegmentGeometry({test::MakeBox({-60, 30, -2}, {-20, 40, 30})}, {test::WallWithHoleAndCrown()}, so);
  }

  ImageContext Context() const {
    ImageContext c;
    c.image = &image;
    c.camera = &spec;
    c.radiance = &radiance;
    c.rays_world = rays_world;
    c.ray_valid = valid;
    c.elevation_deg = elevation;
    c.rays_camera = rays_camera;
    return c;
  }
};

TEST(ImageMaskPasses, ASecondPassFusesTheKeptGeometryAsAFreshCastWould) {
  const Scene scene;
  MaskSettings settings;
  settings.source = MaskSource::kFused;
  settings.geometry = &scene.geometry;
  settings.geometry_labels.coarse_step_px = 4;
  const ImageMask first = ComputeImageMask(scene.Context(), settings);
  ASSERT_EQ(first.used, MaskSource::kFused);
  ASSERT_TRUE(first.geometry.has_value());
  EXPECT_GT(first.geometry_rays, 1000u);

  settings.colour.sky = ColourOptionsFor(SkyRegime::kOvercast, SkyRegimeOptions{});
  const ImageMask fresh = ComputeImageMask(scene.Context(), settings);
  ImageContext again = scene.Context();
  again.earlier = &first;
  const ImageMask second = ComputeImageMask(again, settings);
  EXPECT_EQ(second.mask.labels, fresh.mask.labels);
  EXPECT_EQ(second.mask.reasons, fresh.mask.reasons);
  EXPECT_EQ(second.mask.label_counts, fresh.mask.label_counts);
  EXPECT_EQ(second.geometry_rays, fresh.geometry_rays);
  EXPECT_EQ(second.rays_skipped_below_horizon, fresh.rays_skipped_below_horizon);
  EXPECT_EQ(second.rays_copied_coarse_to_fine, fresh.rays_copied_coarse_to_fine);
  EXPECT_EQ(second.warnings, fresh.warnings);
  ASSERT_TRUE(second.geometry.has_value());
  EXPECT_EQ(second.geometry->labels, fresh.geometry->labels);
  // The overcast set changes the colour's word here, so the test compares two different masks.
  EXPECT_NE(fresh.mask.labels, first.mask.labels);
}

}  // namespace
}  // namespace skydome
