#pragma once
// The world frame (local ENU from the manifest origin) and the coordinate reference systems that
// sources arrive in. Everything in double; heights are taken as given plus `height_offset_m`
// (CONTRACT.md: that is how orthometric heights become ellipsoidal ones, no geoid grid here).
#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace skydome {

/// WGS84 geodetic coordinates: latitude and longitude in degrees, ellipsoidal height in metres.
struct Geodetic {
  double lat_deg = 0;
  double lon_deg = 0;
  double height_m = 0;
};

/// A coordinate reference system a source may be given in (CONTRACT.md `crs`).
struct Crs {
  enum class Kind { kEnu, kEcef, kWgs84, kUtm, kLambert93 };
  Kind kind = Kind::kEnu;
  int utm_zone = 0;        ///< 1..60, only for kUtm
  bool utm_north = true;   ///< only for kUtm

  /// Parses "enu", "ecef", "wgs84", "utm:<zone><N|S>" (e.g. "utm:33N"), "lambert93".
  /// Throws InputError naming the text and the valid forms.
  static Crs Parse(const std::string& text);
  std::string ToString() const;
};

/// Local east-north-up frame at an origin (GeographicLib::LocalCartesian on WGS84).
class EnuFrame {
 public:
  /// Throws InputError if the origin is not finite or |lat| > 90 or |lon| > 180.
  explicit EnuFrame(const Geodetic& origin);
  ~EnuFrame();
  EnuFrame(const EnuFrame&);
  EnuFrame& operator=(const EnuFrame&);

  const Geodetic& origin() const { return origin_; }

  Eigen::Vector3d EnuFromGeodetic(const Geodetic& g) const;
  Geodetic GeodeticFromEnu(const Eigen::Vector3d& enu_m) const;
  Eigen::Vector3d EnuFromEcef(const Eigen::Vector3d& ecef_m) const;
  Eigen::Vector3d EcefFromEnu(const Eigen::Vector3d& enu_m) const;

 private:
  struct Impl;
  Geodetic origin_;
  std::unique_ptr<Impl> impl_;
};

/// Coordinates as a source stores them: for kEnu (x east, y north, z up, m); kEcef (X, Y, Z, m);
/// kWgs84 (x = lon deg, y = lat deg, z = height m, the GIS/LAS axis order); kUtm and kLambert93
/// (x = easting m, y = northing m, z = height m).
/// Returns ENU metres relative to `frame`'s origin, with `height_offset_m` added to the source's
/// height first (for kEcef and kEnu, it is added along the local up). Throws InputError on a
/// non-finite input or a coordinate outside the CRS's domain.
Eigen::Vector3d EnuFromCrs(const EnuFrame& frame, const Crs& crs, const Eigen::Vector3d& xyz,
                           double height_offset_m);

/// Batch form of EnuFromCrs, same rules; `out` is resized to `in.size()`.
void EnuFromCrs(const EnuFrame& frame, const Crs& crs, std::span<const Eigen::Vector3d> in,
                double height_offset_m, std::vector<Eigen::Vector3d>& out);

/// Lambert-93 (EPSG:2154): easting/northing in metres from geodetic (RGF93 taken as WGS84), and back.
Eigen::Vector2d Lambert93FromGeodetic(double lat_deg, double lon_deg);
Eigen::Vector2d GeodeticFromLambert93(double easting_m, double northing_m);  ///< (lat, lon) deg

}  // namespace skydome
