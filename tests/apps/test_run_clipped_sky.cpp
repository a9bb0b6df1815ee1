// The clipped-sky guard (skydome/sky/clipped_sky.hpp) as a user meets it: the overcast sample
// segment (fixture synth_overcast_sample), and a copy of it taken as a 5x longer exposure would
// take it, clipping 95 % of its true sky. The guard must check both and act on neither: the
// model from the unclipped rest already meets the clipped values. (Where it does act, overcast
// seed 21 of docs/results.md, the unit tests of tests/skydome/test_clipped_sky.cpp hold the maths.)
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "apps/cli_run.hpp"
#include "apps/edited_segment.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/sky/dome_io.hpp"
#include "skydome/sky/irradiance.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using skydome::test::CliRun;
using skydome::test::EditedSegment;
using skydome::test::Has;
using skydome::test::ReadJsonFile;
using skydome::test::RunCli;

const fs::path kOvercast = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "overcast_sample";
constexpr double kFullScale = 4095;  // the segment's 12-bit PNGs

cv::Mat TruthSky(const fs::path& seg, const std::string& file) {
  return cv::imread((seg / "truth" / "labels_sky" / fs::path(file).replace_extension(".png")).string(),
                    cv::IMREAD_GRAYSCALE);
}

// The stored level below which 5 % of the truth's sky pixels lie (their brightest channel).
double ClipLevelBelowTheSky(const fs::path& seg) {
  std::vector<float> sky;
  const json manifest = ReadJsonFile(seg / "segment.json");
  for (const json& image : manifest["images"]) {
    const std::string file = image["file"].get<std::string>();
    const skydome::RawImage raw = skydome::ReadImage(seg / file);
    const cv::Mat truth = TruthSky(seg, file);
    EXPECT_FALSE(truth.empty()) << file;
    if (truth.empty()) continue;
    for (int y = 0; y < raw.stored.height_px; ++y) {
      for (int x = 0; x < raw.stored.width_px; ++x) {
        if (truth.at<std::uint8_t>(y, x) == 0) continue;
        sky.push_back(std::max({raw.stored.At(x, y, 0), raw.stored.At(x, y, 1), raw.stored.At(x, y, 2)}));
      }
    }
  }
  if (sky.empty()) return 0;
  const std::size_t k = sky.size() / 20;
  std::nth_element(sky.begin(), sky.begin() + k, sky.end());
  return sky[k];
}

// The overcast sample as a `k` times longer exposure takes it: every stored value times k, clipped
// at the 12-bit full scale, and each image's exposure_s times k (the same relative radiance where
// nothing clipped).
fs::path LongerExposureCopy(double k) {
  const fs::path seg = EditedSegment(kOvercast, "overcast_clipped", [&](json& m) {
    for (json& image : m["images"]) image["exposure_s"] = image["exposure_s"].get<double>() * k;
  });
  const json manifest = ReadJsonFile(kOvercast / "segment.json");
  for (const json& image : manifest["images"]) {
    const std::string file = image["file"].get<std::string>();
    const skydome::RawImage raw = skydome::ReadImage(kOvercast / file);
    cv::Mat m(raw.stored.height_px, raw.stored.width_px, CV_16UC3);
    for (int y = 0; y < raw.stored.height_px; ++y) {
      for (int x = 0; x < raw.stored.width_px; ++x) {
        for (int c = 0; c < 3; ++c) {
          const double v = std::min(kFullScale, std::round(raw.stored.At(x, y, c) * k));
          m.at<cv::Vec3w>(y, x)[2 - c] = static_cast<std::uint16_t>(v);
        }
      }
    }
    fs::remove(seg / file);
    cv::imwrite((seg / file).string(), m);
  }
  fs::create_directory_symlink(kOvercast / "truth", seg / "truth");
  return seg;
}

