// `skydome run` as a user runs it, on the synthetic small clear segment (fixture synth_clear_small)
// and the runs of it made by the fixtures run_clear_small (--threads 1) and run_clear_small_t2
// (--threads 2): the contract's outputs, their grids and headers, the dome against the truth, the
// exit codes of bad input, of a segment without sky and of a garbage image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <utility>

#include "apps/cli_run.hpp"
#include "apps/edited_segment.hpp"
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
using skydome::test::Has;
using skydome::test::RunCli;

const fs::path kSegment = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "clear_small";
const fs::path kRun = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "run_clear_small";
const fs::path kRunT2 = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "run_clear_small_t2";
constexpr double kPi = std::numbers::pi;
// Measured 0.898 (0.871 before the synth fixes of main f89b69f) with the provisional colour masks
// (docs/pipeline.md): walls taken as sky darken the low sky. It is to come down with the tuned and
// fused masks; the bound only guards against worse.
constexpr double kCorrectedRmseBound = 0.97;

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

json ReadJson(const fs::path& p) { return json::parse(Slurp(p)); }

void RequireRun() {
  if (!fs::exists(kRun / "report.json")) GTEST_FAIL() << "fixture run_clear_small not made";
}

TEST(RunCommand, WritesEveryOutputOfTheContract) {
  RequireRun();
  for (const char* name : {"dome.exr", "dome_model.exr", "dome_uncorrected.exr", "coverage.exr",
                           "report.json"}) {
    EXPECT_TRUE(fs::is_regular_file(kRun / name)) << name;
  }
  for (const auto& entry : fs::directory_iterator(kRun)) {
    EXPECT_NE(entry.path().filename().string().rfind(".partial-", 0), 0u) << entry.path();
  }
}

TEST(RunCommand, DomesAreOnTheGridFiniteNonNegativeAndZeroBelowTheHorizon) {
  RequireRun();
  for (const char* name : {"dome.exr", "dome_model.exr", "dome_uncorrected.exr"}) {
    const skydome::Dome dome = skydome::ReadDomeExr(kRun / name);
    ASSERT_EQ(dome.grid.width_px, 1024) << name;
    ASSERT_EQ(dome.grid.height_px, 512) << name;
    double upper = 0;
    for (int y = 0; y < dome.grid.height_px; ++y) {
      const bool below = dome.grid.LatitudeRad(y) < 0;
      for (int x = 0; x < dome.grid.width_px; ++x) {
        const Eigen::Vector3f v = dome.At(x, y);
        ASSERT_TRUE(v.allFinite()) << name << " " << x << " " << y;
        ASSERT_GE(v.minCoeff(), 0.0f) << name << " " << x << " " << y;
        if (below) ASSERT_EQ(v.maxCoeff(), 0.0f) << name << " " << x << " " << y;
        if (!below) upper += v.sum();
      }
    }
    EXPECT_GT(upper, 0) << name;
    const skydome::ExrAttributes a = skydome::ReadExrAttributes(kRun / name);
    EXPECT_EQ(std::get<skydome::ExrEnvmap>(a.at("envmap")), skydome::ExrEnvmap::kLatLong) << name;
  }
  int w = 0, h = 0;
  const std::vector<float> coverage = skydome::ReadExrChannel(kRun / "coverage.exr", "Y", &w, &h);
  EXPECT_EQ(w, 1024);
  EXPECT_EQ(h, 512);
  std::size_t covered = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float c = coverage[y * w + x];
      ASSERT_TRUE(std::isfinite(c) && c >= 0);
      if (y > (h - 1) / 2) ASSERT_EQ(c, 0.0f);
      covered += c > 0;
    }
  }
  EXPECT_GT(covered, 1000u);
}

