#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using skydome::test::CliRun;
using skydome::test::Has;
using skydome::test::RunCli;

const fs::path kSample = fs::path(SKYDOME_SOURCE_DIR) / "samples" / "segment" / "segment.json";

TEST(InfoCommand, SummarisesTheBundledSample) {
  const CliRun run = RunCli("info " + kSample.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Has(run.output, "segment: sample-street")) << run.output;
  EXPECT_TRUE(Has(run.output, "origin: lat 48.8443000 deg, lon 2.4237000 deg, height 35.000 m"))
      << run.output;
  EXPECT_TRUE(Has(run.output, "time: 2011-07-19T09:12:31.000Z")) << run.output;
  EXPECT_TRUE(Has(run.output, "cameras: 2")) << run.output;
  EXPECT_TRUE(Has(run.output, "left: opencv 160x120")) << run.output;
  EXPECT_TRUE(Has(run.output, "right: pinhole 160x120")) << run.output;
  EXPECT_TRUE(Has(run.output, "images: 4")) << run.output;
  // Two shots 0.25 s apart, the vehicle 2 m further east: each camera travels 2 m.
  EXPECT_TRUE(
      Has(run.output, "time span: 2011-07-19T09:12:31.000Z .. 2011-07-19T09:12:31.250Z (0.250 s)"))
      << run.output;
  EXPECT_TRUE(Has(run.output, "trajectory length: 2.00 m")) << run.output;
  EXPECT_TRUE(Has(run.output, "east 0.00 .. 2.00, north -0.80 .. 0.80, up 2.60 .. 2.60"))
      << run.output;
  EXPECT_TRUE(Has(run.output, "geometry: none")) << run.output;
  EXPECT_TRUE(Has(run.output, "warnings: 0")) << run.output;
}

class InfoCommandBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("skydome_info_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

TEST_F(InfoCommandBadInput, LatitudeOfNinetyFiveExitsTwoNamingTheKey) {
  std::ifstream in(kSample);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("48.8443"), 7, "95.0");
  // Images are resolved against the manifest's folder: copy the sample's folder first.
  fs::copy(kSample.parent_path(), folder_, fs::copy_options::recursive);
  std::ofstream(folder_ / "segment.json") << text;
  const CliRun run = RunCli("info " + (folder_ / "segment.json").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Has(run.output, "segment.json: origin.lat: latitude 95")) << run.output;
}

TEST_F(InfoCommandBadInput, MissingManifestOrArgumentExitsTwo) {
  CliRun run = RunCli("info " + (folder_ / "absent.json").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Has(run.output, "absent.json: file not found")) << run.output;
  run = RunCli("info");
  EXPECT_EQ(run.exit_code, 2) << run.output;
}

TEST_F(InfoCommandBadInput, WarningsArePrintedAndDoNotFail) {
  fs::copy(kSample.parent_path(), folder_, fs::copy_options::recursive);
  std::ifstream in(folder_ / "segment.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  text.replace(text.find("\"version\""), 0, "\"operator\": \"someone\", ");
  std::ofstream(folder_ / "segment.json") << text;
  const CliRun run = RunCli("info " + (folder_ / "segment.json").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Has(run.output, "warnings: 1")) << run.output;
  EXPECT_TRUE(Has(run.output, "operator: unknown key, ignored")) << run.output;
}

}  // namespace
