#pragma once
// CityGML (1.0 and 2.0) city models through libcitygml, triangulated by its tesselator.
#include <string>

#include "skydome/lidar/triangle_mesh.hpp"

namespace skydome {

/// Every polygon of every city object, triangulated. Each triangle keeps the gml:id of its
/// outermost enclosing city object (the Building, not its BuildingPart or surfaces) as object id,
/// the semantic surface it lies in (WallSurface, RoofSurface, GroundSurface; other thematic
/// surfaces kOther; none kUnknown) and a geometry class from the object type (buildings and
/// bridges kBuilding; vegetation kVegetation; relief, transport, land use and water kGround).
/// `crs_note` is the model's srsName (else the first geometry's), `crs_epsg` its EPSG code if it
/// names one. A polygon shared by several objects is taken once. Throws InputError naming the file
/// when libcitygml cannot parse it or finds no geometry.
TriangleMesh ReadCityGml(const std::string& path);

/// The EPSG code in an srsName such as "EPSG:25833", "urn:ogc:def:crs:EPSG::25833",
/// "urn:ogc:def:crs,crs:EPSG:6.12:25833,crs:EPSG:6.12:7837" (the first code) or
/// "http://www.opengis.net/def/crs/EPSG/0/25833"; 0 if none.
int EpsgFromSrsName(const std::string& srs_name);

}  // namespace skydome
