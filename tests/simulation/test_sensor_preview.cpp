// The artifacts on a street-like pattern, one at a time, against the artifact-free exposure: each
// must change the image where the physics says and only there. With SKYDOME_SENSOR_PREVIEW_DIR set,
// writes one tone-mapped PNG per artifact and a montage there, to look at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "sensor_test_pattern.hpp"
#include "skydome/simulation/sensor_model.hpp"

namespace skydome {
namespace {

constexpr double kGain = 1.0;

struct Panel {
  std::string name;
  SensorOptions options;
  double gain = kGain;  // exposure scaled by kGain / gain: the same DN from fewer electrons
};

// Base: the ideal sensor but with its clipping, which no camera can switch off.
std::vector<Panel> Panels() {
  const SensorOptions ideal = SensorOptions::Ideal();
  std::vector<Panel> panels;
  panels.push_back({"ideal", ideal});
  SensorOptions o = ideal;
  o.white_balance = SensorOptions{}.white_balance;  // the default camera's colour balance
  o.radiance_to_electrons = SensorOptions{}.radiance_to_electrons;
  panels.push_back({"white_balance", o});
  o = ideal;
  o.bloom.artifact = {true, 0.005};
  panels.push_back({"bloom", o});
  o = ideal;
  o.smear.artifact = {true, 1e-4};
  panels.push_back({"smear", o});
  o = ideal;
  o.flare.veil = {true, 0.05};
  panels.push_back({"veil", o});
  o = ideal;
  o.flare.glare = {true, 0.3};
  panels.push_back({"glare", o});
  o = ideal;
  o.vignetting.enabled = true;
  panels.push_back({"vignetting", o});
  o = ideal;
  o.shot_noise = true;
  o.read_noise_e = 6.0;
  panels.push_back({"noise", o, 32.0});  // 32x less light, 32x the gain: the noise shows
  panels.push_back({"default", SensorOptions{}});
  panels.push_back({"worn", SensorOptions::Worn()});
  return panels;
}

cv::Mat ToneMap(const SensorOutput& out) {
  cv::Mat bgr(out.height_px, out.width_px, CV_8UC3);
  const double max_dn = std::ldexp(1.0, out.bit_depth) - 1.0;
  for (int y = 0; y < out.height_px; ++y)
    for (int x = 0; x < out.width_px; ++x)
      for (int c = 0; c < 3; ++c) {
        const double v = out.dn[(std::size_t(y) * out.width_px + x) * 3 + c] / max_dn;
        bgr.at<cv::Vec3b>(y, x)[2 - c] = cv::saturate_cast<uchar>(255.0 * std::pow(v, 1.0 / 2.2));
      }
  return bgr;
}

class SensorPreview : public ::testing::Test {
 protected:
  void SetUp() override {
    pattern_ = test::MakeTestPattern();
    exposure_s_ = ChooseExposure(pattern_.radiance, kGain, SensorOptions::Ideal(), 0.5, 1200.0);
  }
  SensorOutput Run(const SensorOptions& o, double gain = kGain) const {
    return Expose(pattern_.radiance, exposure_s_ * kGain / gain, gain, pattern_.context, o);
  }
  double Dn(const SensorOutput& out, int x, int y, int c) const {
    return out.dn[(std::size_t(y) * out.width_px + x) * 3 + c];
  }
  test::TestPattern pattern_;
  double exposure_s_ = 0;
};

TEST_F(SensorPreview, WritesMontageWhenAsked) {
  const char* dir = std::getenv("SKYDOME_SENSOR_PREVIEW_DIR");
  std::vector<cv::Mat> tiles;
  for (const Panel& panel : Panels()) {
    const SensorOutput out = Run(panel.options, panel.gain);
    EXPECT_EQ(out.dn.size(), pattern_.radiance.rgb.size()) << panel.name;
    cv::Mat image = ToneMap(out);
    if (dir) {
      cv::imwrite(std::string(dir) + "/sensor_" + panel.name + ".png", image);
      const cv::Point sun(static_cast<int>(pattern_.context.sun_px->x()),
                          static_cast<int>(pattern_.context.sun_px->y()));
      const cv::Rect around = cv::Rect(sun.x - 70, sun.y - 70, 140, 140) & cv::Rect(0, 0, image.cols, image.rows);
      cv::Mat zoom;
      cv::resize(image(around), zoom, cv::Size(), 3, 3, cv::INTER_NEAREST);
      cv::imwrite(std::string(dir) + "/zoom_" + panel.name + ".png", zoom);
    }
    cv::Mat tile;
    cv::resize(image, tile, cv::Size(240, 150), 0, 0, cv::INTER_AREA);
    cv::putText(tile, panel.name, cv::Point(5, 144), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3);
    cv::putText(tile, panel.name, cv::Point(5, 144), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1);
    tiles.push_back(tile);
  }
  ASSERT_EQ(tiles.size(), 10u);
  cv::Mat top, bottom, montage;
  cv::hconcat(std::vector<cv::Mat>(tiles.begin(), tiles.begin() + 5), top);
  cv::hconcat(std::vector<cv::Mat>(tiles.begin() + 5, tiles.end()), bottom);
  cv::vconcat(top, bottom, montage);
  if (dir) cv::imwrite(std::string(dir) + "/sensor_artifacts.png", montage, {cv::IMWRITE_PNG_COMPRESSION, 9});
}

TEST_F(SensorPreview, BloomBrightensOnlyAroundTheSun) {
  SensorOptions o = SensorOptions::Ideal();
  const SensorOutput base = Run(o);
  o.bloom.artifact = {true, 0.005};
  const SensorOutput bloom = Run(o);
  const int sx = static_cast<int>(pattern_.context.sun_px->x()), sy = static_cast<int>(pattern_.context.sun_px->y());
  // 40 and 80 px out (past the clipped aureole), the halo.
  EXPECT_GT(Dn(bloom, sx + 40, sy, 1), Dn(base, sx + 40, sy, 1) + 100);
  EXPECT_GT(Dn(bloom, sx, sy + 80, 1), Dn(base, sx, sy + 80, 1) + 10);
  // Beyond the widest kernel's reach (4 * 9 sigma from the sun's rim) nothing changes.
  const double reach_px = 4 * 9 * o.bloom.sigma_px + 3 + 1;
  for (int y = 0; y < base.height_px; y += 7)
    for (int x = 0; x < base.width_px; x += 7)
      if (std::max(std::abs(x - sx), std::abs(y - sy)) > reach_px)  // the kernel's support is square
        for (int c = 0; c < 3; ++c) ASSERT_EQ(Dn(bloom, x, y, c), Dn(base, x, y, c)) << x << "," << y;
}

TEST_F(SensorPreview, SmearStreaksTheSunsColumnOnly) {
  SensorOptions o = SensorOptions::Ideal();
  const SensorOutput base = Run(o);
  o.smear.artifact = {true, 1e-4};
  const SensorOutput smear = Run(o);
  const int sx = static_cast<int>(pattern_.context.sun_px->x());
  const int wall_y = pattern_.radiance.height_px - 10;
  EXPECT_GT(Dn(smear, sx, wall_y, 1), Dn(base, sx, wall_y, 1) + 100);  // the streak through the walls
  // A column far from the sun gains only the smear of its own (dim) light.
  EXPECT_GT(Dn(smear, sx, wall_y, 1) - Dn(base, sx, wall_y, 1),
            10 * (Dn(smear, 20, wall_y, 1) - Dn(base, 20, wall_y, 1)));
}

TEST_F(SensorPreview, VeilLiftsTheDarkestPixels) {
  SensorOptions o = SensorOptions::Ideal();
  const SensorOutput base = Run(o);
  o.flare.veil = {true, 0.05};
  const SensorOutput veil = Run(o);
  const double lift =
      Dn(veil, 30, pattern_.radiance.height_px - 5, 1) - Dn(base, 30, pattern_.radiance.height_px - 5, 1);
  EXPECT_NEAR(lift, veil.veil_dn[1], 1.0);
  EXPECT_GT(veil.veil_dn[1], 50.0);
}

TEST_F(SensorPreview, WhiteBalanceClipsBlueBeforeRedNearTheSun) {
  SensorOptions o = SensorOptions::Ideal();
  o.white_balance = SensorOptions{}.white_balance;
  o.radiance_to_electrons = SensorOptions{}.radiance_to_electrons;
  const SensorOutput out = Run(o);
  // The rosy rim: blue clipped, red and green not, red above green (pink).
  int rosy = 0;
  for (std::size_t p = 0; p < out.clipped.size(); ++p)
    if (out.clipped[p] == 4 && out.dn[3 * p] > out.dn[3 * p + 1] + 200) ++rosy;
  EXPECT_GT(rosy, 20);
}

}  // namespace
}  // namespace skydome
