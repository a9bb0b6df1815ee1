#include <unistd.h>

#include <algorithm>
#include <array>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <system_error>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/colour_tests.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;

// RGB of each label (sky) and each reason (not sky): docs/colour_masks.md has the legend.
constexpr std::array<std::array<std::uint8_t, 3>, kMaskLabelCount> kLabelColours{{
    {0, 0, 0}, {235, 235, 235}, {40, 110, 255}, {120, 230, 230}}};
constexpr std::array<std::array<std::uint8_t, 3>, kMaskReasonCount> kReasonColours{{
    {0, 0, 0},        // none (unused: sky pixels take their label's colour)
    {0, 0, 0},        // no ray: black
    {70, 70, 70},     // below horizon: dark grey
    {255, 0, 255},    // overexposed: magenta
    {255, 160, 220},  // bloom: pink
    {20, 30, 90},     // dark: navy
    {150, 100, 50},   // colour: brown
    {255, 140, 0},    // morphology: orange
    {200, 30, 30},    // geometry (fused masks): red
}};

void WritePng(const fs::path& path, const cv::Mat& image) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  // The encoder is chosen by the extension, so the temporary name ends in .png too.
  const fs::path temporary =
      path.parent_path() / (path.stem().string() + ".tmp" + std::to_string(::getpid()) + ".png");
  bool written = false;
  try {
    written = cv::imwrite(temporary.string(), image);
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) {
    fs::remove(temporary, ec);
    throw ProcessingError(path.string() + ": cannot write the PNG");
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw ProcessingError(path.string() + ": cannot rename the PNG into place");
  }
}

// The image scaled so the 99th percentile of its brightest channel is 1, sRGB-encoded, as BGR.
cv::Mat ToneMapped(const LinearImage& radiance) {
  std::vector<float> peaks(radiance.PixelCount());
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    peaks[i] = std::max({radiance.rgb[3 * i], radiance.rgb[3 * i + 1], radiance.rgb[3 * i + 2]});
  }
  float white = 1.0f;
  if (!peaks.empty()) {
    auto p99 = peaks.begin() + static_cast<std::ptrdiff_t>(peaks.size() * 99 / 100);
    std::nth_element(peaks.begin(), p99, peaks.end());
    if (*p99 > 0.0f) white = *p99;
  }
  cv::Mat out(radiance.height_px, radiance.width_px, CV_8UC3);
  auto* bgr = out.ptr<std::uint8_t>();
  for (std::size_t i = 0; i < radiance.PixelCount(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double v = SrgbEncode(radiance.rgb[3 * i + c] / white);
      bgr[3 * i + 2 - c] = static_cast<std::uint8_t>(std::lround(255.0 * v));
    }
  }
  return out;
}

}  // namespace

void WriteMaskPng(const std::filesystem::path& path, const SkyMask& mask) {
  if (mask.labels.size() != static_cast<std::size_t>(mask.width_px) * mask.height_px ||
      mask.labels.empty()) {
    throw ProcessingError(path.string() + ": the mask is empty or its size disagrees");
  }
  const cv::Mat image(mask.height_px, mask.width_px, CV_8U,
                      const_cast<std::uint8_t*>(mask.labels.data()));
  WritePng(path, image);
}

void WriteMaskPreviewPng(const std::filesystem::path& path, const SkyMask& mask,
                         const LinearImage* radiance, int max_width_px) {
  const std::size_t n = static_cast<std::size_t>(mask.width_px) * mask.height_px;
  if (mask.labels.size() != n || mask.reasons.size() != n || n == 0) {
    throw ProcessingError(path.string() + ": the mask is empty or its size disagrees");
  }
  cv::Mat labels(mask.height_px, mask.width_px, CV_8UC3);
  auto* bgr = labels.ptr<std::uint8_t>();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& rgb = mask.labels[i] != 0 ? kLabelColours.at(mask.labels[i])
                                          : kReasonColours.at(mask.reasons[i]);
    for (int c = 0; c < 3; ++c) bgr[3 * i + 2 - c] = rgb[c];
  }
  cv::Mat preview = labels;
  if (radiance) {
    if (radiance->width_px != mask.width_px || radiance->height_px != mask.height_px ||
        radiance->rgb.size() != 3 * n) {
      throw ProcessingError(path.string() + ": image and mask sizes disagree");
    }
    cv::hconcat(ToneMapped(*radiance), labels, preview);
  }
  if (max_width_px > 0 && preview.cols > max_width_px) {
    const double scale = static_cast<double>(max_width_px) / preview.cols;
    cv::resize(preview, preview, cv::Size(), scale, scale, cv::INTER_AREA);
  }
  WritePng(path, preview);
}

}  // namespace skydome
