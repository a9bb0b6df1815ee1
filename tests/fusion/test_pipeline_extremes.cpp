// The pipeline at the extremes of issue 6, on segments written from a known model sky
// (model_sky_segment.hpp): the sun at the zenith, on the horizon and below it, polar day, the
// southern hemisphere, the sun in a camera's view or behind a cloud, a sky strip of a few degrees,
// a single image, one patch seen many times, saturated, black and 8-bit images, a leap second and
// the antimeridian. Every dome must be finite and >= 0 without a clamp (the report's guards say
// what acted), within a stated bound of the true sky where there is one. docs/extremes.md has the
// table of cases and the measured errors.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "fusion/model_sky_segment.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/core/time.hpp"
#include "skydome/fusion/reconstruction.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using test::ModelSkyFormat;
using test::ModelSkyShot;
using test::ModelSkySpec;
using test::ViewAt;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

Reconstruction RunModelSky(const std::string& name, const ModelSkySpec& spec, int dome_height_px = 64) {
  const fs::path manifest = test::WriteModelSkySegment(test::ScratchDir() / name, spec);
  ReconstructOptions options = ReconstructOptions::FromPreset(Preset::kFast);
  options.threads = 1;
  options.dome_height_px = dome_height_px;
  Reconstruction r = ReconstructSegment(manifest, options);
  fs::remove_all(manifest.parent_path());
  return r;
}

// Finite, >= 0 and zero below the horizon, something above it; no model value below zero met.
void ExpectPhysicalDomes(const Reconstruction& r, const std::string& what) {
  ASSERT_TRUE(r.ok()) << what << ": " << r.report.failure;
  for (const Dome* dome : {&*r.dome, &*r.dome_uncorrected, &*r.dome_model}) {
    double upper = 0;
    for (int y = 0; y < dome->grid.height_px; ++y) {
      for (int x = 0; x < dome->grid.width_px; ++x) {
        const Eigen::Vector3f v = dome->At(x, y);
        ASSERT_TRUE(v.allFinite()) << what << " " << x << "," << y;
        ASSERT_GE(v.minCoeff(), 0.0f) << what << " " << x << "," << y;
        if (dome->grid.LatitudeRad(y) < 0) ASSERT_EQ(v.maxCoeff(), 0.0f) << what;
        else upper += v.sum();
      }
    }
    EXPECT_GT(upper, 0) << what;
  }
  const ModelGuardReport& g = r.report.model.guards;
  EXPECT_EQ(g.negative_model_values, 0) << what;
  EXPECT_EQ(g.non_finite_model_values, 0) << what;
  EXPECT_TRUE(g.refused.empty()) << what;
}

struct Errors {
  double observed = 0;  ///< the corrected dome over its observed pixels, 3 deg off the sun
  double model = 0;     ///< the model dome over the whole sky, 3 deg off the sun
};

Errors ErrorsAgainstTruth(const Reconstruction& r, const ModelSkySpec& spec, const std::string& what,
                          double exclude_deg = 3) {
  const Eigen::Vector3d sun = test::SunOf(spec);
  Errors e;
  e.observed = test::DomeRmseAgainstSky(*r.dome, spec.sky, sun, &r.coverage, exclude_deg);
  e.model = test::DomeRmseAgainstSky(*r.dome_model, spec.sky, sun, nullptr, exclude_deg);
  std::cout << what << ": model " << r.report.model.name << ", RMS relative error observed " << e.observed
            << ", model " << e.model << ", sun zenith " << r.report.sun.zenith_deg << " deg, azimuth "
            << r.report.sun.azimuth_deg << " deg\n";
  ::testing::Test::RecordProperty(what + "_observed_rmse_rel", std::to_string(e.observed));
  ::testing::Test::RecordProperty(what + "_model_rmse_rel", std::to_string(e.model));
  return e;
}