TEST(RunCommand, HeaderSunIsSpaAtTheSegmentsOriginAndTime) {
  RequireRun();
  const json manifest = ReadJson(kSegment / "segment.json");
  const skydome::Geodetic origin{manifest["origin"]["lat"], manifest["origin"]["lon"],
                                 manifest["origin"]["height"]};
  const skydome::SolarPosition sun =
      skydome::ComputeSolarPosition(skydome::ParseIso8601(manifest["time"].get<std::string>()), origin);
  const skydome::ExrAttributes a = skydome::ReadExrAttributes(kRun / "dome.exr");
  EXPECT_NEAR(std::get<double>(a.at("sunZenithDeg")), sun.zenith_deg, 1e-9);
  EXPECT_NEAR(std::get<double>(a.at("sunAzimuthDeg")), sun.azimuth_deg, 1e-9);
  // The direction by the contract's convention, written here again: azimuth from north, clockwise.
  const double z = sun.zenith_deg * kPi / 180, az = sun.azimuth_deg * kPi / 180;
  const Eigen::Vector3d want(std::sin(z) * std::sin(az), std::sin(z) * std::cos(az), std::cos(z));
  EXPECT_LT((std::get<Eigen::Vector3d>(a.at("sunDirectionEnu")) - want).norm(), 1e-9);
  const Eigen::Vector3d llh = std::get<Eigen::Vector3d>(a.at("originLatLonHeight"));
  EXPECT_EQ(llh.x(), origin.lat_deg);
  EXPECT_EQ(llh.y(), origin.lon_deg);
  EXPECT_EQ(llh.z(), origin.height_m);
  EXPECT_EQ(std::get<std::string>(a.at("timeUtc")), "2011-07-19T09:12:31.000Z");
  EXPECT_TRUE(Has(std::get<std::string>(a.at("units")), "DN / (white_balance * exposure_s * gain * flat_field)"));
  const std::string model = std::get<std::string>(a.at("skyModel"));
  EXPECT_TRUE(model == "perez" || model.rfind("cie:", 0) == 0 || model == "cie_overcast" || model == "uniform") << model;
  EXPECT_FALSE(std::get<std::vector<float>>(a.at("skyModelParametersR")).empty());
  EXPECT_FALSE(std::get<std::vector<float>>(a.at("skyModelParametersB")).empty());
}

// The truth at latitude `lat`, longitude `lon` (the contract's lat-long convention): its nearest
// pixel, since the run's dome (512 rows) is finer than the small segment's truth (256 rows).
double TruthAt(const skydome::Dome& truth, double lat, double lon, int c) {
  const int w = truth.grid.width_px, h = truth.grid.height_px;
  const int x = std::clamp(static_cast<int>(std::lround((kPi - lon) / (2 * kPi) * (w - 1))), 0, w - 1);
  const int y = std::clamp(static_cast<int>(std::lround((kPi / 2 - lat) / kPi * (h - 1))), 0, h - 1);
  return truth.rgb[3 * (static_cast<std::size_t>(y) * w + x) + c];
}

// The contract's measure: sqrt(sum w |D f - T|^2 / sum w |T|^2) over the observed directions
// (coverage > 0) above the horizon and more than 3 deg from the sun, w = cos(latitude).
double RelativeRmseObserved(const fs::path& dome_file) {
  const json truth = ReadJson(kSegment / "truth" / "truth.json");
  const std::vector<double> f = truth["relative_to_truth"].get<std::vector<double>>();
  const skydome::Dome dome = skydome::ReadDomeExr(dome_file);
  const skydome::Dome truth_dome = skydome::ReadDomeExr(kSegment / "truth" / "dome.exr");
  int w = 0, h = 0;
  const std::vector<float> coverage = skydome::ReadExrChannel(kRun / "coverage.exr", "Y", &w, &h);
  const std::vector<double> s = truth["sun"]["direction_enu"].get<std::vector<double>>();
  const Eigen::Vector3d sun(s[0], s[1], s[2]);
  double num = 0, den = 0;
  for (int y = 0; y < h; ++y) {
    const double lat = kPi / 2 - kPi * y / (h - 1);
    if (lat < 0) continue;
    for (int x = 0; x < w; ++x) {
      if (!(coverage[y * w + x] > 0)) continue;
      const double lon = kPi - 2 * kPi * x / (w - 1);
      // EXR (sin lon cos lat, sin lat, cos lon cos lat) = (-east, up, north).
      const Eigen::Vector3d d(-std::sin(lon) * std::cos(lat), std::cos(lon) * std::cos(lat), std::sin(lat));
      if (std::acos(std::clamp(d.dot(sun.normalized()), -1.0, 1.0)) < 3 * kPi / 180) continue;
      const double weight = std::cos(lat);
      for (int c = 0; c < 3; ++c) {
        const double t = TruthAt(truth_dome, lat, lon, c);
        const double e = dome.rgb[3 * (y * w + x) + c] * f[c] - t;
        num += weight * e * e;
        den += weight * t * t;
      }
    }
  }
  return std::sqrt(num / den);
}

