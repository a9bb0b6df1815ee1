// LAS reader against the reference table of ../shared/data/las/README (counted by a separate
// reader) and against files crafted here from the ASPRS byte tables (las_test_bytes.hpp).
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "las_test_bytes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/las_reader.hpp"

namespace skydome {
namespace {

using las_test::Build;
using las_test::LasSpec;
using las_test::TestPoint;
using las_test::WriteFile;

std::string SharedLas(const std::string& name) { return std::string(SKYDOME_SHARED_DATA_DIR) + "/las/" + name; }

std::map<int, std::size_t> Histogram(const PointCloud& cloud) {
  std::map<int, std::size_t> h;
  for (auto c : cloud.las_class) ++h[c];
  return h;
}

void ExpectRange(const PointCloud& cloud, int axis, double lo, double hi) {
  double mn = 1e300, mx = -1e300;
  for (const auto& p : cloud.xyz) {
    mn = std::min(mn, p[axis]);
    mx = std::max(mx, p[axis]);
  }
  EXPECT_NEAR(mn, lo, 1e-3) << "axis " << axis;
  EXPECT_NEAR(mx, hi, 1e-3) << "axis " << axis;
}

// The message of the InputError `f` throws, or "" if it throws none.
template <typename F>
std::string InputErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LasShared, SampleCMatchesReferenceTable) {
  LasHeader h;
  const PointCloud cloud = ReadLas(SharedLas("sample_c.las"), &h);
  EXPECT_EQ(h.version_major, 1);
  EXPECT_EQ(h.version_minor, 2);
  EXPECT_EQ(h.point_format, 3);
  ASSERT_EQ(cloud.size(), 14408u);
  ExpectRange(cloud, 0, 674521.920, 674605.320);
  ExpectRange(cloud, 1, 1206740.080, 1206814.960);
  ExpectRange(cloud, 2, 627.530, 656.230);
  const std::map<int, std::size_t> expected = {{2, 1368}, {3, 93}, {4, 29}, {5, 7}, {6, 12525}, {11, 2}, {14, 45}, {31, 339}};
  EXPECT_EQ(Histogram(cloud), expected);
  EXPECT_EQ(cloud.crs_note, "");
  EXPECT_EQ(cloud.crs_epsg, 0);
  EXPECT_EQ(cloud.gps_time_s.size(), cloud.size());
  // Header bounds agree with the points.
  EXPECT_NEAR(h.min.x(), 674521.920, 1e-3);
  EXPECT_NEAR(h.max.z(), 656.230, 1e-3);
}

TEST(LasShared, WarsawMatchesReferenceTable) {
  LasHeader h;
  const PointCloud cloud = ReadLas(SharedLas("warsaw_small.las"), &h);
  ASSERT_EQ(cloud.size(), 3000u);
  ExpectRange(cloud, 0, 639913.260, 639946.750);
  ExpectRange(cloud, 1, 485143.140, 485175.910);
  ExpectRange(cloud, 2, 84.700, 104.550);
  const std::map<int, std::size_t> expected = {{0, 433}, {2, 1381}, {3, 257}, {4, 27}, {5, 902}};
  EXPECT_EQ(Histogram(cloud), expected);
  EXPECT_EQ(h.vlr_count, 1u);
  // Its WKT record is a placeholder: no usable CRS.
  EXPECT_EQ(cloud.crs_note, "");
  EXPECT_EQ(cloud.crs_epsg, 0);
}

std::vector<TestPoint> ThreePoints() {
  std::vector<TestPoint> pts(3);
  pts[0] = {100, -200, 300, 7, 1, 2, 2, 1000.5, -12};
  pts[1] = {-2147483647, 2147483647, 0, 65535, 2, 2, 5, 2000.25, 30};
  pts[2] = {0, 1, -1, 0, 1, 1, 6, 0.0, 0};
  return pts;
}

struct FormatCase {
  int minor;
  int format;
};

class LasFormats : public ::testing::TestWithParam<FormatCase> {};

TEST_P(LasFormats, CraftedFileReadsBack) {
  const auto [minor, format] = GetParam();
  LasSpec s;
  s.minor = minor;
  s.format = format;
  s.scale[0] = 0.001;
  s.scale[1] = 0.01;
  s.scale[2] = 0.25;
  s.offset[0] = 500000;
  s.offset[1] = 5800000;
  s.offset[2] = -10;
  s.points = ThreePoints();
  if (format >= 6) {
    s.points[0].class_byte = 200;  // extended classes use the full byte
    s.points[0].return_number = 9;
    s.points[0].number_of_returns = 15;
    s.points[1].scan_angle_raw = -15000;  // -90 degrees
  } else {
    s.points[0].class_byte = 2 | 0xE0;  // synthetic, key-point and withheld flags set: class stays 2
  }
  const std::string name = "fmt" + std::to_string(format) + "_v1" + std::to_string(minor) + ".las";
  LasHeader h;
  const PointCloud c = ReadLas(WriteFile(name, Build(s)), &h);
  EXPECT_EQ(h.point_format, format);
  EXPECT_EQ(h.version_minor, minor);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c.xyz[0].x(), 500000.1);
  EXPECT_DOUBLE_EQ(c.xyz[0].y(), 5800000 - 2.0);
  EXPECT_DOUBLE_EQ(c.xyz[0].z(), 300 * 0.25 - 10);
  EXPECT_DOUBLE_EQ(c.xyz[1].x(), -2147483647 * 0.001 + 500000);
  EXPECT_DOUBLE_EQ(c.xyz[1].y(), 2147483647 * 0.01 + 5800000);
  EXPECT_EQ(c.las_class[0], format >= 6 ? 200 : 2);
  EXPECT_EQ(c.las_class[1], 5);
  EXPECT_EQ(c.las_class[2], 6);
  EXPECT_EQ(c.intensity[1], 65535);
  EXPECT_EQ(c.return_number[0], format >= 6 ? 9 : 1);
  EXPECT_EQ(c.number_of_returns[0], format >= 6 ? 15 : 2);
  EXPECT_EQ(c.return_number[1], 2);
  const bool has_gps = format == 1 || format >= 3;
  ASSERT_EQ(c.gps_time_s.size(), has_gps ? 3u : 0u);
  if (has_gps) EXPECT_DOUBLE_EQ(c.gps_time_s[1], 2000.25);
  if (format >= 6) {
    EXPECT_NEAR(c.scan_angle_deg[1], -90.0, 1e-4);
  } else {
    EXPECT_FLOAT_EQ(c.scan_angle_deg[0], -12.0f);
    EXPECT_FLOAT_EQ(c.scan_angle_deg[1], 30.0f);
  }
}

