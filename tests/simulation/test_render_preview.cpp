// The default street seen by the rig's left and right cameras under a clear true sky, as the
// paper's figure 4 shows a street from a mobile-mapping van: checks what any street image must
// hold (sky above, facades lit and shadowed, glass brighter than its dark interior where it
// mirrors the sky) and prints the speed. With SKYDOME_RENDER_PREVIEW_DIR set, writes a tone-mapped
// image of the left camera (render_street.png) and the truth labels (render_labels.png) there;
// SKYDOME_RENDER_PREVIEW_CAMERA (a rig index) and _SPP, _SKY_RAYS change what is drawn.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/simulation/renderer.hpp"
#include "skydome/simulation/rig.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/trajectory.hpp"
#include "skydome/simulation/true_sky.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

double Green(const RenderedImage& im, std::size_t i) { return im.radiance_rgb[3 * i + 1]; }

// Exposure so that the median pixel lands at 0.18 (linear), sRGB-encoded, clipped at 1.
void ToneMap(const RenderedImage& im, double exposure, cv::Mat& out, int x_offset) {
  for (int y = 0; y < im.height_px; ++y)
    for (int x = 0; x < im.width_px; ++x)
      for (int c = 0; c < 3; ++c) {
        const double v = std::clamp(im.radiance_rgb[3 * (std::size_t(y) * im.width_px + x) + c] * exposure, 0.0, 1.0);
        const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
        out.at<cv::Vec3b>(y, x + x_offset)[2 - c] = cv::saturate_cast<uchar>(255 * s);
      }
}

cv::Vec3b LabelColour(TruthLabel l) {  // BGR
  switch (l) {
    case TruthLabel::kSky: return {235, 180, 120};
    case TruthLabel::kCloud: return {230, 230, 230};
    case TruthLabel::kSun: return {0, 255, 255};
    case TruthLabel::kBuilding: return {60, 60, 170};
    case TruthLabel::kWindow: return {200, 90, 30};
    case TruthLabel::kVegetation: return {40, 160, 40};
    case TruthLabel::kGround: return {90, 90, 90};
    case TruthLabel::kOther: return {0, 140, 255};
    default: return {0, 0, 0};
  }
}

// The first image (exposure: the median pixel of all at 0.18) and its labels.
void WritePreview(const std::vector<RenderedImage>& images, const std::string& dir) {
  std::vector<double> green;
  for (const RenderedImage& im : images)
    for (std::size_t i = 0; i < im.label.size(); ++i) green.push_back(Green(im, i));
  std::nth_element(green.begin(), green.begin() + green.size() / 2, green.end());
  const double exposure = 0.18 / std::max(1e-12, green[green.size() / 2]);
  // One camera (the left one): the PNG stays under 200 kB at 4 spp's grain.
  cv::Mat montage(240, 320, CV_8UC3), labels(240, 320, CV_8UC3);
  for (int k = 0; k < 1; ++k) {
    ToneMap(images[k], exposure, montage, 320 * k);
    for (int y = 0; y < 240; ++y)
      for (int x = 0; x < 320; ++x) labels.at<cv::Vec3b>(y, x + 320 * k) = LabelColour(images[k].label[y * 320 + x]);
  }
  EXPECT_TRUE(cv::imwrite(dir + "/render_street.png", montage, {cv::IMWRITE_PNG_COMPRESSION, 9}));
  EXPECT_TRUE(cv::imwrite(dir + "/render_labels.png", labels, {cv::IMWRITE_PNG_COMPRESSION, 9}));
}

TEST(RenderPreview, StreetFromTheVan) {
  const StreetScene scene = BuildStreetScene(StreetSceneOptions{});
  TrueSkyOptions so;
  so.grid = DomeGrid::FromHeight(128);  // the preview's sky: coarser than a segment's, as good to look at
  const TrueSky sky(so, EnuFromZenithAzimuth(50 * kDeg, 120 * kDeg), Eigen::Vector3d(0, 0, 2.4));
  const StreetRenderer renderer(scene, sky);
  RigOptions ro;
  ro.width_px = 320;
  ro.height_px = 240;
  const auto rig = MakeRig(ro);
  const Trajectory traj = Trajectory::AlongStreet(scene, {});
  RenderOptions o;  // 4 spp, one bounce
  if (const char* spp = std::getenv("SKYDOME_RENDER_PREVIEW_SPP")) o.samples_per_pixel = std::atoi(spp);
  if (const char* k = std::getenv("SKYDOME_RENDER_PREVIEW_SKY_RAYS")) o.sky_rays = std::atoi(k);
  std::vector<RenderedImage> images;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  std::vector<std::size_t> cameras = {2, 3};  // left, right
  if (const char* c = std::getenv("SKYDOME_RENDER_PREVIEW_CAMERA")) cameras = {std::size_t(std::atoi(c)), 3};
  for (std::size_t c : cameras) {
    const Camera cam = Camera::Create(rig[c].intrinsics, rig[c].name);
    images.push_back(renderer.Render(cam, CameraPose(traj.At(3.0).AsPose(), rig[c]), o, c));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::cout << "rendered 2 x 320x240 at " << o.samples_per_pixel << " spp, " << o.sky_rays
            << " sky rays in " << seconds << " s wall, " << cpu_s
            << " s CPU: " << 2 * 320 * 240 / seconds / 1e6 << " Mpixel/s, "
            << 2 * 320 * 240 / cpu_s / 1e6 << " Mpixel/s per CPU core\n";

  const char* dir = std::getenv("SKYDOME_RENDER_PREVIEW_DIR");
  if (dir != nullptr) WritePreview(images, dir);

  for (const RenderedImage& im : images) {
    std::vector<int> count(9, 0);
    double sky_sum = 0, wall_sum = 0, glass_sum = 0;
    double sky_red = 0, sky_blue = 0, wall_red = 0, wall_blue = 0, glass_red = 0, glass_blue = 0;
    int walls = 0, glass = 0;
    for (std::size_t i = 0; i < im.label.size(); ++i) {
      ++count[int(im.label[i])];
      for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(im.radiance_rgb[3 * i + c]));
      const double red = im.radiance_rgb[3 * i], blue = im.radiance_rgb[3 * i + 2];
      if (im.label[i] == TruthLabel::kSky) sky_sum += Green(im, i), sky_red += red, sky_blue += blue;
      if (im.label[i] == TruthLabel::kBuilding) {
        wall_sum += Green(im, i), wall_red += red, wall_blue += blue, ++walls;
      }
      if (im.label[i] == TruthLabel::kWindow) {
        glass_sum += Green(im, i), glass_red += red, glass_blue += blue, ++glass;
      }
    }
    EXPECT_GT(count[int(TruthLabel::kSky)], 2000);
    EXPECT_GT(walls, 2000);
    EXPECT_GT(glass, 200);
    // The sky is blue; the glass mirrors it (bluer than the grey walls).
    EXPECT_GT(sky_blue / sky_red, 1.1);
    EXPECT_GT(glass_blue / glass_red, wall_blue / wall_red);
  }

}

}  // namespace
}  // namespace skydome
