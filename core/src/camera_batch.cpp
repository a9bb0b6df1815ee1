// Camera's vectorised forms. Each output is written only at its own index, so the result does not
// depend on how TBB splits the work.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "skydome/core/camera.hpp"

namespace skydome {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kGrain = 1024;

template <class Body>
void ParallelFor(std::size_t n, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain),
                    [&body](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
                    });
}

void CheckSameSize(std::size_t a, std::size_t b, std::size_t c, const char* function) {
  if (a != b || a != c) throw std::invalid_argument(std::string(function) + ": spans of different sizes");
}

}  // namespace

void Camera::ProjectMany(std::span<const Eigen::Vector3d> rays_camera, std::span<Eigen::Vector2d> pixels_px,
                         std::span<std::uint8_t> valid) const {
  CheckSameSize(rays_camera.size(), pixels_px.size(), valid.size(), "Camera::ProjectMany");
  ParallelFor(rays_camera.size(), [&](std::size_t i) {
    const std::optional<Eigen::Vector2d> pixel = Project(rays_camera[i]);
    pixels_px[i] = pixel.value_or(Eigen::Vector2d(kNaN, kNaN));
    valid[i] = pixel.has_value();
  });
}

void Camera::UnprojectMany(std::span<const Eigen::Vector2d> pixels_px,
                           std::span<Eigen::Vector3d> rays_camera, std::span<std::uint8_t> valid) const {
  CheckSameSize(pixels_px.size(), rays_camera.size(), valid.size(), "Camera::UnprojectMany");
  ParallelFor(pixels_px.size(), [&](std::size_t i) {
    const std::optional<Eigen::Vector3d> ray = Unproject(pixels_px[i]);
    rays_camera[i] = ray.value_or(Eigen::Vector3d::Constant(kNaN));
    valid[i] = ray.has_value();
  });
}

namespace {

// The pixel a mirror-symmetric camera computes for `x`: itself, or its mirror 2c - x where that
// is inside the image and lower (`two_c` = 2c, odd, or -1 without symmetry).
std::size_t Twin(std::size_t x, long two_c, std::size_t size) {
  if (two_c < 0) return x;
  const long m = two_c - static_cast<long>(x);
  return m >= 0 && m < static_cast<long>(x) && static_cast<std::size_t>(m) < size ? static_cast<std::size_t>(m) : x;
}

template <class Vector3>
void UnprojectAllPixels(const Camera& camera, std::vector<Vector3>& rays_camera,
                        std::vector<std::uint8_t>& valid) {
  const std::size_t width = static_cast<std::size_t>(camera.width_px());
  const std::size_t height = static_cast<std::size_t>(camera.height_px());
  const std::size_t n = width * height;
  rays_camera.resize(n);
  valid.resize(n);
  const bool mirrors = camera.MirrorsPixels();
  const long two_cx = mirrors ? std::lround(2 * camera.intrinsics().cx_px) : -1;
  const long two_cy = mirrors ? std::lround(2 * camera.intrinsics().cy_px) : -1;
  ParallelFor(n, [&](std::size_t i) {
    const std::size_t x = i % width, y = i / width;
    if (Twin(x, two_cx, width) != x || Twin(y, two_cy, height) != y) return;  // its twin's, below
    const Eigen::Vector2d pixel(static_cast<double>(x), static_cast<double>(y));
    const std::optional<Eigen::Vector3d> ray = camera.Unproject(pixel);
    rays_camera[i] = ray.value_or(Eigen::Vector3d::Constant(kNaN)).template cast<typename Vector3::Scalar>();
    valid[i] = ray.has_value();
  });
  if (!mirrors) return;
  ParallelFor(n, [&](std::size_t i) {
    const std::size_t x = i % width, y = i / width;
    const std::size_t tx = Twin(x, two_cx, width), ty = Twin(y, two_cy, height);
    if (tx == x && ty == y) return;
    const std::size_t j = ty * width + tx;
    Vector3 ray = rays_camera[j];
    if (valid[j]) {  // NaN stays the NaN constant
      if (tx != x) ray.x() = -ray.x();
      if (ty != y) ray.y() = -ray.y();
    }
    rays_camera[i] = ray;
    valid[i] = valid[j];
  });
}

}  // namespace

void Camera::UnprojectImage(std::vector<Eigen::Vector3d>& rays_camera, std::vector<std::uint8_t>& valid) const {
  UnprojectAllPixels(*this, rays_camera, valid);
}

void Camera::UnprojectImage(std::vector<Eigen::Vector3f>& rays_camera, std::vector<std::uint8_t>& valid) const {
  UnprojectAllPixels(*this, rays_camera, valid);
}

}  // namespace skydome
