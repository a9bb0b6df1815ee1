// Reconstruct on a segment made here from a known sky: float EXR images of a Perez sky (CIE type
// 12, blue), the images with the sun in front lifted by a known veil. The fit must give the sky
// back, the veil correction the offsets, the corrected dome the sky where observed; and the
// results do not depend on the thread count.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/core/time.hpp"
#include "skydome/fusion/reconstruction.hpp"
#include "skydome/sky/sky_model.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
constexpr double kPi = std::numbers::pi;
constexpr int kWidth = 160, kHeight = 120;
constexpr double kFocal = 80;  // 90 deg across
const Geodetic kOrigin{48.8443, 2.4237, 35.0};
constexpr const char* kTime = "2011-07-19T09:12:31Z";
const Eigen::Vector3d kZenithRgb(0.25, 0.45, 1.0);  // blue by eq. 2 everywhere (one shape)
const Eigen::Vector3d kVeil(0.04, 0.03, 0.02);

Eigen::Vector3d Sun() {
  return SunDirectionEnu(ComputeSolarPosition(ParseIso8601(kTime), kOrigin));
}

SkyModel TrueSky() { return SkyModel::Cie(12, kZenithRgb); }

// A camera looking along `view` (ENU), its x axis horizontal to the right.
Eigen::Quaterniond LookAt(const Eigen::Vector3d& view) {
  const Eigen::Vector3d z = view.normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return Eigen::Quaterniond(R);
}

struct Shot {
  std::string file;
  Eigen::Vector3d view;
  bool veiled;
};

// 8 cameras 20 deg up every 45 deg of azimuth and one looking up; the sun in front means veil.
std::vector<Shot> Shots() {
  std::vector<Shot> shots;
  const Eigen::Vector3d sun = Sun();
  for (int k = 0; k < 8; ++k) {
    const double az = k * kPi / 4, el = 20 * kPi / 180;
    const Eigen::Vector3d v(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el));
    shots.push_back({"images/ring_" + std::to_string(k) + ".exr", v, v.dot(sun) > 0});
  }
  shots.push_back({"images/up.exr", Eigen::Vector3d::UnitZ(), true});
  return shots;
}

using SkyFunction = std::function<Eigen::Vector3d(const Eigen::Vector3d& dir_enu)>;

// The known sky, or `radiance` with no veil on any image.
fs::path MakeSegment(const fs::path& dir, const SkyFunction& radiance = nullptr) {
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  CameraIntrinsics k;
  k.model = CameraModel::kPinhole;
  k.width_px = kWidth;
  k.height_px = kHeight;
  k.fx_px = k.fy_px = kFocal;
  k.cx_px = (kWidth - 1) / 2.0;
  k.cy_px = (kHeight - 1) / 2.0;
  const Camera camera = Camera::Create(k, "test");
  const SkyModel sky = TrueSky();
  const Eigen::Vector3d sun = Sun();
  json images = json::array();
  for (const Shot& shot : Shots()) {
    const Eigen::Quaterniond q = LookAt(shot.view);
    LinearImage image(kWidth, kHeight);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const Eigen::Vector3d d = q * *camera.Unproject(Eigen::Vector2d(x, y));
        // Below the horizon: dark ground (the horizon cut takes it out anyway).
        const Eigen::Vector3d up = radiance ? radiance(d) : sky.RadianceRgb(d, sun);
        Eigen::Vector3d v = d.z() >= 0 ? up : Eigen::Vector3d(0.01, 0.01, 0.01);
        if (shot.veiled && !radiance) v += kVeil;
        for (int c = 0; c < 3; ++c) image.At(x, y, c) = static_cast<float>(v[c]);
      }
    }
    WriteExr(dir / shot.file, image);
    images.push_back({{"file", shot.file}, {"camera", "pin"}, {"position", {0.0, 0.0, 2.0}},
                      {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}}, {"exposure_s", 1.0}});
  }
  const json manifest = {
      {"version", 1}, {"name", "known-sky"},
      {"origin", {{"lat", kOrigin.lat_deg}, {"lon", kOrigin.lon_deg}, {"height", kOrigin.height_m}}},
      {"time", kTime},
      {"cameras", {{"pin", {{"model", "pinhole"}, {"width", kWidth}, {"height", kHeight},
                            {"fx", kFocal}, {"fy", kFocal}, {"cx", k.cx_px}, {"cy", k.cy_px},
                            {"bit_depth", 32}}}}},
      {"images", images}};
  std::ofstream(dir / "segment.json") << manifest.dump(2);
  return dir / "segment.json";
}

