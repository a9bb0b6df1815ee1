#include "skydome/lidar/las_writer.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>

#include "las_bytes.hpp"
#include "skydome/core/error.hpp"

namespace skydome {
namespace {

using las_bytes::Put;

constexpr std::size_t kHeaderSize = 375;     // LAS 1.4
constexpr std::size_t kVlrHeaderSize = 54;
constexpr std::uint16_t kRecordLength = 30;  // point format 6
constexpr std::uint16_t kWktGlobalEncodingBit = 1u << 4;

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw InputError("LAS output '" + path + "': " + what);
}

void PutText(std::string& buffer, std::size_t offset, std::size_t size, const std::string& text) {
  buffer.replace(offset, std::min(size, text.size()), text.substr(0, size));
}

Eigen::Vector3d DefaultOffset(const PointCloud& cloud) {
  if (cloud.xyz.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = cloud.xyz.front();
  for (const auto& p : cloud.xyz) lo = lo.cwiseMin(p);
  return lo.array().floor().matrix();
}

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

std::string BuildWktVlr(const std::string& wkt) {
  std::string text = wkt;
  text.push_back('\0');  // the spec's WKT record is NUL-terminated
  if (text.size() > std::numeric_limits<std::uint16_t>::max()) throw InputError("LAS output: WKT text too long for a VLR");
  std::string vlr(kVlrHeaderSize, '\0');
  PutText(vlr, 2, 16, "LASF_Projection");
  Put<std::uint16_t>(vlr, 18, 2112);
  Put<std::uint16_t>(vlr, 20, static_cast<std::uint16_t>(text.size()));
  PutText(vlr, 22, 32, "OGC WKT");
  return vlr + text;
}

std::string BuildHeader(const PointCloud& cloud, const LasWriteOptions& options, const Eigen::Vector3d& offset,
                        const Bounds& bounds, std::uint32_t vlr_count, std::uint32_t offset_to_points) {
  std::string h(kHeaderSize, '\0');
  PutText(h, 0, 4, "LASF");
  Put<std::uint16_t>(h, 6, options.wkt.empty() ? 0 : kWktGlobalEncodingBit);
  h[24] = 1;
  h[25] = 4;
  PutText(h, 26, 32, "skydome");
  PutText(h, 58, 32, options.generating_software);
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  Put<std::uint16_t>(h, 90, static_cast<std::uint16_t>(utc.tm_yday + 1));
  Put<std::uint16_t>(h, 92, static_cast<std::uint16_t>(utc.tm_year + 1900));
  Put<std::uint16_t>(h, 94, kHeaderSize);
  Put<std::uint32_t>(h, 96, offset_to_points);
  Put<std::uint32_t>(h, 100, vlr_count);
  h[104] = 6;
  Put<std::uint16_t>(h, 105, kRecordLength);
  // Legacy count and legacy returns stay 0: format 6 points must not be counted there (spec 1.4).
  for (int a = 0; a < 3; ++a) {
    Put<double>(h, 131 + 8 * a, options.scale[a]);
    Put<double>(h, 155 + 8 * a, offset[a]);
    Put<double>(h, 179 + 16 * a, bounds.max[a]);
    Put<double>(h, 187 + 16 * a, bounds.min[a]);
  }
  Put<std::uint64_t>(h, 227, 0);  // no waveform data
  Put<std::uint64_t>(h, 235, 0);  // no EVLRs
  Put<std::uint32_t>(h, 243, 0);
  Put<std::uint64_t>(h, 247, cloud.size());
  std::uint64_t by_return[15] = {};
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const int r = cloud.return_number.empty() ? 1 : cloud.return_number[i];
    if (r >= 1 && r <= 15) ++by_return[r - 1];
  }
  for (int r = 0; r < 15; ++r) Put<std::uint64_t>(h, 255 + 8 * r, by_return[r]);
  return h;
}

std::int32_t ToStored(double value, double scale, double offset, const std::string& path, std::size_t index,
                      int axis) {
  const double stored = std::round((value - offset) / scale);
  if (!std::isfinite(value) || stored < std::numeric_limits<std::int32_t>::min() ||
      stored > std::numeric_limits<std::int32_t>::max()) {
    Fail(path, "point " + std::to_string(index) + " coordinate " + std::to_string(axis) + " = " +
                   std::to_string(value) + " is not finite or does not fit a 32-bit integer at scale " +
                   std::to_string(scale) + " and offset " + std::to_string(offset));
  }
  return static_cast<std::int32_t>(stored);
}

void CheckAttributeSizes(const PointCloud& cloud, const std::string& path) {
  const std::size_t n = cloud.size();
  auto check = [&](std::size_t size, const char* name) {
    if (size != 0 && size != n) Fail(path, std::string(name) + " has " + std::to_string(size) + " entries for " + std::to_string(n) + " points");
  };
  check(cloud.las_class.size(), "las_class");
  check(cloud.intensity.size(), "intensity");
  check(cloud.return_number.size(), "return_number");
  check(cloud.number_of_returns.size(), "number_of_returns");
  check(cloud.gps_time_s.size(), "gps_time_s");
  check(cloud.scan_angle_deg.size(), "scan_angle_deg");
}

std::string BuildRecord(const PointCloud& cloud, std::size_t i, const Eigen::Vector3d& scale,
                        const Eigen::Vector3d& offset, const std::string& path) {
  std::string r(kRecordLength, '\0');
  for (int a = 0; a < 3; ++a) Put<std::int32_t>(r, 4 * a, ToStored(cloud.xyz[i][a], scale[a], offset[a], path, i, a));
  Put<std::uint16_t>(r, 12, cloud.intensity.empty() ? 0 : cloud.intensity[i]);
  const int ret = cloud.return_number.empty() ? 1 : cloud.return_number[i] & 0x0F;
  const int num = cloud.number_of_returns.empty() ? 1 : cloud.number_of_returns[i] & 0x0F;
  r[14] = static_cast<char>(ret | (num << 4));
  r[16] = static_cast<char>(cloud.las_class.empty() ? 0 : cloud.las_class[i]);
  const double angle = cloud.scan_angle_deg.empty() ? 0.0 : cloud.scan_angle_deg[i];
  Put<std::int16_t>(r, 18, static_cast<std::int16_t>(std::clamp(std::round(angle / 0.006), -30000.0, 30000.0)));
  Put<double>(r, 22, cloud.gps_time_s.empty() ? 0.0 : cloud.gps_time_s[i]);
  return r;
}

}  // namespace