INSTANTIATE_TEST_SUITE_P(AllFormats, LasFormats,
                         ::testing::Values(FormatCase{2, 0}, FormatCase{2, 1}, FormatCase{2, 2}, FormatCase{2, 3},
                                           FormatCase{3, 4}, FormatCase{3, 5}, FormatCase{3, 0}, FormatCase{4, 0},
                                           FormatCase{4, 3}, FormatCase{4, 6}, FormatCase{4, 7}, FormatCase{4, 8},
                                           FormatCase{4, 9}, FormatCase{4, 10}));

TEST(LasHeader, LongerRecordsWithExtraBytesAreSkipped) {
  LasSpec s;
  s.format = 1;
  s.points = ThreePoints();
  std::string bytes = Build(s);
  // Rebuild the point block with 4 extra bytes per record and patch the record length (offset 105).
  const std::size_t start = 227;
  std::string points;
  for (int i = 0; i < 3; ++i) points += bytes.substr(start + 28 * i, 28) + std::string(4, '\x7f');
  bytes = bytes.substr(0, start) + points;
  las_test::Put<std::uint16_t>(bytes, 105, 32);
  const PointCloud c = ReadLas(WriteFile("extra_bytes.las", bytes));
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c.xyz[2].z(), -0.01);
  EXPECT_EQ(c.las_class[2], 6);
}

std::string GeoKeys(std::uint16_t key, std::uint16_t value) {
  std::string b;
  const std::uint16_t shorts[] = {1, 1, 0, 2, 1024, 0, 1, 1, key, 0, 1, value};
  las_test::PutBytes(b, 0, shorts, sizeof shorts);
  return b;
}

TEST(LasCrs, GeoKeyProjectedCode) {
  LasSpec s;
  s.points = ThreePoints();
  s.vlrs.push_back({"LASF_Projection", 34735, GeoKeys(3072, 25833)});
  LasHeader h;
  const PointCloud c = ReadLas(WriteFile("geokey_proj.las", Build(s)), &h);
  EXPECT_EQ(h.epsg, 25833);
  EXPECT_EQ(c.crs_epsg, 25833);
  EXPECT_EQ(c.crs_note, "EPSG:25833");
  EXPECT_EQ(c.size(), 3u);
}

TEST(LasCrs, GeoKeyGeographicCode) {
  LasSpec s;
  s.points = ThreePoints();
  s.vlrs.push_back({"LASF_Projection", 34735, GeoKeys(2048, 4326)});
  EXPECT_EQ(ReadLas(WriteFile("geokey_geo.las", Build(s))).crs_epsg, 4326);
}

