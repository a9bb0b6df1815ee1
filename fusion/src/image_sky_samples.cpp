// Sky pixels to sky samples: each pixel's solid angle from its neighbours' rays.
#include "skydome/fusion/image_sky_samples.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/segmentation/mask_labels.hpp"

namespace skydome {
namespace {

bool Valid(std::span<const std::uint8_t> valid, std::span<const Eigen::Vector3f> rays,
           std::size_t i) {
  if (!valid.empty() && valid[i] == 0) return false;
  return rays[i].allFinite();
}

// The derivative of the ray along an axis, per pixel: central where both neighbours have a ray;
// at a border (or beside a pixel without a ray) the second-order one-sided difference
// (-3 r0 + 4 r1 - r2) / 2 where two rays follow on that side, the first-order one with one; none
// (zero) otherwise. `at(k)` gives the index k pixels along the axis, or -1 outside the image.
template <typename At>
Eigen::Vector3d Step(std::span<const Eigen::Vector3f> rays, std::span<const std::uint8_t> valid,
                     std::size_t i, const At& at) {
  const auto ok = [&](long k) { return k >= 0 && Valid(valid, rays, static_cast<std::size_t>(k)); };
  const auto r = [&](long k) { return rays[static_cast<std::size_t>(k)].cast<double>(); };
  const long before = at(-1), after = at(1);
  const Eigen::Vector3d here = rays[i].cast<double>();
  if (ok(before) && ok(after)) return 0.5 * (r(after) - r(before));
  if (ok(after)) {
    const long after2 = at(2);
    if (ok(after2)) return 0.5 * (-3.0 * here + 4.0 * r(after) - r(after2));
    return r(after) - here;
  }
  if (ok(before)) {
    const long before2 = at(-2);
    if (ok(before2)) return 0.5 * (3.0 * here - 4.0 * r(before) + r(before2));
    return here - r(before);
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

std::vector<float> PixelSolidAnglesSr(std::span<const Eigen::Vector3f> rays, int width_px,
                                      int height_px, std::span<const std::uint8_t> valid) {
  const std::size_t n = static_cast<std::size_t>(width_px) * height_px;
  if (width_px < 1 || height_px < 1 || rays.size() != n || (!valid.empty() && valid.size() != n)) {
    throw InputError("PixelSolidAnglesSr: " + std::to_string(rays.size()) + " rays for " +
                     std::to_string(width_px) + " x " + std::to_string(height_px) + " pixels");
  }
  std::vector<float> omega(n, 0.0f);
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width_px + x;
      if (!Valid(valid, rays, i)) continue;
      const auto along_x = [&](int k) -> long {
        const int xx = x + k;
        return xx >= 0 && xx < width_px ? static_cast<long>(i) + k : -1;
      };
      const auto along_y = [&](int k) -> long {
        const int yy = y + k;
        return yy >= 0 && yy < height_px ? static_cast<long>(i) + static_cast<long>(k) * width_px : -1;
      };
      const Eigen::Vector3d dx = Step(rays, valid, i, along_x);
      const Eigen::Vector3d dy = Step(rays, valid, i, along_y);
      omega[i] = static_cast<float>(dx.cross(dy).norm());
    }
  }
  return omega;
}

std::vector<SkySample> ImageSkySamples(const LinearImage& radiance,
                                       std::span<const std::uint8_t> labels,
                                       std::span<const Eigen::Vector3f> rays_world,
                                       std::span<const float> solid_angle_sr,
                                       const ImageSampling& sampling, long long* clamped_values) {
  const std::size_t n = radiance.PixelCount();
  if (labels.size() != n || rays_world.size() != n || solid_angle_sr.size() != n ||
      radiance.rgb.size() != 3 * n || (!sampling.weight_scale.empty() && sampling.weight_scale.size() != n)) {
    throw InputError("ImageSkySamples: labels, rays, solid angles and weight factors must have the image's " +
                     std::to_string(n) + " pixels");
  }
  if (sampling.stride_px < 1) throw InputError("ImageSkySamples: stride must be >= 1");
  const float stride_area = static_cast<float>(sampling.stride_px) * sampling.stride_px;
  const double cos_90 = 0.0;
  const auto weight_of = [&](std::size_t i) {  // 0 where no sample
    const std::uint8_t label = labels[i];
    // Sky whose radiance is not the sky's (kSkyNotMeasured) is in the mask, not in the samples.
    if (!IsMeasuredSky(static_cast<MaskLabel>(label)) ||
        (sampling.only_label != 0 && label != sampling.only_label)) {
      return 0.0f;
    }
    const float scale = sampling.weight_scale.empty() ? 1.0f : sampling.weight_scale[i];
    const float weight = solid_angle_sr[i] * stride_area * scale;
    if (!(weight > 0.0f) || !std::isfinite(weight) || !rays_world[i].allFinite()) return 0.0f;
    return weight;
  };
  std::size_t count = 0;  // counted first: a million samples grown by doubling copy and fault twice
  for (int y = 0; y < radiance.height_px; y += sampling.stride_px) {
    for (int x = 0; x < radiance.width_px; x += sampling.stride_px) count += weight_of(radiance.PixelIndex(x, y)) > 0.0f;
  }
  std::vector<SkySample> samples;
  samples.reserve(count);
  for (int y = 0; y < radiance.height_px; y += sampling.stride_px) {
    for (int x = 0; x < radiance.width_px; x += sampling.stride_px) {
      const std::size_t i = radiance.PixelIndex(x, y);
      const float weight = weight_of(i);
      if (!(weight > 0.0f)) continue;
      SkySample s;
      s.dir_enu = rays_world[i].cast<double>();
      for (int c = 0; c < 3; ++c) {
        const float v = radiance.rgb[3 * i + c] + sampling.shift[c];
        if (v < 0.0f && clamped_values) ++*clamped_values;
        s.rgb[c] = std::max(0.0f, v);
      }
      s.weight = weight;
      s.source_id = sampling.source_id;
      s.reliable = sampling.per_direction_reliability
                       ? s.dir_enu.dot(sampling.sun_dir_enu) < cos_90
                       : sampling.image_reliable;
      samples.push_back(s);
    }
  }
  return samples;
}

}  // namespace skydome