bool HasWarning(const std::vector<std::string>& warnings, const std::string& part) {
  for (const std::string& w : warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

ModelSkySpec At(double lat, double lon, const std::string& time) {
  ModelSkySpec spec;
  spec.origin = {lat, lon, 10.0};
  spec.time = time;
  spec.shots = test::RingAndUp();
  return spec;
}

// The Tropic of Cancer at the June solstice, local solar noon: the sun within 0.1 deg of the
// zenith, so it is in front of every camera (the ring looks 20 deg up): no reliable image, said,
// the model fitted on all images.
TEST(PipelineExtremes, SunAtTheZenithInTheTropics) {
  const ModelSkySpec spec = At(23.4367, 0.0, "2016-06-21T12:01:45Z");
  const Reconstruction r = RunModelSky("zenith", spec);
  ExpectPhysicalDomes(r, "zenith");
  EXPECT_LT(r.report.sun.zenith_deg, 0.2);
  for (const ImageReport& image : r.report.images) EXPECT_FALSE(image.reliable) << image.file;
  EXPECT_TRUE(HasWarning(r.report.model.warnings, "no reliable image")) << r.report.model.reason;
  const Errors e = ErrorsAgainstTruth(r, spec, "zenith");
  // The splat's error on the steep circumsolar sky, the sun being in the up camera's view.
  EXPECT_LT(e.observed, 0.02);
  EXPECT_LT(e.model, 0.05);
}

// Paris, the sun 0.44 deg above the horizon (refraction included) in the west-north-west: the
// horizon guard acts on the dome's lowest row (512 pixels at height 256) and is counted.
TEST(PipelineExtremes, SunOnTheHorizon) {
  const ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T19:40:00Z");
  const Reconstruction r = RunModelSky("horizon", spec, 256);
  ExpectPhysicalDomes(r, "horizon");
  EXPECT_GT(r.report.sun.zenith_deg, 89.0);
  EXPECT_LT(r.report.sun.zenith_deg, 90.0);
  const ModelGuardReport& g = r.report.model.guards;
  if (r.report.model.name != "uniform") EXPECT_EQ(g.horizon_guard_pixels, 512);
  const Errors e = ErrorsAgainstTruth(r, spec, "horizon");
  EXPECT_LT(e.observed, 0.02);
  EXPECT_LT(e.model, 0.05);
}

// Civil twilight: the sun 3 deg below the horizon. The sky still glows towards it (CIE 12
// evaluated with the sun where it is); there is no sun term in any dome, and a dome is made.
TEST(PipelineExtremes, CivilTwilightStillGivesADome) {
  const ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T20:10:00Z");
  const Reconstruction r = RunModelSky("twilight", spec);
  ExpectPhysicalDomes(r, "twilight");
  EXPECT_GT(r.report.sun.zenith_deg, 91.0);
  EXPECT_LT(r.report.sun.zenith_deg, 96.0);
  const Errors e = ErrorsAgainstTruth(r, spec, "twilight");
  EXPECT_LT(e.observed, 0.01);
  EXPECT_LT(e.model, 0.05);
}

// Longyearbyen (78.2 N) at local solar midnight in June: the sun 11.7 deg up in the north, its
// azimuth across 0 / 360 deg.
TEST(PipelineExtremes, PolarDayAtMidnight) {
  const ModelSkySpec spec = At(78.2232, 15.6267, "2016-06-21T22:57:00Z");
  const Reconstruction r = RunModelSky("polar_day", spec);
  ExpectPhysicalDomes(r, "polar day");
  EXPECT_NEAR(r.report.sun.zenith_deg, 90 - 11.7, 0.5);
  EXPECT_TRUE(r.report.sun.azimuth_deg < 2 || r.report.sun.azimuth_deg > 358) << r.report.sun.azimuth_deg;
  const Errors e = ErrorsAgainstTruth(r, spec, "polar_day");
  EXPECT_LT(e.observed, 0.01);
  EXPECT_LT(e.model, 0.05);
}

// Sydney at noon in June (southern winter): the sun 32 deg up in the north.
TEST(PipelineExtremes, SouthernHemisphere) {
  const ModelSkySpec spec = At(-33.8688, 151.2093, "2016-06-21T01:55:00Z");
  const Reconstruction r = RunModelSky("southern", spec);
  ExpectPhysicalDomes(r, "southern");
  EXPECT_NEAR(r.report.sun.zenith_deg, 33.87 + 23.44, 0.5);
  EXPECT_TRUE(r.report.sun.azimuth_deg < 5 || r.report.sun.azimuth_deg > 355) << r.report.sun.azimuth_deg;
  const Errors e = ErrorsAgainstTruth(r, spec, "southern");
  EXPECT_LT(e.observed, 0.01);
  EXPECT_LT(e.model, 0.05);
}

// One more camera looks straight at the sun: 12-bit PNG exposed for the sky (the zenith's blue
// at 2000 DN), so its disk (0.6 deg, 1000 x the zenith) and the brightest circumsolar sky clip, and
// the image carries a veil. Overexposed pixels (grown by the bloom) are counted and left out of
// the sky; the rest of the dome is the sky.
TEST(PipelineExtremes, SunInsideACamerasView) {
  ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T09:12:31Z");
  const Eigen::Vector3d sun = test::SunOf(spec);
  spec.shots.push_back({"at_sun", sun, Eigen::Vector3d(0.04, 0.03, 0.02)});
  spec.format = ModelSkyFormat::kPng12;
  spec.exposure_s = 2000;
  spec.paint = [sun](const Eigen::Vector3d& d, const Eigen::Vector3d& sky, std::size_t) {
    return d.dot(sun) > std::cos(0.6 * kDeg) ? Eigen::Vector3d::Constant(1000) : sky;
  };
  const Reconstruction r = RunModelSky("sun_in_view", spec);
  ExpectPhysicalDomes(r, "sun in view");
  const ImageReport& at_sun = r.report.images.back();
  EXPECT_GT(at_sun.overexposed_pixels, 0);
  EXPECT_FALSE(at_sun.reliable);
  const Errors e = ErrorsAgainstTruth(r, spec, "sun_in_view");
  EXPECT_LT(e.observed, 0.02);
  EXPECT_LT(e.model, 0.05);
}

// The same camera, the sun behind a grey cloud 12 deg across: the cloud is labelled cloud and is
// in the dome where observed; the model is not pulled towards it, so the sky more than 15 deg from
// the sun is the clear sky.
TEST(PipelineExtremes, SunBehindACloud) {
  ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T09:12:31Z");
  const Eigen::Vector3d sun = test::SunOf(spec);
  spec.shots.push_back({"at_sun", sun});
  spec.paint = [sun](const Eigen::Vector3d& d, const Eigen::Vector3d& sky, std::size_t) {
    return d.dot(sun) > std::cos(12 * kDeg) ? Eigen::Vector3d::Constant(1.5) : sky;
  };
  const Reconstruction r = RunModelSky("sun_behind_cloud", spec);
  ExpectPhysicalDomes(r, "sun behind a cloud");
  EXPECT_GT(r.report.images.back().cloud_pixels, 0);
  const Errors e = ErrorsAgainstTruth(r, spec, "sun_behind_cloud", 15);
  EXPECT_LT(e.observed, 0.01);
  EXPECT_LT(e.model, 0.05);
}

// A north-south street canyon whose sky is a strip 4 deg wide overhead (walls elsewhere), seen by
// three cameras looking up it: too few dome cells for Perez, a scale model, the rest of the dome
// filled from it.
TEST(PipelineExtremes, CanyonWhoseSkyIsAStripOfFourDegrees) {
  ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T09:12:31Z");
  spec.shots = {{"north", ViewAt(60, 0)}, {"up", ViewAt(90, 0)}, {"south", ViewAt(60, 180)}};
  spec.width_px = 640;  // 0.14 deg a pixel: the strip is 28 pixels wide
  spec.height_px = 480;
  spec.focal_px = 320;
  spec.paint = [](const Eigen::Vector3d& d, const Eigen::Vector3d& sky, std::size_t) {
    const bool wall = std::abs(std::atan2(d.x(), std::max(d.z(), 1e-9))) > 2 * kDeg || d.z() <= 0;
    return wall ? Eigen::Vector3d(0.03, 0.025, 0.02) : sky;
  };
  const Reconstruction r = RunModelSky("strip", spec);
  ExpectPhysicalDomes(r, "strip");
  EXPECT_NE(r.report.model.name, "perez") << r.report.model.reason;
  const Errors e = ErrorsAgainstTruth(r, spec, "strip");
  EXPECT_LT(e.observed, 0.02);
  // Measured 510 observed of the 4096 sky pixels (the strip's rows converge at the zenith).
  EXPECT_GT(r.report.filled_dome_pixels, 5 * r.report.observed_dome_pixels);
  EXPECT_LT(e.model, 0.05);
}

// One camera, the sun behind it.
TEST(PipelineExtremes, ASingleImage) {
  ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T09:12:31Z");
  spec.shots = {{"only", ViewAt(30, 296)}};
  const Reconstruction r = RunModelSky("single", spec);
  ExpectPhysicalDomes(r, "single image");
  EXPECT_TRUE(r.report.images[0].reliable);
  const Errors e = ErrorsAgainstTruth(r, spec, "single");
  EXPECT_LT(e.observed, 0.01);
  EXPECT_LT(e.model, 0.5);
}

// Five images of the same patch of sky (one pose): the fit sees one 90 deg patch five times.
TEST(PipelineExtremes, ImagesThatAllSeeTheSamePatch) {
  ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T09:12:31Z");
  spec.shots.clear();
  for (int k = 0; k < 5; ++k) spec.shots.push_back({"same_" + std::to_string(k), ViewAt(30, 296)});
  const Reconstruction r = RunModelSky("same_patch", spec);
  ExpectPhysicalDomes(r, "same patch");
  const Errors e = ErrorsAgainstTruth(r, spec, "same_patch");
  EXPECT_LT(e.observed, 0.01);
  EXPECT_LT(e.model, 0.5);
}

// Every pixel at the camera's saturation (float EXR above `saturation`, and 12-bit PNG at 4095):
// nothing is known of the sky. The expected behaviour: no dome, status failed with the reason.
TEST(PipelineExtremes, FullySaturatedImagesGiveNoDomeAndSayWhy) {
  for (const ModelSkyFormat format : {ModelSkyFormat::kFloatExr, ModelSkyFormat::kPng12}) {
    ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T09:12:31Z");
    spec.format = format;
    if (format == ModelSkyFormat::kFloatExr) spec.saturation = 50;
    spec.exposure_s = 1e6;  // PNG: every stored value clips at 4095
    spec.paint = [](const Eigen::Vector3d&, const Eigen::Vector3d&, std::size_t) { return Eigen::Vector3d::Constant(100); };
    const Reconstruction r = RunModelSky("saturated", spec);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.dome.has_value());
    std::cout << "saturated: " << r.report.failure << "\n";
    EXPECT_NE(r.report.failure.find("no sky pixel"), std::string::npos) << r.report.failure;
    for (const ImageReport& image : r.report.images) {
      EXPECT_EQ(image.overexposed_pixels, static_cast<long long>(spec.width_px) * spec.height_px) << image.file;
    }
  }
}

TEST(PipelineExtremes, FullyBlackImagesGiveNoDomeAndSayWhy) {
  for (const ModelSkyFormat format : {ModelSkyFormat::kFloatExr, ModelSkyFormat::kPng12}) {
    ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T09:12:31Z");
    spec.format = format;
    spec.paint = [](const Eigen::Vector3d&, const Eigen::Vector3d&, std::size_t) { return Eigen::Vector3d::Zero(); };
    const Reconstruction r = RunModelSky("black", spec);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.dome.has_value());
    std::cout << "black: " << r.report.failure << "\n";
    EXPECT_NE(r.report.failure.find("no sky pixel"), std::string::npos) << r.report.failure;
  }
}