TEST(LasCrs, WktRecordText) {
  LasSpec s;
  s.minor = 4;
  s.format = 6;
  s.points = ThreePoints();
  const std::string wkt =
      R"(PROJCS["RGF93 / Lambert-93",GEOGCS["RGF93",AUTHORITY["EPSG","4171"]],AUTHORITY["EPSG","2154"]])";
  s.vlrs.push_back({"LASF_Projection", 2112, wkt + std::string(3, '\0')});
  const PointCloud c = ReadLas(WriteFile("wkt.las", Build(s)));
  EXPECT_EQ(c.crs_note, wkt);
  EXPECT_EQ(c.crs_epsg, 2154);
}

TEST(LasCrs, WktInAnEvlr) {
  // LAS 1.4 allows the WKT record after the points, as an EVLR (60-byte header, 64-bit length).
  LasSpec s;
  s.minor = 4;
  s.format = 6;
  s.points = ThreePoints();
  std::string bytes = Build(s);
  const std::string wkt = R"(PROJCS["ETRS89 / UTM zone 33N",AUTHORITY["EPSG","25833"]])";
  const std::uint64_t evlr_at = bytes.size();
  std::string evlr(60, '\0');
  std::memcpy(evlr.data() + 2, "LASF_Projection", 15);
  las_test::Put<std::uint16_t>(evlr, 18, 2112);
  las_test::Put<std::uint64_t>(evlr, 20, wkt.size() + 1);
  bytes += evlr + wkt + std::string(1, '\0');
  las_test::Put<std::uint64_t>(bytes, 235, evlr_at);
  las_test::Put<std::uint32_t>(bytes, 243, 1);
  LasHeader h;
  const PointCloud c = ReadLas(WriteFile("evlr.las", bytes), &h);
  EXPECT_EQ(h.evlr_count, 1u);
  EXPECT_EQ(c.crs_note, wkt);
  EXPECT_EQ(c.crs_epsg, 25833);
  EXPECT_EQ(c.size(), 3u);
  // An EVLR that claims more bytes than the file holds.
  las_test::Put<std::uint64_t>(bytes, evlr_at + 20, 1u << 30);
  const std::string msg = InputErrorOf([&] { ReadLas(WriteFile("evlr_bad.las", bytes)); });
  EXPECT_NE(msg.find("EVLR 0"), std::string::npos) << msg;
}

TEST(LasBad, EveryTruncationAndRandomCorruptionIsAnInputErrorOrReads) {
  // No crash, no other exception type: every prefix of a valid file, and files with random bytes
  // overwritten (fixed seed), either read or throw InputError.
  LasSpec s;
  s.minor = 4;
  s.format = 7;
  s.points = ThreePoints();
  s.vlrs.push_back({"LASF_Projection", 34735, GeoKeys(3072, 25833)});
  const std::string bytes = Build(s);
  std::size_t errors = 0;
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    try {
      const PointCloud c = ReadLas(WriteFile("prefix.las", bytes.substr(0, n)));
      ADD_FAILURE() << "a " << n << "-byte prefix read as " << c.size() << " points";
    } catch (const InputError&) {
      ++errors;
    }
  }
  EXPECT_EQ(errors, bytes.size());
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 300; ++trial) {
    std::string corrupt = bytes;
    for (int k = 0; k < 4; ++k) corrupt[rng() % corrupt.size()] = static_cast<char>(rng() & 0xFF);
    try {
      const PointCloud c = ReadLas(WriteFile("corrupt.las", corrupt));
      for (const auto& p : c.xyz) ASSERT_TRUE(p.allFinite());
    } catch (const InputError&) {
    }
  }
}

TEST(LasBad, MissingFile) {
  const std::string msg = InputErrorOf([] { ReadLas("/nonexistent/none.las"); });
  EXPECT_NE(msg.find("none.las"), std::string::npos) << msg;
}

