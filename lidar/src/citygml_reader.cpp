#include "skydome/lidar/citygml_reader.hpp"

#include <citygml/citygml.h>
#include <citygml/citygmllogger.h>
#include <citygml/citymodel.h>
#include <citygml/cityobject.h>
#include <citygml/geometry.h>
#include <citygml/polygon.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <unordered_set>

#include "mesh_builder.hpp"
#include "skydome/core/error.hpp"

namespace skydome {
namespace {

using Type = citygml::CityObject::CityObjectsType;

/// Keeps libcitygml's messages for the error text instead of printing them.
class CollectingLogger : public citygml::CityGMLLogger {
 public:
  CollectingLogger() : CityGMLLogger(LOGLEVEL::LL_ERROR) {}
  void log(LOGLEVEL, const std::string& message, const char*, int) const override {
    if (!messages_.empty()) messages_ += "; ";
    messages_ += message;
  }
  const std::string& messages() const { return messages_; }

 private:
  mutable std::string messages_;
};

SurfaceKind SurfaceOf(Type type) {
  switch (type) {
    case Type::COT_WallSurface: return SurfaceKind::kWall;
    case Type::COT_RoofSurface: return SurfaceKind::kRoof;
    case Type::COT_GroundSurface: return SurfaceKind::kGround;
    case Type::COT_ClosureSurface:
    case Type::COT_FloorSurface:
    case Type::COT_InteriorWallSurface:
    case Type::COT_CeilingSurface:
    case Type::COT_OuterCeilingSurface:
    case Type::COT_OuterFloorSurface: return SurfaceKind::kOther;
    default: return SurfaceKind::kUnknown;
  }
}

GeometryClass ClassOf(Type type) {
  switch (type) {
    case Type::COT_Building:
    case Type::COT_BuildingPart:
    case Type::COT_BuildingInstallation:
    case Type::COT_Bridge:
    case Type::COT_BridgePart:
    case Type::COT_BridgeConstructionElement:
    case Type::COT_BridgeInstallation:
    case Type::COT_Tunnel: return GeometryClass::kBuilding;
    case Type::COT_PlantCover:
    case Type::COT_SolitaryVegetationObject: return GeometryClass::kVegetation;
    case Type::COT_ReliefFeature:
    case Type::COT_ReliefComponent:
    case Type::COT_TINRelief:
    case Type::COT_MassPointRelief:
    case Type::COT_BreaklineRelief:
    case Type::COT_RasterRelief:
    case Type::COT_Road:
    case Type::COT_Track:
    case Type::COT_Railway:
    case Type::COT_Square:
    case Type::COT_TransportationObject:
    case Type::COT_LandUse:
    case Type::COT_WaterBody: return GeometryClass::kGround;
    default: return GeometryClass::kOther;
  }
}

struct Context {
  std::uint32_t object = 0;
  SurfaceKind surface = SurfaceKind::kUnknown;
  GeometryClass geometry_class = GeometryClass::kOther;
};

class CityGmlTriangulator {
 public:
  explicit CityGmlTriangulator(std::string path) : path_(std::move(path)) {}

  void VisitRoot(const citygml::CityObject& root) {
    Context context;
    context.object = builder_.Object(root.getId());
    context.geometry_class = ClassOf(root.getType());
    Visit(root, context);
  }

  MeshBuilder& builder() { return builder_; }
  const std::string& first_geometry_srs() const { return first_geometry_srs_; }

 private:
  void Visit(const citygml::CityObject& object, Context context) {
    const SurfaceKind own = SurfaceOf(object.getType());
    if (own != SurfaceKind::kUnknown) context.surface = own;
    for (unsigned i = 0; i < object.getGeometriesCount(); ++i) VisitGeometry(object.getGeometry(i), context);
    for (unsigned i = 0; i < object.getChildCityObjectsCount(); ++i) Visit(object.getChildCityObject(i), context);
  }