// The same sky stored as 12-bit and as 8-bit PNG (exposure at 0.9 of full scale for the
// brightest pixel): both give the sky, 8-bit within its coarser quantisation.
TEST(PipelineExtremes, EightBitImagesInsteadOfTwelveBit) {
  Errors errors[2];
  int i = 0;
  for (const ModelSkyFormat format : {ModelSkyFormat::kPng12, ModelSkyFormat::kPng8}) {
    ModelSkySpec spec = At(48.8443, 2.4237, "2011-07-19T09:12:31Z");
    spec.format = format;
    const std::string name = format == ModelSkyFormat::kPng8 ? "png8" : "png12";
    const Reconstruction r = RunModelSky(name, spec);
    ExpectPhysicalDomes(r, name);
    errors[i++] = ErrorsAgainstTruth(r, spec, name);
  }
  EXPECT_LT(errors[0].observed, 0.01);
  EXPECT_LT(errors[1].observed, 0.02);
  EXPECT_LT(errors[1].model, 0.05);
}

// 2016-12-31T23:59:60Z, the leap second, in Sydney (11 am local): it is POSIX time's
// 2017-01-01T00:00:00Z, so the run is that instant's to the bit (the sun moves 0.004 deg in 1 s).
TEST(PipelineExtremes, ALeapSecondIsTheNextDaysFirstInstant) {
  const ModelSkySpec leap = At(-33.8688, 151.2093, "2016-12-31T23:59:60Z");
  ModelSkySpec next = leap;
  next.time = "2017-01-01T00:00:00Z";
  const Reconstruction a = RunModelSky("leap", leap);
  const Reconstruction b = RunModelSky("after_leap", next);
  ExpectPhysicalDomes(a, "leap second");
  EXPECT_EQ(a.time_utc, "2017-01-01T00:00:00.000Z");
  EXPECT_EQ(a.report.sun.zenith_deg, b.report.sun.zenith_deg);
  EXPECT_TRUE(a.dome->rgb == b.dome->rgb);
  const Errors e = ErrorsAgainstTruth(a, leap, "leap_second");
  EXPECT_LT(e.observed, 0.01);
}

