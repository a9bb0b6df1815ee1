#include "skydome/segmentation/morphology.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

void CheckSize(const std::vector<std::uint8_t>& set, int width_px, int height_px,
               const char* what) {
  if (width_px < 0 || height_px < 0 ||
      set.size() != static_cast<std::size_t>(width_px) * height_px) {
    throw InputError(std::string(what) + ": " + std::to_string(set.size()) + " bytes for a " +
                     std::to_string(width_px) + " x " + std::to_string(height_px) + " image");
  }
}

cv::Mat DiscMat(int radius_px) {
  const std::vector<std::uint8_t> disc = DiscKernel(radius_px);
  return cv::Mat(2 * radius_px + 1, 2 * radius_px + 1, CV_8U,
                 const_cast<std::uint8_t*>(disc.data()))
      .clone();
}

// Outside the image: 0 for a dilation (nothing there), 1 for an erosion (so the border does not
// eat the sky that touches the frame, as it always does at the top of an upward image).
void Erode(cv::Mat& image, const cv::Mat& kernel) {
  cv::erode(image, image, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(1));
}
void Dilate(cv::Mat& image, const cv::Mat& kernel) {
  cv::dilate(image, image, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
}

// Components (8-connected) of the 0/1 `image` with fewer than `min_pixels` pixels set to 0.
void RemoveSmallComponents(cv::Mat& image, double min_pixels) {
  cv::Mat component, stats, centroids;
  const int count = cv::connectedComponentsWithStats(image, component, stats, centroids, 8, CV_32S);
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(count), 0);
  for (int c = 1; c < count; ++c) {
    keep[c] = static_cast<double>(stats.at<int>(c, cv::CC_STAT_AREA)) >= min_pixels ? 1 : 0;
  }
  for (int y = 0; y < image.rows; ++y) {
    const int* row = component.ptr<int>(y);
    std::uint8_t* out = image.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.cols; ++x) out[x] = keep[row[x]];
  }
}

}  // namespace

void MorphologyOptions::Check() const {
  if (opening_radius_px < 0 || opening_radius_px > 100) {
    throw InputError("morphology.opening_radius_px = " + std::to_string(opening_radius_px) +
                     ": must be in 0..100");
  }
  if (closing_radius_px < 0 || closing_radius_px > 100) {
    throw InputError("morphology.closing_radius_px = " + std::to_string(closing_radius_px) +
                     ": must be in 0..100");
  }
  if (!std::isfinite(min_component_fraction) || min_component_fraction < 0.0 ||
      min_component_fraction > 1.0) {
    throw InputError("morphology.min_component_fraction = " +
                     std::to_string(min_component_fraction) + ": must be in [0, 1]");
  }
}

std::vector<std::uint8_t> DiscKernel(int radius_px) {
  if (radius_px < 0) throw InputError("DiscKernel: radius " + std::to_string(radius_px) + " < 0");
  const int size = 2 * radius_px + 1;
  std::vector<std::uint8_t> disc(static_cast<std::size_t>(size) * size, 0);
  for (int dy = -radius_px; dy <= radius_px; ++dy) {
    for (int dx = -radius_px; dx <= radius_px; ++dx) {
      if (dx * dx + dy * dy <= radius_px * radius_px) {
        disc[static_cast<std::size_t>(dy + radius_px) * size + dx + radius_px] = 1;
      }
    }
  }
  return disc;
}

void FilterSkyMorphology(std::vector<std::uint8_t>& sky, int width_px, int height_px,
                         const MorphologyOptions& options) {
  CheckSize(sky, width_px, height_px, "FilterSkyMorphology");
  options.Check();
  if (sky.empty()) return;
  for (auto& value : sky) value = value != 0 ? 1 : 0;
  cv::Mat image(height_px, width_px, CV_8U, sky.data());
  if (options.opening_radius_px > 0) {
    const cv::Mat kernel = DiscMat(options.opening_radius_px);
    Erode(image, kernel);
    Dilate(image, kernel);
  }
  const double min_pixels = options.min_component_fraction * static_cast<double>(sky.size());
  if (min_pixels <= 1.0) return;
  RemoveSmallComponents(image, min_pixels);
}

std::vector<std::uint8_t> KeepLargeComponents(const std::vector<std::uint8_t>& set, int width_px,
                                              int height_px, double min_pixels) {
  CheckSize(set, width_px, height_px, "KeepLargeComponents");
  if (!(min_pixels >= 0.0)) {
    throw InputError("KeepLargeComponents: min_pixels " + std::to_string(min_pixels) + " < 0");
  }
  std::vector<std::uint8_t> kept(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) kept[i] = set[i] != 0 ? 1 : 0;
  if (min_pixels <= 1.0 || set.empty()) return kept;
  cv::Mat image(height_px, width_px, CV_8U, kept.data());
  RemoveSmallComponents(image, min_pixels);
  return kept;
}

std::vector<std::uint8_t> CloseSet(const std::vector<std::uint8_t>& set, int width_px,
                                   int height_px, int radius_px) {
  CheckSize(set, width_px, height_px, "CloseSet");
  if (radius_px < 0) throw InputError("CloseSet: radius " + std::to_string(radius_px) + " < 0");
  std::vector<std::uint8_t> closed(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) closed[i] = set[i] != 0 ? 1 : 0;
  if (radius_px == 0 || set.empty()) return closed;
  cv::Mat image(height_px, width_px, CV_8U, closed.data());
  const cv::Mat kernel = DiscMat(radius_px);
  Dilate(image, kernel);
  Erode(image, kernel);
  return closed;
}

}  // namespace skydome
