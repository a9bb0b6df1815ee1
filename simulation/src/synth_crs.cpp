// The CRS of the georeferenced files of `skydome synth`.
#include "synth_crs.hpp"

namespace skydome::synth {

/// The contract CRS the georeferenced files are written in: Lambert-93 over France, else UTM.
Crs ChooseCrs(const Geodetic& origin) {
  if (origin.lat_deg > 41.0 && origin.lat_deg < 51.5 && origin.lon_deg > -5.5 && origin.lon_deg < 10.0) {
    return Crs::Parse("lambert93");
  }
  return UtmCrsFor(origin.lat_deg, origin.lon_deg);
}

int EpsgOf(const Crs& crs) {
  if (crs.kind == Crs::Kind::kLambert93) return 2154;
  if (crs.kind == Crs::Kind::kUtm) return (crs.utm_north ? 32600 : 32700) + crs.utm_zone;
  return 0;
}

/// A short WKT1 naming the CRS by its EPSG code (what LAS readers look for).
std::string WktOf(const Crs& crs) {
  const int epsg = EpsgOf(crs);
  if (epsg == 0) return "";
  const std::string name = crs.kind == Crs::Kind::kLambert93
                               ? "RGF93 / Lambert-93"
                               : "WGS 84 / UTM zone " + std::to_string(crs.utm_zone) + (crs.utm_north ? "N" : "S");
  return "PROJCS[\"" + name + "\",AUTHORITY[\"EPSG\",\"" + std::to_string(epsg) + "\"]]";
}

Eigen::Vector3d CrsFromEnu(const EnuFrame& frame, const Crs& crs, const Eigen::Vector3d& enu) {
  const Geodetic g = frame.GeodeticFromEnu(enu);
  Eigen::Vector2d en;
  if (crs.kind == Crs::Kind::kLambert93) {
    en = Lambert93FromGeodetic(g.lat_deg, g.lon_deg);
  } else {
    en = UtmFromGeodetic(crs.utm_zone, crs.utm_north, g.lat_deg, g.lon_deg);
  }
  return {en.x(), en.y(), g.height_m};
}

}  // namespace skydome::synth
