#include "skydome/core/segment_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

namespace skydome {
namespace {

double SecondsBetween(const UtcTime& from, const UtcTime& to) {
  return static_cast<double>(to.unix_seconds - from.unix_seconds) +
         (to.fraction_s - from.fraction_s);
}

bool Earlier(const UtcTime& a, const UtcTime& b) { return SecondsBetween(b, a) < 0; }

/// Path length through one camera's centres in time order: the rig's trajectory as it saw it.
double TrajectoryLength_m(const SegmentManifest& manifest, const std::string& camera) {
  std::vector<const ImageEntry*> images;
  for (const ImageEntry& image : manifest.images) {
    if (image.camera == camera) images.push_back(&image);
  }
  std::stable_sort(images.begin(), images.end(), [](const ImageEntry* a, const ImageEntry* b) {
    return Earlier(a->time, b->time);
  });
  double length_m = 0;
  for (std::size_t i = 1; i < images.size(); ++i) {
    length_m += (images[i]->pose.C_world - images[i - 1]->pose.C_world).norm();
  }
  return length_m;
}

std::string Relative(const std::filesystem::path& path, const std::filesystem::path& folder) {
  const std::filesystem::path relative = path.lexically_relative(folder);
  return relative.empty() ? path.string() : relative.string();
}

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

void SummariseCameras(const SegmentManifest& manifest, std::ostringstream& out) {
  out << "cameras: " << manifest.cameras.size() << "\n";
  for (const auto& [name, camera] : manifest.cameras) {
    const CameraIntrinsics& k = camera.intrinsics;
    const auto count = std::count_if(manifest.images.begin(), manifest.images.end(),
                                     [&](const ImageEntry& image) { return image.camera == name; });
    out << "  " << name << ": " << ToString(k.model) << " " << k.width_px << "x" << k.height_px;
    if (k.model != CameraModel::kEquirectangular) {
      out << ", f " << Fixed(k.fx_px, 1) << " x " << Fixed(k.fy_px, 1) << " px, c ("
          << Fixed(k.cx_px, 1) << ", " << Fixed(k.cy_px, 1) << ") px";
    }
    if (!k.distortion.empty()) out << ", " << k.distortion.size() << " distortion coefficients";
    out << ", bit_depth " << (camera.bit_depth ? std::to_string(camera.bit_depth) : "of the files");
    if (camera.saturation) out << ", saturation " << *camera.saturation;
    out << ", white balance " << camera.white_balance[0] << " " << camera.white_balance[1] << " "
        << camera.white_balance[2];
    out << ", flat-field "
        << (camera.flat_field.empty() ? "none" : Relative(camera.flat_field, manifest.folder))
        << "\n";
    out << "    images: " << count << ", trajectory "
        << Fixed(TrajectoryLength_m(manifest, name), 2) << " m\n";
  }
}

void SummariseImages(const SegmentManifest& manifest, std::ostringstream& out) {
  out << "images: " << manifest.images.size() << "\n";
  if (manifest.images.empty()) return;
  UtcTime first = manifest.images.front().time;
  UtcTime last = first;
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = -low;
  for (const ImageEntry& image : manifest.images) {
    if (Earlier(image.time, first)) first = image.time;
    if (Earlier(last, image.time)) last = image.time;
    low = low.cwiseMin(image.pose.C_world);
    high = high.cwiseMax(image.pose.C_world);
  }
  out << "  time span: " << first.ToIso8601() << " .. " << last.ToIso8601() << " ("
      << Fixed(SecondsBetween(first, last), 3) << " s)\n";
  double longest_m = 0;
  for (const auto& [name, camera] : manifest.cameras) {
    longest_m = std::max(longest_m, TrajectoryLength_m(manifest, name));
  }
  out << "  trajectory length: " << Fixed(longest_m, 2) << " m (longest camera path)\n";
  out << "  camera centres (ENU m): east " << Fixed(low.x(), 2) << " .. " << Fixed(high.x(), 2)
      << ", north " << Fixed(low.y(), 2) << " .. " << Fixed(high.y(), 2) << ", up "
      << Fixed(low.z(), 2) << " .. " << Fixed(high.z(), 2) << "\n";
}

void SummariseGeometry(const SegmentManifest& manifest, std::ostringstream& out) {
  if (manifest.geometry.empty()) {
    out << "geometry: none (colour masks only)\n";
    return;
  }
  out << "geometry: " << manifest.geometry.size() << "\n";
  for (const GeometrySource& source : manifest.geometry) {
    out << "  " << ToString(source.type) << " " << source.file << ", crs " << source.crs.ToString()
        << ", height offset " << Fixed(source.height_offset_m, 3) << " m\n";
  }
}

}  // namespace

std::string SummariseSegment(const SegmentManifest& manifest) {
  std::ostringstream out;
  out << "segment: " << manifest.name << " (manifest version " << manifest.version << ")\n";
  out << "folder: " << manifest.folder.string() << "\n";
  out << "origin: lat " << Fixed(manifest.origin.lat_deg, 7) << " deg, lon "
      << Fixed(manifest.origin.lon_deg, 7) << " deg, height " << Fixed(manifest.origin.height_m, 3)
      << " m (WGS84, ellipsoidal)\n";
  out << "time: " << manifest.time.ToIso8601() << "\n";
  SummariseCameras(manifest, out);
  SummariseImages(manifest, out);
  SummariseGeometry(manifest, out);
  out << "warnings: " << manifest.warnings.size() << "\n";
  for (const std::string& warning : manifest.warnings) out << "  " << warning << "\n";
  return out.str();
}

}  // namespace skydome
