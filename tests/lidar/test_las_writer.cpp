// LAS 1.4 format 6 writer: the bytes are checked against the ASPRS offsets read here by hand, then
// read back through the reader.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "las_test_bytes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/las_reader.hpp"
#include "skydome/lidar/las_writer.hpp"

namespace skydome {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <typename T>
T At(const std::string& b, std::size_t offset) {
  T v;
  std::memcpy(&v, b.data() + offset, sizeof v);
  return v;
}

PointCloud SampleCloud() {
  PointCloud c;
  c.xyz = {{652000.1234, 6862000.5678, 35.25}, {652010.0, 6862020.0, 40.0}, {651999.999, 6861999.001, -3.5}};
  c.las_class = {2, 6, 200};
  c.intensity = {10, 20, 65535};
  c.return_number = {1, 2, 15};
  c.number_of_returns = {1, 2, 15};
  c.gps_time_s = {1.5, 2.5, 1e9};
  c.scan_angle_deg = {0.0f, -30.0f, 12.0f};
  return c;
}

TEST(LasWriter, BytesFollowTheSpec) {
  const std::string path = las_test::TempPath("written_bytes.las");
  WriteLas(path, SampleCloud());
  const std::string b = Slurp(path);
  ASSERT_EQ(b.size(), 375u + 3 * 30u);
  EXPECT_EQ(b.substr(0, 4), "LASF");
  EXPECT_EQ(b[24], 1);
  EXPECT_EQ(b[25], 4);
  EXPECT_EQ(At<std::uint16_t>(b, 94), 375);
  EXPECT_EQ(At<std::uint32_t>(b, 96), 375u);
  EXPECT_EQ(b[104], 6);
  EXPECT_EQ(At<std::uint16_t>(b, 105), 30);
  EXPECT_EQ(At<std::uint32_t>(b, 107), 0u);  // legacy count is 0 for format 6
  EXPECT_EQ(At<std::uint64_t>(b, 247), 3u);
  EXPECT_EQ(At<std::uint64_t>(b, 255), 1u);       // one first return
  EXPECT_EQ(At<std::uint64_t>(b, 255 + 8), 1u);   // one second return
  EXPECT_DOUBLE_EQ(At<double>(b, 131), 0.001);
  EXPECT_DOUBLE_EQ(At<double>(b, 155), 651999.0);  // default offset: floor of the minimum
  EXPECT_DOUBLE_EQ(At<double>(b, 163), 6861999.0);
  EXPECT_DOUBLE_EQ(At<double>(b, 171), -4.0);
  // Point 0 record: X = (652000.1234 - 651999) / 0.001 rounded.
  EXPECT_EQ(At<std::int32_t>(b, 375 + 0), 1123);
  EXPECT_EQ(At<std::int32_t>(b, 375 + 4), 1568);
  EXPECT_EQ(At<std::int32_t>(b, 375 + 8), 39250);
  // Point 2: class byte 16, returns byte 14, scan angle int16 at 18 (0.006 deg), GPS time at 22.
  const std::size_t p2 = 375 + 60;
  EXPECT_EQ(static_cast<unsigned char>(b[p2 + 16]), 200);
  EXPECT_EQ(static_cast<unsigned char>(b[p2 + 14]), 0xFF);
  EXPECT_EQ(At<std::uint16_t>(b, p2 + 12), 65535);
  EXPECT_EQ(At<std::int16_t>(b, p2 + 18), 2000);
  EXPECT_DOUBLE_EQ(At<double>(b, p2 + 22), 1e9);
  // Header bounds (max x at 179, min x at 187).
  EXPECT_NEAR(At<double>(b, 179), 652010.0, 1e-9);
  EXPECT_NEAR(At<double>(b, 187), 651999.999, 1e-9);
}

TEST(LasWriter, RoundTripThroughReader) {
  const std::string path = las_test::TempPath("roundtrip.las");
  const PointCloud in = SampleCloud();
  WriteLas(path, in);
  LasHeader h;
  const PointCloud out = ReadLas(path, &h);
  EXPECT_EQ(h.version_minor, 4);
  EXPECT_EQ(h.point_format, 6);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_NEAR((out.xyz[i] - in.xyz[i]).cwiseAbs().maxCoeff(), 0.0, 0.0005 + 1e-9) << i;
  }
  EXPECT_EQ(out.las_class, in.las_class);
  EXPECT_EQ(out.intensity, in.intensity);
  EXPECT_EQ(out.return_number, in.return_number);
  EXPECT_EQ(out.gps_time_s, in.gps_time_s);
  EXPECT_NEAR(out.scan_angle_deg[1], -30.0, 0.006);
  EXPECT_EQ(out.crs_note, "");
}

TEST(LasWriter, WktVlrIsWrittenAndRead) {
  const std::string path = las_test::TempPath("with_wkt.las");
  LasWriteOptions o;
  o.wkt = R"(PROJCS["RGF93 v1 / Lambert-93",GEOGCS["RGF93 v1"],AUTHORITY["EPSG","2154"]])";
  WriteLas(path, SampleCloud(), o);
  const std::string b = Slurp(path);
  EXPECT_EQ(At<std::uint16_t>(b, 6) & 0x10, 0x10);  // WKT bit of the global encoding
  EXPECT_EQ(At<std::uint32_t>(b, 100), 1u);
  EXPECT_EQ(b.substr(375 + 2, 15), "LASF_Projection");
  EXPECT_EQ(At<std::uint16_t>(b, 375 + 18), 2112);
  const PointCloud c = ReadLas(path);
  EXPECT_EQ(c.crs_note, o.wkt);
  EXPECT_EQ(c.crs_epsg, 2154);
  EXPECT_EQ(c.size(), 3u);
}

TEST(LasWriter, EmptyCloud) {
  const std::string path = las_test::TempPath("empty.las");
  WriteLas(path, PointCloud{});
  EXPECT_EQ(ReadLas(path).size(), 0u);
}

TEST(LasWriter, BadInputs) {
  PointCloud c = SampleCloud();
  c.xyz[1].x() = std::nan("");
  EXPECT_THROW(WriteLas(las_test::TempPath("nan.las"), c), InputError);
  c = SampleCloud();
  LasWriteOptions o;
  o.scale = Eigen::Vector3d(1e-9, 0.001, 0.001);  // 652000 / 1e-9 does not fit 32 bits...
  o.offset = Eigen::Vector3d::Zero();
  EXPECT_THROW(WriteLas(las_test::TempPath("overflow.las"), c, o), InputError);
  o = {};
  o.scale.y() = 0.0;
  EXPECT_THROW(WriteLas(las_test::TempPath("zero.las"), c, o), InputError);
  c.las_class.pop_back();
  EXPECT_THROW(WriteLas(las_test::TempPath("sizes.las"), c), InputError);
  EXPECT_THROW(WriteLas("/nonexistent/dir/x.las", SampleCloud()), InputError);
}

}  // namespace
}  // namespace skydome
