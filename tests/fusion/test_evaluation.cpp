// `EvaluateResult` from files: the fabricated segment of evaluation_test_segment.hpp with hand
// counted masks and domes off by known factors, the missing-file cases, and the JSON keys.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fusion/evaluation_test_segment.hpp"
#include "skydome/core/error.hpp"
#include "skydome/fusion/evaluation.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using test::MessageOf;

constexpr double kFloatTol = 2e-6;

class EvaluationFiles : public test::ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    segment_ = Path("segment");
    out_ = Path("out");
    test::WriteTestSegment(segment_);
  }
  fs::path Truth() const { return segment_ / "truth"; }
  fs::path segment_, out_;
};

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(EvaluationFiles, FabricatedSegmentGivesTheHandCountsAndTheKnownErrors) {
  test::WriteTestResult(out_, Eigen::Vector3d::Constant(0.1));
  const Evaluation e = EvaluateResult(Truth(), out_);
  ASSERT_TRUE(e.masks.has_value());
  ASSERT_EQ(e.masks->images.size(), 1u);
  const MaskCounts& c = e.masks->pooled;
  // The hand count of test_evaluation_masks.cpp, now with elevations from the TRUE pose (the
  // given one looks up and would count 46 pixels) and clipping from the stored image.
  EXPECT_EQ(c.counted, 22);
  EXPECT_EQ(c.below_horizon, 24);
  EXPECT_EQ(c.overexposed, 2);
  EXPECT_EQ(c.false_sky, 1);
  EXPECT_EQ(c.missed_sky, 3);
  EXPECT_EQ(c.confusion[1][1], 8);
  // Domes: corrected off by 10 %, model by 20 %, uncorrected by 30 %.
  ASSERT_TRUE(e.corrected && e.model && e.uncorrected);
  EXPECT_NEAR(e.corrected->measures.hemisphere.joint, 0.1, kFloatTol);
  EXPECT_NEAR(e.corrected->measures.observed->joint, 0.1, kFloatTol);
  EXPECT_NEAR(e.model->measures.hemisphere.joint, 0.2, kFloatTol);
  EXPECT_NEAR(e.uncorrected->measures.observed->joint, 0.3, kFloatTol);
  // A dome 10 % high everywhere has every irradiance 10 % high.
  EXPECT_NEAR(e.corrected->measures.irradiance.horizontal.rel_err, 0.1, 1e-6);
  EXPECT_NEAR(e.corrected->measures.irradiance.west.rel_err_per_channel[2], 0.1, 1e-6);
  EXPECT_NEAR(e.uncorrected->measures.irradiance.north.rel_err, 0.3, 1e-6);
  EXPECT_TRUE((e.sun_dir_enu - test::TestSunEnu()).norm() < 1e-5);
  EXPECT_FALSE(e.light.has_value());
  EXPECT_TRUE(e.warnings.empty());
}

TEST_F(EvaluationFiles, JsonHoldsTheContractKeys) {
  test::WriteTestResult(out_, Eigen::Vector3d(0.1, -0.2, 0.05));
  const nlohmann::json j = nlohmann::json::parse(EvaluationToJson(EvaluateResult(Truth(), out_)));
  for (const char* key : {"error_rate", "false_sky", "missed_sky"}) {
    ASSERT_TRUE(j["mask"][key].is_number()) << key;
  }
  EXPECT_DOUBLE_EQ(j["mask"]["error_rate"].get<double>(), 4.0 / 22);
  EXPECT_DOUBLE_EQ(j["mask"]["false_sky_within_truth_not_sky"].get<double>(), 1.0 / 8);
  for (const char* key : {"rmse_rel_observed", "rmse_rel_hemisphere"}) {
    ASSERT_TRUE(j["dome"][key].is_number()) << key;
  }
  for (const char* key : {"horizontal_rel_err", "north_rel_err", "east_rel_err", "south_rel_err",
                          "west_rel_err"}) {
    ASSERT_TRUE(j["irradiance"][key].is_number()) << key;
  }
  const nlohmann::json& per_channel = j["domes"]["corrected"]["rmse_rel_hemisphere_per_channel"];
  ASSERT_EQ(per_channel.size(), 3u);
  EXPECT_NEAR(per_channel[1].get<double>(), 0.2, kFloatTol);
  EXPECT_NEAR(j["domes"]["uncorrected"]["rmse_rel_observed_per_channel"][0].get<double>(), 0.3,
              kFloatTol);
  ASSERT_EQ(j["images"].size(), 1u);
  EXPECT_EQ(j["images"][0]["file"], "images/front_000.exr");
  EXPECT_EQ(j["confusion"]["sky"]["taken_sky"], 8);
  EXPECT_EQ(j["confusion"]["window"]["taken_sky"], 1);
  EXPECT_TRUE(j.contains("light"));
  EXPECT_TRUE(j["light"].is_null());
}

TEST_F(EvaluationFiles, NoMasksFolderLeavesOutTheMaskMeasures) {
  test::WriteTestResult(out_, Eigen::Vector3d::Constant(0.1), true, false);
  const Evaluation e = EvaluateResult(Truth(), out_);
  EXPECT_FALSE(e.masks.has_value());
  ASSERT_TRUE(e.corrected.has_value());
  ASSERT_FALSE(e.warnings.empty());
  EXPECT_TRUE(Contains(e.warnings[0], "masks"));
  const nlohmann::json j = nlohmann::json::parse(EvaluationToJson(e));
  EXPECT_TRUE(j["mask"].is_null());
  EXPECT_TRUE(j["dome"]["rmse_rel_hemisphere"].is_number());
}