// The same place given as longitude 180 and -180: one sun, one dome (to float rounding).
TEST(PipelineExtremes, TheAntimeridianFromEitherSide) {
  const ModelSkySpec east = At(-16.8, 180.0, "2016-03-01T00:00:00Z");
  ModelSkySpec west = east;
  west.origin.lon_deg = -180.0;
  const Reconstruction a = RunModelSky("lon_180", east);
  const Reconstruction b = RunModelSky("lon_minus_180", west);
  ExpectPhysicalDomes(a, "lon 180");
  ExpectPhysicalDomes(b, "lon -180");
  EXPECT_NEAR(a.report.sun.zenith_deg, b.report.sun.zenith_deg, 1e-9);
  EXPECT_NEAR(a.report.sun.azimuth_deg, b.report.sun.azimuth_deg, 1e-9);
  double worst = 0;
  for (std::size_t i = 0; i < a.dome->rgb.size(); ++i) {
    worst = std::max(worst, std::abs(double(a.dome->rgb[i]) - b.dome->rgb[i]) / std::max(1e-6, double(b.dome->rgb[i])));
  }
  EXPECT_LT(worst, 1e-5);
  const Errors e = ErrorsAgainstTruth(a, east, "antimeridian");
  EXPECT_LT(e.observed, 0.01);
}

}  // namespace
}  // namespace skydome