  void VisitGeometry(const citygml::Geometry& geometry, const Context& context) {
    if (first_geometry_srs_.empty()) first_geometry_srs_ = geometry.getSRSName();
    for (unsigned i = 0; i < geometry.getPolygonsCount(); ++i) AddPolygon(*geometry.getPolygon(i), context);
    for (unsigned i = 0; i < geometry.getGeometriesCount(); ++i) VisitGeometry(geometry.getGeometry(i), context);
  }

  void AddPolygon(const citygml::Polygon& polygon, const Context& context) {
    if (!seen_.insert(&polygon).second) return;  // shared (xlinked) polygon: keep its first owner
    const auto& vertices = polygon.getVertices();
    const auto& indices = polygon.getIndices();
    const auto base = static_cast<std::uint32_t>(builder_.vertex_count());
    for (const auto& v : vertices) {
      const Eigen::Vector3d p(v.x, v.y, v.z);
      if (!p.allFinite()) {
        throw InputError("CityGML file '" + path_ + "': polygon '" + polygon.getId() + "' has a non-finite vertex");
      }
      builder_.AddVertex(p);
    }
    for (std::size_t k = 0; k + 2 < indices.size(); k += 3) {
      const std::uint32_t a = indices[k], b = indices[k + 1], c = indices[k + 2];
      if (a >= vertices.size() || b >= vertices.size() || c >= vertices.size()) {
        throw InputError("CityGML file '" + path_ + "': polygon '" + polygon.getId() +
                         "' has a triangle index beyond its vertices");
      }
      builder_.AddTriangle(base + a, base + b, base + c, context.object, context.surface, context.geometry_class);
    }
  }

  std::string path_;
  MeshBuilder builder_;
  std::unordered_set<const citygml::Polygon*> seen_;
  std::string first_geometry_srs_;
};

}  // namespace

int EpsgFromSrsName(const std::string& srs_name) {
  // "EPSG:25833", "EPSG::25833", "EPSG:6.12:25833", ".../EPSG/0/25833": the code follows the last
  // separator of the first EPSG reference.
  static const std::regex epsg(R"re(EPSG(?:[:/]+[0-9.]*)?[:/]+([0-9]+))re", std::regex::icase);
  std::smatch m;
  if (!std::regex_search(srs_name, m, epsg)) return 0;
  return std::stoi(m[1].str());
}

TriangleMesh ReadCityGml(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("CityGML file '" + path + "': cannot be opened");
  citygml::ParserParams params;
  params.tesselate = true;
  auto logger = std::make_shared<CollectingLogger>();
  std::shared_ptr<const citygml::CityModel> model;
  try {
    model = citygml::load(path, params, logger);
  } catch (const std::exception& e) {
    throw InputError("CityGML file '" + path + "': cannot be parsed (" + e.what() + ")");
  } catch (...) {  // Xerces throws its own exception types, not derived from std::exception
    throw InputError("CityGML file '" + path + "': cannot be parsed (XML error" +
                     (logger->messages().empty() ? std::string() : ": " + logger->messages()) + ")");
  }
  if (!model) {
    throw InputError("CityGML file '" + path + "': cannot be parsed" +
                     (logger->messages().empty() ? std::string() : " (" + logger->messages() + ")"));
  }
  CityGmlTriangulator triangulator(path);
  for (unsigned i = 0; i < model->getNumRootCityObjects(); ++i) triangulator.VisitRoot(model->getRootCityObject(static_cast<int>(i)));
  TriangleMesh mesh = triangulator.builder().Take();
  if (mesh.triangles.empty()) throw InputError("CityGML file '" + path + "': no polygon geometry found");
  mesh.crs_note = model->getSRSName().empty() ? triangulator.first_geometry_srs() : model->getSRSName();
  mesh.crs_epsg = EpsgFromSrsName(mesh.crs_note);
  return mesh;
}

}  // namespace skydome
