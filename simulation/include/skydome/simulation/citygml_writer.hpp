#pragma once
// CityGML 2.0 LoD2 output of the given city model: one bldg:Building per building, bounded by
// WallSurface / RoofSurface / GroundSurface, each a gml:MultiSurface of gml:Polygon with a 3D
// gml:posList. Coordinates georeferenced through core/geodesy: ENU -> geodetic -> the CRS, heights
// ellipsoidal (a manifest reading it back gives the same `crs` and height_offset 0).
#include <string>

#include "skydome/core/geodesy.hpp"
#include "skydome/simulation/given_geometry.hpp"

namespace skydome {

/// The srsName written for a CRS: "EPSG:2154" (lambert93), "EPSG:326zz"/"EPSG:327zz" (UTM north /
/// south), "EPSG:4978" (ecef); "" for enu (no srsName). wgs84 is refused (InputError): its
/// degrees would not keep millimetres at the precision written.
std::string SrsNameFor(const Crs& crs);

/// Writes the model. Throws InputError naming the file when it cannot be written or for a wgs84 crs.
void WriteCityGml(const std::string& path, const GivenCityModel& model, const EnuFrame& frame, const Crs& crs);

}  // namespace skydome
