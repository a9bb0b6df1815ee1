#include "embree_geometry.hpp"

#include <string>

#include "skydome/core/error.hpp"

namespace skydome {

namespace {

Eigen::Vector3f ToLocal(const Eigen::Vector3d& p_enu, const Eigen::Vector3d& origin_enu) {
  return (p_enu - origin_enu).cast<float>();  // difference in double, then one rounding to float
}

// Zero area in the float coordinates Embree will see (the cross product taken in double, so
// that only a truly degenerate float triangle counts).
bool IsDegenerate(const float* v0, const float* v1, const float* v2) {
  const Eigen::Vector3d a(v0[0], v0[1], v0[2]);
  const Eigen::Vector3d b(v1[0], v1[1], v1[2]);
  const Eigen::Vector3d c(v2[0], v2[1], v2[2]);
  return (b - a).cross(c - a).squaredNorm() == 0.0;
}

}  // namespace

RTCGeometry NewTriangleGeometry(RayScene::Impl& impl, const TriangleMesh& mesh,
                                const Eigen::Vector3d& origin_enu, std::string_view source,
                                std::size_t& degenerate) {
  RTCGeometry geometry = rtcNewGeometry(impl.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertices.size()));
  auto* indices = static_cast<std::uint32_t*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(std::uint32_t), mesh.triangles.size()));
  if (vertices == nullptr || indices == nullptr) {
    if (geometry != nullptr) rtcReleaseGeometry(geometry);
    impl.errors.ThrowIfError("mesh buffer allocation");
    throw ProcessingError(std::string(source) + ": Embree buffer allocation failed");
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3f q = ToLocal(mesh.vertices[i], origin_enu);
    vertices[3 * i] = q.x();
    vertices[3 * i + 1] = q.y();
    vertices[3 * i + 2] = q.z();
  }
  degenerate = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    indices[3 * t] = tri[0];
    indices[3 * t + 1] = tri[1];
    indices[3 * t + 2] = tri[2];
    if (IsDegenerate(vertices + 3 * tri[0], vertices + 3 * tri[1], vertices + 3 * tri[2])) {
      ++degenerate;
    }
  }
  return geometry;
}

RTCGeometry NewDiscGeometry(RayScene::Impl& impl, std::span<const Eigen::Vector3d> centres_enu,
                            std::span<const float> radii_m,
                            std::span<const Eigen::Vector3f> normals,
                            const Eigen::Vector3d& origin_enu, std::string_view source) {
  const std::size_t n = centres_enu.size();
  const bool oriented = !normals.empty();
  RTCGeometry geometry = rtcNewGeometry(
      impl.device, oriented ? RTC_GEOMETRY_TYPE_ORIENTED_DISC_POINT : RTC_GEOMETRY_TYPE_DISC_POINT);
  auto* points = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), n));
  float* normal_buffer = nullptr;
  if (oriented) {
    normal_buffer = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_NORMAL, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), n));
  }
  if (points == nullptr || (oriented && normal_buffer == nullptr)) {
    if (geometry != nullptr) rtcReleaseGeometry(geometry);
    impl.errors.ThrowIfError("disc buffer allocation");
    throw ProcessingError(std::string(source) + ": Embree point geometry is unavailable");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f q = ToLocal(centres_enu[i], origin_enu);
    points[4 * i] = q.x();
    points[4 * i + 1] = q.y();
    points[4 * i + 2] = q.z();
    points[4 * i + 3] = radii_m[i];
    if (oriented) {
      const Eigen::Vector3f m = normals[i].normalized();
      normal_buffer[3 * i] = m.x();
      normal_buffer[3 * i + 1] = m.y();
      normal_buffer[3 * i + 2] = m.z();
    }
  }
  return geometry;
}

}  // namespace skydome
