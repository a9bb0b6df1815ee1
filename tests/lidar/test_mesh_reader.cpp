// ReadMesh on OBJ and PLY meshes written here (the text is the reference), and the bad inputs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "skydome/core/error.hpp"
#include "skydome/lidar/mesh_reader.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

std::string WriteText(const std::string& name, const std::string& text) {
  return test::WriteScratch(name, text);
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadMesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

double Area(const TriangleMesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  return 0.5 * (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]).norm();
}

TEST(ObjReader, FacesObjectsAndIndexForms) {
  const std::string path = WriteText("scene.obj",
                                     "# a unit square, a pentagon and a degenerate face\n"
                                     "mtllib none.mtl\n"
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                     "vt 0 0\nvn 0 0 1\n"
                                     "f 1/1/1 2/1/1 3/1/1 4/1/1\n"           // before any o/g: object = file stem
                                     "o house_7\n"
                                     "v 0 0 5\nv 2 0 5\nv 3 1 5\nv 1 3 5\nv -1 1 5\n"
                                     "usemtl red\ns off\n"
                                     "f -5//1 -4//1 -3//1 -2//1 -1//1\n"     // negative indices, v//vn
                                     "g tree 1\n"
                                     "f 1/1 2/1 2/1\n"                       // repeated index: dropped
                                     "f 1 2 +3\n"
                                     "v 5 0 0\n"
                                     "f 1 2 10\n");                          // collinear: dropped
  const TriangleMesh m = ReadMesh(path);
  ASSERT_EQ(m.vertices.size(), 10u);
  EXPECT_DOUBLE_EQ(m.vertices[8].x(), -1.0);
  // Square: 2 triangles, pentagon: 3, then one good triangle; 2 degenerates dropped.
  ASSERT_EQ(m.triangle_count(), 6u);
  EXPECT_EQ(m.dropped_degenerate, 2u);
  EXPECT_EQ(m.object_ids.at(m.object_index[0]), "scene");
  EXPECT_EQ(m.object_ids.at(m.object_index[2]), "house_7");
  EXPECT_EQ(m.object_ids.at(m.object_index[5]), "tree 1");
  EXPECT_EQ(m.triangles[2], (std::array<std::uint32_t, 3>{4, 5, 6}));  // fan from the first vertex
  EXPECT_EQ(m.triangles[4], (std::array<std::uint32_t, 3>{4, 7, 8}));
  // Square area 1; pentagon (shoelace of its vertices) 7.
  EXPECT_NEAR(Area(m, 0) + Area(m, 1), 1.0, 1e-12);
  EXPECT_NEAR(Area(m, 2) + Area(m, 3) + Area(m, 4), 7.0, 1e-12);
  for (auto s : m.surface) EXPECT_EQ(s, SurfaceKind::kUnknown);
  EXPECT_EQ(m.surface.size(), m.triangle_count());
  EXPECT_EQ(m.geometry_class.size(), m.triangle_count());
}

TEST(ObjReader, LargeCoordinatesStayDouble) {
  const TriangleMesh m = ReadMesh(WriteText("utm.obj", "v 390500.001 5819300.002 40\nv 390501.001 5819300.002 40\n"
                                                       "v 390500.001 5819301.002 40.5\nf 1 2 3\n"));
  ASSERT_EQ(m.triangle_count(), 1u);
  EXPECT_DOUBLE_EQ(m.vertices[0].y(), 5819300.002);
}

TEST(ObjReader, BadInputsNameTheLine) {
  std::string msg = ErrorOf(WriteText("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"));
  EXPECT_NE(msg.find("bad_index.obj' line 4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
  msg = ErrorOf(WriteText("zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"));
  EXPECT_NE(msg.find("line 4"), std::string::npos) << msg;
  msg = ErrorOf(WriteText("bad_number.obj", "v 0 0 0\nv 1 x 0\n"));
  EXPECT_NE(msg.find("line 2"), std::string::npos) << msg;
  msg = ErrorOf(WriteText("nan.obj", "v 0 nan 0\n"));
  EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
  msg = ErrorOf(WriteText("short.obj", "v 0 0\n"));
  EXPECT_NE(msg.find("3 coordinates"), std::string::npos) << msg;
  msg = ErrorOf(WriteText("neg.obj", "v 0 0 0\nf -2 -1 -1\n"));
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
  EXPECT_NE(ErrorOf("/nonexistent/a.obj").find("a.obj"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("mesh.stl", "solid\n")).find("unknown extension"), std::string::npos);
}

TEST(PlyMesh, AsciiQuadTriangleAndDegenerate) {
  const std::string path = WriteText("mesh.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 5\n"
                                     "property double x\nproperty double y\nproperty double z\n"
                                     "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
                                     "652000.5 6862000.25 10\n652002.5 6862000.25 10\n652002.5 6862003.25 10\n"
                                     "652000.5 6862003.25 10\n652001.5 6862000.25 10\n"
                                     "4 0 1 2 3\n3 0 1 4\n3 1 2 3\n");
  const TriangleMesh m = ReadMesh(path);
  ASSERT_EQ(m.vertices.size(), 5u);
  EXPECT_DOUBLE_EQ(m.vertices[0].x(), 652000.5);
  EXPECT_DOUBLE_EQ(m.vertices[2].y(), 6862003.25);
  ASSERT_EQ(m.triangle_count(), 3u);  // quad -> 2, collinear (0, 1, 4) dropped, then 1
  EXPECT_EQ(m.dropped_degenerate, 1u);
  EXPECT_NEAR(Area(m, 0) + Area(m, 1), 6.0, 1e-9);
  EXPECT_EQ(m.object_ids, std::vector<std::string>{"mesh"});
}

TEST(PlyMesh, BadInputs) {
  EXPECT_NE(ErrorOf(WriteText("bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                         "property float y\nproperty float z\nelement face 1\n"
                                         "property list uchar int vertex_indices\nend_header\n"
                                         "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"))
                .find("bad.ply"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("points_only.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                                 "property float y\nproperty float z\nend_header\n0 0 0\n"))
                .find("no faces"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("junk.ply", "junk\n")).find("junk.ply"), std::string::npos);
}

}  // namespace
}  // namespace skydome
