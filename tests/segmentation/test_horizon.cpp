// The horizon cut: elevation of ENU rays against atan2 closed forms; rays below it are never sky.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/horizon.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {
namespace {

TEST(Horizon, ElevationOfRays) {
  const std::vector<Eigen::Vector3f> rays{{0, 0, 1},  {1, 0, 0},     {0, -3, 0}, {1, 0, 1},
                                          {0, 2, -2}, {1, 1, 2},     {0, 0, -5}, {0, 0, 0},
                                          {1, std::nanf(""), 0}, {0.0f, 1.0f, 1e-4f}};
  const auto e = ElevationsDeg(rays);
  EXPECT_NEAR(e[0], 90.0, 1e-5);
  EXPECT_NEAR(e[1], 0.0, 1e-6);
  EXPECT_NEAR(e[2], 0.0, 1e-6);
  EXPECT_NEAR(e[3], 45.0, 1e-5);
  EXPECT_NEAR(e[4], -45.0, 1e-5);
  EXPECT_NEAR(e[5], std::atan(2.0 / std::sqrt(2.0)) * 180.0 / std::numbers::pi, 1e-4);  // 54.7356
  EXPECT_NEAR(e[6], -90.0, 1e-5);
  EXPECT_TRUE(std::isnan(e[7]));
  EXPECT_TRUE(std::isnan(e[8]));
  EXPECT_NEAR(e[9], 1e-4 * 180.0 / std::numbers::pi, 1e-7);
  const std::vector<std::uint8_t> valid{1, 0, 1, 1, 1, 1, 1, 1, 1, 1};
  EXPECT_TRUE(std::isnan(ElevationsDeg(rays, valid)[1]));
  EXPECT_THROW(ElevationsDeg(rays, std::vector<std::uint8_t>(3, 1)), InputError);
}

TEST(Horizon, BelowHorizonIncludesNoRay) {
  const std::vector<float> e{10.f, 0.f, -0.01f, std::nanf(""), 5.f};
  EXPECT_EQ(BelowHorizon(e, 0.0), (std::vector<std::uint8_t>{0, 0, 1, 1, 0}));
  EXPECT_EQ(BelowHorizon(e, 5.0), (std::vector<std::uint8_t>{0, 1, 1, 1, 0}));
}

TEST(Horizon, MaskCutsBelowTheHorizon) {
  // A uniform blue image; the elevation falls from +30 at the top row to -30 at the bottom.
  const int w = 40, h = 61;
  LinearImage sky(w, h);
  std::vector<float> elevation(w * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      sky.At(x, y, 0) = 50.f;
      sky.At(x, y, 1) = 100.f;
      sky.At(x, y, 2) = 220.f;
      elevation[y * w + x] = 30.f - y;
    }
  }
  elevation[0] = std::nanf("");
  MaskInputs inputs;
  inputs.elevation_deg = elevation;
  SkyMaskOptions options;
  options.morphology.opening_radius_px = 0;
  options.morphology.min_component_fraction = 0.0;
  SkyMask mask = ComputeColourSkyMask(sky, inputs, options);
  EXPECT_EQ(mask.ReasonAt(0, 0), MaskReason::kNoRay);
  for (int y = 0; y < h; ++y) {
    const bool above = 30 - y >= 0;
    EXPECT_EQ(IsSky(mask.LabelAt(5, y)), above) << y;
    if (!above) EXPECT_EQ(mask.ReasonAt(5, y), MaskReason::kBelowHorizon);
  }
  EXPECT_EQ(mask.SkyCount(), static_cast<std::size_t>(31 * w - 1));
  options.horizon_deg = 10.0;
  mask = ComputeColourSkyMask(sky, inputs, options);
  EXPECT_EQ(mask.SkyCount(), static_cast<std::size_t>(21 * w - 1));
  inputs.elevation_deg = std::span<const float>(elevation.data(), 5);
  EXPECT_THROW(ComputeColourSkyMask(sky, inputs, options), InputError);
}

}  // namespace
}  // namespace skydome
