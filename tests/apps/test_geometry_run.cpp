// `skydome run` with geometry that cannot be used (issue 5): a source in the wrong CRS is exit 2
// naming the file when --masks fused is asked for, and a warning with the other sources when
// fused is only the default; --geometry picks the sources.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "apps/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using skydome::test::Has;
using skydome::test::RunCli;

const fs::path kSegment = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "clear_small";

// A copy of the fixture whose lidar is declared ENU (its numbers are Lambert-93).
fs::path WrongCrsSegment() {
  const fs::path dir = fs::path(SKYDOME_BINARY_DIR) / "test_tmp" / ("geometry_run_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(kSegment, dir / "seg", fs::copy_options::recursive);
  std::ifstream in(dir / "seg" / "segment.json");
  json m = json::parse(in);
  for (json& g : m["geometry"]) {
    if (g["type"] == "point_cloud") g["crs"] = "enu";
  }
  std::ofstream(dir / "seg" / "segment.json") << m.dump(1);
  return dir;
}

json Report(const fs::path& out) {
  std::ifstream in(out / "report.json");
  return json::parse(in);
}

TEST(GeometryRun, WrongCrsIsExitTwoWhenFusedIsAskedForAndAWarningOtherwise) {
  const fs::path dir = WrongCrsSegment();
  const std::string seg = (dir / "seg" / "segment.json").string();
  const auto asked = RunCli("run " + seg + " -o " + (dir / "out1").string() + " --masks fused");
  EXPECT_EQ(asked.exit_code, 2) << asked.output;
  EXPECT_TRUE(Has(asked.output, "segment.las")) << asked.output;
  EXPECT_TRUE(Has(asked.output, "lambert93")) << asked.output;

  const auto by_default = RunCli("run " + seg + " -o " + (dir / "out2").string());
  ASSERT_EQ(by_default.exit_code, 0) << by_default.output;
  const json r = Report(dir / "out2");
  EXPECT_EQ(r["masks"]["used"], "fused");
  EXPECT_EQ(r["geometry"]["points"], 0);           // the lidar was skipped
  EXPECT_GT(r["geometry"]["triangles"].get<long long>(), 100);  // the city model made the masks
  bool warned = false;
  for (const json& w : r["warnings"]) warned |= Has(w.get<std::string>(), "segment.las");
  EXPECT_TRUE(warned);

  // --geometry lidar with the only lidar unusable: colour masks, said so.
  const auto lidar = RunCli("run " + seg + " -o " + (dir / "out3").string() + " --geometry lidar");
  ASSERT_EQ(lidar.exit_code, 0) << lidar.output;
  const json r3 = Report(dir / "out3");
  EXPECT_EQ(r3["masks"]["used"], "colour");
  EXPECT_EQ(RunCli("run " + seg + " -o " + (dir / "out4").string() + " --geometry mesh").exit_code, 2);
  fs::remove_all(dir);
}

}  // namespace