class KnownSky : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    manifest_ = new fs::path(MakeSegment(test::ScratchDir() / "known_sky"));
    ReconstructOptions options;
    options.threads = 1;
    options.dome_height_px = 128;
    result_ = new Reconstruction(ReconstructSegment(*manifest_, options));
  }
  static void TearDownTestSuite() {
    fs::remove_all(manifest_->parent_path());
    delete result_;
    delete manifest_;
  }
  static fs::path* manifest_;
  static Reconstruction* result_;
};
fs::path* KnownSky::manifest_ = nullptr;
Reconstruction* KnownSky::result_ = nullptr;

TEST_F(KnownSky, ReliabilityIsTheSunBehindTheCamera) {
  const Reconstruction& r = *result_;
  ASSERT_TRUE(r.ok()) << r.report.failure;
  const std::vector<Shot> shots = Shots();
  ASSERT_EQ(r.report.images.size(), shots.size());
  const Eigen::Vector3d sun = Sun();
  for (std::size_t i = 0; i < shots.size(); ++i) {
    const ImageReport& image = r.report.images[i];
    const double angle = std::acos(shots[i].view.normalized().dot(sun)) * 180 / kPi;
    EXPECT_NEAR(image.sun_angle_to_axis_deg, angle, 1e-4) << i;
    EXPECT_EQ(image.reliable, !shots[i].veiled) << i;
    EXPECT_TRUE(image.processed);
    EXPECT_GT(image.blue_sky_pixels, 0) << i;
  }
}

TEST_F(KnownSky, TheFitGivesTheSkyBack) {
  const Reconstruction& r = *result_;
  ASSERT_TRUE(r.ok());
  // The true sky is ISO 15469 type 12 and the veiled images carry a veil: with its veil
  // candidate the generating model wins over Perez's extra freedom.
  EXPECT_EQ(r.report.model.name, "cie:12") << r.report.model.reason;
  EXPECT_NE(r.report.model.reason.find("chose cie:12+veil"), std::string::npos) << r.report.model.reason;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(r.report.model.channels[c].values[0], kZenithRgb[c], 0.02 * kZenithRgb[c]) << c;
  }
  // The model dome against the true sky over the upper hemisphere, RMS relative.
  const Dome& model = *r.dome_model;
  const SkyModel sky = TrueSky();
  double num = 0, den = 0;
  for (int y = 0; y < model.grid.height_px; ++y) {
    if (model.grid.LatitudeRad(y) <= 0) continue;
    for (int x = 0; x < model.grid.width_px; ++x) {
      const Eigen::Vector3d t = sky.RadianceRgb(model.grid.DirectionEnu(x, y), Sun());
      const double w = model.grid.SolidAngleWeight(y);
      num += w * (model.At(x, y).cast<double>() - t).squaredNorm();
      den += w * t.squaredNorm();
    }
  }
  RecordProperty("model_rmse_rel", std::to_string(std::sqrt(num / den)));
  std::cout << "known sky: model dome RMS relative error over the hemisphere " << std::sqrt(num / den) << "\n";
  EXPECT_LT(std::sqrt(num / den), 1e-3);  // measured 2.5e-8
}

TEST_F(KnownSky, VeilCorrectionRecoversTheOffsets) {
  const Reconstruction& r = *result_;
  ASSERT_TRUE(r.ok());
  int corrected = 0;
  for (const ImageReport& image : r.report.images) {
    if (image.reliable) {
      EXPECT_FALSE(image.veil.applied) << image.file;
      continue;
    }
    ASSERT_TRUE(image.veil.applied) << image.file << ": " << image.veil.note;
    ++corrected;
    std::cout << image.file << ": veil " << image.veil.offset.transpose() << " +- "
              << image.veil.standard_error.transpose() << " (true " << kVeil.transpose() << ")\n";
    for (int c = 0; c < 3; ++c) {
      // Noise-free and an exact model: measured to 1e-8; the bound is 1 % of the veil.
      EXPECT_NEAR(image.veil.offset[c], kVeil[c], 0.01 * kVeil[c])
          << image.file << " channel " << c;
      EXPECT_GE(image.veil.standard_error[c], 0.0);
    }
  }
  EXPECT_GE(corrected, 4);
}