// `skydome eval`'s horizontal irradiance error of the run's model dome (dome_model.exr put in
// dome.exr's place, so that eval's units and quadrature are used), and the same for the model
// before the clipped sky raised it (the lift divided out per channel).
struct ModelErrors {
  json clipped_sky;
  double raised = 0;
  double unraised = 0;
};

ModelErrors RunFast(const fs::path& seg, const fs::path& out) {
  const CliRun cli = RunCli("run " + (seg / "segment.json").string() + " -o " + out.string() + " --preset fast --threads 2");
  EXPECT_EQ(cli.exit_code, 0) << cli.output;
  ModelErrors m;
  const json report = ReadJsonFile(out / "report.json");
  m.clipped_sky = report["model"]["guards"]["clipped_sky"];
  bool warned = false;
  for (const json& w : report["warnings"]) warned = warned || Has(w.get<std::string>(), "the dome is a lower bound");
  EXPECT_EQ(warned, m.clipped_sky["lifted"].get<bool>()) << report["warnings"].dump();

  const fs::path model_out = out.string() + "_model";
  fs::remove_all(model_out);
  fs::create_directories(model_out);
  for (const char* name : {"report.json", "coverage.exr"}) fs::copy_file(out / name, model_out / name);
  fs::copy_file(out / "dome_model.exr", model_out / "dome.exr");
  const CliRun eval = RunCli("eval --truth " + (seg / "truth").string() + " --result " + model_out.string() +
                             " --json --no-light");
  EXPECT_EQ(eval.exit_code, 0) << eval.output;
  m.raised = json::parse(eval.output.substr(eval.output.find('{')))["irradiance"]["horizontal_rel_err"].get<double>();
  const Eigen::Vector3d e =
      skydome::IrradianceOnPlane(skydome::ReadDomeExr(out / "dome_model.exr"), Eigen::Vector3d::UnitZ());
  double unraised_sum = 0;
  for (int c = 0; c < 3; ++c) unraised_sum += e[c] / m.clipped_sky["lift"][c].get<double>();
  m.unraised = (1 + m.raised) * unraised_sum / e.sum() - 1;
  return m;
}

TEST(RunClippedSky, ADeckClippedIn95PercentOfItsPixelsIsCheckedAndLeftAloneWhereTheModelMeetsIt) {
  ASSERT_TRUE(fs::exists(kOvercast / "segment.json")) << "fixture synth_overcast_sample not made";
  const ModelErrors original = RunFast(kOvercast, skydome::test::ScratchDir() / "overcast_original_run");
  EXPECT_TRUE(original.clipped_sky["checked"].get<bool>());
  EXPECT_LT(original.clipped_sky["clipped_share"].get<double>(), 0.9);
  EXPECT_FALSE(original.clipped_sky["lifted"].get<bool>()) << original.clipped_sky.dump();

  const double level = ClipLevelBelowTheSky(kOvercast);
  ASSERT_GT(level, 0);
  const fs::path seg = LongerExposureCopy(kFullScale / level);
  const ModelErrors clipped = RunFast(seg, seg / "out");
  const json& c = clipped.clipped_sky;
  std::cout << "exposure x " << kFullScale / level << ": " << c.dump()
            << "\nhorizontal irradiance error of the model dome: original " << original.raised << ", clipped "
            << clipped.raised << "\n";
  // Most of the open sky clipped, but the model from the unclipped rest meets the clipped values
  // (measured: below them at 0 / 0.6 / 1.6 % of the samples): nothing to raise, and the dome
  // stays near the truth (measured +4.2 %) instead of being pushed up.
  EXPECT_GE(c["clipped_share"].get<double>(), 0.9);
  EXPECT_FALSE(c["lifted"].get<bool>()) << c.dump();
  EXPECT_TRUE(Has(c["note"].get<std::string>(), "not needed")) << c.dump();
  for (int ch = 0; ch < 3; ++ch) EXPECT_LT(c["below_share"][ch].get<double>(), 0.1) << ch;
  EXPECT_LT(std::abs(clipped.raised), 0.15);
}

}  // namespace
