#include "skydome/lidar/source_to_enu.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "skydome/core/error.hpp"
#include "skydome/lidar/mesh_reader.hpp"
#include "skydome/lidar/point_cloud_reader.hpp"

namespace skydome {
namespace {

bool SameCrs(const Crs& a, const Crs& b) {
  if (a.kind != b.kind) return false;
  return a.kind != Crs::Kind::kUtm || (a.utm_zone == b.utm_zone && a.utm_north == b.utm_north);
}

Crs Utm(int zone, bool north) {
  Crs c;
  c.kind = Crs::Kind::kUtm;
  c.utm_zone = zone;
  c.utm_north = north;
  return c;
}

Crs OfKind(Crs::Kind kind) {
  Crs c;
  c.kind = kind;
  return c;
}

std::string Km(double metres) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(metres < 10000 ? 2 : 0) << metres / 1000.0 << " km";
  return s.str();
}

Eigen::Vector3d Mean(const std::vector<Eigen::Vector3d>& xyz) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : xyz) sum += p;
  return xyz.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(xyz.size()));
}

/// The CRSs the raw numbers could plausibly be in: the file's own, and each contract CRS whose
/// domain the centroid's numbers fall in (UTM: the origin's zone and its neighbours).
std::vector<Crs> Candidates(const Eigen::Vector3d& raw, const EnuFrame& frame, int file_epsg) {
  std::vector<Crs> out;
  if (auto file = CrsFromEpsg(file_epsg)) out.push_back(*file);
  out.push_back(OfKind(Crs::Kind::kEnu));
  const double r = raw.norm();
  if (r > 6.3e6 && r < 6.4e6) out.push_back(OfKind(Crs::Kind::kEcef));
  if (std::abs(raw.x()) <= 180 && std::abs(raw.y()) <= 90) out.push_back(OfKind(Crs::Kind::kWgs84));
  const bool utm_like = raw.x() > 1e5 && raw.x() < 9e5 && raw.y() >= 0 && raw.y() <= 1e7;
  if (utm_like) {
    try {
      const Crs home = UtmCrsFor(frame.origin().lat_deg, frame.origin().lon_deg);
      for (int dz : {0, -1, 1}) {
        const int zone = (home.utm_zone - 1 + dz + 60) % 60 + 1;
        out.push_back(Utm(zone, home.utm_north));
      }
    } catch (const InputError&) {
      // polar origin: no UTM candidate
    }
  }
  if (raw.x() > 0 && raw.x() < 1.3e6 && raw.y() > 6.0e6 && raw.y() < 7.2e6) out.push_back(OfKind(Crs::Kind::kLambert93));
  return out;
}

struct Landing {
  Crs crs;
  double distance_m;
};

/// Where the raw centroid lands for each candidate other than `given`; the nearest first.
std::optional<Landing> BestGuess(const Eigen::Vector3d& raw, const Crs& given, const EnuFrame& frame, int file_epsg,
                                 double height_offset_m) {
  std::optional<Landing> best;
  for (const Crs& c : Candidates(raw, frame, file_epsg)) {
    if (SameCrs(c, given)) continue;
    try {
      const double d = EnuFromCrs(frame, c, raw, height_offset_m).norm();
      if (!best || d < best->distance_m) best = Landing{c, d};
    } catch (const InputError&) {
      // outside this CRS's domain: not a candidate
    }
  }
  return best;
}

std::string FileSays(int file_epsg) {
  if (file_epsg == 0) return "";
  const auto known = CrsFromEpsg(file_epsg);
  return " (the file says EPSG:" + std::to_string(file_epsg) + (known ? ", i.e. " + known->ToString() : "") + ")";
}

[[noreturn]] void FailFar(const std::string& source, const Eigen::Vector3d& raw, const Crs& crs, const EnuFrame& frame,
                          int file_epsg, double height_offset_m, const std::string& what) {
  std::ostringstream m;
  m << source << ": " << what << " with crs '" << crs.ToString() << "'" << FileSays(file_epsg) << ". ";
  const auto guess = BestGuess(raw, crs, frame, file_epsg, height_offset_m);
  if (guess && guess->distance_m < 1e6) {
    m << "The numbers (centroid " << std::fixed << std::setprecision(1) << raw.x() << ", " << raw.y() << ", "
      << raw.z() << ") probably are in crs '" << guess->crs.ToString() << "': it lands " << Km(guess->distance_m)
      << " from the origin. Check the source's crs and the manifest origin.";
  } else {
    m << "No contract crs puts the numbers (centroid " << std::fixed << std::setprecision(1) << raw.x() << ", "
      << raw.y() << ", " << raw.z() << ") near the origin: check the manifest origin, or express the data in one "
      << "of enu, ecef, wgs84, utm:<zone><N|S>, lambert93.";
  }
  throw InputError(m.str());
}