// RMS relative difference of a dome and the true sky over its observed pixels (coverage > 0).
double ObservedRmse(const Reconstruction& r, const Dome& dome) {
  const SkyModel sky = TrueSky();
  double num = 0, den = 0;
  for (int y = 0; y < dome.grid.height_px; ++y) {
    if (dome.grid.LatitudeRad(y) <= 0) continue;
    for (int x = 0; x < dome.grid.width_px; ++x) {
      if (!(r.coverage[y * dome.grid.width_px + x] > 0)) continue;
      const Eigen::Vector3d d = dome.grid.DirectionEnu(x, y);
      if (std::acos(std::clamp(d.dot(Sun()), -1.0, 1.0)) < 3 * kPi / 180) continue;
      const Eigen::Vector3d t = sky.RadianceRgb(d, Sun());
      const double w = dome.grid.SolidAngleWeight(y);
      num += w * (dome.At(x, y).cast<double>() - t).squaredNorm();
      den += w * t.squaredNorm();
    }
  }
  return std::sqrt(num / den);
}

TEST_F(KnownSky, CorrectedDomeIsTheSkyUncorrectedCarriesTheVeil) {
  const Reconstruction& r = *result_;
  ASSERT_TRUE(r.ok());
  const double corrected = ObservedRmse(r, *r.dome);
  const double uncorrected = ObservedRmse(r, *r.dome_uncorrected);
  RecordProperty("corrected_rmse_rel", std::to_string(corrected));
  RecordProperty("uncorrected_rmse_rel", std::to_string(uncorrected));
  std::cout << "known sky: observed RMS relative error, corrected " << corrected << ", uncorrected "
            << uncorrected << "\n";
  // Measured 0.0010 (the bilinear splat against the sky at pixel centres) and 0.020.
  EXPECT_LT(corrected, 0.005);
  EXPECT_LT(corrected, 0.25 * uncorrected);
  EXPECT_GT(r.report.observed_dome_pixels, 1000);
}

TEST_F(KnownSky, VeilCorrectionLowersTheSeams) {
  const Reconstruction& r = *result_;
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.report.colour_regime.name, "clear") << r.report.colour_regime.reason;
  const SeamsReport& s = r.report.seams;
  ASSERT_TRUE(s.computed);
  ASSERT_TRUE(s.uncorrected.measured);
  ASSERT_TRUE(s.corrected.measured);
  EXPECT_EQ(s.uncorrected.pixels, s.corrected.pixels);
  EXPECT_EQ(s.uncorrected.images, 9);
  std::cout << "known sky: seams uncorrected " << s.uncorrected.rms_relative << ", corrected "
            << s.corrected.rms_relative << " over " << s.uncorrected.pixels << " pixels\n";
  // The veil (0.04, 0.03, 0.02) on the sun-facing images against none on the others: where a
  // veiled and an unveiled image meet they differ by the veil, a few percent of the sky.
  EXPECT_GT(s.uncorrected.rms_relative, 0.005);
  EXPECT_LT(s.corrected.rms_relative, 0.25 * s.uncorrected.rms_relative);
}

TEST_F(KnownSky, ThreeThreadsGiveTheSameDomes) {
  ReconstructOptions options;
  options.threads = 3;
  options.dome_height_px = 128;
  const Reconstruction other = ReconstructSegment(*manifest_, options);
  ASSERT_TRUE(other.ok());
  EXPECT_TRUE(other.dome->rgb == result_->dome->rgb);
  EXPECT_TRUE(other.dome_uncorrected->rgb == result_->dome_uncorrected->rgb);
  EXPECT_TRUE(other.dome_model->rgb == result_->dome_model->rgb);
  EXPECT_TRUE(other.coverage == result_->coverage);
  EXPECT_EQ(other.report.seams.uncorrected.rms_relative, result_->report.seams.uncorrected.rms_relative);
  EXPECT_EQ(other.report.seams.corrected.rms_relative, result_->report.seams.corrected.rms_relative);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(other.report.model.channels[c].values, result_->report.model.channels[c].values);
  }
}

// The schedule switches (read ahead, the image pipeline, the fits side by side: ReconstructOptions)
// change when the work is done, not what it gives: off, on two threads, the first pass's domes.
TEST_F(KnownSky, TheOldScheduleGivesTheSameDomes) {
  ReconstructOptions options;
  options.threads = 2;
  options.dome_height_px = 128;
  options.read_ahead = false;
  options.image_pipeline = false;
  options.parallel_fits = false;
  const Reconstruction other = ReconstructSegment(*manifest_, options);
  ASSERT_TRUE(other.ok());
  EXPECT_TRUE(other.dome->rgb == result_->dome->rgb);
  EXPECT_TRUE(other.dome_uncorrected->rgb == result_->dome_uncorrected->rgb);
  EXPECT_TRUE(other.coverage == result_->coverage);
  ASSERT_EQ(other.masks.size(), result_->masks.size());
  for (std::size_t i = 0; i < other.masks.size(); ++i) EXPECT_TRUE(other.masks[i].labels == result_->masks[i].labels);
  EXPECT_EQ(other.report.seams.corrected.rms_relative, result_->report.seams.corrected.rms_relative);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(other.report.model.channels[c].values, result_->report.model.channels[c].values);
}

