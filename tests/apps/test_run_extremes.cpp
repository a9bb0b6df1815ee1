// `skydome run` at the extremes of issue 6, as a user runs it: two synthetic segments at sites no
// preset reaches (fixture run_extremes: the equator on the antimeridian at the equinox noon, the
// sun at the zenith and the lidar's UTM 60S northings at 1e7 m; Longyearbyen at midnight in June,
// polar day), a leap second, and the bundled sample's images stored as float EXR, as 8-bit PNG,
// fully saturated and fully black. docs/extremes.md has the table.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/cli_run.hpp"
#include "apps/edited_segment.hpp"
#include "skydome/core/geodesy.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/core/time.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/dome_io.hpp"
#include "support/scratch.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using skydome::test::CliRun;
using skydome::test::EditedSegment;
using skydome::test::Has;
using skydome::test::ReadJsonFile;
using skydome::test::RunCli;

const fs::path kExtremes = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "extremes";
const fs::path kSample = fs::path(SKYDOME_SOURCE_DIR) / "samples" / "street-clear";

// Every dome of OUT finite, >= 0, zero below the horizon; the report's guards there and quiet.
void ExpectPhysicalRun(const fs::path& out) {
  for (const char* name : {"dome.exr", "dome_model.exr", "dome_uncorrected.exr"}) {
    const skydome::Dome dome = skydome::ReadDomeExr(out / name);
    double upper = 0;
    for (int y = 0; y < dome.grid.height_px; ++y) {
      for (int x = 0; x < dome.grid.width_px; ++x) {
        const Eigen::Vector3f v = dome.At(x, y);
        ASSERT_TRUE(v.allFinite()) << out / name;
        ASSERT_GE(v.minCoeff(), 0.0f) << out / name;
        if (dome.grid.LatitudeRad(y) < 0) ASSERT_EQ(v.maxCoeff(), 0.0f) << out / name;
        else upper += v.sum();
      }
    }
    EXPECT_GT(upper, 0) << out / name;
  }
  const json r = ReadJsonFile(out / "report.json");
  EXPECT_EQ(r["status"], "ok");
  const json& g = r["model"]["guards"];
  for (const char* key : {"horizon_guard_samples", "horizon_guard_pixels", "parameters_at_bound",
                          "positivity_penalty_points", "negative_model_values", "negative_model_pixels",
                          "non_finite_model_values", "most_negative_model_value", "refused"}) {
    EXPECT_TRUE(g.contains(key)) << key;
  }
  EXPECT_EQ(g["negative_model_values"], 0);
  EXPECT_EQ(g["non_finite_model_values"], 0);
  // The veil correction's one clamp (a corrected value below zero read as zero) is counted.
  for (const json& image : r["images"]) {
    EXPECT_TRUE(image["veil"].contains("clamped_values")) << image["file"];
    if (image["veil"]["clamped_values"].get<long long>() > 0)
      std::cout << image["file"] << ": " << image["veil"]["clamped_values"] << " corrected values read as zero\n";
  }
}

// `skydome eval`'s measures of a run against its segment's truth.
json Eval(const fs::path& segment, const fs::path& out) {
  const CliRun run = RunCli("eval --truth " + (segment / "truth").string() + " --result " + out.string() + " --json --no-light");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const std::size_t brace = run.output.find('{');
  if (brace == std::string::npos) return json::object();
  return json::parse(run.output.substr(brace));
}

void RequireExtremes(const std::string& site) {
  if (!fs::exists(kExtremes / (site + "_run") / "report.json")) GTEST_FAIL() << "fixture run_extremes not made";
}

double LasDouble(const std::string& bytes, std::size_t offset) {
  double v = 0;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}

