// `skydome eval`'s light part (docs/light_simulation.md) on the synthetic fixture segment: a
// result dome equal to the truth (as relative radiance, times relative_to_truth) differs by 0,
// one 20 % low by the light simulation's -20 % of the sky's share; --no-light skips it; a segment
// whose world cannot be rebuilt only warns.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "fusion/evaluation_test_segment.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/sky/dome_io.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::Has;
using test::RunCli;

const fs::path kFixture = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "clear_small";

/// The JSON object in a run's output (stderr's warnings come before it, on their own lines).
json JsonOf(const std::string& output) { return json::parse(output.substr(output.find('{'))); }

class EvalLight : public test::ScratchFolderTest {
 protected:
  void SetUp() override {
    if (!fs::exists(kFixture / "truth" / "truth.json")) GTEST_SKIP() << "fixture " << kFixture << " not made";
    ScratchFolderTest::SetUp();
    const Dome truth = ReadDomeExr(kFixture / "truth" / "dome.exr");
    const json t = json::parse(std::ifstream(kFixture / "truth" / "truth.json"));
    // Result domes in contract relative radiance: the truth divided by relative_to_truth; the
    // model one 0.8 times that.
    Dome relative = truth, low = truth;
    for (std::size_t i = 0; i < truth.rgb.size(); ++i) {
      relative.rgb[i] = float(truth.rgb[i] / t["relative_to_truth"][i % 3].get<double>());
      low.rgb[i] = 0.8f * relative.rgb[i];
    }
    fs::create_directories(Path("out"));
    WriteDomeExr(Path("out") / "dome.exr", relative);
    WriteDomeExr(Path("out") / "dome_model.exr", low);
    WriteExrSingleChannel(Path("out") / "coverage.exr", truth.grid.width_px, truth.grid.height_px,
                          std::vector<float>(truth.grid.PixelCount(), 1.0f));
  }
  std::string Args(const std::string& extra) const {
    return "eval --truth '" + (kFixture / "truth").string() + "' --result '" + Path("out").string() + "'" + extra;
  }
};

TEST_F(EvalLight, JsonHasPerProbePerDomeDifferences) {
  const test::CliRun run = RunCli(Args(" --json --light-paths 8192 2>/dev/null"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const json j = JsonOf(run.output);
  ASSERT_TRUE(j["light"].is_object()) << run.output;
  EXPECT_EQ(j["light"]["interreflections"], 2);
  EXPECT_EQ(j["light"]["paths_per_probe"], 8192);
  ASSERT_EQ(j["light"]["probes"].size(), 2u);
  EXPECT_TRUE(j["light"]["probes"][0]["sunlit"].get<bool>());
  EXPECT_FALSE(j["light"]["probes"][1]["sunlit"].get<bool>());
  for (const auto& p : j["light"]["probes"]) {
    const auto& d = p["domes"];
    EXPECT_EQ(d["truth"]["relative_difference"].get<double>(), 0.0);
    // The same dome through relative radiance and the factor: only float rounding.
    EXPECT_NEAR(d["corrected"]["relative_difference"].get<double>(), 0.0, 1e-5);
    // 0.8 x the sky: -20 % of the sky's share of the radiance, i.e. of (total - sun's part).
    const double total = d["truth"]["radiance_rgb"][0].get<double>();
    const double sky = total - p["sun_part_rgb"][0].get<double>();
    EXPECT_NEAR(d["model"]["relative_difference"].get<double>(), -0.2 * sky / total, 1e-5);
    EXPECT_LT(d["truth"]["standard_error_rgb"][0].get<double>(), 0.02 * total);
  }
}

TEST_F(EvalLight, TablesShowTheLightAndNoLightSkipsIt) {
  const test::CliRun run = RunCli(Args(" --light-paths 4096"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Has(run.output, "Light simulation (paper section 4.2)")) << run.output;
  EXPECT_TRUE(Has(run.output, "probe A (sunlit)")) << run.output;
  EXPECT_TRUE(Has(run.output, "probe B (shadowed)")) << run.output;
  const test::CliRun off = RunCli(Args(" --json --no-light 2>/dev/null"));
  ASSERT_EQ(off.exit_code, 0) << off.output;
  EXPECT_TRUE(JsonOf(off.output)["light"].is_null());
  EXPECT_EQ(RunCli(Args(" --light-paths 100")).exit_code, 2);
}

TEST_F(EvalLight, ASegmentNotMadeBySynthOnlyWarns) {
  test::WriteTestSegment(Path("segment"));
  test::WriteTestResult(Path("fabricated"), Eigen::Vector3d::Constant(0.1));
  const test::CliRun run = RunCli("eval --truth '" + Path("segment/truth").string() + "' --result '" +
                                  Path("fabricated").string() + "' --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Has(run.output, "light simulation not run")) << run.output;
  EXPECT_TRUE(JsonOf(run.output.substr(run.output.find("\n{") + 1))["light"].is_null());
}

}  // namespace
}  // namespace skydome
