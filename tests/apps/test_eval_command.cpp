// `skydome eval`: the JSON and the tables on the fabricated segment of
// tests/fusion/evaluation_test_segment.hpp, and exit code 2 naming the file for bad inputs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "fusion/evaluation_test_segment.hpp"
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
