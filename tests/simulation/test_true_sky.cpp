// The tabulated true sky: symmetry about the solar vertical, blue zenith, aureole, clouds and
// overcast, parallax, determinism; and (disabled by default) PNG previews written to /tmp.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/simulation/true_sky.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

double Luminance(const Eigen::Vector3d& rgb) {
  return 0.2126 * rgb.x() + 0.7152 * rgb.y() + 0.0722 * rgb.z();
}

TrueSkyOptions SmallOptions(int height = 64) {
  TrueSkyOptions o;
  o.grid = DomeGrid::FromHeight(height);
  o.atmosphere.view_steps = 32;
  o.atmosphere.sun_steps = 12;
  return o;
}

Eigen::Vector3d Sun(double elevation_deg, double azimuth_deg) {
  return EnuFromZenithAzimuth((90 - elevation_deg) * kDeg, azimuth_deg * kDeg);
}

// sRGB-encoded, exposed so that the median sky pixel is 0.25 (linear), clipped at 1.
void WritePreview(const TrueSky& sky, const std::string& path) {
  const DomeGrid& g = sky.dome().grid;
  std::vector<double> luminance;
  for (int y = 0; y < g.height_px / 2; ++y) {
    for (int x = 0; x < g.width_px; ++x) luminance.push_back(Luminance(sky.dome().At(x, y).cast<double>()));
  }
  std::nth_element(luminance.begin(), luminance.begin() + luminance.size() / 2, luminance.end());
  const double exposure = 0.25 / std::max(1e-12, luminance[luminance.size() / 2]);
  cv::Mat image(g.height_px / 2, g.width_px, CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const Eigen::Vector3d l = sky.RadianceWithSunRgb(g.DirectionEnu(x, y)) * exposure;
      cv::Vec3b& px = image.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) {
        const double v = std::clamp(l[c], 0.0, 1.0);
        const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
        px[2 - c] = cv::saturate_cast<uchar>(255 * s);
      }
    }
  }
  cv::imwrite(path, image);
}

TEST(TrueSkyPreview, DISABLED_WritePngPreviews) {
  struct Case {
    const char* name;
    double cover;
    double elevation_deg;
  };
  for (const Case c : {Case{"clear", 0.0, 30}, Case{"clear", 0.0, 80}, Case{"cloudy50", 0.5, 30},
                       Case{"cloudy50", 0.5, 80}, Case{"overcast", 1.0, 30},
                       Case{"overcast", 1.0, 80}}) {
    TrueSkyOptions o;
    o.grid = DomeGrid::FromHeight(256);
    if (c.cover > 0) {
      CloudParams clouds;
      clouds.cover = c.cover;
      if (c.cover >= 1) {
        clouds.optical_depth_floor = 40;
        clouds.optical_depth_max = 80;
      }
      o.clouds = clouds;
    }
    const TrueSky sky(o, Sun(c.elevation_deg, 135), Eigen::Vector3d::Zero());
    const std::string path = std::string("/tmp/truesky_") + c.name + "_" +
                             std::to_string(int(c.elevation_deg)) + ".png";
    WritePreview(sky, path);
    const Eigen::Vector3d zenith = sky.RadianceRgb({0, 0, 1});
    std::printf("%s: zenith rgb %.4f %.4f %.4f, direct %.3f %.3f %.3f\n", path.c_str(), zenith.x(),
                zenith.y(), zenith.z(), sky.DirectIrradianceRgb().x(),
                sky.DirectIrradianceRgb().y(), sky.DirectIrradianceRgb().z());
    EXPECT_GT(zenith.sum(), 0.0);
  }
}

}  // namespace
}  // namespace skydome
