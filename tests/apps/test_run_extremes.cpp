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
}

// `skydome eval`'s measures of a run against its segment's truth.
json Eval(const fs::path& segment, const fs::path& out) {
  const CliRun run = RunCli("eval --truth " + (segment / "truth").string() + " --result " + out.string() + " --json");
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
  // The lidar in UTM 60S: northings just under 1e7 m (LAS 1.4 header: max Y at byte 195, min Y 203).
  std::ifstream las(seg / "lidar" / "segment.las", std::ios::binary);
  std::string header(375, '\0');
  las.read(header.data(), static_cast<std::streamsize>(header.size()));
  EXPECT_GT(LasDouble(header, 203), 9.9999e6);
  EXPECT_LT(LasDouble(header, 195), 1.0e7);
  EXPECT_EQ(r["masks"]["used"], "fused");
  EXPECT_GT(r["geometry"]["points"].get<long long>(), 10000);
  // The street crosses longitude 180: its images lie on both sides of it.
  const json manifest = ReadJsonFile(seg / "segment.json");
  const skydome::EnuFrame frame({manifest["origin"]["lat"], manifest["origin"]["lon"], manifest["origin"]["height"]});
  int east = 0, west = 0;
  for (const json& image : manifest["images"]) {
    const std::vector<double> p = image["position"].get<std::vector<double>>();
    const double lon = frame.GeodeticFromEnu(Eigen::Vector3d(p[0], p[1], p[2])).lon_deg;
    (lon > 0 ? east : west) += 1;
  }
  std::cout << "images east of 180: " << east << ", west: " << west << "\n";
  const json e = Eval(seg, out);
  std::cout << "equator: " << e.dump() << "\n";
  EXPECT_LT(e["mask"]["error_rate"].get<double>(), 0.15);
  EXPECT_LT(e["dome"]["rmse_rel_observed"].get<double>(), 0.3);
}

TEST(RunExtremes, PolarDayWithTheSunLowInTheNorthAtMidnight) {
  RequireExtremes("polar");
  const fs::path seg = kExtremes / "polar", out = kExtremes / "polar_run";
  ExpectPhysicalRun(out);
  const json r = ReadJsonFile(out / "report.json");
  EXPECT_NEAR(r["sun"]["zenith_deg"].get<double>(), 90 - 11.7, 0.5);
  const json e = Eval(seg, out);
  std::cout << "polar day: " << e.dump() << "\n";
  EXPECT_LT(e["mask"]["error_rate"].get<double>(), 0.15);
  EXPECT_LT(e["dome"]["rmse_rel_observed"].get<double>(), 0.3);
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
  for (const json& image : ReadJsonFile(kSample / "segment.json")["images"]) {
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

CliRun RunSample(const fs::path& seg, const fs::path& out) {
  return RunCli("run " + (seg / "segment.json").string() + " -o " + out.string() + " --preset fast --threads 2");
}

// The 12-bit run of the sample with the same options, once per test process.
const fs::path& SampleRun() {
  static const fs::path out = [] {
    const fs::path o = skydome::test::ScratchDir() / "sample_12bit";
    const CliRun run = RunSample(kSample, o);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return o;
  }();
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
  EXPECT_LT(difference, 0.1);
  EXPECT_LT(e8["dome"]["rmse_rel_observed"].get<double>(), e12["dome"]["rmse_rel_observed"].get<double>() + 0.05);
}

// Every stored value at full scale, or zero: nothing is known of the sky. Exit 1, report.json
// saying why, no dome.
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
    const CliRun run = RunSample(seg, out);
    EXPECT_EQ(run.exit_code, 1) << name << ": " << run.output;
    ASSERT_TRUE(fs::exists(out / "report.json")) << name;
    const json r = ReadJsonFile(out / "report.json");
    std::cout << name << ": " << r["failure"] << "\n";
    EXPECT_EQ(r["status"], "failed") << name;
    EXPECT_TRUE(Has(r["failure"].get<std::string>(), "no sky pixel")) << r["failure"];
    EXPECT_FALSE(fs::exists(out / "dome.exr")) << name;
    for (const json& image : r["images"]) {
      EXPECT_EQ(image["sky_pixels"], 0) << name;
      if (value > 0) EXPECT_EQ(image["overexposed_pixels"], 480 * 360) << name;
    }
  }
}

}  // namespace
