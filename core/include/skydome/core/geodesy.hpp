#pragma once
// The world frame (local ENU from the manifest origin) and the coordinate reference systems that
// sources arrive in. Everything in double; heights are taken as given plus `height_offset_m`
// (CONTRACT.md: that is how orthometric heights become ellipsoidal ones, no geoid grid here).
// Parameters and conventions: docs/geodesy.md.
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
  int utm_zone = 0;       ///< 1..60, only for kUtm
  bool utm_north = true;  ///< only for kUtm

  /// Parses "enu", "ecef", "wgs84", "utm:<zone><N|S>" (e.g. "utm:33N"), "lambert93" (case is
  /// ignored). The letter after a UTM zone is the hemisphere (N north, S south), not an MGRS
  /// latitude band. Throws InputError naming the text and the valid forms, also for a zone
  /// outside 1..60.
  static Crs Parse(const std::string& text);
  /// The canonical text, e.g. "utm:33N"; Parse(ToString()) gives the same Crs.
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

  /// Throws InputError on a non-finite input or |lat| > 90.
  Eigen::Vector3d EnuFromGeodetic(const Geodetic& g) const;
  Geodetic GeodeticFromEnu(const Eigen::Vector3d& enu_m) const;
  /// Throws InputError on a non-finite input.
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
/// height first (for kEnu along the frame's up; for kEcef to the point's own ellipsoidal height,
/// i.e. along the normal through the point). Throws InputError on a non-finite input or a
/// coordinate outside the CRS's domain (|lat| > 90, |lon| > 180, a UTM zone outside 1..60 or a
/// UTM easting/northing outside GeographicLib's accepted ranges).
Eigen::Vector3d EnuFromCrs(const EnuFrame& frame, const Crs& crs, const Eigen::Vector3d& xyz,
                           double height_offset_m);

/// Batch form of EnuFromCrs, same rules; `out` is resized to `in.size()`. The error message of a
/// bad point names its index. `in` may be `out`'s own data (in place; on an error the points
/// before the bad one, and some after it, are converted, the bad one is not).
void EnuFromCrs(const EnuFrame& frame, const Crs& crs, std::span<const Eigen::Vector3d> in,
                double height_offset_m, std::vector<Eigen::Vector3d>& out);

/// Geodetic (WGS84) to ECEF and back, metres.
Eigen::Vector3d EcefFromGeodetic(const Geodetic& g);
Geodetic GeodeticFromEcef(const Eigen::Vector3d& ecef_m);

/// A Lambert conformal conic with two standard parallels (EPSG method 9802), on an ellipsoid.
struct LambertConic2SP {
  double a_m = 0;                 ///< equatorial radius
  double inverse_flattening = 0;  ///< 1/f
  double lat1_deg = 0;            ///< first standard parallel
  double lat2_deg = 0;            ///< second standard parallel
  double lat_origin_deg = 0;      ///< latitude of the false origin
  double lon_origin_deg = 0;      ///< longitude of the false origin (central meridian)
  double false_easting_m = 0;
  double false_northing_m = 0;
};

/// EPSG:2154 (RGF93 / Lambert-93): GRS80 (a = 6378137 m, 1/f = 298.257222101), parallels 44 and
/// 49 deg N, false origin 46.5 N 3 E at (700000, 6600000) m.
inline constexpr LambertConic2SP kLambert93{.a_m = 6378137.0,
                                            .inverse_flattening = 298.257222101,
                                            .lat1_deg = 44.0,
                                            .lat2_deg = 49.0,
                                            .lat_origin_deg = 46.5,
                                            .lon_origin_deg = 3.0,
                                            .false_easting_m = 700000.0,
                                            .false_northing_m = 6600000.0};

/// Easting/northing (m) of a latitude/longitude on `p`'s ellipsoid (GeographicLib's
/// LambertConformalConic). Throws InputError on non-finite input or |lat| > 90.
Eigen::Vector2d LccFromGeodetic(const LambertConic2SP& p, double lat_deg, double lon_deg);
/// (lat, lon) deg of an easting/northing (m). Throws InputError on non-finite input.
Eigen::Vector2d GeodeticFromLcc(const LambertConic2SP& p, double easting_m, double northing_m);

/// Lambert-93 (EPSG:2154): easting/northing in metres from geodetic, and back. RGF93 is taken as
/// WGS84 (they agree to a few centimetres in France, well below what a street scene needs).
Eigen::Vector2d Lambert93FromGeodetic(double lat_deg, double lon_deg);
Eigen::Vector2d GeodeticFromLambert93(double easting_m, double northing_m);  ///< (lat, lon) deg

/// UTM easting/northing (m) of a WGS84 latitude/longitude in the given zone and hemisphere
/// (northings of the southern hemisphere carry the 10000 km false northing). Throws InputError
/// on non-finite input, |lat| > 90 or a zone outside 1..60.
Eigen::Vector2d UtmFromGeodetic(int zone, bool north, double lat_deg, double lon_deg);
/// (lat, lon) deg of a UTM easting/northing. Throws InputError on non-finite input, a zone
/// outside 1..60 or an easting/northing outside GeographicLib's ranges.
Eigen::Vector2d GeodeticFromUtm(int zone, bool north, double easting_m, double northing_m);
/// The standard UTM zone (1..60) of a point, with the Norway and Svalbard exceptions; the
/// hemisphere is lat >= 0. Throws InputError on non-finite input or |lat| > 90 (and for the
/// polar caps beyond 84 N / 80 S, which UTM does not cover).
Crs UtmCrsFor(double lat_deg, double lon_deg);

}  // namespace skydome
