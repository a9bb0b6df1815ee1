#include "skydome/fusion/geometry_preview.hpp"

#include <opencv2/imgcodecs.hpp>

#include <array>

#include "skydome/core/error.hpp"

namespace skydome {

namespace {

// RGB per GeometryLabel.
constexpr std::array<std::array<std::uint8_t, 3>, kGeometryLabelCount> kColours{{
    {0, 0, 0},        // not cast: black
    {80, 150, 255},   // open sky: blue
    {150, 150, 150},  // unknown: grey
    {230, 200, 150},  // building: sand
    {30, 120, 40},    // vegetation: green
    {100, 70, 50},    // ground: brown
    {255, 140, 0},    // other: orange
    {150, 230, 120},  // foliage: light green
    {160, 40, 160},   // margin: purple
}};

}  // namespace

void WriteGeometryLabelsPng(const std::filesystem::path& path, const GeometryLabels& labels,
                            const SkyMask* fused, std::span<const std::uint8_t> truth_sky,
                            std::span<const std::uint8_t> evaluate) {
  cv::Mat image(labels.height_px, labels.width_px, CV_8UC3);
  for (int y = 0; y < labels.height_px; ++y) {
    for (int x = 0; x < labels.width_px; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * labels.width_px + x;
      std::array<std::uint8_t, 3> c = kColours.at(labels.labels[i]);
      const bool counted = evaluate.empty() || (evaluate.size() == labels.labels.size() && evaluate[i] != 0);
      if (fused != nullptr && truth_sky.size() == labels.labels.size() && counted) {
        const bool taken = fused->labels[i] != 0, truth = truth_sky[i] != 0;
        if (taken && !truth) c = {255, 0, 0};
        if (!taken && truth) c = {255, 255, 0};
      }
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(c[2], c[1], c[0]);
    }
  }
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (!cv::imwrite(path.string(), image)) throw ProcessingError(path.string() + ": cannot write the PNG");
}

}  // namespace skydome