// An image that cannot be decoded, read ahead or not: skipped with the reader's own words, the
// others processed, the same dome either way.
TEST_F(KnownSky, AnUnreadableImageReadAheadIsSkippedAsWhenReadInTurn) {
  const fs::path dir = test::ScratchDir() / "known_sky_unreadable";
  fs::remove_all(dir);
  fs::copy(manifest_->parent_path(), dir, fs::copy_options::recursive);
  const std::string broken = Shots()[1].file;
  std::ofstream(dir / broken, std::ios::trunc) << "not an image";
  std::vector<Reconstruction> runs;
  for (bool ahead : {true, false}) {
    ReconstructOptions options;
    options.threads = 2;
    options.dome_height_px = 128;
    options.read_ahead = ahead;
    runs.push_back(ReconstructSegment(dir / "segment.json", options));
    ASSERT_TRUE(runs.back().ok()) << runs.back().report.failure;
  }
  for (const Reconstruction& r : runs) {
    ASSERT_EQ(r.report.images.size(), Shots().size());
    const ImageReport& skipped = r.report.images[1];
    EXPECT_EQ(skipped.file, broken);
    EXPECT_FALSE(skipped.processed);
    ASSERT_EQ(skipped.warnings.size(), 1u);
    EXPECT_TRUE(skipped.warnings[0].starts_with("skipped: cannot be read: ")) << skipped.warnings[0];
    EXPECT_NE(skipped.warnings[0].find(broken), std::string::npos) << skipped.warnings[0];
    for (std::size_t i = 0; i < r.report.images.size(); ++i) EXPECT_EQ(r.report.images[i].processed, i != 1);
  }
  EXPECT_EQ(runs[0].report.images[1].warnings, runs[1].report.images[1].warnings);
  EXPECT_TRUE(runs[0].dome->rgb == runs[1].dome->rgb);
  fs::remove_all(dir);
}

TEST_F(KnownSky, MasksHaveTheImagesSizeAndTheLabelValues) {
  const Reconstruction& r = *result_;
  ASSERT_EQ(r.masks.size(), Shots().size());
  for (const ImageLabels& m : r.masks) {
    EXPECT_EQ(m.width_px, kWidth);
    EXPECT_EQ(m.height_px, kHeight);
    ASSERT_EQ(m.labels.size(), static_cast<std::size_t>(kWidth * kHeight));
    for (std::uint8_t v : m.labels) ASSERT_LE(v, 2);
  }
}

// One 360 camera (x east, y down, z north: it sees the dome grid itself) of the same sky, no
// veil: reliability is per direction (the half of the sky away from the sun fits the model), the
// image is affected (it sees the sun) and its offset is the model's misfit, near zero.
TEST(Reconstruct, EquirectangularCameraGivesTheSky) {
  const fs::path dir = test::ScratchDir() / "known_sky_360";
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  CameraIntrinsics k;
  k.model = CameraModel::kEquirectangular;
  k.width_px = 256;
  k.height_px = 128;
  const Camera camera = Camera::Create(k, "test");
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitX();
  R.col(1) = -Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitY();
  const Eigen::Quaterniond q(R);
  const SkyModel sky = TrueSky();
  LinearImage image(k.width_px, k.height_px);
  for (int y = 0; y < k.height_px; ++y) {
    for (int x = 0; x < k.width_px; ++x) {
      const Eigen::Vector3d d = q * *camera.Unproject(Eigen::Vector2d(x, y));
      const Eigen::Vector3d v = d.z() >= 0 ? sky.RadianceRgb(d, Sun()) : Eigen::Vector3d(0.01, 0.01, 0.01);
      for (int c = 0; c < 3; ++c) image.At(x, y, c) = static_cast<float>(v[c]);
    }
  }
  WriteExr(dir / "images/pano.exr", image);
  const json manifest = {
      {"version", 1}, {"name", "known-sky-360"},
      {"origin", {{"lat", kOrigin.lat_deg}, {"lon", kOrigin.lon_deg}, {"height", kOrigin.height_m}}},
      {"time", kTime},
      {"cameras", {{"pano", {{"model", "equirectangular"}, {"width", k.width_px},
                             {"height", k.height_px}, {"bit_depth", 32}}}}},
      {"images", {{{"file", "images/pano.exr"}, {"camera", "pano"}, {"position", {0.0, 0.0, 2.0}},
                   {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}}, {"exposure_s", 1.0}}}}};
  std::ofstream(dir / "segment.json") << manifest.dump(2);
  ReconstructOptions options;
  options.threads = 1;
  options.dome_height_px = 64;
  const Reconstruction r = ReconstructSegment(dir / "segment.json", options);
  fs::remove_all(dir);
  ASSERT_TRUE(r.ok()) << r.report.failure;
  ASSERT_EQ(r.report.images.size(), 1u);
  const ImageReport& pano = r.report.images[0];
  EXPECT_FALSE(pano.reliable);
  EXPECT_TRUE(pano.affected);
  // The sky is CIE type 12: the model selection finds that type rather than a 15-parameter Perez.
  EXPECT_EQ(r.report.model.name, "cie:12") << r.report.model.reason;
  ASSERT_TRUE(pano.veil.applied) << pano.veil.note;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(pano.veil.offset[c], 0.0, 0.005 * kZenithRgb[c]) << c;
  const double rmse = ObservedRmse(r, *r.dome);
  std::cout << "360 camera: observed RMS relative error " << rmse << "\n";
  EXPECT_LT(rmse, 0.01);
  EXPECT_GT(r.report.observed_dome_pixels, 0.9 * 64 * 64);  // nearly the whole upper half
}

