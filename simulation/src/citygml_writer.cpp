#include "skydome/simulation/citygml_writer.hpp"

#include <cstdio>
#include <fstream>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

Eigen::Vector3d InCrs(const EnuFrame& frame, const Crs& crs, const Eigen::Vector3d& enu) {
  if (crs.kind == Crs::Kind::kEnu) return enu;
  if (crs.kind == Crs::Kind::kEcef) return frame.EcefFromEnu(enu);
  const Geodetic g = frame.GeodeticFromEnu(enu);
  const Eigen::Vector2d en = crs.kind == Crs::Kind::kLambert93
                                 ? Lambert93FromGeodetic(g.lat_deg, g.lon_deg)
                                 : UtmFromGeodetic(crs.utm_zone, crs.utm_north, g.lat_deg, g.lon_deg);
  return {en.x(), en.y(), g.height_m};
}

const char* SurfaceElement(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::kRoof:
      return "bldg:RoofSurface";
    case SurfaceKind::kGround:
      return "bldg:GroundSurface";
    default:
      return "bldg:WallSurface";
  }
}

void Polygon(std::ofstream& out, const Lod2Polygon& p, const EnuFrame& frame, const Crs& crs, const std::string& srs,
             const std::string& id) {
  out << "      <bldg:boundedBy>\n        <" << SurfaceElement(p.kind) << " gml:id=\"" << id << "\">\n"
      << "          <bldg:lod2MultiSurface>\n            <gml:MultiSurface" << srs << " srsDimension=\"3\">\n"
      << "              <gml:surfaceMember>\n                <gml:Polygon>\n                  <gml:exterior>\n"
      << "                    <gml:LinearRing>\n                      <gml:posList>";
  char number[64];
  for (std::size_t k = 0; k <= p.ring_enu.size(); ++k) {  // closed ring: the first point again
    const Eigen::Vector3d c = InCrs(frame, crs, p.ring_enu[k % p.ring_enu.size()]);
    std::snprintf(number, sizeof number, "%s%.4f %.4f %.4f", k ? " " : "", c.x(), c.y(), c.z());
    out << number;
  }
  out << "</gml:posList>\n                    </gml:LinearRing>\n                  </gml:exterior>\n"
      << "                </gml:Polygon>\n              </gml:surfaceMember>\n            </gml:MultiSurface>\n"
      << "          </bldg:lod2MultiSurface>\n        </" << SurfaceElement(p.kind) << ">\n      </bldg:boundedBy>\n";
}

}  // namespace

std::string SrsNameFor(const Crs& crs) {
  switch (crs.kind) {
    case Crs::Kind::kLambert93:
      return "EPSG:2154";
    case Crs::Kind::kUtm:
      return "EPSG:" + std::to_string((crs.utm_north ? 32600 : 32700) + crs.utm_zone);
    case Crs::Kind::kEcef:
      return "EPSG:4978";
    case Crs::Kind::kEnu:
      return "";
    case Crs::Kind::kWgs84:
      break;
  }
  throw InputError("CityGML output: crs '" + crs.ToString() + "' is not supported (use lambert93, utm, ecef or enu)");
}

void WriteCityGml(const std::string& path, const GivenCityModel& model, const EnuFrame& frame, const Crs& crs) {
  const std::string srs_name = SrsNameFor(crs);
  const std::string srs = srs_name.empty() ? "" : " srsName=\"" + srs_name + "\"";
  std::ofstream out(path);
  if (!out) throw InputError("CityGML file '" + path + "': cannot be written");
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<core:CityModel xmlns:core=\"http://www.opengis.net/citygml/2.0\""
      << " xmlns:bldg=\"http://www.opengis.net/citygml/building/2.0\" xmlns:gml=\"http://www.opengis.net/gml\">\n"
      << "  <gml:name>skydome synthetic LoD2 model</gml:name>\n";
  std::size_t surface = 0;
  for (const Lod2Building& b : model.buildings) {
    out << "  <core:cityObjectMember>\n    <bldg:Building gml:id=\"" << b.id << "\">\n";
    for (const Lod2Polygon& p : b.polygons) Polygon(out, p, frame, crs, srs, b.id + "_s" + std::to_string(surface++));
    out << "    </bldg:Building>\n  </core:cityObjectMember>\n";
  }
  out << "</core:CityModel>\n";
  out.flush();
  if (!out) throw InputError("CityGML file '" + path + "': write failed");
}

}  // namespace skydome