TEST(LasBad, NotLasSignature) {
  const std::string path = WriteFile("not_las.las", std::string(400, 'x'));
  const std::string msg = InputErrorOf([&] { ReadLas(path); });
  EXPECT_NE(msg.find("LASF"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not_las.las"), std::string::npos) << msg;
}

TEST(LasBad, TruncatedHeader) {
  LasSpec s;
  s.points = ThreePoints();
  const std::string path = WriteFile("trunc_header.las", Build(s).substr(0, 100));
  const std::string msg = InputErrorOf([&] { ReadLas(path); });
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("trunc_header.las"), std::string::npos) << msg;
}

TEST(LasBad, Truncated14Header) {
  LasSpec s;
  s.minor = 4;
  s.format = 6;
  const std::string path = WriteFile("trunc_header14.las", Build(s).substr(0, 300));
  EXPECT_NE(InputErrorOf([&] { ReadLas(path); }).find("375"), std::string::npos);
}

TEST(LasBad, HeaderSizeTooSmallForVersion) {
  LasSpec s;
  s.minor = 4;
  s.format = 6;
  s.points = ThreePoints();
  std::string bytes = Build(s);
  las_test::Put<std::uint16_t>(bytes, 94, 235);  // a 1.3-sized header in a 1.4 file
  const std::string msg = InputErrorOf([&] { ReadLas(WriteFile("small_header.las", bytes)); });
  EXPECT_NE(msg.find("header size 235 is below the 375 bytes of LAS 1.4"), std::string::npos) << msg;
}

TEST(LasBad, TruncatedPointBlock) {
  LasSpec s;
  s.format = 3;
  s.points = ThreePoints();
  const std::string bytes = Build(s);
  const std::string path = WriteFile("trunc_points.las", bytes.substr(0, bytes.size() - 10));
  const std::string msg = InputErrorOf([&] { ReadLas(path); });
  EXPECT_NE(msg.find("trunc_points.las"), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
}

TEST(LasBad, CountBeyondFileNamesBothNumbers) {
  LasSpec s;
  s.format = 0;
  s.points = ThreePoints();
  s.claimed_count = 1000;
  const std::string path = WriteFile("count_beyond.las", Build(s));
  const std::string msg = InputErrorOf([&] { ReadLas(path); });
  EXPECT_NE(msg.find("count_beyond.las"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1000 points"), std::string::npos) << msg;
  EXPECT_NE(msg.find("20000"), std::string::npos) << msg;     // bytes needed: 1000 * 20
  EXPECT_NE(msg.find("has 60 "), std::string::npos) << msg;   // bytes present: 3 * 20
}

TEST(LasBad, Count64BeyondFileDoesNotOverflow) {
  LasSpec s;
  s.minor = 4;
  s.format = 6;
  s.points = ThreePoints();
  s.claimed_count = UINT64_MAX - 1;
  const std::string path = WriteFile("count_huge.las", Build(s));
  EXPECT_NE(InputErrorOf([&] { ReadLas(path); }).find("beyond the file"), std::string::npos);
}

TEST(LasBad, ZeroScaleNamesAxis) {
  LasSpec s;
  s.points = ThreePoints();
  s.scale[1] = 0.0;
  const std::string path = WriteFile("zero_scale.las", Build(s));
  const std::string msg = InputErrorOf([&] { ReadLas(path); });
  EXPECT_NE(msg.find("y scale"), std::string::npos) << msg;
  EXPECT_NE(msg.find("zero_scale.las"), std::string::npos) << msg;
}

TEST(LasBad, NonFiniteOffset) {
  LasSpec s;
  s.points = ThreePoints();
  s.offset[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(InputErrorOf([&] { ReadLas(WriteFile("nan_offset.las", Build(s))); }).find("z offset"), std::string::npos);
}

TEST(LasBad, NonFiniteCoordinate) {
  LasSpec s;
  s.points = ThreePoints();
  s.scale[0] = 1e308;  // finite, but X * scale overflows to infinity
  const std::string msg = InputErrorOf([&] { ReadLas(WriteFile("inf_coord.las", Build(s))); });
  EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
}

TEST(LasBad, UnknownFormatAndShortRecord) {
  LasSpec s;
  s.points = ThreePoints();
  std::string bytes = Build(s);
  bytes[104] = 11;
  EXPECT_NE(InputErrorOf([&] { ReadLas(WriteFile("fmt11.las", bytes)); }).find("format 11"), std::string::npos);
  bytes = Build(s);
  las_test::Put<std::uint16_t>(bytes, 105, 19);
  EXPECT_NE(InputErrorOf([&] { ReadLas(WriteFile("short_rec.las", bytes)); }).find("record length 19"), std::string::npos);
}

void ExpectLazMessage(const std::string& msg) {
  EXPECT_NE(msg.find("compressed LAS is not supported"), std::string::npos) << msg;
  EXPECT_NE(msg.find("laszip"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pdal translate"), std::string::npos) << msg;
}

TEST(LasBad, LazByCompressionBit) {
  LasSpec s;
  s.format = 3;
  s.format_byte_extra = 0x80;
  s.points = ThreePoints();
  ExpectLazMessage(InputErrorOf([&] { ReadLas(WriteFile("bit7.las", Build(s))); }));
}

TEST(LasBad, LazByLaszipVlr) {
  LasSpec s;
  s.format = 3;
  s.points = ThreePoints();
  s.vlrs.push_back({"laszip encoded", 22204, std::string(34, '\0')});
  ExpectLazMessage(InputErrorOf([&] { ReadLas(WriteFile("vlr.las", Build(s))); }));
}

TEST(LasBad, LazByExtension) {
  LasSpec s;
  s.points = ThreePoints();
  ExpectLazMessage(InputErrorOf([&] { ReadLas(WriteFile("plain.laz", Build(s))); }));
}

}  // namespace
}  // namespace skydome
