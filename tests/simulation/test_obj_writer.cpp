// OBJ output read back through the project's OBJ reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "skydome/core/error.hpp"
#include "support/scratch.hpp"
#include "skydome/lidar/mesh_reader.hpp"
#include "skydome/simulation/obj_writer.hpp"

namespace skydome {
namespace {

std::string TempPath(const std::string& name) { return test::ScratchPath(name); }

TEST(ObjWriter, CityModelReadsBackWithItsBuildings) {
  const GivenCityModel model = DeriveCityModel(BuildStreetScene({}));
  const std::string path = TempPath("lod2.obj");
  WriteCityModelObj(path, model);
  const TriangleMesh read = ReadMesh(path);
  const TriangleMesh truth = TriangulateCityModel(model);
  ASSERT_EQ(read.triangle_count(), truth.triangle_count());
  std::set<std::string> ids(read.object_ids.begin(), read.object_ids.end());
  for (const auto& b : model.buildings) EXPECT_EQ(ids.count(b.id), 1u) << b.id;
  double area_read = 0, area_truth = 0;
  auto area = [](const TriangleMesh& m, std::size_t t) {
    const auto& a = m.vertices[m.triangles[t][0]];
    return 0.5 * (m.vertices[m.triangles[t][1]] - a).cross(m.vertices[m.triangles[t][2]] - a).norm();
  };
  for (std::size_t t = 0; t < read.triangle_count(); ++t) area_read += area(read, t), area_truth += area(truth, t);
  EXPECT_NEAR(area_read, area_truth, 1e-4 * area_truth);
}

TEST(ObjWriter, MeshKeepsVerticesToTheMicrometre) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {10.1234567, 0, 0}, {0, -3.25, 40.000001}};
  m.triangles = {{0, 1, 2}};
  m.object_index = {0};
  m.object_ids = {"thing"};
  const std::string path = TempPath("tri.obj");
  WriteMeshObj(path, m);
  const TriangleMesh read = ReadMesh(path);
  ASSERT_EQ(read.triangle_count(), 1u);
  EXPECT_NEAR(read.vertices[read.triangles[0][1]].x(), 10.1234567, 1e-6);
  EXPECT_NEAR(read.vertices[read.triangles[0][2]].z(), 40.000001, 1e-6);
  EXPECT_EQ(read.object_ids.at(read.object_index[0]), "thing");
}

TEST(ObjWriter, UnwritablePathIsAnInputError) {
  EXPECT_THROW(WriteMeshObj("/nonexistent/dir/x.obj", TriangleMesh{}), InputError);
}

}  // namespace
}  // namespace skydome
