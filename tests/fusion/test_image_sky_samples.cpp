// Pixel solid angles and sky samples of one image, against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/image_sky_samples.hpp"
#include "skydome/segmentation/mask_labels.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

Camera Pinhole(int w, int h, double f) {
  CameraIntrinsics k;
  k.model = CameraModel::kPinhole;
  k.width_px = w;
  k.height_px = h;
  k.fx_px = k.fy_px = f;
  k.cx_px = (w - 1) / 2.0;
  k.cy_px = (h - 1) / 2.0;
  return Camera::Create(k, "test");
}

TEST(PixelSolidAngles, PinholeMatchesCosCubedOverFocalSquared) {
  const int w = 64, h = 48;
  const double f = 40;
  const Camera cam = Pinhole(w, h, f);
  std::vector<Eigen::Vector3f> rays;
  std::vector<std::uint8_t> valid;
  cam.UnprojectImage(rays, valid);
  const std::vector<float> omega = PixelSolidAnglesSr(rays, w, h, valid);
  for (int y = 1; y < h - 1; y += 5) {
    for (int x = 1; x < w - 1; x += 7) {
      const double px = (x - (w - 1) / 2.0) / f, py = (y - (h - 1) / 2.0) / f;
      const double cos_theta = 1.0 / std::sqrt(1 + px * px + py * py);
      const double expected = std::pow(cos_theta, 3) / (f * f);
      EXPECT_NEAR(omega[y * w + x], expected, 2e-3 * expected) << x << " " << y;
    }
  }
  // Border pixels use second-order one-sided differences: within a percent at the corner.
  const double px = (w - 1) / 2.0 / f, py = (h - 1) / 2.0 / f;
  const double corner = std::pow(1.0 / std::sqrt(1 + px * px + py * py), 3) / (f * f);
  EXPECT_NEAR(omega[0], corner, 0.01 * corner);
  EXPECT_NEAR(omega[w * h - 1], corner, 0.01 * corner);
}

TEST(PixelSolidAngles, EquirectangularSumsToTheSphere) {
  CameraIntrinsics k;
  k.model = CameraModel::kEquirectangular;
  k.width_px = 256;
  k.height_px = 128;
  const Camera cam = Camera::Create(k, "test");
  std::vector<Eigen::Vector3f> rays;
  std::vector<std::uint8_t> valid;
  cam.UnprojectImage(rays, valid);
  const std::vector<float> omega = PixelSolidAnglesSr(rays, k.width_px, k.height_px, valid);
  double total = 0;
  for (float o : omega) total += o;
  EXPECT_NEAR(total, 4 * kPi, 0.02 * 4 * kPi);
  // A row at latitude lat: cos(lat) dlat dlon per pixel (dlat = pi/(H-1), dlon = 2pi/(W-1)).
  const int y = 40;
  const double lat = kPi / 2 - kPi * y / (k.height_px - 1);
  const double expected = std::cos(lat) * (kPi / (k.height_px - 1)) * (2 * kPi / (k.width_px - 1));
  EXPECT_NEAR(omega[y * k.width_px + 100], expected, 1e-3 * expected);
}

TEST(PixelSolidAngles, NoRayNoWeightAndBadSizesThrow) {
  std::vector<Eigen::Vector3f> rays(4, Eigen::Vector3f::UnitZ());
  std::vector<std::uint8_t> valid{1, 0, 1, 1};
  const std::vector<float> omega = PixelSolidAnglesSr(rays, 2, 2, valid);
  EXPECT_EQ(omega[1], 0.0f);
  EXPECT_THROW(PixelSolidAnglesSr(rays, 3, 2, valid), InputError);
}

struct TinyImage {
  LinearImage radiance{4, 2};
  std::vector<std::uint8_t> labels{0, 1, 2, 2, 1, 0, 2, 1};
  std::vector<Eigen::Vector3f> rays;
  std::vector<float> omega = std::vector<float>(8, 0.25f);
  TinyImage() {
    for (int i = 0; i < 8; ++i) {
      // Directions fanning from east (i = 0) over the zenith to west (i = 7).
      const double a = kPi * i / 7.0;
      rays.emplace_back(std::cos(a), 0.0f, std::sin(a) + 0.01f);
      for (int c = 0; c < 3; ++c) radiance.rgb[3 * i + c] = 1.0f + i + 0.1f * c;
    }
    radiance.rgb[3 * 2 + 0] = -0.5f;  // noise of an HDR source
  }
};

TEST(ImageSkySamples, SkyPixelsInPixelOrderWithTheirWeightAndSource) {
  TinyImage t;
  ImageSampling s;
  s.source_id = 7;
  s.image_reliable = false;
  const std::vector<SkySample> samples = ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s);
  ASSERT_EQ(samples.size(), 6u);
  EXPECT_EQ(samples[0].rgb.x(), t.radiance.rgb[3]);  // pixel 1
  EXPECT_EQ(samples[1].rgb.x(), 0.0f);               // negative read as 0
  EXPECT_EQ(samples[0].weight, 0.25f);
  EXPECT_EQ(samples[0].source_id, 7u);
  EXPECT_FALSE(samples[0].reliable);
  s.only_label = 2;
  EXPECT_EQ(ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s).size(), 3u);
}