TEST(RunExtremes, EquatorOnTheAntimeridianAtNoonWithTheSunAtTheZenith) {
  RequireExtremes("equator");
  const fs::path seg = kExtremes / "equator", out = kExtremes / "equator_run";
  ExpectPhysicalRun(out);
  const json r = ReadJsonFile(out / "report.json");
  EXPECT_LT(r["sun"]["zenith_deg"].get<double>(), 0.5);
  // The lidar in UTM 60S: northings within a few tens of metres of 1e7 m, on both sides of it (the
  // street crosses the equator too). LAS 1.4 header: max Y at byte 195, min Y at 203.
  std::ifstream las(seg / "lidar" / "segment.las", std::ios::binary);
  std::string header(375, '\0');
  las.read(header.data(), static_cast<std::streamsize>(header.size()));
  std::cout << "LAS northings " << LasDouble(header, 203) << " .. " << LasDouble(header, 195) << " m, eastings "
            << LasDouble(header, 187) << " .. " << LasDouble(header, 179) << " m\n";
  EXPECT_GT(LasDouble(header, 203), 1e7 - 200);
  EXPECT_LT(LasDouble(header, 195), 1e7 + 200);
  EXPECT_EQ(r["masks"]["used"], "fused");
  EXPECT_GT(r["geometry"]["points"].get<long long>(), 10000);
  // The street crosses longitude 180: the lidar's west edge lies east of 179.9 deg, its east edge
  // west of -179.9 deg (UTM zone 60 runs on across the antimeridian).
  const double north = 0.5 * (LasDouble(header, 203) + LasDouble(header, 195));
  const double west_lon = skydome::GeodeticFromUtm(60, false, LasDouble(header, 187), north).y();
  const double east_lon = skydome::GeodeticFromUtm(60, false, LasDouble(header, 179), north).y();
  std::cout << "lidar from longitude " << west_lon << " to " << east_lon << " deg\n";
  EXPECT_GT(west_lon, 179.9);
  EXPECT_LT(east_lon, -179.9);
  const json e = Eval(seg, out);
  std::cout << "equator: mask " << e["mask"]["error_rate"] << ", dome " << e["dome"].dump() << "\n";
  // Measured 0.076 and 0.106 (the bundled Paris sample: 0.049 and 0.080).
  EXPECT_LT(e["mask"]["error_rate"].get<double>(), 0.12);
  EXPECT_LT(e["dome"]["rmse_rel_observed"].get<double>(), 0.16);
}

TEST(RunExtremes, PolarDayWithTheSunLowInTheNorthAtMidnight) {
  RequireExtremes("polar");
  const fs::path seg = kExtremes / "polar", out = kExtremes / "polar_run";
  ExpectPhysicalRun(out);
  const json r = ReadJsonFile(out / "report.json");
  EXPECT_NEAR(r["sun"]["zenith_deg"].get<double>(), 90 - 11.7, 0.5);
  // The sun behind a building: the front camera has it 20 deg off its axis, and the true world
  // hides its whole disk (truth.json); the image is affected (the sun in front), its pixels there
  // are the building's, and the dome stays physical.
  const json truth = ReadJsonFile(seg / "truth" / "truth.json");
  ASSERT_EQ(truth["images"][0]["file"], "images/front_000.png");
  EXPECT_TRUE(truth["images"][0]["sun_in_view"].get<bool>());
  EXPECT_EQ(truth["images"][0]["sun_visible_fraction"].get<double>(), 0.0);
  EXPECT_LT(r["images"][0]["sun_angle_to_axis_deg"].get<double>(), 30.0);
  EXPECT_TRUE(r["images"][0]["affected"].get<bool>());
  const json e = Eval(seg, out);
  std::cout << "polar day: mask " << e["mask"]["error_rate"] << ", dome " << e["dome"].dump() << "\n";
  // Measured 0.027 and 0.089.
  EXPECT_LT(e["mask"]["error_rate"].get<double>(), 0.06);
  EXPECT_LT(e["dome"]["rmse_rel_observed"].get<double>(), 0.14);
}

