// Overexposure: flags from stored values, grown by a Euclidean radius (closed form: dx^2 + dy^2 <=
// r^2), never sky; the paper's rosy artifact (blue clipped, red not) through a real 12-bit file.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/radiometry.hpp"
#include "skydome/segmentation/overexposure.hpp"
#include "skydome/segmentation/sky_mask.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

TEST(Overexposure, AnyChannelFlagsThePixel) {
  LinearImage image(4, 1);
  image.saturated = {0, kSaturatedR, kSaturatedB, kSaturatedR | kSaturatedG | kSaturatedB};
  EXPECT_EQ(OverexposedPixels(image), (std::vector<std::uint8_t>{0, 1, 1, 1}));
  image.saturated.pop_back();
  EXPECT_THROW(OverexposedPixels(image), InputError);
}

TEST(Overexposure, GrowthIsAEuclideanDisc) {
  const int w = 41, h = 31, cx = 20, cy = 15;
  for (int radius : {0, 1, 2, 3, 5, 7}) {
    std::vector<std::uint8_t> mask(w * h, 0);
    mask[cy * w + cx] = 1;
    const auto grown = GrowOverexposure(mask, w, h, radius);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const int d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
        ASSERT_EQ(grown[y * w + x], d2 <= radius * radius ? 1 : 0)
            << "radius " << radius << " at " << x << ", " << y;
      }
    }
  }
}

TEST(Overexposure, GrowthAtTheBorderAndBadInput) {
  std::vector<std::uint8_t> mask(10 * 10, 0);
  mask[0] = 1;  // corner
  const auto grown = GrowOverexposure(mask, 10, 10, 3);
  int count = 0;
  for (auto v : grown) count += v;
  // Quarter disc of radius 3 with its axes: points (x, y >= 0) with x^2 + y^2 <= 9: 11.
  EXPECT_EQ(count, 11);
  EXPECT_THROW(GrowOverexposure(mask, 10, 9, 3), InputError);
  EXPECT_THROW(GrowOverexposure(mask, 10, 10, -1), InputError);
}

TEST(Overexposure, OverexposedAndBloomPixelsAreNeverSky) {
  // A uniform blue sky with one clipped pixel: it and its bloom disc are not sky.
  const int w = 60, h = 40;
  LinearImage sky(w, h);
  for (std::size_t i = 0; i < sky.PixelCount(); ++i) {
    sky.rgb[3 * i] = 60.f;
    sky.rgb[3 * i + 1] = 120.f;
    sky.rgb[3 * i + 2] = 250.f;
  }
  sky.saturated[20 * w + 30] = kSaturatedB;
  MaskInputs inputs;  // 8-bit, unit scale
  SkyMaskOptions options;
  options.bloom_radius_px = 3;
  options.morphology.opening_radius_px = 0;
  const SkyMask mask = ComputeColourSkyMask(sky, inputs, options);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int d2 = (x - 30) * (x - 30) + (y - 20) * (y - 20);
      const MaskReason expected = d2 == 0  ? MaskReason::kOverexposed
                                  : d2 <= 9 ? MaskReason::kBloom
                                            : MaskReason::kNone;
      ASSERT_EQ(mask.ReasonAt(x, y), expected) << x << ", " << y;
      ASSERT_EQ(IsSky(mask.LabelAt(x, y)), expected == MaskReason::kNone);
    }
  }
  EXPECT_EQ(mask.reason_counts[static_cast<int>(MaskReason::kOverexposed)], 1u);
  EXPECT_EQ(mask.reason_counts[static_cast<int>(MaskReason::kBloom)], 28u);  // 29 - 1
}

TEST(Overexposure, RosyArtifactIsFlaggedBeforeTheFlatField) {
  // 12-bit values in a 16-bit PNG: blue clipped (4095), red and green not. The lens darkens the
  // corner (flat-field 0.7 blue, 0.9 red): after division blue is far above 4095 and the pixel
  // looks like sky by eq. 1 ((R - B) < 0), yet it must be flagged: the flag was taken on 4095.
  const int w = 8, h = 8;
  cv::Mat stored(h, w, CV_16UC3, cv::Scalar(1000, 1500, 2000));  // BGR: blue 1000 ... red 2000
  stored.at<cv::Vec3w>(0, 0) = cv::Vec3w(4095, 3900, 3800);       // the rosy pixel
  const std::string path = test::ScratchPath("rosy.png");
  ASSERT_TRUE(cv::imwrite(path, stored));
  ReadImageOptions read;
  read.bit_depth = 12;
  const RawImage raw = ReadImage(path, read);
  FlatField flat;
  flat.width_px = w;
  flat.height_px = h;
  flat.rgb.assign(3 * w * h, 1.0f);
  flat.rgb[0] = 0.9f;  // R
  flat.rgb[1] = 0.8f;  // G
  flat.rgb[2] = 0.7f;  // B
  const LinearImage radiance = ToRelativeRadiance(raw, ExposureSettings{}, &flat);
  EXPECT_NEAR(radiance.At(0, 0, 2), 4095.0 / 0.7, 1e-2);  // blue above the clipping level
  EXPECT_NEAR(radiance.At(0, 0, 0), 3800.0 / 0.9, 1e-2);
  // The radiance alone passes eq. 1 (ratio (4222 - 5850) / 1628 = -1): it would be taken as sky.
  const SkyColourOptions colour;
  EXPECT_EQ(EvaluateSkyTest({radiance.At(0, 0, 0), radiance.At(0, 0, 1), radiance.At(0, 0, 2)},
                            {3800, 3900, 4095}, 81.9, 0.0, colour),
            SkyTestResult::kSky);
  SkyMaskOptions options;
  options.bloom_radius_px = 0;
  options.morphology.opening_radius_px = 0;
  options.morphology.min_component_fraction = 0.0;
  const SkyMask mask =
      ComputeColourSkyMask(radiance, MaskInputsFor(FullScaleDn(12, std::nullopt), {}, &flat),
                           options);
  EXPECT_EQ(mask.ReasonAt(0, 0), MaskReason::kOverexposed);
  EXPECT_EQ(mask.LabelAt(0, 0), MaskLabel::kNotSky);
  // Its unclipped neighbours (red above blue: a wall) are rejected by colour, not overexposure.
  EXPECT_EQ(mask.ReasonAt(1, 0), MaskReason::kColour);
}

}  // namespace
}  // namespace skydome