TEST(RunCommand, CorrectedDomeIsCloseToTheTruthWhereObserved) {
  RequireRun();
  const double corrected = RelativeRmseObserved(kRun / "dome.exr");
  const double uncorrected = RelativeRmseObserved(kRun / "dome_uncorrected.exr");
  RecordProperty("rmse_rel_observed_corrected", std::to_string(corrected));
  RecordProperty("rmse_rel_observed_uncorrected", std::to_string(uncorrected));
  std::cout << "relative RMSE over observed directions: corrected " << corrected
            << ", uncorrected " << uncorrected << "\n";
  EXPECT_LT(corrected, kCorrectedRmseBound);
}

// Near the zenith the up-looking cameras see open sky with few walls: there the aggregated dome
// before veil correction, in the contract's units times relative_to_truth, is the truth's radiance
// up to the images' veil. (The corrected dome also carries the model's error, measured in
// docs/results.md.)
TEST(RunCommand, DomeHasTheTruthsUnitsNearTheZenith) {
  RequireRun();
  const json truth = ReadJson(kSegment / "truth" / "truth.json");
  const std::vector<double> f = truth["relative_to_truth"].get<std::vector<double>>();
  const skydome::Dome dome = skydome::ReadDomeExr(kRun / "dome_uncorrected.exr");
  const skydome::Dome truth_dome = skydome::ReadDomeExr(kSegment / "truth" / "dome.exr");
  int w = 0, h = 0;
  const std::vector<float> coverage = skydome::ReadExrChannel(kRun / "coverage.exr", "Y", &w, &h);
  for (int c = 0; c < 3; ++c) {
    std::vector<double> ratio;
    for (int y = 0; y < h; ++y) {
      if (90.0 * y / ((h - 1) / 2.0) > 30.0) break;  // zenith angle of row y
      for (int x = 0; x < w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        const double lat = kPi / 2 - kPi * y / (h - 1), lon = kPi - 2 * kPi * x / (w - 1);
        if (coverage[i] > 0) ratio.push_back(dome.rgb[3 * i + c] * f[c] / TruthAt(truth_dome, lat, lon, c));
      }
    }
    ASSERT_GT(ratio.size(), 1000u);
    std::nth_element(ratio.begin(), ratio.begin() + ratio.size() / 2, ratio.end());
    const double median = ratio[ratio.size() / 2];
    std::cout << "channel " << c << ": median dome / truth within 30 deg of the zenith " << median << "\n";
    // Measured 1.001..1.005 (1.05..1.13 on the fixture before main f89b69f, whose veil was
    // larger: it is not corrected here, no blue sky being found).
    EXPECT_GT(median, 0.9) << c;
    EXPECT_LT(median, 1.15) << c;
  }
}

TEST(RunCommand, MasksHaveTheImageSizesAndTheDocumentedValues) {
  RequireRun();
  const json manifest = ReadJson(kSegment / "segment.json");
  for (const json& image : manifest["images"]) {
    fs::path mask = kRun / "masks" / image["file"].get<std::string>();
    mask.replace_extension(".png");
    ASSERT_TRUE(fs::exists(mask)) << mask;
    const skydome::RawImage raw = skydome::ReadImage(mask);
    const json camera = manifest["cameras"][image["camera"].get<std::string>()];
    EXPECT_EQ(raw.stored.width_px, camera["width"].get<int>());
    EXPECT_EQ(raw.stored.height_px, camera["height"].get<int>());
    EXPECT_EQ(raw.stored_type, skydome::StoredType::kUint8);
    EXPECT_EQ(raw.file_channels, 1);
    for (std::size_t i = 0; i < raw.stored.PixelCount(); ++i) {
      const float v = raw.stored.rgb[3 * i];
      // 0 not sky, 1 cloud, 2 blue sky, 3 sky not measured (fused masks: the bloom under open sky).
      ASSERT_TRUE(v == 0 || v == 1 || v == 2 || v == 3) << mask << " pixel " << i << ": " << v;
    }
  }
}

