#include "sky_growth.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <opencv2/imgproc.hpp>

namespace skydome::fusion_internal {

namespace {

float Brightest(const LinearImage& image, std::size_t i) {
  const float* p = &image.rgb[3 * i];
  return std::max({p[0], p[1], p[2], 0.0f});
}

}  // namespace

std::vector<std::uint8_t> GrowFromSeeds(const std::vector<GrowthRole>& roles, int width_px, int height_px,
                                        const LinearImage* radiance, double max_step) {
  const std::size_t n = roles.size();
  std::vector<std::uint8_t> grown(n, 0);
  const bool step_test = radiance != nullptr && max_step > 0.0;
  auto smooth = [&](std::size_t from, std::size_t to) {
    if (!step_test) return true;
    const double a = Brightest(*radiance, from), b = Brightest(*radiance, to);
    return std::abs(a - b) <= max_step * std::max(a, b);
  };
  std::vector<std::size_t> frontier;
  for (std::size_t i = 0; i < n; ++i) {
    if (roles[i] == GrowthRole::kSeed) frontier.push_back(i);
  }
  const std::size_t w = static_cast<std::size_t>(width_px), h = static_cast<std::size_t>(height_px);
  while (!frontier.empty()) {
    const std::size_t p = frontier.back();
    frontier.pop_back();
    const std::size_t x = p % w, y = p / w;
    auto visit = [&](std::size_t q) {
      if (roles[q] != GrowthRole::kCandidate || grown[q] != 0 || !smooth(p, q)) return;
      grown[q] = 1;
      frontier.push_back(q);
    };
    if (x > 0) visit(p - 1);
    if (x + 1 < w) visit(p + 1);
    if (y > 0) visit(p - w);
    if (y + 1 < h) visit(p + w);
  }
  return grown;
}

std::vector<float> LocalSpread(const LinearImage& radiance) {
  const int w = radiance.width_px, h = radiance.height_px;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<float> spread(n, 1.0f);
  if (n == 0) return spread;
  cv::Mat brightest(h, w, CV_32F);
  for (std::size_t i = 0; i < n; ++i) brightest.ptr<float>()[i] = Brightest(radiance, i);
  // The 3x3 max and min; OpenCV's default border leaves the pixels outside the image out.
  cv::Mat hi, lo;
  const cv::Mat box = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::dilate(brightest, hi, box);
  cv::erode(brightest, lo, box);
  for (std::size_t i = 0; i < n; ++i) {
    const float top = hi.ptr<float>()[i];
    if (top > 0.0f) spread[i] = (top - lo.ptr<float>()[i]) / top;
  }
  return spread;
}

}  // namespace skydome::fusion_internal