TEST_F(EvaluationFiles, NoDomesLeavesOutTheDomeMeasures) {
  test::WriteTestResult(out_, Eigen::Vector3d::Zero(), false, true);
  const Evaluation e = EvaluateResult(Truth(), out_);
  EXPECT_TRUE(e.masks.has_value());
  EXPECT_FALSE(e.corrected || e.model || e.uncorrected);
  ASSERT_FALSE(e.warnings.empty());
  const nlohmann::json j = nlohmann::json::parse(EvaluationToJson(e));
  EXPECT_TRUE(j["dome"].is_null());
  EXPECT_TRUE(j["irradiance"].is_null());
  EXPECT_TRUE(j["mask"]["error_rate"].is_number());
}

TEST_F(EvaluationFiles, AMissingMaskCountsAsNothingTakenAsSky) {
  // skydome run writes no mask for an image it skipped.
  test::WriteTestResult(out_, Eigen::Vector3d::Zero());
  const fs::path mask = out_ / "masks" / "images" / "front_000.png";
  fs::remove(mask);
  const Evaluation e = EvaluateResult(Truth(), out_);
  ASSERT_TRUE(e.masks.has_value());
  const MaskCounts& c = e.masks->pooled;
  EXPECT_EQ(c.counted, 22);
  EXPECT_EQ(c.missed_sky, 14);  // every counted truth-sky pixel
  EXPECT_EQ(c.false_sky, 0);
  ASSERT_EQ(e.warnings.size(), 1u);
  EXPECT_TRUE(Contains(e.warnings[0], mask.string())) << e.warnings[0];
}

TEST_F(EvaluationFiles, AResultOnAnotherGridIsResampled) {
  test::WriteTestResult(out_, Eigen::Vector3d::Zero(), true, false);
  // A finer result of the same smooth sky off by 4 %: resampling adds only interpolation error.
  WriteDomeExr(out_ / "dome.exr", test::ResultDome(Eigen::Vector3d::Constant(0.04), 64));
  WriteExrSingleChannel(out_ / "coverage.exr", 128, 64, std::vector<float>(128 * 64, 1.0f));
  fs::remove(out_ / "dome_model.exr");
  fs::remove(out_ / "dome_uncorrected.exr");
  const Evaluation e = EvaluateResult(Truth(), out_);
  ASSERT_TRUE(e.corrected.has_value());
  EXPECT_TRUE(e.corrected->measures.resampled);
  EXPECT_NEAR(e.corrected->measures.hemisphere.joint, 0.04, 2e-3);
  EXPECT_NEAR(e.corrected->measures.irradiance.horizontal.rel_err, 0.04, 2e-3);
}

TEST_F(EvaluationFiles, MissingOrBadFilesNameTheFile) {
  test::WriteTestResult(out_, Eigen::Vector3d::Zero());
  // Each case breaks one file, checks the message names it, and repairs it.
  auto message = [&] { return MessageOf([&] { EvaluateResult(Truth(), out_); }); };
  EXPECT_EQ(message(), "");

  fs::rename(Truth() / "truth.json", Truth() / "t.json");
  EXPECT_TRUE(Contains(message(), "truth.json")) << message();
  fs::rename(Truth() / "t.json", Truth() / "truth.json");

  const fs::path mask = out_ / "masks" / "images" / "front_000.png";
  test::WriteBytePng(mask, 8, 5, std::vector<std::uint8_t>(40, 0));
  EXPECT_TRUE(Contains(message(), mask.string())) << message();
  test::WriteTestResult(out_, Eigen::Vector3d::Zero());

  const fs::path labels = Truth() / "labels" / "images" / "front_000.png";
  test::WriteBytePng(labels, 8, 6, std::vector<std::uint8_t>(48, 9));
  EXPECT_TRUE(Contains(message(), labels.string())) << message();
  test::WriteTestSegment(segment_);

  LinearImage not_a_dome(64, 40);
  WriteExr(out_ / "dome.exr", not_a_dome);
  EXPECT_TRUE(Contains(message(), (out_ / "dome.exr").string())) << message();
  test::WriteTestResult(out_, Eigen::Vector3d::Zero());

  fs::remove(out_ / "coverage.exr");
  EXPECT_TRUE(Contains(message(), "coverage.exr")) << message();
  test::WriteTestResult(out_, Eigen::Vector3d::Zero());

  fs::remove(Truth() / "dome.exr");
  EXPECT_TRUE(Contains(message(), (Truth() / "dome.exr").string())) << message();
  test::WriteTestSegment(segment_);

  fs::remove(segment_ / "images" / "front_000.exr");
  EXPECT_TRUE(Contains(message(), "front_000.exr")) << message();
  test::WriteTestSegment(segment_);

  EXPECT_THROW(EvaluateResult(Truth(), Path("nowhere")), InputError);
  fs::create_directories(Path("empty"));
  EXPECT_TRUE(Contains(MessageOf([&] { EvaluateResult(Truth(), Path("empty")); }), "empty"));
  EXPECT_EQ(message(), "");
}

}  // namespace
}  // namespace skydome
