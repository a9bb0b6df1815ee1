// `skydome sky` run as a user runs it: a cie:1 sky checked pixel by pixel against the ISO
// formula written here, the sun's side, the header, and exit code 2 with no file for bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "apps/cli_run.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/dome_io.hpp"

namespace {

namespace fs = std::filesystem;
using skydome::test::CliRun;
using skydome::test::Has;
using skydome::test::RunCli;
constexpr double kPi = std::numbers::pi;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("skydome_test_sky_command_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(SkyCommand, Cie1SkyMatchesTheFormulaAndIsOneAtTheZenith) {
  const fs::path out = Scratch("cie1.exr");
  const CliRun r = RunCli("sky --model cie:1 --sun-zenith 30 --sun-azimuth 120 --height 64 -o " +
                          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const skydome::Dome dome = skydome::ReadDomeExr(out);
  ASSERT_EQ(dome.grid.width_px, 128);
  ASSERT_EQ(dome.grid.height_px, 64);
  const double zenith_value = 1 + 4 * std::exp(-0.7);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 128; x += 5) {
      // Latitude of the contract's grid, written out: pi/2 - pi y / (H - 1).
      const double lat = kPi / 2 - kPi * y / 63;
      const Eigen::Vector3f v = dome.At(x, y);
      if (lat < 0) {
        EXPECT_EQ(v, Eigen::Vector3f::Zero());
        continue;
      }
      const double expected = (1 + 4 * std::exp(-0.7 / std::sin(lat))) / zenith_value;
      EXPECT_NEAR(v.x(), expected, 1e-6) << x << "," << y;
      EXPECT_EQ(v.x(), v.y());
      EXPECT_EQ(v.x(), v.z());
    }
  }
  EXPECT_NEAR(dome.At(64, 0).x(), 1.0, 1e-7);
  const auto header = skydome::ReadExrAttributes(out);
  EXPECT_EQ(std::get<std::string>(header.at("skydome:model")), "cie:1");
  EXPECT_EQ(std::get<int>(header.at("skydome:cie_type")), 1);
  EXPECT_EQ(std::get<double>(header.at("skydome:sun_zenith_deg")), 30.0);
  EXPECT_EQ(std::get<double>(header.at("skydome:sun_azimuth_deg")), 120.0);
  EXPECT_TRUE(Has(std::get<std::string>(header.at("skydome:units")), "1 at the zenith"));
  EXPECT_TRUE(std::holds_alternative<skydome::ExrEnvmap>(header.at("envmap")));
}

TEST(SkyCommand, SunInTheEastPutsTheBrightestPixelRightOfTheCentre) {
  const fs::path out = Scratch("perez_east.exr");
  const CliRun r = RunCli(
      "sky --model perez --params -1,-0.32,10,-3,0.45 --sun-zenith 50 --sun-azimuth 90 "
      "--height 90 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const skydome::Dome dome = skydome::ReadDomeExr(out);
  int best_x = 0, best_y = 0;
  float best = -1;
  for (int y = 0; y < dome.grid.height_px; ++y) {
    for (int x = 0; x < dome.grid.width_px; ++x) {
      if (dome.At(x, y).x() > best) best = dome.At(x, y).x(), best_x = x, best_y = y;
    }
  }
  // East is azimuth 90: longitude pi/2, x = (W - 1) / 4 to the right of the centre column.
  EXPECT_GT(best_x, (dome.grid.width_px - 1) / 2);
  EXPECT_NEAR(best_x, 0.75 * (dome.grid.width_px - 1), 1.5);
  EXPECT_NEAR(best_y, 50.0 / 180 * (dome.grid.height_px - 1), 1.5);
  EXPECT_NEAR(dome.At(10, 0).x(), 1.0, 1e-6);
  EXPECT_TRUE(Has(r.output, "perez"));
}

TEST(SkyCommand, UniformIsOneEverywhereAboveTheHorizon) {
  const fs::path out = Scratch("uniform.exr");
  const CliRun r = RunCli("sky --model uniform --sun-zenith 10 --sun-azimuth 0 --height 16 -o " +
                          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const skydome::Dome dome = skydome::ReadDomeExr(out);
  EXPECT_EQ(dome.At(3, 7), Eigen::Vector3f::Ones());
  EXPECT_EQ(dome.At(3, 8), Eigen::Vector3f::Zero());
}

void ExpectRefused(const std::string& arguments, const std::string& says, const fs::path& out) {
  const CliRun r = RunCli(arguments + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
  EXPECT_TRUE(Has(r.output, says)) << arguments << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << arguments;
}

TEST(SkyCommand, BadInputExitsWithTwoAndWritesNothing) {
  const fs::path out = Scratch("never.exr");
  ExpectRefused("sky --model hosek --sun-zenith 30 --sun-azimuth 0", "perez, cie:N", out);
  ExpectRefused("sky --model cie:16 --sun-zenith 30 --sun-azimuth 0", "1, 2, ..., 15", out);
  ExpectRefused("sky --model cie:x --sun-zenith 30 --sun-azimuth 0", "1, 2, ..., 15", out);
  ExpectRefused("sky --model perez --sun-zenith 30 --sun-azimuth 0", "a,b,c,d,e", out);
  ExpectRefused("sky --model perez --params 1,2,3 --sun-zenith 30 --sun-azimuth 0", "a,b,c,d,e",
                out);
  ExpectRefused("sky --model perez --params 1,2,3,x,5 --sun-zenith 30 --sun-azimuth 0",
                "coefficient d", out);
  ExpectRefused("sky --model perez --params -1,-0.3,10,-3,nan --sun-zenith 30 --sun-azimuth 0",
                "coefficient e", out);
  ExpectRefused("sky --model cie:3 --params 1,2,3,4,5 --sun-zenith 30 --sun-azimuth 0",
                "only for --model perez", out);
  ExpectRefused("sky --model cie:3 --sun-zenith 95 --sun-azimuth 0", "--sun-zenith", out);
  ExpectRefused("sky --model cie:3 --sun-zenith 30 --sun-azimuth 400", "--sun-azimuth", out);
  ExpectRefused("sky --model cie:3 --sun-zenith 30 --sun-azimuth 0 --height 1", "--height", out);
  // 1 - 1.2 exp(-3 gamma) < 0 within 3.5 deg of the sun, though 0.75 at the zenith.
  ExpectRefused("sky --model perez --params 0,-1,-1.2,-3,0 --sun-zenith 30 --sun-azimuth 0",
                "negative", out);
  const CliRun missing = RunCli("sky --model cie:1 --sun-zenith 30 --sun-azimuth 0");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_TRUE(Has(missing.output, "output")) << missing.output;
}

}  // namespace
