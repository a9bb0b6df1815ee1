// CityGML reader on the Berlin sample (61 LoD2 buildings, EPSG:25833). The references come from
// the file's text, scanned here with a regex (not libcitygml): its posList bounds and the polygon
// areas by Newell's formula, per semantic surface.
#include <gtest/gtest.h>

#include <filesystem>
#include <Eigen/Geometry>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "skydome/core/error.hpp"
#include "skydome/lidar/citygml_reader.hpp"
#include "skydome/lidar/mesh_reader.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

const std::string kBerlin = std::string(SKYDOME_SHARED_DATA_DIR) + "/citygml/berlin_open_data_sample_data.citygml";

struct TextReference {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);
  std::map<SurfaceKind, double> area_m2;
  std::set<std::string> building_ids;
};

double NewellArea(const std::vector<Eigen::Vector3d>& ring) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const Eigen::Vector3d o = ring.front();  // relative to the first point, for precision
  for (std::size_t i = 0; i < ring.size(); ++i) n += (ring[i] - o).cross(ring[(i + 1) % ring.size()] - o);
  return 0.5 * n.norm();
}

const TextReference& Reference() {
  static const TextReference ref = [] {
    TextReference r;
    std::ifstream in(kBerlin);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const std::regex token(
        R"re(<bldg:Building gml:id="([^"]+)"|<bldg:(Wall|Roof|Ground)Surface|<gml:(exterior|interior)>|<gml:posList[^>]*>([^<]*)</gml:posList>)re");
    SurfaceKind surface = SurfaceKind::kUnknown;
    bool interior = false;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), token); it != std::sregex_iterator(); ++it) {
      const auto& m = *it;
      if (m[1].matched) r.building_ids.insert(m[1].str());
      if (m[2].matched) surface = m[2] == "Wall" ? SurfaceKind::kWall : m[2] == "Roof" ? SurfaceKind::kRoof : SurfaceKind::kGround;
      if (m[3].matched) interior = m[3] == "interior";
      if (!m[4].matched) continue;
      std::istringstream numbers(m[4].str());
      std::vector<Eigen::Vector3d> ring;
      Eigen::Vector3d p;
      while (numbers >> p.x() >> p.y() >> p.z()) {
        ring.push_back(p);
        r.min = r.min.cwiseMin(p);
        r.max = r.max.cwiseMax(p);
      }
      if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
      r.area_m2[surface] += (interior ? -1 : 1) * NewellArea(ring);
    }
    return r;
  }();
  return ref;
}

const TriangleMesh& Berlin() {
  static const TriangleMesh mesh = ReadMesh(kBerlin);
  return mesh;
}

TEST(CityGml, SixtyOneBuildingsWithTheirIds) {
  const TriangleMesh& m = Berlin();
  ASSERT_GT(m.triangle_count(), 1000u);
  std::set<std::string> used;
  for (auto index : m.object_index) used.insert(m.object_ids.at(index));
  EXPECT_EQ(used.size(), 61u);
  EXPECT_EQ(used, Reference().building_ids);
  EXPECT_EQ(Reference().building_ids.size(), 61u);
  for (auto c : m.geometry_class) ASSERT_EQ(c, GeometryClass::kBuilding);
}

TEST(CityGml, SrsNameAndEpsg) {
  EXPECT_EQ(Berlin().crs_note, "EPSG:25833");
  EXPECT_EQ(Berlin().crs_epsg, 25833);
}

TEST(CityGml, VerticesSpanThePosListBounds) {
  const TriangleMesh& m = Berlin();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_LT((lo - Reference().min).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((hi - Reference().max).cwiseAbs().maxCoeff(), 1e-6);
  // UTM 33N near Berlin: easting ~3.9e5, northing ~5.82e6 (the file's envelope).
  EXPECT_NEAR(lo.x(), 390477.995, 0.01);
  EXPECT_NEAR(hi.y(), 5819552.649, 0.01);
}

TEST(CityGml, SurfaceAreasMatchTheFilesPolygons) {
  const TriangleMesh& m = Berlin();
  std::map<SurfaceKind, double> area;
  std::map<SurfaceKind, std::size_t> count;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const auto& tri = m.triangles[t];
    const Eigen::Vector3d a = m.vertices[tri[0]];
    area[m.surface[t]] += 0.5 * (m.vertices[tri[1]] - a).cross(m.vertices[tri[2]] - a).norm();
    ++count[m.surface[t]];
  }
  EXPECT_GT(count[SurfaceKind::kWall], 0u);
  EXPECT_GT(count[SurfaceKind::kRoof], 0u);
  EXPECT_GT(count[SurfaceKind::kGround], 0u);
  EXPECT_EQ(count[SurfaceKind::kUnknown], 0u);
  for (auto kind : {SurfaceKind::kWall, SurfaceKind::kRoof, SurfaceKind::kGround}) {
    const double expected = Reference().area_m2.at(kind);
    EXPECT_GT(expected, 100.0);
    EXPECT_NEAR(area[kind], expected, 1e-4 * expected) << "surface " << static_cast<int>(kind);
    std::cout << "surface " << static_cast<int>(kind) << ": triangles " << area[kind] << " m2, polygons "
              << expected << " m2, relative difference " << (area[kind] - expected) / expected << "\n";
  }
  std::cout << "walls " << area[SurfaceKind::kWall] << " m2, roofs " << area[SurfaceKind::kRoof] << " m2, grounds "
            << area[SurfaceKind::kGround] << " m2, " << m.triangle_count() << " triangles, "
            << m.dropped_degenerate << " degenerate dropped\n";
}

TEST(CityGml, SrsNameForms) {
  EXPECT_EQ(EpsgFromSrsName("EPSG:25833"), 25833);
  EXPECT_EQ(EpsgFromSrsName("urn:ogc:def:crs:EPSG::2154"), 2154);
  EXPECT_EQ(EpsgFromSrsName("urn:ogc:def:crs:EPSG:6.12:25832"), 25832);
  EXPECT_EQ(EpsgFromSrsName("urn:ogc:def:crs,crs:EPSG:6.12:25833,crs:EPSG:6.12:7837"), 25833);
  EXPECT_EQ(EpsgFromSrsName("http://www.opengis.net/def/crs/EPSG/0/4978"), 4978);
  EXPECT_EQ(EpsgFromSrsName("local"), 0);
  EXPECT_EQ(EpsgFromSrsName(""), 0);
}

std::string WriteText(const std::string& name, const std::string& text) {
  return test::WriteScratch(name, text);
}

TEST(CityGml, BadFiles) {
  EXPECT_THROW(ReadMesh("/nonexistent/city.gml"), InputError);
  const std::string broken = WriteText("broken.gml", "<CityModel><cityObjectMember><bldg:Building");
  try {
    ReadMesh(broken);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.gml"), std::string::npos) << e.what();
  }
  const std::string empty = WriteText("empty.gml",
                                      R"(<?xml version="1.0"?><CityModel xmlns="http://www.opengis.net/citygml/1.0"></CityModel>)");
  EXPECT_THROW(ReadMesh(empty), InputError);
}

}  // namespace
}  // namespace skydome