TEST(RunCommand, ReportHasTheContractsKeys) {
  RequireRun();
  const json r = ReadJson(kRun / "report.json");
  for (const char* key : {"version", "status", "sun", "model", "images", "timings_ms", "preset",
                          "threads", "warnings", "outputs", "masks", "dome", "units"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  EXPECT_EQ(r["status"], "ok");
  EXPECT_EQ(r["preset"], "balanced");
  EXPECT_EQ(r["threads"], 1);
  for (const char* key : {"zenith_deg", "azimuth_deg", "direction_enu", "time_utc"}) {
    EXPECT_TRUE(r["sun"].contains(key)) << key;
  }
  for (const char* key : {"name", "channels", "reason", "parameter_names"}) {
    EXPECT_TRUE(r["model"].contains(key)) << key;
  }
  for (const char* c : {"R", "G", "B"}) {
    for (const char* key : {"parameters", "standard_deviations", "covariance", "rms_relative"}) {
      EXPECT_TRUE(r["model"]["channels"][c].contains(key)) << c << " " << key;
    }
  }
  for (const char* stage : {"manifest", "sun", "images", "fit", "veil", "aggregate", "write"}) {
    EXPECT_TRUE(r["timings_ms"].contains(stage)) << stage;
  }
  // A clear segment keeps the clear set under fused masks too; the reason says why.
  EXPECT_EQ(r["masks"]["colour_regime"]["name"], "clear");
  EXPECT_TRUE(Has(r["masks"]["colour_regime"]["reason"].get<std::string>(), "clear regime"));
  ASSERT_TRUE(r["seams"].is_object());
  for (const char* which : {"uncorrected", "corrected"}) {
    ASSERT_TRUE(r["seams"][which].is_object()) << which;  // the six cameras overlap
    const double seam = r["seams"][which]["rms_relative"].get<double>();
    EXPECT_TRUE(std::isfinite(seam) && seam >= 0) << which;
    EXPECT_GT(r["seams"][which]["pixels"].get<long long>(), 0) << which;
  }
  EXPECT_EQ(ReadJson(kRunT2 / "report.json")["seams"], r["seams"]);  // same for 2 threads
  const json truth = ReadJson(kSegment / "truth" / "truth.json");
  ASSERT_EQ(r["images"].size(), truth["images"].size());
  for (std::size_t i = 0; i < r["images"].size(); ++i) {
    const json& image = r["images"][i];
    for (const char* key : {"file", "reliable", "sun_angle_to_axis_deg", "veil", "sky_pixels",
                            "blue_sky_pixels", "overexposed_pixels", "warnings", "mask"}) {
      EXPECT_TRUE(image.contains(key)) << key;
    }
    for (const char* key : {"offset", "standard_error", "applied"}) {
      EXPECT_TRUE(image["veil"].contains(key)) << key;
    }
    // The synthesiser's own figure of the sun's angle to the axis, from the true pose: the given
    // pose differs by the INS errors (a fraction of a degree).
    EXPECT_NEAR(image["sun_angle_to_axis_deg"].get<double>(),
                truth["images"][i]["sun_angle_to_axis_deg"].get<double>(), 1.0) << i;
    EXPECT_EQ(image["reliable"].get<bool>(), image["sun_angle_to_axis_deg"].get<double>() > 90) << i;
    EXPECT_EQ(image["mask"].get<std::string>(),
              fs::path("masks" / fs::path(image["file"].get<std::string>())).replace_extension(".png").generic_string());
  }
}

TEST(RunCommand, OneAndTwoThreadsGiveTheSameBytes) {
  RequireRun();
  ASSERT_TRUE(fs::exists(kRunT2 / "dome.exr")) << "fixture run_clear_small_t2 not made";
  for (const char* name : {"dome.exr", "dome_model.exr", "dome_uncorrected.exr", "coverage.exr"}) {
    EXPECT_TRUE(Slurp(kRun / name) == Slurp(kRunT2 / name)) << name;
  }
  EXPECT_EQ(ReadJson(kRunT2 / "report.json")["threads"], 2);
}

// A scratch copy of the fixture's segment whose manifest is `edit`ed; images and calibration are
// linked, not copied.
fs::path EditedSegment(const std::string& name, const std::function<void(json&)>& edit) {
  return skydome::test::EditedSegment(kSegment, name, edit);
}

TEST(RunCommand, BadManifestExitsTwoNamingTheKeyAndWritesNothing) {
  if (!fs::exists(kSegment / "segment.json")) GTEST_FAIL() << "fixture not made";
  const fs::path seg = EditedSegment("bad_manifest", [](json& m) { m.erase("origin"); });
  const fs::path out = seg / "out";
  const CliRun run = RunCli("run " + (seg / "segment.json").string() + " -o " + out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Has(run.output, "origin")) << run.output;
  EXPECT_FALSE(fs::exists(out));

  const fs::path seg2 = EditedSegment("bad_rotation", [](json& m) {
    m["images"][2]["rotation_wxyz"] = json::array({2.0, 0.0, 0.0, 0.0});
  });
  const CliRun run2 = RunCli("run " + (seg2 / "segment.json").string() + " -o " + out.string());
  EXPECT_EQ(run2.exit_code, 2) << run2.output;
  EXPECT_TRUE(Has(run2.output, "images[2]") && Has(run2.output, "rotation_wxyz")) << run2.output;
  EXPECT_FALSE(fs::exists(out));

  // An image whose size is not its camera's, and a missing image: exit 2 naming the entry.
  const fs::path seg3 = EditedSegment("bad_size", [](json& m) {
    const std::string camera = m["images"][1]["camera"];
    m["cameras"][camera]["width"] = 320;
  });
  const CliRun run3 = RunCli("run " + (seg3 / "segment.json").string() + " -o " + out.string());
  EXPECT_EQ(run3.exit_code, 2) << run3.output;
  EXPECT_TRUE(Has(run3.output, "images[1].file") && Has(run3.output, "640 x 480")) << run3.output;
  EXPECT_FALSE(fs::exists(out));
  const fs::path seg4 = EditedSegment("missing_image", [](json& m) { m["images"][3]["file"] = "images/nowhere.png"; });
  const CliRun run4 = RunCli("run " + (seg4 / "segment.json").string() + " -o " + out.string());
  EXPECT_EQ(run4.exit_code, 2) << run4.output;
  EXPECT_TRUE(Has(run4.output, "images[3].file") && Has(run4.output, "nowhere.png")) << run4.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunCommand, BadOptionsExitTwoListingTheValidValues) {
  if (!fs::exists(kSegment / "segment.json")) GTEST_FAIL() << "fixture not made";
  const fs::path out = skydome::test::ScratchDir() / "bad_options";
  const std::string seg = (kSegment / "segment.json").string();
  // Each bad option, and the list of valid values its message must give ("" where none is listed).
  const std::pair<const char*, const char*> cases[] = {
      {"--preset quick", "fast, balanced, accurate"}, {"--masks geometry", "colour, fused"},
      {"--threads -2", ""},                          {"--coarse-step 0", "1..32"},
      {"--rays-per-pixel 3", "1, 4, 9"},             {"--fit-starts some", "all, clear"},
      {"--fit-per-cell 0", "1..4096"},              {"--lidar-voxel 2", "0..1 m"},
      {"--lidar-voxel -0.5", "0..1 m"},           {"--image-downsample 0", "1..8"},
      {"--image-downsample 9", "1..8"},          {"--image-downsample half", "auto or an integer in 1..8"},
      {"--fill-scale mean", "observed, none"},       {"--fill-blend inside", "both, outside, adaptive"},
      {"--overlap-scale 1.5", "0..1"},
      {"--overlap-scale -0.1", "0..1"},           {"--sky-edge-ramp 17", "0..16"},
      {"--sky-edge-ramp -1", "0..16"},            {"--fit-bags-start whole", "fit, starts"},
  };
  for (const auto& [option, valid] : cases) {
    const CliRun bad = RunCli("run " + seg + " -o " + out.string() + " " + option);
    EXPECT_EQ(bad.exit_code, 2) << option << ": " << bad.output;
    EXPECT_TRUE(Has(bad.output, valid)) << option << ": " << bad.output;
  }
  CliRun run = RunCli("run " + seg);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunCommand, NoSkyInAnyImageExitsOneWithAReport) {
  if (!fs::exists(kSegment / "segment.json")) GTEST_FAIL() << "fixture not made";
  // Every camera turned to look straight down (180 deg about east): no ray above the horizon.
  const fs::path seg = EditedSegment("no_sky", [](json& m) {
    for (json& image : m["images"]) image["rotation_wxyz"] = json::array({0.0, 1.0, 0.0, 0.0});
  });
  const fs::path out = seg / "out";
  // An earlier run's dome and a user's file in OUT: the failed run removes the one, keeps the other.
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine";
  std::ofstream(out / "dome.exr") << "an earlier dome";
  const CliRun run = RunCli("run " + (seg / "segment.json").string() + " -o " + out.string() + " --masks colour");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(Slurp(out / "notes.txt"), "mine");
  EXPECT_TRUE(Has(run.output, "no sky pixel")) << run.output;
  ASSERT_TRUE(fs::exists(out / "report.json"));
  const json r = ReadJson(out / "report.json");
  EXPECT_EQ(r["status"], "failed");
  EXPECT_TRUE(Has(r["failure"].get<std::string>(), "no sky pixel")) << r["failure"];
  EXPECT_FALSE(fs::exists(out / "dome.exr"));
  EXPECT_FALSE(fs::exists(out / "coverage.exr"));
  for (const json& image : r["images"]) EXPECT_EQ(image["sky_pixels"], 0);
}

TEST(RunCommand, ImagesLookingDownCastNoGeometryRays) {
  if (!fs::exists(kSegment / "segment.json")) GTEST_FAIL() << "fixture not made";
  const fs::path seg = EditedSegment("no_sky_fused", [](json& m) {
    for (json& image : m["images"]) image["rotation_wxyz"] = json::array({0.0, 1.0, 0.0, 0.0});
  });
  // Below-horizon pixels cast too, so that only the no-sky-in-view test can save their rays:
  // all 6 x 640 x 480 pixels, one ray each (balanced).
  const fs::path out = seg / "out";
  const CliRun run = RunCli("run " + (seg / "segment.json").string() + " -o " + out.string() +
                            " --masks fused --cast-below-horizon");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const json r = ReadJson(out / "report.json");
  EXPECT_EQ(r["geometry"]["images_no_sky_in_view"].get<int>(), 6);
  EXPECT_EQ(r["geometry"]["rays"].get<long long>(), 0);
  EXPECT_EQ(r["geometry"]["rays_saved"]["no_sky_in_view"].get<long long>(), 6LL * 640 * 480);
  EXPECT_EQ(r["geometry"]["rays_saved"]["below_horizon"].get<long long>(), 0);
  for (const json& image : r["images"]) EXPECT_TRUE(image["no_sky_in_view"].get<bool>());
}

TEST(RunCommand, NightExitsOneWithAReportThatSaysWhy) {
  if (!fs::exists(kSegment / "segment.json")) GTEST_FAIL() << "fixture not made";
  // Paris, 01:30 local time in July: the sun is about 17 deg below the horizon (NOAA's tables).
  const fs::path seg = EditedSegment("night", [](json& m) {
    m["time"] = "2011-07-19T23:30:00Z";
    for (json& image : m["images"]) image["time"] = "2011-07-19T23:30:00Z";
  });
  const fs::path out = seg / "out";
  const CliRun run = RunCli("run " + (seg / "segment.json").string() + " -o " + out.string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(Has(run.output, "night")) << run.output;
  const json r = ReadJson(out / "report.json");
  EXPECT_EQ(r["status"], "failed");
  EXPECT_TRUE(Has(r["failure"].get<std::string>(), "below the horizon")) << r["failure"];
  EXPECT_GT(r["sun"]["zenith_deg"].get<double>(), 96.0);
  EXPECT_FALSE(fs::exists(out / "dome.exr"));
}

TEST(RunCommand, GarbageImageIsSkippedWithAWarning) {
  if (!fs::exists(kSegment / "segment.json")) GTEST_FAIL() << "fixture not made";
  const fs::path seg = EditedSegment("garbage", [](json&) {});
  const json manifest = ReadJson(seg / "segment.json");
  const std::string bad = manifest["images"][0]["file"];
  fs::remove(seg / bad);
  std::ofstream(seg / bad, std::ios::binary) << "this is not a PNG file at all";
  const fs::path out = seg / "out";
  const CliRun run = RunCli("run " + (seg / "segment.json").string() + " -o " + out.string() +
                            " --preset fast --masks colour");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const json r = ReadJson(out / "report.json");
  EXPECT_EQ(r["status"], "ok");
  EXPECT_FALSE(r["images"][0]["processed"].get<bool>());
  ASSERT_FALSE(r["images"][0]["warnings"].empty());
  EXPECT_TRUE(Has(r["images"][0]["warnings"][0].get<std::string>(), "skipped")) << r["images"][0];
  EXPECT_TRUE(r["images"][1]["processed"].get<bool>());
  EXPECT_TRUE(fs::exists(out / "dome.exr"));
  EXPECT_EQ(skydome::ReadDomeExr(out / "dome.exr").grid.height_px, 512);  // every preset's
  fs::path mask = out / "masks" / bad;
  EXPECT_FALSE(fs::exists(mask.replace_extension(".png")));
}

TEST(RunCommand, AllImagesUnreadableExitsOneWithAReport) {
  if (!fs::exists(kSegment / "segment.json")) GTEST_FAIL() << "fixture not made";
  const fs::path seg = EditedSegment("all_garbage", [](json&) {});
  for (const auto& e : fs::directory_iterator(seg / "images")) {
    const fs::path p = e.path();
    fs::remove(p);
    std::ofstream(p, std::ios::binary) << "garbage";
  }
  const fs::path out = seg / "out";
  const CliRun run = RunCli("run " + (seg / "segment.json").string() + " -o " + out.string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const json r = ReadJson(out / "report.json");
  EXPECT_EQ(r["status"], "failed");
  EXPECT_TRUE(Has(r["failure"].get<std::string>(), "no image could be read")) << r["failure"];
}

TEST(RunCommand, FusedMasksUseTheGeometryByDefault) {
  RequireRun();
  // The fixture lists geometry, so the default is fused (CONTRACT.md, docs/geometry_masks.md).
  const json r = ReadJson(kRun / "report.json");
  EXPECT_EQ(r["masks"]["requested"], "fused");
  EXPECT_EQ(r["masks"]["used"], "fused");
  EXPECT_EQ(r["geometry"]["sources"], "both");
  EXPECT_GT(r["geometry"]["points"].get<long long>(), 100000);
  EXPECT_GT(r["geometry"]["triangles"].get<long long>(), 100);
  // 6 images of 640 x 480, a ray per pixel above the horizon: about a million rays, of which the
  // coarse-to-fine casting (balanced: step 4) casts a part and copies the others' hits.
  const long long rays = r["geometry"]["rays"].get<long long>();
  const json& saved = r["geometry"]["rays_saved"];
  EXPECT_GT(rays + saved["coarse_to_fine"].get<long long>(), 500000);
  EXPECT_GT(saved["coarse_to_fine"].get<long long>(), rays / 2);
  // The cameras looking sideways see the street below the horizon: not cast.
  EXPECT_GT(saved["below_horizon"].get<long long>(), 100000);
  EXPECT_EQ(saved["no_sky_in_view"].get<long long>(), 0);
  EXPECT_EQ(r["geometry"]["images_no_sky_in_view"].get<int>(), 0);
  EXPECT_EQ(r["knobs"]["coarse_step"].get<int>(), 4);
  EXPECT_EQ(r["knobs"]["rays_per_pixel"].get<int>(), 1);
  // Balanced casts 4 sub-rays again at the solidity boundaries: a part of the rays, 4 per pixel.
  EXPECT_TRUE(r["knobs"]["edge_rays"].get<bool>());
  const long long edge_rays = r["geometry"]["rays_edge"].get<long long>();
  EXPECT_GT(edge_rays, 0);
  EXPECT_LT(edge_rays, rays / 2);
  EXPECT_EQ(edge_rays % 4, 0);
  EXPECT_FALSE(r["knobs"]["cast_below_horizon"].get<bool>());
  // The street's ground and the walls' lowest metre or so lie below every camera's horizon
  // (cameras 2.5 m up): a good part of the lidar gets no disc, but never all of it.
  EXPECT_FALSE(r["knobs"]["discs_out_of_reach"].get<bool>());
  EXPECT_TRUE(r["knobs"]["unknown_growth"].get<bool>());  // every preset grows the sky into the unknown
  EXPECT_TRUE(r["knobs"]["unknown_growth_dim"].get<bool>());  // on by default since session 13
  EXPECT_TRUE(r["knobs"]["pale_cloud"].get<bool>());          // on by default since session 13
  EXPECT_EQ(r["knobs"]["pale_cloud_depth_px"].get<int>(), 10);
  EXPECT_DOUBLE_EQ(r["knobs"]["pale_cloud_max_warmth"].get<double>(), 0.20);
  EXPECT_TRUE(r["knobs"]["growth_pale"].get<bool>());
  EXPECT_TRUE(r["knobs"]["growth_pale_band"].get<bool>());      // on by default since session 15
  EXPECT_TRUE(r["knobs"]["dark_blue_with_lidar"].get<bool>());  // on by default since session 15
  EXPECT_TRUE(r["knobs"]["sky_ring"].get<bool>());              // on by default since session 16
  EXPECT_TRUE(r["knobs"]["sky_ring_margin"].get<bool>());
  EXPECT_FALSE(r["knobs"]["sky_ring_measured"].get<bool>());
  EXPECT_DOUBLE_EQ(r["knobs"]["sky_ring_max_step"].get<double>(), 0.3);
  EXPECT_TRUE(r["knobs"]["thin_dark_lines"].get<bool>());  // on by default since session 17
  EXPECT_DOUBLE_EQ(r["knobs"]["thin_dark_min_contrast"].get<double>(), 0.25);
  EXPECT_TRUE(r["knobs"]["margin_growth"].get<bool>());        // on by default since session 17
  EXPECT_TRUE(r["knobs"]["margin_growth_bloom"].get<bool>());
  EXPECT_FALSE(r["knobs"]["sky_speckles"].get<bool>());        // session 17's speckles: off
  EXPECT_EQ(r["knobs"]["sky_speckles_max_px"].get<int>(), 4);
  EXPECT_TRUE(r["knobs"]["solid_edge_growth"].get<bool>());  // session 18's silhouette overhang: on
  EXPECT_EQ(r["knobs"]["solid_edge_max_depth_px"].get<int>(), 8);
  EXPECT_TRUE(r["knobs"]["city_bloom_needs_source"].get<bool>());
  EXPECT_TRUE(r["knobs"]["unobserved_with_city"].get<bool>());  // on by default since session 10
  EXPECT_EQ(r["knobs"]["unobserved_city_allowance_m"].get<double>(), 20.0);
  EXPECT_TRUE(r["knobs"]["unscanned_city_band"].get<bool>());  // on by default since session 12
  EXPECT_EQ(r["knobs"]["unscanned_city_band_m"].get<double>(), 1.0);
  EXPECT_TRUE(r["knobs"]["volume_hulls"].get<bool>());  // on by default since session 16
  EXPECT_TRUE(r["knobs"]["margin_colour_sky_city"].get<bool>());  // on by default since session 16
  EXPECT_TRUE(r["knobs"]["growth_city"].get<bool>());             // on by default since session 16
  EXPECT_EQ(r["knobs"]["volume_hull_tolerance_m"].get<double>(), 0.1);
  EXPECT_TRUE(r["knobs"]["city_bloom_clipped_sky"].get<bool>());
  EXPECT_TRUE(r["knobs"]["city_dark_blue_sky"].get<bool>());
  EXPECT_EQ(r["knobs"]["fill_blend"], "adaptive");
  EXPECT_EQ(r["knobs"]["overlap_scale"].get<double>(), 0.05);  // balanced weighs the overlaps
  EXPECT_EQ(r["knobs"]["sky_edge_ramp"].get<int>(), 0);
  EXPECT_EQ(r["knobs"]["fit_bags"].get<int>(), 4);  // balanced bags its Perez fits since session 13
  EXPECT_EQ(r["knobs"]["fit_bags_start"].get<std::string>(), "starts");  // session 17: --fit-bags-start fit is an option
  EXPECT_FALSE(r["knobs"]["select_bags"].get<bool>());  // session 15's bag-scored selection: off
  // A Perez sky is the mean of 4 bags, a CIE or uniform one has none.
  EXPECT_EQ(r["model"]["fit_bags"].get<int>(), r["model"]["name"] == "perez" ? 4 : 0);
  EXPECT_EQ(r["knobs"]["veil_refits"].get<int>(), 3);  // balanced fits veil and model together since session 15
  EXPECT_EQ(r["knobs"]["veil_refit_fit"], "warm");     // its rounds refit the chosen Perez sky alone
  // This segment's one reliable camera sees its blue sky in 20 dome cells, under the bar of 64
  // (session 16, docs/model_selection.md): the fit takes the other images' blue sky as with no
  // reliable one, so the veil rounds run (before: CIE 12 on the 20 cells, observed 5.48 %,
  // hemisphere 39.19 %; now Perez, 2.35 and 12.06 %).
  EXPECT_TRUE(r["knobs"]["thin_blue_stand_in"].get<bool>());
  EXPECT_EQ(r["knobs"]["thin_blue_min_cells"].get<int>(), 64);
  EXPECT_EQ(r["knobs"]["thin_blue_fit"], "others");
  EXPECT_EQ(r["knobs"]["thin_blue_min_share"].get<double>(), 0.5);
  EXPECT_NE(r["model"]["reason"].get<std::string>().find("reliable blue sky too thin to carry the dome"),
            std::string::npos);
  EXPECT_GT(r["model"]["veil_refits"].get<int>(), 0);
  EXPECT_LE(r["model"]["veil_refits"].get<int>(), 3);
  EXPECT_FALSE(r["model"]["veil_refit_offsets"].empty());
  const long long unreached = r["geometry"]["points_unreached"].get<long long>();
  EXPECT_GT(unreached, r["geometry"]["points"].get<long long>() / 5);
  EXPECT_LT(unreached, r["geometry"]["points"].get<long long>());
  EXPECT_GT(r["resources"]["peak_rss_mb"].get<double>(), 10.0);
  EXPECT_GT(r["geometry"]["mrays_per_s"].get<double>(), 0.0);
  const double share = r["geometry"]["share_of_run"].get<double>();
  EXPECT_GT(share, 0.0);
  EXPECT_LE(share, 1.0);
  for (const json& w : r["warnings"]) EXPECT_FALSE(Has(w.get<std::string>(), "not available yet")) << w;
}

}  // namespace