// An overcast sky: a slightly warm white deck (white-balanced (1, 0.95, 0.86), eq. 1's ratio +1)
// with Moon and Spencer's gradation (1 + 2 cos theta) / 3. The clear set takes none of it and
// eq. 2 finds no blue sky, so the colour masks switch to the overcast regime: a dome, no Perez
// fit, and the dome is the sky where observed.
TEST(Reconstruct, OvercastSkyGivesADomeInTheOvercastRegime) {
  const Eigen::Vector3d deck(0.9, 0.855, 0.774);
  const auto overcast = [&](const Eigen::Vector3d& d) {
    return Eigen::Vector3d(deck * (1 + 2 * std::max(d.z(), 0.0)) / 3);
  };
  const fs::path manifest = MakeSegment(test::ScratchDir() / "overcast_sky", overcast);
  ReconstructOptions options;
  options.threads = 2;
  options.dome_height_px = 64;
  const Reconstruction r = ReconstructSegment(manifest, options);
  fs::remove_all(manifest.parent_path());
  ASSERT_TRUE(r.ok()) << r.report.failure;
  EXPECT_EQ(r.report.colour_regime.name, "overcast") << r.report.colour_regime.reason;
  EXPECT_EQ(r.report.colour_regime.blue_share, 0.0);
  EXPECT_NE(r.report.model.name, "perez") << r.report.model.reason;
  EXPECT_NE(r.report.model.name, "perez+veil") << r.report.model.reason;
  long long sky = 0;
  for (const ImageReport& image : r.report.images) sky += image.sky_pixels;
  EXPECT_GT(sky, 9 * kWidth * kHeight / 3);  // most of what is above the horizon
  const double rmse = [&] {
    double num = 0, den = 0;
    const DomeGrid& g = r.dome->grid;
    for (int y = 0; y < g.height_px; ++y) {
      if (g.LatitudeRad(y) <= 0) continue;
      for (int x = 0; x < g.width_px; ++x) {
        if (!(r.coverage[std::size_t(y) * g.width_px + x] > 0)) continue;
        const Eigen::Vector3d t = overcast(g.DirectionEnu(x, y));
        num += (r.dome->At(x, y).cast<double>() - t).squaredNorm();
        den += t.squaredNorm();
      }
    }
    return std::sqrt(num / den);
  }();
  std::cout << "overcast sky: model " << r.report.model.name << ", observed RMS relative error "
            << rmse << ", seams " << r.report.seams.corrected.rms_relative << "\n";
  EXPECT_LT(rmse, 0.01);
  // No veil anywhere: the images agree where they overlap, to the splat's sampling of the gradient.
  ASSERT_TRUE(r.report.seams.corrected.measured);
  EXPECT_LT(r.report.seams.corrected.rms_relative, 0.01);
}

TEST(Reconstruct, BadOptionsAreInputErrors) {
  SegmentManifest m;
  ReconstructOptions o;
  o.dome_height_px = 3;
  EXPECT_THROW(Reconstruct(m, o), InputError);
}

}  // namespace
}  // namespace skydome