void WarnOnDisagreement(const std::string& source, const Crs& crs, int file_epsg, std::vector<std::string>* warnings) {
  if (warnings == nullptr || file_epsg == 0) return;
  const auto known = CrsFromEpsg(file_epsg);
  if (!known) {
    warnings->push_back(source + ": the file says EPSG:" + std::to_string(file_epsg) +
                        ", which is none of the contract's crs; using the manifest's crs '" + crs.ToString() + "'");
  } else if (!SameCrs(*known, crs)) {
    warnings->push_back(source + ": the file says EPSG:" + std::to_string(file_epsg) + " (" + known->ToString() +
                        ") but the manifest's crs is '" + crs.ToString() + "'; using the manifest's");
  }
}

void ConvertNormals(const std::string& source, const std::vector<Eigen::Vector3d>& raw, PointCloud& cloud,
                    const Crs& crs, double height_offset_m, const EnuFrame& frame, std::vector<std::string>* warnings) {
  if (cloud.normals.empty()) return;
  if (crs.kind == Crs::Kind::kWgs84) {
    cloud.normals.clear();
    if (warnings) warnings->push_back(source + ": normals of a wgs84 source (x/y in degrees) are dropped");
    return;
  }
  constexpr double kStep_m = 0.1;  // short enough for the map's curvature, long enough for double
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Eigen::Vector3d n = cloud.normals[i].cast<double>();
    if (n.squaredNorm() == 0) continue;
    const Eigen::Vector3d tip = EnuFromCrs(frame, crs, raw[i] + kStep_m * n, height_offset_m);
    cloud.normals[i] = (tip - cloud.xyz[i]).normalized().cast<float>();
  }
}

}  // namespace

std::optional<Crs> CrsFromEpsg(int epsg) {
  if (epsg == 4978) return OfKind(Crs::Kind::kEcef);
  if (epsg == 4326 || epsg == 4979) return OfKind(Crs::Kind::kWgs84);
  if (epsg == 2154) return OfKind(Crs::Kind::kLambert93);
  if (epsg >= 32601 && epsg <= 32660) return Utm(epsg - 32600, true);
  if (epsg >= 32701 && epsg <= 32760) return Utm(epsg - 32700, false);
  if (epsg >= 25828 && epsg <= 25838) return Utm(epsg - 25800, true);
  return std::nullopt;
}

namespace {

/// ConvertToEnu, but in place as it goes: `xyz` is left half converted on an error. For the
/// loaders, whose data is dropped then: no second copy of a big cloud to allocate and fill.
void ConvertToEnuInPlace(const std::string& source, std::vector<Eigen::Vector3d>& xyz, const Crs& crs,
                         double height_offset_m, const EnuFrame& frame, int file_epsg,
                         std::vector<std::string>* warnings, const SourceEnuOptions& options) {
  if (!std::isfinite(height_offset_m)) throw InputError(source + ": height_offset is not finite");
  WarnOnDisagreement(source, crs, file_epsg, warnings);
  if (xyz.empty()) return;
  const Eigen::Vector3d raw_centroid = Mean(xyz);
  try {
    EnuFromCrs(frame, crs, xyz, height_offset_m, xyz);
  } catch (const InputError& e) {
    FailFar(source, raw_centroid, crs, frame, file_epsg, height_offset_m,
            std::string("the coordinates are outside the crs's domain (") + e.what() + ")");
  }
  const double distance_m = Mean(xyz).norm();
  if (!(distance_m <= options.max_centroid_distance_m)) {
    FailFar(source, raw_centroid, crs, frame, file_epsg, height_offset_m,
            "its centroid lands " + Km(distance_m) + " from the origin (more than " +
                Km(options.max_centroid_distance_m) + ")");
  }
}

}  // namespace

void ConvertToEnu(const std::string& source, std::vector<Eigen::Vector3d>& xyz, const Crs& crs, double height_offset_m,
                  const EnuFrame& frame, int file_epsg, std::vector<std::string>* warnings,
                  const SourceEnuOptions& options) {
  std::vector<Eigen::Vector3d> enu = xyz;  // xyz stays as it was on an error
  ConvertToEnuInPlace(source, enu, crs, height_offset_m, frame, file_epsg, warnings, options);
  xyz = std::move(enu);
}

PointCloud LoadPointCloudEnu(const std::string& path, const Crs& crs, double height_offset_m, const EnuFrame& frame,
                             std::vector<std::string>* warnings, const SourceEnuOptions& options) {
  PointCloud cloud = ReadPointCloud(path);
  const std::vector<Eigen::Vector3d> raw = cloud.normals.empty() ? std::vector<Eigen::Vector3d>() : cloud.xyz;
  const std::string source = "point cloud '" + path + "'";
  ConvertToEnuInPlace(source, cloud.xyz, crs, height_offset_m, frame, cloud.crs_epsg, warnings, options);
  ConvertNormals(source, raw, cloud, crs, height_offset_m, frame, warnings);
  return cloud;
}

TriangleMesh LoadMeshEnu(const std::string& path, const Crs& crs, double height_offset_m, const EnuFrame& frame,
                         std::vector<std::string>* warnings, const SourceEnuOptions& options) {
  TriangleMesh mesh = ReadMesh(path);
  ConvertToEnuInPlace("mesh '" + path + "'", mesh.vertices, crs, height_offset_m, frame, mesh.crs_epsg, warnings, options);
  return mesh;
}

}  // namespace skydome