// The equator segment's time moved to the leap second 2016-12-31T23:59:60Z (noon on the
// antimeridian): POSIX time's 2017-01-01T00:00:00Z; the sun is SPA's at that instant.
TEST(RunExtremes, ALeapSecondThroughThePipeline) {
  RequireExtremes("equator");
  const fs::path seg = EditedSegment(kExtremes / "equator", "leap", [](json& m) {
    m["time"] = "2016-12-31T23:59:60Z";
    for (json& image : m["images"]) image["time"] = "2016-12-31T23:59:60Z";
  });
  const fs::path out = seg / "out";
  const CliRun run = RunCli("run " + (seg / "segment.json").string() + " -o " + out.string() +
                            " --preset fast --masks colour --threads 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ExpectPhysicalRun(out);
  const json r = ReadJsonFile(out / "report.json");
  EXPECT_EQ(r["sun"]["time_utc"], "2017-01-01T00:00:00.000Z");
  const json manifest = ReadJsonFile(seg / "segment.json");
  const skydome::SolarPosition sun = skydome::ComputeSolarPosition(
      skydome::ParseIso8601("2017-01-01T00:00:00Z"),
      {manifest["origin"]["lat"], manifest["origin"]["lon"], manifest["origin"]["height"]});
  EXPECT_NEAR(r["sun"]["zenith_deg"].get<double>(), sun.zenith_deg, 1e-9);
  EXPECT_NEAR(r["sun"]["azimuth_deg"].get<double>(), sun.azimuth_deg, 1e-9);
}

// The bundled sample with every image rewritten by `rewrite` (stored 12-bit values in, the new
// file's values out) and the cameras' keys edited by `edit_camera`.
fs::path RewrittenSample(const std::string& name, const std::string& extension,
                         const std::function<void(const skydome::RawImage&, const fs::path&)>& rewrite,
                         const std::function<void(json&)>& edit_camera) {
  const fs::path seg = EditedSegment(kSample, name, [&](json& m) {
    for (auto& [camera, spec] : m["cameras"].items()) edit_camera(spec);
    for (json& image : m["images"]) {
      fs::path file = image["file"].get<std::string>();
      image["file"] = file.replace_extension(extension).generic_string();
    }
  });
  const json original = ReadJsonFile(kSample / "segment.json");
  for (const json& image : original["images"]) {
    const fs::path from = kSample / image["file"].get<std::string>();
    fs::path to = seg / image["file"].get<std::string>();
    fs::remove(to);
    rewrite(skydome::ReadImage(from), to.replace_extension(extension));
  }
  return seg;
}

cv::Mat ToMat(const skydome::RawImage& raw, int type, double factor) {
  cv::Mat m(raw.stored.height_px, raw.stored.width_px, type);
  for (int y = 0; y < raw.stored.height_px; ++y) {
    for (int x = 0; x < raw.stored.width_px; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double v = std::round(raw.stored.At(x, y, c) * factor);
        if (type == CV_8UC3) m.at<cv::Vec3b>(y, x)[2 - c] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
        else m.at<cv::Vec3w>(y, x)[2 - c] = static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0));
      }
    }
  }
  return m;
}

// `masks`: "colour" where the images' storage is what is tested (no ray casting), "" for the
// default fused masks.
CliRun RunSample(const fs::path& seg, const fs::path& out, const std::string& masks = "colour") {
  return RunCli("run " + (seg / "segment.json").string() + " -o " + out.string() + " --preset fast --threads 2" +
                (masks.empty() ? "" : " --masks " + masks));
}

// The 12-bit run of the sample with the same options (colour masks): fixture.run_extremes_sample.
const fs::path& SampleRun() {
  static const fs::path out = kExtremes / "sample_run";
  if (!fs::exists(out / "dome.exr")) ADD_FAILURE() << "fixture run_extremes_sample not made";
  return out;
}

double RelativeRmsDifference(const skydome::Dome& a, const skydome::Dome& b) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    num += std::pow(double(a.rgb[i]) - b.rgb[i], 2);
    den += std::pow(double(b.rgb[i]), 2);
  }
  return std::sqrt(num / den);
}

