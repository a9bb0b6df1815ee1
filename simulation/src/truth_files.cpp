// Label maps and previews through OpenCV's PNG codec.
#include "skydome/simulation/truth_files.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

void Write(const std::filesystem::path& path, const cv::Mat& mat) {
  std::filesystem::create_directories(path.parent_path());
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), mat);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw ProcessingError(path.string() + ": cannot write the PNG");
}

double Srgb(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

}  // namespace

void WriteLabelPng(const std::filesystem::path& path, int width_px, int height_px,
                   const std::vector<std::uint8_t>& values) {
  if (width_px < 1 || height_px < 1 || values.size() != static_cast<std::size_t>(width_px) * height_px) {
    throw InputError(path.string() + ": label map size does not match " + std::to_string(width_px) + " x " +
                     std::to_string(height_px));
  }
  cv::Mat mat(height_px, width_px, CV_8UC1, const_cast<std::uint8_t*>(values.data()));
  Write(path, mat);
}

void WritePreviewPng(const std::filesystem::path& path, int width_px, int height_px, const std::vector<float>& rgb,
                     double white) {
  if (width_px < 1 || height_px < 1 || rgb.size() != 3 * static_cast<std::size_t>(width_px) * height_px) {
    throw InputError(path.string() + ": preview size does not match");
  }
  if (!(white > 0) || !std::isfinite(white)) white = 1.0;
  cv::Mat mat(height_px, width_px, CV_8UC3);
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) {
      const std::size_t i = 3 * (static_cast<std::size_t>(y) * width_px + x);
      auto& px = mat.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) {  // OpenCV stores BGR
        px[2 - c] = static_cast<std::uint8_t>(std::lround(255.0 * Srgb(rgb[i + c] / white)));
      }
    }
  }
  Write(path, mat);
}

}  // namespace skydome
