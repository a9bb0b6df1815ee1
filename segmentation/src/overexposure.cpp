#include "skydome/segmentation/overexposure.hpp"

#include <opencv2/imgproc.hpp>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/morphology.hpp"

namespace skydome {

std::vector<std::uint8_t> OverexposedPixels(const LinearImage& image) {
  if (image.saturated.size() != image.PixelCount()) {
    throw InputError("overexposure: saturation flags hold " +
                     std::to_string(image.saturated.size()) + " bytes for " +
                     std::to_string(image.PixelCount()) + " pixels");
  }
  std::vector<std::uint8_t> mask(image.PixelCount());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = image.saturated[i] != 0 ? 1 : 0;
  return mask;
}

std::vector<std::uint8_t> GrowOverexposure(const std::vector<std::uint8_t>& mask, int width_px,
                                           int height_px, int radius_px) {
  if (width_px < 0 || height_px < 0 ||
      mask.size() != static_cast<std::size_t>(width_px) * height_px) {
    throw InputError("GrowOverexposure: mask of " + std::to_string(mask.size()) +
                     " bytes for a " + std::to_string(width_px) + " x " +
                     std::to_string(height_px) + " image");
  }
  if (radius_px < 0) {
    throw InputError("GrowOverexposure: bloom radius " + std::to_string(radius_px) + " < 0");
  }
  std::vector<std::uint8_t> grown(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) grown[i] = mask[i] != 0 ? 1 : 0;
  if (radius_px == 0 || mask.empty()) return grown;
  std::vector<std::uint8_t> disc = DiscKernel(radius_px);
  const cv::Mat kernel(2 * radius_px + 1, 2 * radius_px + 1, CV_8U, disc.data());
  cv::Mat image(height_px, width_px, CV_8U, grown.data());
  // Beyond the border nothing is overexposed: a constant 0 border, not OpenCV's default.
  cv::dilate(image, image, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  return grown;
}

}  // namespace skydome
