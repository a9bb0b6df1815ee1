#include "solid_edge_band.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <opencv2/imgproc.hpp>
#include <string>

#include "pixel_colour.hpp"
#include "skydome/core/error.hpp"

namespace skydome::fusion_internal {

namespace {

/// The silhouette's outside: what the geometry says may be sky (the margin lies outside the
/// solid, around its edges).
bool Outside(GeometryLabel g) {
  return g == GeometryLabel::kOpenSky || g == GeometryLabel::kUnknown || g == GeometryLabel::kFoliage ||
         g == GeometryLabel::kMargin;
}

}  // namespace

std::vector<std::uint8_t> SolidEdgeDepthPx(const GeometryLabels& geometry, int max_depth_px) {
  if (max_depth_px < 0 || max_depth_px > 255) {
    throw InputError("SolidEdgeDepthPx: max_depth_px " + std::to_string(max_depth_px) + " is outside 0..255");
  }
  const int w = geometry.width_px, h = geometry.height_px;
  const std::size_t n = geometry.labels.size();
  std::vector<std::uint8_t> depth(n, 0);
  const auto building = [&](std::size_t i) {
    return static_cast<GeometryLabel>(geometry.labels[i]) == GeometryLabel::kBuilding;
  };
  // Layer 1: building pixels with an outside 4-neighbour; layer k + 1: the unvisited building
  // neighbours of layer k. Each layer is built in index order, so the result is the same
  // whatever the search order.
  std::vector<std::size_t> layer;
  for (int y = 0; y < h && max_depth_px > 0; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (!building(i)) continue;
      const bool edge = (x > 0 && Outside(static_cast<GeometryLabel>(geometry.labels[i - 1]))) ||
                        (x + 1 < w && Outside(static_cast<GeometryLabel>(geometry.labels[i + 1]))) ||
                        (y > 0 && Outside(static_cast<GeometryLabel>(geometry.labels[i - w]))) ||
                        (y + 1 < h && Outside(static_cast<GeometryLabel>(geometry.labels[i + w])));
      if (edge) {
        depth[i] = 1;
        layer.push_back(i);
      }
    }
  }
  for (int d = 2; d <= max_depth_px && !layer.empty(); ++d) {
    std::vector<std::size_t> next;
    for (const std::size_t i : layer) {
      const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
      const std::size_t nb[4] = {x > 0 ? i - 1 : i, x + 1 < w ? i + 1 : i, y > 0 ? i - w : i, y + 1 < h ? i + w : i};
      for (const std::size_t j : nb) {
        if (j == i || depth[j] != 0 || !building(j)) continue;
        depth[j] = static_cast<std::uint8_t>(d);
        next.push_back(j);
      }
    }
    layer.swap(next);
  }
  return depth;
}

std::vector<std::uint8_t> LargeSkyComponents(const SkyMask& fused, std::size_t min_pixels) {
  const int w = fused.width_px, h = fused.height_px;
  const std::size_t n = fused.labels.size();
  cv::Mat sky(h, w, CV_8U, cv::Scalar(0));
  for (std::size_t i = 0; i < n; ++i) {
    if (IsSky(static_cast<MaskLabel>(fused.labels[i]))) sky.at<std::uint8_t>(static_cast<int>(i / w), static_cast<int>(i % w)) = 1;
  }
  cv::Mat component, stats, centroids;
  cv::connectedComponentsWithStats(sky, component, stats, centroids, 4, CV_32S);
  std::vector<std::uint8_t> out(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = component.at<int>(static_cast<int>(i / w), static_cast<int>(i % w));
    if (c > 0 && static_cast<std::size_t>(stats.at<int>(c, cv::CC_STAT_AREA)) >= min_pixels) out[i] = 1;
  }
  return out;
}

LocalSky LocalSkyAround(const SkyMask& fused, const LinearImage& radiance, const std::array<double, 3>& white_balance,
                        int radius_px, std::size_t min_pixels) {
  const int w = fused.width_px, h = fused.height_px;
  const std::size_t n = fused.labels.size();
  if (radiance.rgb.size() != 3 * n || n != static_cast<std::size_t>(w) * h) {
    throw InputError("LocalSkyAround: the radiance has another size than the mask");
  }
  if (radius_px < 0 || radius_px > 255) {
    throw InputError("LocalSkyAround: radius_px " + std::to_string(radius_px) + " is outside 0..255");
  }
  cv::Mat value(h, w, CV_64F, cv::Scalar(0)), blue(h, w, CV_64F, cv::Scalar(0)), count(h, w, CV_64F, cv::Scalar(0));
  for (std::size_t i = 0; i < n; ++i) {
    if (!IsSky(static_cast<MaskLabel>(fused.labels[i]))) continue;
    const int y = static_cast<int>(i / w), x = static_cast<int>(i % w);
    const std::array<double, 3> c = Balanced(radiance, i, white_balance);
    value.at<double>(y, x) = Brightest(c);
    blue.at<double>(y, x) = BlueShare(c);
    count.at<double>(y, x) = 1.0;
  }
  cv::Mat value_sum, blue_sum, count_sum;
  cv::integral(value, value_sum, CV_64F);
  cv::integral(blue, blue_sum, CV_64F);
  cv::integral(count, count_sum, CV_64F);
  LocalSky out{std::vector<float>(n, std::nanf("")), std::vector<float>(n, std::nanf(""))};
  for (int y = 0; y < h; ++y) {
    const int y0 = std::max(0, y - radius_px), y1 = std::min(h, y + radius_px + 1);
    for (int x = 0; x < w; ++x) {
      const int x0 = std::max(0, x - radius_px), x1 = std::min(w, x + radius_px + 1);
      const auto box = [&](const cv::Mat& s) {
        return s.at<double>(y1, x1) - s.at<double>(y0, x1) - s.at<double>(y1, x0) + s.at<double>(y0, x0);
      };
      const double c = box(count_sum);
      if (c < 0.5 || c + 0.5 < static_cast<double>(min_pixels)) continue;
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      out.brightness[i] = static_cast<float>(box(value_sum) / c);
      out.blue_share[i] = static_cast<float>(box(blue_sum) / c);
    }
  }
  return out;
}

}  // namespace skydome::fusion_internal
