// The CityGML writer read back through the project's libcitygml reader and LoadMeshEnu: the
// same buildings, surface kinds and, after Lambert-93 or UTM and back, ENU coordinates to 1 mm.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "skydome/core/error.hpp"
#include "support/scratch.hpp"
#include "skydome/lidar/mesh_reader.hpp"
#include "skydome/lidar/source_to_enu.hpp"
#include "skydome/simulation/citygml_writer.hpp"

namespace skydome {
namespace {

const Geodetic kParis{48.8443, 2.4237, 35.0};

const GivenCityModel& Model() {
  static const GivenCityModel m = DeriveCityModel(BuildStreetScene({}));
  return m;
}

std::string TempPath(const std::string& name) { return test::ScratchPath(name); }

double Area(const TriangleMesh& m, std::size_t t) {
  const auto& a = m.vertices[m.triangles[t][0]];
  return 0.5 * (m.vertices[m.triangles[t][1]] - a).cross(m.vertices[m.triangles[t][2]] - a).norm();
}

void ExpectSameModel(const TriangleMesh& read, const GivenCityModel& model) {
  const TriangleMesh truth = TriangulateCityModel(model);
  std::set<std::string> ids;
  for (auto i : read.object_index) ids.insert(read.object_ids.at(i));
  EXPECT_EQ(ids.size(), model.buildings.size());
  std::map<SurfaceKind, double> area_read, area_truth;
  for (std::size_t t = 0; t < read.triangle_count(); ++t) area_read[read.surface[t]] += Area(read, t);
  for (std::size_t t = 0; t < truth.triangle_count(); ++t) area_truth[truth.surface[t]] += Area(truth, t);
  for (auto k : {SurfaceKind::kWall, SurfaceKind::kRoof, SurfaceKind::kGround}) {
    EXPECT_GT(area_truth[k], 100.0);
    EXPECT_NEAR(area_read[k], area_truth[k], 1e-3 * area_truth[k]);
  }
  EXPECT_EQ(area_read[SurfaceKind::kUnknown], 0.0);
  // Every vertex read lies within 1 mm of a vertex of its own building's polygons.
  std::map<std::string, std::vector<Eigen::Vector3d>> corners;
  for (const auto& b : model.buildings)
    for (const auto& p : b.polygons) corners[b.id].insert(corners[b.id].end(), p.ring_enu.begin(), p.ring_enu.end());
  double worst = 0;
  for (std::size_t t = 0; t < read.triangle_count(); ++t) {
    const auto& own = corners.at(read.object_ids[read.object_index[t]]);
    for (auto i : read.triangles[t]) {
      double best = 1e9;
      for (const auto& c : own) best = std::min(best, (c - read.vertices[i]).norm());
      worst = std::max(worst, best);
    }
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(CityGmlWriter, Lambert93ReadsBackToTheSameEnu) {
  const std::string path = TempPath("l93.gml");
  const EnuFrame frame(kParis);
  WriteCityGml(path, Model(), frame, Crs::Parse("lambert93"));
  const TriangleMesh raw = ReadMesh(path);
  EXPECT_EQ(raw.crs_epsg, 2154);
  for (auto c : raw.geometry_class) ASSERT_EQ(c, GeometryClass::kBuilding);
  // Lambert-93 of eastern Paris: E ~ 6.6e5, N ~ 6.86e6 (the projection's published range).
  EXPECT_NEAR(raw.vertices.front().x(), 6.6e5, 2e4);
  EXPECT_NEAR(raw.vertices.front().y(), 6.86e6, 2e4);
  ExpectSameModel(LoadMeshEnu(path, Crs::Parse("lambert93"), 0.0, frame), Model());
}

TEST(CityGmlWriter, UtmReadsBackToTheSameEnu) {
  const std::string path = TempPath("utm.gml");
  const EnuFrame frame(kParis);
  WriteCityGml(path, Model(), frame, Crs::Parse("utm:31N"));
  const TriangleMesh raw = ReadMesh(path);
  EXPECT_EQ(raw.crs_epsg, 32631);
  ExpectSameModel(LoadMeshEnu(path, Crs::Parse("utm:31N"), 0.0, frame), Model());
}

TEST(CityGmlWriter, TextHoldsTheLod2Elements) {
  const std::string path = TempPath("text.gml");
  WriteCityGml(path, Model(), EnuFrame(kParis), Crs::Parse("enu"));
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<bldg:Building "), Model().buildings.size());
  EXPECT_EQ(count("<bldg:GroundSurface "), Model().buildings.size());
  EXPECT_GE(count("<bldg:RoofSurface "), Model().buildings.size());
  EXPECT_EQ(count("<bldg:WallSurface "), 4 * Model().buildings.size());
  EXPECT_EQ(count("srsName"), 0u);
}

TEST(CityGmlWriter, BadCrsAndPathAreInputErrors) {
  EXPECT_THROW(WriteCityGml(TempPath("w.gml"), Model(), EnuFrame(kParis), Crs::Parse("wgs84")), InputError);
  EXPECT_THROW(WriteCityGml("/nonexistent/dir/x.gml", Model(), EnuFrame(kParis), Crs::Parse("lambert93")), InputError);
}

}  // namespace
}  // namespace skydome