TEST(ImageSkySamples, SkyNotMeasuredIsLeftOut) {
  // Pixels 1 and 6 become sky whose radiance is not the sky's (the bloom under open sky): sky in
  // the mask, no sample. 6 sky samples before, 4 after; pixel 2 is then the first.
  TinyImage t;
  t.labels[1] = t.labels[6] = static_cast<std::uint8_t>(MaskLabel::kSkyNotMeasured);
  ImageSampling s;
  const std::vector<SkySample> samples = ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s);
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_EQ(samples[0].rgb.y(), t.radiance.rgb[3 * 2 + 1]);
  s.only_label = 2;
  EXPECT_EQ(ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s).size(), 2u);
}

TEST(ImageSkySamples, StrideScalesTheWeightAndShiftClampsAtZero) {
  TinyImage t;
  ImageSampling s;
  s.stride_px = 2;
  s.shift = Eigen::Vector3f(0.0f, -1.0f, -10.0f);
  const std::vector<SkySample> samples = ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s);
  // Pixels (0, 0) and (2, 0) of the 4 x 2 image: labels 0 and 2.
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_FLOAT_EQ(samples[0].weight, 1.0f);  // 0.25 sr x 2^2
  EXPECT_EQ(samples[0].rgb.x(), 0.0f);       // -0.5 read as 0
  EXPECT_FLOAT_EQ(samples[0].rgb.y(), 1.0f + 2 + 0.1f - 1.0f);
  EXPECT_EQ(samples[0].rgb.z(), 0.0f);       // shifted below 0: 0
}

// Every value read as zero is counted: the sky pixels 1, 2, 3, 4, 6, 7 hold 1 + i + 0.1 c (pixel 2's
// R is -0.5); a shift of -4.5 takes below zero every channel of pixels 1, 2 and 3 (1 + i + 0.2 <= 4.2)
// and none of 4, 6, 7 (>= 5): 9 values.
TEST(ImageSkySamples, ValuesBelowZeroAreCounted) {
  TinyImage t;
  ImageSampling s;
  long long clamped = 0;
  ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s, &clamped);
  EXPECT_EQ(clamped, 1);  // the HDR noise alone
  s.shift = Eigen::Vector3f::Constant(-4.5f);
  clamped = 0;
  ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s, &clamped);
  EXPECT_EQ(clamped, 9);
}

TEST(ImageSkySamples, PerDirectionReliabilityFollowsTheAngleToTheSun) {
  TinyImage t;
  ImageSampling s;
  s.per_direction_reliability = true;
  s.sun_dir_enu = Eigen::Vector3d(1, 0, 0.2).normalized();  // low in the east
  const std::vector<SkySample> samples = ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s);
  for (const SkySample& sample : samples) {
    const double angle_deg = std::acos(sample.dir_enu.normalized().dot(s.sun_dir_enu)) * 180 / kPi;
    EXPECT_EQ(sample.reliable, angle_deg > 90.0) << angle_deg;
  }
}

// The edge ramp's factors (SkyEdgeWeights) scale each sample's weight; a factor of 0 gives none.
TEST(ImageSkySamples, WeightFactorsScaleTheWeightsAndZeroDropsTheSample) {
  TinyImage t;
  const std::vector<float> factor{1.0f, 0.5f, 0.0f, 1.0f, 0.25f, 1.0f, 1.0f, 1.0f};
  ImageSampling s;
  s.weight_scale = factor;
  const std::vector<SkySample> samples = ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s);
  ASSERT_EQ(samples.size(), 5u);  // the sky pixels 1, 3, 4, 6, 7; pixel 2 dropped
  EXPECT_FLOAT_EQ(samples[0].weight, 0.125f);
  EXPECT_FLOAT_EQ(samples[1].weight, 0.25f);
  EXPECT_FLOAT_EQ(samples[2].weight, 0.0625f);
  const std::vector<float> short_factor(7, 1.0f);
  s.weight_scale = short_factor;
  EXPECT_THROW(ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, s), InputError);
}

TEST(ImageSkySamples, BadSizesThrow) {
  TinyImage t;
  t.labels.pop_back();
  EXPECT_THROW(ImageSkySamples(t.radiance, t.labels, t.rays, t.omega, {}), InputError);
  TinyImage u;
  ImageSampling s;
  s.stride_px = 0;
  EXPECT_THROW(ImageSkySamples(u.radiance, u.labels, u.rays, u.omega, s), InputError);
}

}  // namespace
}  // namespace skydome
