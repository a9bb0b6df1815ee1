// ReadPointCloud dispatch: PLY and PCD files written here as ASCII (the text is the reference),
// LAS through the LAS reader, and the bad inputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "skydome/core/error.hpp"
#include "skydome/lidar/las_writer.hpp"
#include "skydome/lidar/point_cloud_reader.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

std::string WriteText(const std::string& name, const std::string& text) {
  return test::WriteScratch(name, text);
}

TEST(PointCloudReader, AsciiPlyDoublesWithNormals) {
  const std::string path = WriteText("cloud.ply",
                                     "ply\nformat ascii 1.0\ncomment georeferenced, needs double\n"
                                     "element vertex 3\n"
                                     "property double x\nproperty double y\nproperty double z\n"
                                     "property float nx\nproperty float ny\nproperty float nz\n"
                                     "end_header\n"
                                     "652000.125 6862000.375 35.5 0 0 1\n"
                                     "652001.001 6862002.002 36.25 0 0 2\n"
                                     "-1.5 2.5 -3.5 3 4 0\n");
  const PointCloud c = ReadPointCloud(path);
  ASSERT_EQ(c.size(), 3u);
  // A float would give 0.5 m steps at 6.8e6: these must come through in double.
  EXPECT_DOUBLE_EQ(c.xyz[0].x(), 652000.125);
  EXPECT_DOUBLE_EQ(c.xyz[0].y(), 6862000.375);
  EXPECT_DOUBLE_EQ(c.xyz[1].x(), 652001.001);
  EXPECT_DOUBLE_EQ(c.xyz[1].y(), 6862002.002);
  EXPECT_DOUBLE_EQ(c.xyz[2].z(), -3.5);
  EXPECT_FALSE(c.has_classes());
  // PCL maps PLY's nx/ny/nz to normal_x/y/z; they are normalised.
  ASSERT_EQ(c.normals.size(), 3u);
  EXPECT_FLOAT_EQ(c.normals[1].z(), 1.0f);
  EXPECT_FLOAT_EQ(c.normals[2].x(), 0.6f);
  EXPECT_FLOAT_EQ(c.normals[2].y(), 0.8f);
}

TEST(PointCloudReader, AsciiPlyFloatWithoutNormals) {
  const std::string path = WriteText("cloud_float.PLY",
                                     "ply\nformat ascii 1.0\nelement vertex 2\n"
                                     "property float x\nproperty float y\nproperty float z\nend_header\n"
                                     "1 2 3\n4.5 5.5 -6.5\n");
  const PointCloud c = ReadPointCloud(path);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c.xyz[1].y(), 5.5);
  EXPECT_TRUE(c.normals.empty());
}

TEST(PointCloudReader, AsciiPcdWithNormalsAndNaN) {
  const std::string path = WriteText("cloud.pcd",
                                     "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
                                     "FIELDS x y z normal_x normal_y normal_z\nSIZE 8 8 8 4 4 4\n"
                                     "TYPE F F F F F F\nCOUNT 1 1 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"
                                     "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
                                     "390500.123 5819300.456 40.5 1 0 0\n"
                                     "nan nan nan 0 0 1\n"
                                     "-2 -3 -4 0 -1 0\n");
  const PointCloud c = ReadPointCloud(path);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.dropped_non_finite, 1u);
  EXPECT_DOUBLE_EQ(c.xyz[0].x(), 390500.123);
  EXPECT_DOUBLE_EQ(c.xyz[0].y(), 5819300.456);
  EXPECT_DOUBLE_EQ(c.xyz[1].z(), -4.0);
  ASSERT_EQ(c.normals.size(), 2u);
  EXPECT_FLOAT_EQ(c.normals[0].x(), 1.0f);
  EXPECT_FLOAT_EQ(c.normals[1].y(), -1.0f);
}

TEST(PointCloudReader, AsciiPcdXyzOnly) {
  const std::string path = WriteText("xyz.pcd",
                                     "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                     "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                                     "0.25 0.5 0.75\n10 20 30\n");
  const PointCloud c = ReadPointCloud(path);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c.xyz[0].z(), 0.75);
  EXPECT_DOUBLE_EQ(c.xyz[1].x(), 10.0);
  EXPECT_TRUE(c.normals.empty());
}

TEST(PointCloudReader, PlyWithPdalClassification) {
  const std::string path = WriteText("classified.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 3\n"
                                     "property double x\nproperty double y\nproperty double z\n"
                                     "property uchar classification\nproperty ushort intensity\nend_header\n"
                                     "1 2 3 2 100\n4 5 6 6 65535\n7 8 9 5 0\n");
  const PointCloud c = ReadPointCloud(path);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.las_class, (std::vector<std::uint8_t>{2, 6, 5}));
  EXPECT_EQ(c.intensity, (std::vector<std::uint16_t>{100, 65535, 0}));
}

TEST(PointCloudReader, LasByExtension) {
  PointCloud in;
  in.xyz = {{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}};
  in.las_class = {2, 6};
  const std::string path = test::ScratchPath("dispatch.LAS");
  WriteLas(path, in);
  const PointCloud c = ReadPointCloud(path);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.las_class[1], 6);
  EXPECT_NEAR(c.xyz[1].z(), 6.0, 1e-9);
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadPointCloud(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PointCloudReader, BadInputs) {
  EXPECT_NE(ErrorOf("/nonexistent/none.pcd").find("none.pcd"), std::string::npos);
  EXPECT_NE(ErrorOf("/nonexistent/none.ply").find("none.ply"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("cloud.xyz", "1 2 3\n")).find("unknown extension"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("garbage.ply", "this is not a ply file\n")).find("garbage.ply"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("garbage.pcd", "VERSION 0.7\nFIELDS x y\n")).find("garbage.pcd"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("noxyz.pcd", "VERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                           "WIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n"))
                .find("no x, y, z"),
            std::string::npos);
  // Headers that promise far more points than the data holds.
  EXPECT_NE(ErrorOf(WriteText("short_binary.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                                 "WIDTH 100000000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                                                 "POINTS 100000000\nDATA binary\n0123456789ab"))
                .find("short_binary.pcd"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("short_ascii.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                                "WIDTH 5\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 5\nDATA ascii\n1 2 3\n"))
                .find("short_ascii.pcd"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("short_binary.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\n"
                                                 "property float x\nproperty float y\nproperty float z\n"
                                                 "end_header\n0123456789ab"))
                .find("short_binary.ply"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("compressed.laz", "LASF")).find("compressed LAS is not supported"), std::string::npos);
}

}  // namespace
}  // namespace skydome
