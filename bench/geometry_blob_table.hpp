#pragma once
// bench_geometry_masks --blob-table: per overexposed blob of an image, what its bloom ring under
// the geometry's open sky became in the fused mask against the truth, with the blob's features
// (size, angle to the sun, what surrounds it): where a per-blob source test could part the glare
// of a wall the city model lacks from clipped sky. A diagnostic, not a rule.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "skydome/fusion/geometry_fusion.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/core/linear_image.hpp"

namespace blob_table {

struct BlobRow {
  std::size_t pixels = 0, open_sky_pixels = 0;
  float min_sun_deg = 1e9f;
  int top = 1 << 30, bottom = -1, left = 1 << 30, right = -1;
  std::size_t ring_open = 0, ring_taken_sky = 0, ring_taken_not_sky = 0, ring_truth_sky = 0;
  std::size_t surround = 0, surround_truth_sky = 0, surround_colour_sky = 0, surround_open = 0, surround_solid = 0;
  std::size_t below = 0, below_solid = 0;  // surround pixels under the blob's bottom row
  std::vector<float> spreads;              // surround pixels' 3x3 spread of the brightest channel
};

/// Prints one line per blob whose ring under open sky the fusion took (at least `min_taken` px).
inline void Print(const char* image, const skydome::SkyMask& colour, const skydome::SkyMask& fused,
                  const skydome::GeometryLabels& g, const std::vector<std::uint8_t>& truth_sky,
                  const std::vector<std::uint8_t>& eval, const std::vector<float>& sun_deg,
                  const skydome::LinearImage& radiance, int bloom_radius_px,
                  int surround_px, std::size_t min_taken) {
  using namespace skydome;
  const int w = colour.width_px, h = colour.height_px;
  const std::size_t n = colour.labels.size();
  cv::Mat over(h, w, CV_8U), free_of_over(h, w, CV_8U);
  for (std::size_t i = 0; i < n; ++i) {
    const bool o = static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kOverexposed;
    over.data[i] = o ? 1 : 0;
    free_of_over.data[i] = o ? 0 : 255;
  }
  cv::Mat brightest(h, w, CV_32F), hi, lo;
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = &radiance.rgb[3 * i];
    brightest.ptr<float>()[i] = std::max({p[0], p[1], p[2], 0.0f});
  }
  const cv::Mat box = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::dilate(brightest, hi, box);
  cv::erode(brightest, lo, box);
  cv::Mat comp, dist, vor;
  const int count = cv::connectedComponents(over, comp, 8, CV_32S) - 1;
  if (count <= 0) return;
  cv::distanceTransform(free_of_over, dist, vor, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  const auto* c = comp.ptr<std::int32_t>();
  const auto* v = vor.ptr<std::int32_t>();
  const auto* d = dist.ptr<float>();
  std::vector<std::int32_t> blob_of_label(n + 1, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (c[i] > 0) blob_of_label[static_cast<std::size_t>(v[i])] = c[i] - 1;
  }
  std::vector<BlobRow> rows(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < n; ++i) {
    if (c[i] <= 0) continue;
    BlobRow& r = rows[static_cast<std::size_t>(c[i] - 1)];
    ++r.pixels;
    const int y = static_cast<int>(i / w), x = static_cast<int>(i % w);
    r.top = std::min(r.top, y);
    r.bottom = std::max(r.bottom, y);
    r.left = std::min(r.left, x);
    r.right = std::max(r.right, x);
    if (static_cast<GeometryLabel>(g.labels[i]) == GeometryLabel::kOpenSky) ++r.open_sky_pixels;
    if (!std::isnan(sun_deg[i])) r.min_sun_deg = std::min(r.min_sun_deg, sun_deg[i]);
  }
  const float reach = static_cast<float>(bloom_radius_px + surround_px) + 1e-3f;
  for (std::size_t i = 0; i < n; ++i) {
    if (c[i] > 0 || !(d[i] <= reach)) continue;
    const std::int32_t b = blob_of_label[static_cast<std::size_t>(v[i])];
    if (b < 0) continue;
    BlobRow& r = rows[static_cast<std::size_t>(b)];
    const auto gl = static_cast<GeometryLabel>(g.labels[i]);
    if (static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kBloom) {
      if (gl != GeometryLabel::kOpenSky || !eval[i]) continue;
      ++r.ring_open;
      r.ring_truth_sky += truth_sky[i] ? 1 : 0;
      if (fused.labels[i] != 0) ++(truth_sky[i] ? r.ring_taken_sky : r.ring_taken_not_sky);
      continue;
    }
    ++r.surround;
    {
      const float top = hi.ptr<float>()[i];
      r.spreads.push_back(top > 0 ? (top - lo.ptr<float>()[i]) / top : 1.0f);
    }
    r.surround_truth_sky += truth_sky[i] ? 1 : 0;
    r.surround_colour_sky += IsSky(static_cast<MaskLabel>(colour.labels[i])) ? 1 : 0;
    r.surround_open += gl == GeometryLabel::kOpenSky ? 1 : 0;
    r.surround_solid += IsSolid(gl) ? 1 : 0;
    const int y = static_cast<int>(i / w);
    if (y > r.bottom) {
      ++r.below;
      r.below_solid += IsSolid(gl) ? 1 : 0;
    }
  }
  for (std::size_t b = 0; b < rows.size(); ++b) {
    BlobRow& r = rows[b];
    float spread = -1.0f;
    if (!r.spreads.empty()) {
      auto mid = r.spreads.begin() + static_cast<std::ptrdiff_t>(r.spreads.size() / 2);
      std::nth_element(r.spreads.begin(), mid, r.spreads.end());
      spread = *mid;
    }
    if (r.ring_taken_sky + r.ring_taken_not_sky < min_taken) continue;
    const auto share = [](std::size_t a, std::size_t t) { return t ? static_cast<double>(a) / t : -1.0; };
    std::printf("   blob %s #%zu px %zu open %.2f sun %.1f box %dx%d@(%d,%d) ring_open %zu taken sky %zu NOT %zu | "
                "surround %zu truth_sky %.2f colour_sky %.2f open %.2f solid %.2f below %zu solid %.2f spread %.3f\n",
                image, b, r.pixels, share(r.open_sky_pixels, r.pixels), r.min_sun_deg, r.right - r.left + 1,
                r.bottom - r.top + 1, r.left, r.top, r.ring_open, r.ring_taken_sky, r.ring_taken_not_sky, r.surround,
                share(r.surround_truth_sky, r.surround), share(r.surround_colour_sky, r.surround),
                share(r.surround_open, r.surround), share(r.surround_solid, r.surround), r.below,
                share(r.below_solid, r.below), spread);
  }
}

}  // namespace blob_table
