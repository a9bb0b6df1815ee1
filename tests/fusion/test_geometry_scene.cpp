// Loading a segment's geometry: good sources, and each bad one of issue 5 both as a required
// source (InputError naming the file: exit 2) and as an optional one (a warning, colour only).
#include <gtest/gtest.h>

#include <fstream>

#include "support/scratch.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_scene.hpp"

namespace skydome {
namespace {

class GeometryScene : public test::ScratchFolderTest {
 protected:
  std::string Write(const std::string& name, const std::string& text) {
    const auto path = folder_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  SegmentManifest With(const std::string& path, GeometrySource::Type type, const std::string& crs = "enu") {
    SegmentManifest m;
    m.origin = Geodetic{48.8443, 2.4237, 35.0};
    GeometrySource s;
    s.type = type;
    s.file = std::filesystem::path(path).filename().string();
    s.path = path;
    s.crs = Crs::Parse(crs);
    m.geometry.push_back(s);
    return m;
  }
  // Required: an InputError naming the file. Optional: a warning naming it, nothing loaded.
  void ExpectRefused(const SegmentManifest& m, const std::string& file, const std::string& what = "") {
    SegmentGeometryOptions o;
    o.required = true;
    try {
      LoadSegmentGeometry(m, o);
      ADD_FAILURE() << "no throw for " << file;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(file), std::string::npos) << msg;
      if (!what.empty()) EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
    o.required = false;
    const SegmentGeometry g = LoadSegmentGeometry(m, o);
    EXPECT_TRUE(g.empty());
    ASSERT_EQ(g.warnings.size(), 1u);
    EXPECT_NE(g.warnings[0].find(file), std::string::npos) << g.warnings[0];
  }
};

const char* kBoxObj =
    "v 0 10 0\nv 4 10 0\nv 4 14 0\nv 0 14 0\nv 0 10 6\nv 4 10 6\nv 4 14 6\nv 0 14 6\n"
    "o b1\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\nf 5 6 7 8\n";

TEST_F(GeometryScene, GoodMeshAndCloudLoad) {
  SegmentManifest m = With(Write("box.obj", kBoxObj), GeometrySource::Type::kMesh);
  const std::string ply = Write("pts.ply",
                                "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                "property float z\nend_header\n0 5 0\n0.2 5 0\n0 5 0.2\n0.2 5 0.2\n");
  GeometrySource cloud;
  cloud.type = GeometrySource::Type::kPointCloud;
  cloud.file = "pts.ply";
  cloud.path = ply;
  cloud.crs = Crs::Parse("enu");
  m.geometry.push_back(cloud);
  const SegmentGeometry both = LoadSegmentGeometry(m);
  EXPECT_TRUE(both.has_city);
  EXPECT_TRUE(both.has_lidar);
  EXPECT_EQ(both.triangles, 10u);
  EXPECT_EQ(both.points, 4u);
  EXPECT_TRUE(both.scene.committed());
  EXPECT_NEAR(both.city_bounds_enu.max().z(), 6.0, 1e-6);
  SegmentGeometryOptions o;
  o.sources = GeometrySources::kCity;
  const SegmentGeometry city = LoadSegmentGeometry(m, o);
  EXPECT_TRUE(city.has_city);
  EXPECT_FALSE(city.has_lidar);
  o.sources = GeometrySources::kLidar;
  const SegmentGeometry lidar = LoadSegmentGeometry(m, o);
  EXPECT_FALSE(lidar.has_city);
  EXPECT_TRUE(lidar.has_lidar);
}

TEST_F(GeometryScene, NonFiniteCoordinatesAreRefused) {
  const std::string obj = Write("nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n");
  ExpectRefused(With(obj, GeometrySource::Type::kMesh), "nan.obj");
  const std::string inf = Write("inf.obj", "v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n");
  ExpectRefused(With(inf, GeometrySource::Type::kMesh), "inf.obj");
}

TEST_F(GeometryScene, AnEmptyCloudIsRefused) {
  const std::string ply = Write("empty.ply",
                                "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                                "property float z\nend_header\n");
  ExpectRefused(With(ply, GeometrySource::Type::kPointCloud), "empty.ply");
}

TEST_F(GeometryScene, OnlyDegenerateTrianglesAreRefused) {
  // Three collinear vertices and a repeated index: nothing a ray could hit.
  const std::string obj = Write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n");
  ExpectRefused(With(obj, GeometrySource::Type::kMesh), "flat.obj", "no usable triangles");
}

TEST_F(GeometryScene, SomeDegenerateTrianglesAreAWarning) {
  const std::string obj = Write("some.obj", std::string(kBoxObj) + "v 9 9 9\nf 1 1 9\n");
  const SegmentGeometry g = LoadSegmentGeometry(With(obj, GeometrySource::Type::kMesh));
  EXPECT_TRUE(g.has_city);
  bool warned = false;
  for (const auto& w : g.warnings) warned = warned || w.find("degenerate") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST_F(GeometryScene, CityGmlWithoutGeometryIsRefused) {
  const std::string gml = Write(
      "nogeom.gml",
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<core:CityModel xmlns:core=\"http://www.opengis.net/citygml/2.0\" "
      "xmlns:bldg=\"http://www.opengis.net/citygml/building/2.0\" xmlns:gml=\"http://www.opengis.net/gml\">\n"
      "<core:cityObjectMember><bldg:Building gml:id=\"b1\"><bldg:measuredHeight uom=\"m\">10</bldg:measuredHeight>"
      "</bldg:Building></core:cityObjectMember>\n</core:CityModel>\n");
  ExpectRefused(With(gml, GeometrySource::Type::kMesh), "nogeom.gml");
}

TEST_F(GeometryScene, WrongCrsIsRefused) {
  // Lambert-93 numbers declared as ENU: the data lands thousands of km from the origin.
  const std::string obj = Write("l93.obj",
                                "v 657000 6860000 40\nv 657010 6860000 40\nv 657000 6860010 40\nf 1 2 3\n");
  ExpectRefused(With(obj, GeometrySource::Type::kMesh), "l93.obj", "lambert93");
}

TEST_F(GeometryScene, AMissingFileIsRefused) {
  ExpectRefused(With((folder_ / "gone.las").string(), GeometrySource::Type::kPointCloud), "gone.las");
}

TEST_F(GeometryScene, AnOptionalFailureKeepsTheGoodSources) {
  SegmentManifest m = With(Write("box.obj", kBoxObj), GeometrySource::Type::kMesh);
  GeometrySource bad;
  bad.type = GeometrySource::Type::kPointCloud;
  bad.file = "gone.ply";
  bad.path = folder_ / "gone.ply";
  bad.crs = Crs::Parse("enu");
  m.geometry.push_back(bad);
  const SegmentGeometry g = LoadSegmentGeometry(m);
  EXPECT_TRUE(g.has_city);
  EXPECT_FALSE(g.has_lidar);
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_NE(g.warnings[0].find("gone.ply"), std::string::npos);
  EXPECT_EQ(ParseGeometrySources("city", "x"), GeometrySources::kCity);
  EXPECT_THROW(ParseGeometrySources("mesh", "--geometry"), InputError);
}

}  // namespace
}  // namespace skydome
