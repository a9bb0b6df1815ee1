#pragma once
// Internal to segment_synthesizer.cpp: the CRS the lidar and the CityGML model are written in.
#include <Eigen/Core>
#include <string>

#include "skydome/core/geodesy.hpp"

namespace skydome::synth {

/// Lambert-93 over France (lat 41-51.5, lon -5.5-10), the point's UTM zone elsewhere.
Crs ChooseCrs(const Geodetic& origin);
/// 2154, 326zz / 327zz; 0 for the other kinds.
int EpsgOf(const Crs& crs);
/// A short WKT1 naming the CRS by its EPSG code (what LAS readers look for); "" without one.
std::string WktOf(const Crs& crs);
/// Easting, northing, ellipsoidal height of an ENU point (lambert93 or utm only).
Eigen::Vector3d CrsFromEnu(const EnuFrame& frame, const Crs& crs, const Eigen::Vector3d& enu);

}  // namespace skydome::synth
