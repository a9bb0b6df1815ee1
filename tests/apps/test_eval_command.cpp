// `skydome eval`: the JSON and the tables on the fabricated segment of
// tests/fusion/evaluation_test_segment.hpp, and exit code 2 naming the file for bad inputs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "fusion/evaluation_test_segment.hpp"
#include "skydome/core/image_io.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using test::Has;
using test::RunCli;

// stdout alone (the JSON), stderr to a file.
test::CliRun RunStdout(const std::string& arguments, const fs::path& stderr_file) {
  const std::string command =
      std::string(SKYDOME_CLI) + " " + arguments + " 2>'" + stderr_file.string() + "'";
  test::CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

class EvalCommand : public test::ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    test::WriteTestSegment(Path("segment"));
    test::WriteTestResult(Path("out"), Eigen::Vector3d::Constant(0.1));
  }
  std::string Args(const std::string& extra = "") const {
    return "eval --truth '" + Path("segment/truth").string() + "' --result '" +
           Path("out").string() + "'" + extra;
  }
};

TEST_F(EvalCommand, JsonIsOneObjectWithTheContractKeys) {
  const test::CliRun run = RunStdout(Args(" --json"), Path("stderr.txt"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(run.output);  // throws unless one JSON value
  ASSERT_TRUE(j.is_object());
  EXPECT_DOUBLE_EQ(j["mask"]["error_rate"].get<double>(), 4.0 / 22);
  EXPECT_DOUBLE_EQ(j["mask"]["false_sky"].get<double>(), 1.0 / 22);
  EXPECT_DOUBLE_EQ(j["mask"]["missed_sky"].get<double>(), 3.0 / 22);
  EXPECT_NEAR(j["dome"]["rmse_rel_observed"].get<double>(), 0.1, 2e-6);
  EXPECT_NEAR(j["dome"]["rmse_rel_hemisphere"].get<double>(), 0.1, 2e-6);
  for (const char* key : {"horizontal_rel_err", "north_rel_err", "east_rel_err", "south_rel_err",
                          "west_rel_err"}) {
    EXPECT_NEAR(j["irradiance"][key].get<double>(), 0.1, 1e-6) << key;
  }
  for (const char* dome : {"corrected", "model", "uncorrected"}) {
    EXPECT_EQ(j["domes"][dome]["rmse_rel_hemisphere_per_channel"].size(), 3u) << dome;
  }
  EXPECT_EQ(j["images"].size(), 1u);
  EXPECT_TRUE(j["confusion"].is_object());
  EXPECT_TRUE(j.contains("light"));
  EXPECT_TRUE(j.contains("seams"));  // null: the fabricated result has no report.json
  EXPECT_TRUE(j["seams"].is_null());
}

// The run's truth-free seams are read back from OUT/report.json and shown as they are.
TEST_F(EvalCommand, SeamsOfTheRunsReportAreShown) {
  {
    const nlohmann::json report = {
        {"status", "ok"},
        {"seams", {{"sun_exclusion_deg", 3.0},
                   {"uncorrected", {{"rms_relative", 0.025}, {"pixels", 1234}, {"solid_angle_sr", 0.5},
                                    {"images", 2}}},
                   {"corrected", {{"rms_relative", 0.0125}, {"pixels", 1234}, {"solid_angle_sr", 0.5},
                                  {"images", 2}}}}}};
    std::ofstream(Path("out/report.json")) << report.dump();
  }
  const test::CliRun json_run = RunStdout(Args(" --json --no-light"), Path("stderr.txt"));
  ASSERT_EQ(json_run.exit_code, 0) << json_run.output;
  const nlohmann::json j = nlohmann::json::parse(json_run.output);
  EXPECT_DOUBLE_EQ(j["seams"]["uncorrected"].get<double>(), 0.025);
  EXPECT_DOUBLE_EQ(j["seams"]["corrected"].get<double>(), 0.0125);
  EXPECT_EQ(j["seams"]["pixels"], 1234);
  const test::CliRun text = RunCli(Args(" --no-light"));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_TRUE(Has(text.output, "Seams")) << text.output;
  EXPECT_TRUE(Has(text.output, "2.50")) << text.output;
  EXPECT_TRUE(Has(text.output, "1.25")) << text.output;
  // A failed run's report (seams null) gives none; seams of the wrong shape are bad input.
  std::ofstream(Path("out/report.json")) << R"({"status": "failed", "seams": null})";
  const test::CliRun none = RunStdout(Args(" --json --no-light"), Path("stderr.txt"));
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_TRUE(nlohmann::json::parse(none.output)["seams"].is_null());
  std::ofstream(Path("out/report.json")) << R"({"seams": {"uncorrected": 3}})";
  const test::CliRun bad = RunCli(Args(" --no-light"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(Has(bad.output, "report.json: seams")) << bad.output;
}

TEST_F(EvalCommand, TablesByDefault) {
  const test::CliRun run = RunCli(Args());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Has(run.output, "images/front_000.exr")) << run.output;
  EXPECT_TRUE(Has(run.output, "pooled"));
  EXPECT_TRUE(Has(run.output, " 18.18 "));  // 4 / 22
  EXPECT_TRUE(Has(run.output, "uncorrected"));
  EXPECT_TRUE(Has(run.output, " 10.00 "));  // the corrected dome's 10 %
  EXPECT_TRUE(Has(run.output, "horizontal"));
}

TEST_F(EvalCommand, NoMasksWarnsAndStillScoresTheDomes) {
  fs::remove_all(Path("out/masks"));
  const test::CliRun run = RunStdout(Args(" --json"), Path("stderr.txt"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(run.output);
  EXPECT_TRUE(j["mask"].is_null());
  EXPECT_TRUE(j["dome"]["rmse_rel_hemisphere"].is_number());
  std::ifstream err(Path("stderr.txt"));
  const std::string warning((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(Has(warning, "warning")) << warning;
  EXPECT_TRUE(Has(warning, "masks")) << warning;
}

// The sRGB transfer function (IEC 61966-2-1), written here independently of the code's.
double Srgb(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

TEST_F(EvalCommand, PreviewsAreWrittenOnTheTruthGridWithADivergingDifference) {
  const test::CliRun run = RunCli(Args(" --no-light --previews '" + Path("previews").string() + "'"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const DomeGrid grid = DomeGrid::FromHeight(test::kTruthDomeHeight);
  for (const char* name : {"truth", "corrected", "model", "uncorrected", "corrected_diff", "model_diff",
                           "uncorrected_diff"}) {
    const fs::path file = Path("previews") / (std::string(name) + ".png");
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    const RawImage image = ReadImage(file);
    EXPECT_EQ(image.stored.width_px, grid.width_px) << name;
    EXPECT_EQ(image.stored.height_px, grid.height_px) << name;
  }
  // The domes are 10 % and 20 % too bright everywhere: red, (1, 1 - e / 0.5, 1 - e / 0.5) before
  // the gamma, at a pixel far from the sun (azimuth 120 deg): the zenith row's neighbour, north.
  const int x = grid.width_px / 2;
  const int y = 3;
  ASSERT_LT(grid.DirectionEnu(x, y).dot(test::TestSunEnu().normalized()), std::cos(10 * M_PI / 180));
  for (const auto& [name, e] : {std::pair{"corrected_diff", 0.1}, std::pair{"model_diff", 0.2}}) {
    const LinearImage& diff = ReadImage(Path("previews") / (std::string(name) + ".png")).stored;
    const float* p = &diff.rgb[3 * (y * diff.width_px + x)];
    ASSERT_GT(p[0], 0) << name;
    EXPECT_NEAR(p[1] / p[0], Srgb(1 - e / 0.5), 1.5 / 255) << name;
    EXPECT_NEAR(p[2] / p[0], Srgb(1 - e / 0.5), 1.5 / 255) << name;
  }
  // Below the horizon: black.
  const LinearImage& diff = ReadImage(Path("previews/corrected_diff.png")).stored;
  EXPECT_EQ(diff.rgb[3 * ((grid.height_px - 1) * grid.width_px + x)], 0.0f);
}

TEST_F(EvalCommand, BadInputsExitTwoNamingTheFile) {
  fs::remove(Path("segment/truth/truth.json"));
  test::CliRun run = RunCli(Args(" --json"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Has(run.output, "truth.json")) << run.output;
  test::WriteTestSegment(Path("segment"));

  const fs::path mask = Path("out/masks/images/front_000.png");
  test::WriteBytePng(mask, 4, 6, std::vector<std::uint8_t>(24, 1));
  run = RunCli(Args());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Has(run.output, mask.string())) << run.output;
  test::WriteTestResult(Path("out"), Eigen::Vector3d::Zero());

  WriteExr(Path("out/dome_model.exr"), LinearImage(60, 40));
  run = RunCli(Args());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Has(run.output, "dome_model.exr")) << run.output;

  run = RunCli("eval --truth '" + Path("segment/truth").string() + "'");
  EXPECT_EQ(run.exit_code, 2);  // --result is required
}

}  // namespace
}  // namespace skydome
