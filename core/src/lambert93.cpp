// Projected CRSs: Lambert conformal conic (Lambert-93 and any EPSG 9802 LCC) and UTM, both
// through GeographicLib.
#include <GeographicLib/LambertConformalConic.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/core/geodesy.hpp"

namespace skydome {
namespace {

void CheckLatLonFinite(double lat_deg, double lon_deg, const char* where) {
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg)) {
    throw InputError(std::string(where) + ": latitude/longitude not finite");
  }
  if (std::abs(lat_deg) > 90.0) {
    throw InputError(std::string(where) + ": latitude " + std::to_string(lat_deg) +
                     " deg outside -90..90");
  }
}

void CheckZone(int zone) {
  if (zone < 1 || zone > 60) {
    throw InputError("UTM zone " + std::to_string(zone) + " outside 1..60");
  }
}

// GeographicLib puts its own origin at the latitude of minimum scale; the EPSG false origin is
// elsewhere (46.5 N for Lambert-93), so the northing is shifted by the false origin's y.
struct LccProjection {
  GeographicLib::LambertConformalConic lcc;
  double y_false_origin_m;

  explicit LccProjection(const LambertConic2SP& p)
      : lcc(p.a_m, 1.0 / p.inverse_flattening, p.lat1_deg, p.lat2_deg, 1.0), y_false_origin_m(0) {
    double x = 0;
    lcc.Forward(p.lon_origin_deg, p.lat_origin_deg, p.lon_origin_deg, x, y_false_origin_m);
  }
};

const LccProjection& Lambert93Projection() {
  static const LccProjection projection(kLambert93);
  return projection;
}

Eigen::Vector2d Forward(const LccProjection& proj, const LambertConic2SP& p, double lat_deg,
                        double lon_deg) {
  CheckLatLonFinite(lat_deg, lon_deg, "LCC projection");
  double x = 0, y = 0;
  proj.lcc.Forward(p.lon_origin_deg, lat_deg, lon_deg, x, y);
  return {p.false_easting_m + x, p.false_northing_m + y - proj.y_false_origin_m};
}

Eigen::Vector2d Reverse(const LccProjection& proj, const LambertConic2SP& p, double easting_m,
                        double northing_m) {
  if (!std::isfinite(easting_m) || !std::isfinite(northing_m)) {
    throw InputError("LCC projection: easting/northing not finite");
  }
  double lat = 0, lon = 0;
  proj.lcc.Reverse(p.lon_origin_deg, easting_m - p.false_easting_m,
                   northing_m - p.false_northing_m + proj.y_false_origin_m, lat, lon);
  return {lat, lon};
}

}  // namespace

Eigen::Vector2d LccFromGeodetic(const LambertConic2SP& p, double lat_deg, double lon_deg) {
  return Forward(LccProjection(p), p, lat_deg, lon_deg);
}

Eigen::Vector2d GeodeticFromLcc(const LambertConic2SP& p, double easting_m, double northing_m) {
  return Reverse(LccProjection(p), p, easting_m, northing_m);
}

Eigen::Vector2d Lambert93FromGeodetic(double lat_deg, double lon_deg) {
  return Forward(Lambert93Projection(), kLambert93, lat_deg, lon_deg);
}

Eigen::Vector2d GeodeticFromLambert93(double easting_m, double northing_m) {
  return Reverse(Lambert93Projection(), kLambert93, easting_m, northing_m);
}

Eigen::Vector2d UtmFromGeodetic(int zone, bool north, double lat_deg, double lon_deg) {
  CheckLatLonFinite(lat_deg, lon_deg, "UTM projection");
  CheckZone(zone);
  try {
    int got_zone = 0;
    bool got_north = true;
    double x = 0, y = 0;
    GeographicLib::UTMUPS::Forward(lat_deg, lon_deg, got_zone, got_north, x, y, zone);
    // Forward picks the hemisphere from the latitude; the caller's may differ near the equator.
    if (got_north != north)
      y += north ? -GeographicLib::UTMUPS::UTMShift() : GeographicLib::UTMUPS::UTMShift();
    return {x, y};
  } catch (const GeographicLib::GeographicErr& e) {
    throw InputError("UTM zone " + std::to_string(zone) + ": " + e.what());
  }
}

Eigen::Vector2d GeodeticFromUtm(int zone, bool north, double easting_m, double northing_m) {
  CheckZone(zone);
  if (!std::isfinite(easting_m) || !std::isfinite(northing_m)) {
    throw InputError("UTM zone " + std::to_string(zone) + ": easting/northing not finite");
  }
  try {
    double lat = 0, lon = 0;
    GeographicLib::UTMUPS::Reverse(zone, north, easting_m, northing_m, lat, lon);
    return {lat, lon};
  } catch (const GeographicLib::GeographicErr& e) {
    throw InputError("UTM zone " + std::to_string(zone) + (north ? "N" : "S") + ": " + e.what());
  }
}

Crs UtmCrsFor(double lat_deg, double lon_deg) {
  CheckLatLonFinite(lat_deg, lon_deg, "UTM zone");
  if (lat_deg >= 84.0 || lat_deg < -80.0) {
    throw InputError("UTM zone: latitude " + std::to_string(lat_deg) +
                     " deg is in a polar cap (UPS), not covered by UTM");
  }
  Crs crs;
  crs.kind = Crs::Kind::kUtm;
  crs.utm_zone = GeographicLib::UTMUPS::StandardZone(lat_deg, lon_deg);
  crs.utm_north = lat_deg >= 0;
  return crs;
}

}  // namespace skydome
