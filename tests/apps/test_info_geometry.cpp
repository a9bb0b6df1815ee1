// `skydome info` reads every geometry source into ENU: a good LAS is summarised, and a truncated
// one, a zero scale or a wrong crs exit with 2 and a message naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/cli_run.hpp"
#include "skydome/lidar/las_writer.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::Has;
using test::RunCli;

const fs::path kSample = fs::path(SKYDOME_SOURCE_DIR) / "samples" / "segment" / "segment.json";

// Lambert-93 of the sample's origin (48.8443 N, 2.4237 E), from IGN's published constants
// (see tests/core/test_geodesy.cpp): the points below are written in that CRS.
constexpr double kOriginEastingL93 = 657705.106;
constexpr double kOriginNorthingL93 = 6860626.941;

class InfoGeometry : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("skydome_info_geometry_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::copy(kSample.parent_path(), folder_, fs::copy_options::recursive);
    fs::create_directories(folder_ / "lidar");
    PointCloud cloud;
    for (int i = 0; i < 100; ++i) {
      // A wall 10 m north of the origin (class 6) and the street below it (class 2).
      const bool wall = i % 2 == 0;
      cloud.xyz.emplace_back(kOriginEastingL93 + 0.1 * i, kOriginNorthingL93 + (wall ? 10.0 : 2.0),
                             35.0 + (wall ? 5.0 : 0.0));
      cloud.las_class.push_back(wall ? 6 : 2);
    }
    WriteLas((folder_ / "lidar" / "street.las").string(), cloud);
  }
  void TearDown() override { fs::remove_all(folder_); }

  void UseGeometry(const std::string& crs) {
    std::ifstream in(folder_ / "segment.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    const std::string entry = R"([{"type": "point_cloud", "file": "lidar/street.las", "crs": ")" +
                              crs + R"("}])";
    text.replace(text.find("\"geometry\": []"), 14, "\"geometry\": " + entry);
    std::ofstream(folder_ / "segment.json") << text;
  }

  CliRun Info(const std::string& flags = "") {
    return RunCli("info " + flags + " " + (folder_ / "segment.json").string());
  }

  fs::path folder_;
};

TEST_F(InfoGeometry, SummarisesALasSourceInEnu) {
  UseGeometry("lambert93");
  const CliRun run = Info();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Has(run.output, "lidar/street.las (point_cloud, crs lambert93)")) << run.output;
  EXPECT_TRUE(Has(run.output, "100 points")) << run.output;
  EXPECT_TRUE(Has(run.output, "building 50")) << run.output;
  EXPECT_TRUE(Has(run.output, "ground 50")) << run.output;
  // The street lies 2 m north of the origin and the wall 10 m: Lambert-93's grid north differs
  // from true north by the meridian convergence, sin(48.84 deg) * (2.4237 - 3) deg = -0.43 deg,
  // which moves the points by a few centimetres at most.
  EXPECT_TRUE(Has(run.output, "north 2.0")) << run.output;
  EXPECT_TRUE(Has(run.output, ".. 10.0")) << run.output;
}

TEST_F(InfoGeometry, TruncatedLasExitsTwoNamingTheFile) {
  UseGeometry("lambert93");
  const fs::path las = folder_ / "lidar" / "street.las";
  fs::resize_file(las, fs::file_size(las) - 10);
  const CliRun run = Info();
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Has(run.output, "street.las")) << run.output;
  EXPECT_FALSE(Has(run.output, "segment: ")) << "nothing but the error is printed\n" << run.output;
  EXPECT_EQ(Info("--no-geometry").exit_code, 0);
}

TEST_F(InfoGeometry, ZeroScaleExitsTwoNamingTheScale) {
  UseGeometry("lambert93");
  // LAS 1.4 header: the X scale factor is a double at byte offset 131 (ASPRS LAS 1.4 R15, table 3).
  std::fstream las(folder_ / "lidar" / "street.las", std::ios::in | std::ios::out | std::ios::binary);
  const double zero = 0.0;
  las.seekp(131);
  las.write(reinterpret_cast<const char*>(&zero), sizeof zero);
  las.close();
  const CliRun run = Info();
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Has(run.output, "street.las")) << run.output;
  EXPECT_TRUE(Has(run.output, "scale")) << run.output;
}

TEST_F(InfoGeometry, WrongCrsExitsTwoSuggestingTheRightOne) {
  UseGeometry("utm:31N");
  const CliRun run = Info();
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Has(run.output, "street.las")) << run.output;
  EXPECT_TRUE(Has(run.output, "lambert93")) << run.output;
}

}  // namespace
}  // namespace skydome