// The stored values as float EXR (bit_depth 32, saturation 4095 where the PNG clipped): the same
// relative radiance, the same masks, the same dome to the bit.
TEST(RunExtremes, FloatExrInputGivesTheSameDomeAsThePng) {
  const fs::path seg = RewrittenSample(
      "exr", ".exr", [](const skydome::RawImage& raw, const fs::path& to) { skydome::WriteExr(to, raw.stored); },
      [](json& camera) {
        camera["bit_depth"] = 32;
        camera["saturation"] = 4095;
      });
  const fs::path out = seg / "out";
  const CliRun run = RunSample(seg, out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ExpectPhysicalRun(out);
  for (const char* name : {"dome.exr", "dome_uncorrected.exr", "dome_model.exr"}) {
    EXPECT_TRUE(skydome::ReadDomeExr(out / name).rgb == skydome::ReadDomeExr(SampleRun() / name).rgb) << name;
  }
}

// 8-bit PNG (the 12-bit values x 255 / 4095, the exposure scaled alike): the same sky to the
// coarser quantisation; against the truth no worse than the 12-bit run by more than the bound.
TEST(RunExtremes, EightBitInsteadOfTwelveBit) {
  const double k = 255.0 / 4095.0;
  const fs::path seg = RewrittenSample(
      "png8", ".png", [k](const skydome::RawImage& raw, const fs::path& to) { cv::imwrite(to.string(), ToMat(raw, CV_8UC3, k)); },
      [](json& camera) { camera["bit_depth"] = 8; });
  {
    json m = ReadJsonFile(seg / "segment.json");
    for (json& image : m["images"]) image["exposure_s"] = image["exposure_s"].get<double>() * k;
    std::ofstream(seg / "segment.json") << m.dump(2);
  }
  const fs::path out = seg / "out";
  const CliRun run = RunSample(seg, out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ExpectPhysicalRun(out);
  const double difference = RelativeRmsDifference(skydome::ReadDomeExr(out / "dome.exr"),
                                                   skydome::ReadDomeExr(SampleRun() / "dome.exr"));
  fs::create_directory_symlink(kSample / "truth", seg / "truth");
  const json e8 = Eval(seg, out), e12 = Eval(kSample, SampleRun());
  std::cout << "8-bit: dome vs 12-bit " << difference << "; eval 8-bit " << e8["dome"].dump() << "\n12-bit "
            << e12["dome"].dump() << "\n";
  // Measured 0.081 (the darkest sky pixels, a few DN in 8 bits, change the masks' edges) and
  // 0.0674 against 0.0670.
  EXPECT_LT(difference, 0.15);
  EXPECT_LT(e8["dome"]["rmse_rel_observed"].get<double>(), e12["dome"]["rmse_rel_observed"].get<double>() + 0.02);
}

// Every stored value at full scale, or zero: nothing is known of the sky. Exit 1, report.json
// saying why, no dome. Saturated pixels are never sky; black ones the fused masks may take as sky
// where the geometry sees open sky, and then no model has light: "no usable sky model" (before
// this was caught, a dome of zeros was written with exit 0).
TEST(RunExtremes, FullySaturatedOrBlackImagesExitOneWithAReport) {
  for (const double value : {4095.0, 0.0}) {
    const std::string name = value > 0 ? "saturated" : "black";
    const fs::path seg = RewrittenSample(
        name, ".png",
        [value](const skydome::RawImage& raw, const fs::path& to) {
          skydome::RawImage flat = raw;
          std::fill(flat.stored.rgb.begin(), flat.stored.rgb.end(), static_cast<float>(value));
          cv::imwrite(to.string(), ToMat(flat, CV_16UC3, 1.0));
        },
        [](json&) {});
    const fs::path out = seg / "out";
    const CliRun run = RunSample(seg, out, "");
    EXPECT_EQ(run.exit_code, 1) << name << ": " << run.output;
    ASSERT_TRUE(fs::exists(out / "report.json")) << name;
    const json r = ReadJsonFile(out / "report.json");
    const std::string failure = r["failure"].get<std::string>();
    std::cout << name << ": " << failure << "\n";
    EXPECT_EQ(r["status"], "failed") << name;
    EXPECT_TRUE(Has(failure, value > 0 ? "no sky pixel" : "no usable sky model")) << failure;
    EXPECT_TRUE(Has(run.output, failure.substr(0, 30))) << run.output;
    EXPECT_FALSE(fs::exists(out / "dome.exr")) << name;
    for (const json& image : r["images"]) {
      if (value > 0) EXPECT_EQ(image["sky_pixels"], 0) << name;
      if (value > 0) EXPECT_EQ(image["overexposed_pixels"], 480 * 360) << name;
    }
  }
}

}  // namespace