void WriteLas(const std::string& path, const PointCloud& cloud, const LasWriteOptions& options) {
  for (int a = 0; a < 3; ++a) {
    if (!(options.scale[a] > 0.0) || !std::isfinite(options.scale[a])) Fail(path, "scale must be finite and positive");
  }
  CheckAttributeSizes(cloud, path);
  const Eigen::Vector3d offset = options.offset.value_or(DefaultOffset(cloud));
  if (!offset.allFinite()) Fail(path, "offset is not finite");

  std::string records;
  records.reserve(cloud.size() * kRecordLength);
  Bounds bounds;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    records += BuildRecord(cloud, i, options.scale, offset, path);
    // Bounds of the values as stored (after quantisation), as a reader will see them.
    Eigen::Vector3d stored;
    for (int a = 0; a < 3; ++a) stored[a] = std::round((cloud.xyz[i][a] - offset[a]) / options.scale[a]) * options.scale[a] + offset[a];
    bounds.min = i == 0 ? stored : bounds.min.cwiseMin(stored);
    bounds.max = i == 0 ? stored : bounds.max.cwiseMax(stored);
  }
  const std::string vlrs = options.wkt.empty() ? std::string() : BuildWktVlr(options.wkt);
  const auto offset_to_points = static_cast<std::uint32_t>(kHeaderSize + vlrs.size());
  const std::string header = BuildHeader(cloud, options, offset, bounds, options.wkt.empty() ? 0 : 1, offset_to_points);

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) Fail(path, "cannot be opened for writing");
  out << header << vlrs << records;
  if (!out) Fail(path, "write failed");
}

}  // namespace skydome
