// Reads the `small` clear segment that the ctest fixture synth_clear_small made once
// (tests/CMakeLists.txt) and checks it against the contract and against independent references.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "skydome/core/camera.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/lidar/mesh_reader.hpp"
#include "skydome/lidar/point_cloud_reader.hpp"
#include "skydome/lidar/source_to_enu.hpp"
#include "skydome/simulation/flat_field.hpp"
#include "skydome/sky/dome_grid.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kDir = fs::path(SKYDOME_BINARY_DIR) / "fixtures" / "clear_small";

json ReadJson(const fs::path& p) {
  std::ifstream f(p);
  return json::parse(f);
}

class SynthSegment : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kDir / "segment.json")) GTEST_SKIP() << "fixture " << kDir << " not made (run ctest)";
    manifest_ = skydome::LoadSegmentManifest(kDir / "segment.json");
    truth_ = ReadJson(kDir / "truth" / "truth.json");
  }
  skydome::SegmentManifest manifest_;
  json truth_;
};

TEST_F(SynthSegment, ManifestLoadsAndEveryImageMatchesItsCamera) {
  // LoadSegmentManifest checks that every file exists and has its camera's size.
  EXPECT_EQ(manifest_.version, 1);
  EXPECT_TRUE(manifest_.warnings.empty());
  EXPECT_EQ(manifest_.images.size(), 6u);
  EXPECT_EQ(manifest_.cameras.size(), 6u);
  EXPECT_NEAR(manifest_.origin.lat_deg, 48.8443, 1e-9);
  for (const auto& image : manifest_.images) {
    const auto& cam = manifest_.cameras.at(image.camera);
    const skydome::ImageInfo info = skydome::ReadImageInfo(image.path);
    EXPECT_EQ(info.width_px, cam.intrinsics.width_px);
    EXPECT_EQ(info.stored_type, skydome::StoredType::kUint16);
    EXPECT_EQ(cam.bit_depth, 12);
    EXPECT_GT(image.exposure_s, 1e-5);
    EXPECT_LT(image.exposure_s, 0.1);  // a street camera's milliseconds, not seconds
    // The given pose is the true one plus INS-like error: centimetres, hundredths of a degree.
    const json* t = nullptr;
    for (const auto& e : truth_["images"]) {
      if (e["file"] == image.file) t = &e;
    }
    ASSERT_NE(t, nullptr) << image.file;
    const auto& p = (*t)["true_pose"]["position"];
    const Eigen::Vector3d c_true(p[0], p[1], p[2]);
    EXPECT_LT((c_true - image.pose.C_world).norm(), 0.3);
    EXPECT_NEAR(c_true.z(), 2.4, 0.3);  // the rig's mount height above the ground
  }
  ASSERT_EQ(manifest_.geometry.size(), 2u);
}

TEST_F(SynthSegment, LidarReadsBackNearTheOrigin) {
  const auto& src = manifest_.geometry[0];
  ASSERT_EQ(src.type, skydome::GeometrySource::Type::kPointCloud);
  EXPECT_EQ(src.crs.ToString(), "lambert93");
  const skydome::PointCloud raw = skydome::ReadPointCloud(src.path.string());
  EXPECT_EQ(raw.crs_epsg, 2154);
  EXPECT_GT(raw.size(), 10000u);
  // Lambert-93 of Paris: easting ~655 km, northing ~6.86e6 m (IGN's published values for the
  // Paris area: E 600-700 km, N 6.80-6.90e6 m).
  EXPECT_GT(raw.xyz[0].x(), 6.0e5);
  EXPECT_LT(raw.xyz[0].x(), 7.0e5);
  EXPECT_GT(raw.xyz[0].y(), 6.80e6);
  EXPECT_LT(raw.xyz[0].y(), 6.90e6);
  const skydome::EnuFrame frame(manifest_.origin);
  const skydome::PointCloud enu = skydome::LoadPointCloudEnu(src.path.string(), src.crs, 0.0, frame);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : enu.xyz) mean += p;
  mean /= static_cast<double>(enu.size());
  EXPECT_LT(mean.head<2>().norm(), 80.0);
  // The world's ground is the plane z = 0: ground returns (class 2) lie on it, to the range noise
  // and the delivery's few-centimetre misregistration.
  std::size_t ground = 0;
  for (std::size_t i = 0; i < enu.size(); ++i) {
    if (enu.las_class[i] != 2) continue;
    ++ground;
    EXPECT_NEAR(enu.xyz[i].z(), 0.0, 0.12) << i;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(ground, 1000u);
}

TEST_F(SynthSegment, CityModelReadsBack) {
  const auto& src = manifest_.geometry[1];
  ASSERT_EQ(src.type, skydome::GeometrySource::Type::kMesh);
  const skydome::TriangleMesh raw = skydome::ReadMesh(src.path.string());
  EXPECT_EQ(raw.crs_epsg, 2154);
  const skydome::EnuFrame frame(manifest_.origin);
  const skydome::TriangleMesh mesh = skydome::LoadMeshEnu(src.path.string(), src.crs, 0.0, frame);
  EXPECT_EQ(mesh.object_ids.size(), truth_["city_model"]["buildings"].get<std::size_t>());
  double min_z = 1e9, max_z = -1e9;
  for (const auto& v : mesh.vertices) {
    min_z = std::min(min_z, v.z());
    max_z = std::max(max_z, v.z());
  }
  EXPECT_NEAR(min_z, 0.0, 0.01);  // footprints on the ground plane
  EXPECT_GT(max_z, 5.0);
  EXPECT_LT(max_z, 60.0);
}

TEST_F(SynthSegment, TruthDomeHasTheContractGridAndTheSun) {
  const fs::path dome = kDir / "truth" / "dome.exr";
  const skydome::ImageInfo info = skydome::ReadImageInfo(dome);
  EXPECT_EQ(info.width_px, 2 * info.height_px);
  EXPECT_TRUE(info.IsFloat());
  const skydome::ExrAttributes a = skydome::ReadExrAttributes(dome);
  ASSERT_TRUE(a.count("envmap"));
  EXPECT_EQ(std::get<skydome::ExrEnvmap>(a.at("envmap")), skydome::ExrEnvmap::kLatLong);
  const double zenith = std::get<double>(a.at("sunZenithDeg"));
  const double azimuth = std::get<double>(a.at("sunAzimuthDeg"));
  // SPA for the segment's site and time (the truth uses it too, but through TrueSky).
  const auto spa = skydome::ComputeSolarPosition(manifest_.time, manifest_.origin);
  EXPECT_NEAR(zenith, spa.zenith_deg, 0.05);
  EXPECT_NEAR(azimuth, spa.azimuth_deg, 0.05);
  // The direction from the contract's angle convention, written out here.
  const Eigen::Vector3d sun = std::get<Eigen::Vector3d>(a.at("sunDirectionEnu"));
  const double th = zenith * M_PI / 180, ph = azimuth * M_PI / 180;
  EXPECT_LT((sun - Eigen::Vector3d(std::sin(th) * std::sin(ph), std::sin(th) * std::cos(ph), std::cos(th))).norm(),
            1e-6);
  // Lower hemisphere zero (the contract), sky above it positive and bluer than red.
  const skydome::RawImage im = skydome::ReadImage(dome);
  const int w = im.stored.width_px, h = im.stored.height_px;
  for (int x = 0; x < w; x += 7) EXPECT_EQ(im.stored.At(x, h - 1, 0), 0.0f);
  const float zr = im.stored.At(w / 2, 0, 0), zb = im.stored.At(w / 2, 0, 2);
  EXPECT_GT(zr, 0.0f);
  EXPECT_GT(zb, zr);  // a clear zenith is blue
  EXPECT_EQ(truth_["dome"]["grid"][0].get<int>(), w);
}

TEST_F(SynthSegment, LabelsMatchImagesAndTheContractMapping) {
  std::set<int> contract_sky;
  for (const auto& l : truth_["labels"]["legend"]) {
    if (l["contract_sky"].get<bool>()) contract_sky.insert(l["value"].get<int>());
  }
  // sky 1, cloud 2, sun 3 are sky in the contract; nothing else is.
  EXPECT_EQ(contract_sky, (std::set<int>{1, 2, 3}));
  ASSERT_EQ(truth_["images"].size(), manifest_.images.size());
  for (const auto& image : manifest_.images) {
    const fs::path lp = kDir / "truth" / "labels" / image.file;
    const fs::path sp = kDir / "truth" / "labels_sky" / image.file;
    const skydome::RawImage labels = skydome::ReadImage(lp);
    const skydome::RawImage sky = skydome::ReadImage(sp);
    const auto& cam = manifest_.cameras.at(image.camera).intrinsics;
    ASSERT_EQ(labels.stored.width_px, cam.width_px);
    ASSERT_EQ(labels.stored.height_px, cam.height_px);
    EXPECT_EQ(labels.file_channels, 1);
    std::size_t n_sky = 0, n_ground = 0;
    for (std::size_t i = 0; i < labels.stored.PixelCount(); ++i) {
      const int l = static_cast<int>(labels.stored.rgb[3 * i]);
      const int s = static_cast<int>(sky.stored.rgb[3 * i]);
      ASSERT_LE(l, 8);
      ASSERT_EQ(s, contract_sky.count(l) ? 255 : 0) << image.file << " pixel " << i;
      n_sky += s == 255;
      n_ground += l == 7;
    }
    // Cameras looking up see sky; every camera sees some of the world or the sky.
    if (image.camera.rfind("up_", 0) == 0) EXPECT_GT(n_sky, labels.stored.PixelCount() / 10) << image.file;
    if (image.camera == "front" || image.camera == "back") EXPECT_GT(n_ground, 0u) << image.file;
  }
}

TEST_F(SynthSegment, RelativeRadianceTimesTheFactorIsTheTruthDome) {
  // The contract's relative radiance DN / (wb * exposure * gain * flat), less the image's true
  // veil, times truth.json's factor, against the truth dome along the pixel's true direction.
  const Eigen::Vector3d sun(truth_["sun"]["direction_enu"][0], truth_["sun"]["direction_enu"][1],
                            truth_["sun"]["direction_enu"][2]);
  const skydome::RawImage dome_im = skydome::ReadImage(kDir / "truth" / "dome.exr");
  skydome::Dome dome(skydome::DomeGrid{dome_im.stored.width_px, dome_im.stored.height_px});
  dome.rgb = dome_im.stored.rgb;
  std::size_t checked_images = 0;
  for (std::size_t k = 0; k < manifest_.images.size(); ++k) {
    const auto& image = manifest_.images[k];
    if (image.camera.rfind("up_", 0) != 0) continue;
    const json& t = truth_["images"][k];
    ASSERT_EQ(t["file"], image.file);
    const auto& spec = manifest_.cameras.at(image.camera);
    const skydome::Camera camera = skydome::Camera::Create(spec.intrinsics, image.camera);
    const skydome::RawImage stored = skydome::ReadImage(image.path, {.bit_depth = 12});
    const skydome::RawImage flat = skydome::ReadImage(spec.flat_field);
    const skydome::RawImage labels = skydome::ReadImage(kDir / "truth" / "labels" / image.file);
    const auto& q = t["true_pose"]["rotation_wxyz"];
    const Eigen::Quaterniond R(q[0], q[1], q[2], q[3]);
    std::vector<double> ratio[3];
    for (int y = 2; y < stored.stored.height_px - 2; y += 3) {
      for (int x = 2; x < stored.stored.width_px - 2; x += 3) {
        if (labels.stored.At(x, y, 0) != 1.0f || stored.stored.IsOverexposed(x, y)) continue;
        const auto ray = camera.Unproject(Eigen::Vector2d(x, y));
        if (!ray) continue;
        const Eigen::Vector3d d = R * *ray;
        if (d.z() < 0.1 || std::acos(std::clamp(d.dot(sun), -1.0, 1.0)) < 10 * M_PI / 180) continue;
        const Eigen::Vector3d truth = dome.LookupEnu(d);
        for (int c = 0; c < 3; ++c) {
          const double rel = stored.stored.At(x, y, c) /
                             (spec.white_balance[c] * image.exposure_s * image.gain * flat.stored.At(x, y, c));
          const double value = (rel - t["veil_relative"][c].get<double>()) * t["relative_to_truth"][c].get<double>();
          ratio[c].push_back(value / truth[c]);
        }
      }
    }
    ASSERT_GT(ratio[0].size(), 200u) << image.file;
    for (int c = 0; c < 3; ++c) {
      std::nth_element(ratio[c].begin(), ratio[c].begin() + ratio[c].size() / 2, ratio[c].end());
      EXPECT_NEAR(ratio[c][ratio[c].size() / 2], 1.0, 0.05) << image.file << " channel " << c;
    }
    ++checked_images;
  }
  EXPECT_EQ(checked_images, 2u);
}

TEST_F(SynthSegment, TruthRecordsTheFactorFromTheSensorOptions) {
  // relative -> truth = gain_e_per_dn / radiance_to_electrons (sensor_model.hpp's chain).
  const json& s = truth_["options"]["sensor"];
  for (int c = 0; c < 3; ++c) {
    const double expected = s["gain_e_per_dn"].get<double>() / s["radiance_to_electrons"][c].get<double>();
    EXPECT_NEAR(truth_["relative_to_truth"][c].get<double>(), expected, 1e-12 * expected);
  }
  EXPECT_EQ(truth_["options"]["preset"], "clear");
  EXPECT_EQ(truth_["options"]["seed"], 1);
  for (const auto& e : truth_["images"]) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(e["veil_relative"][c].get<double>(), 0.0);
      EXPECT_TRUE(std::isfinite(e["veil_relative"][c].get<double>()));
    }
  }
  EXPECT_NE(truth_["dome"]["note"].get<std::string>().find("centre"), std::string::npos);
}

/// veil = b median(L) + v E_sun frac / pi cos(gamma)^p (docs/sensor_model.md), in relative radiance:
/// the sun's part from truth.json's own numbers; the base part against the stored image's median
/// relative radiance, less the veil, which is the scene's median radiance (to noise and glare).
/// Returns how many images show the sun's disk (label 3 at the sun's pixel).
std::size_t CheckVeil(const fs::path& dir) {
  const skydome::SegmentManifest manifest = skydome::LoadSegmentManifest(dir / "segment.json");
  const json truth = ReadJson(dir / "truth" / "truth.json");
  const json& flare = truth["options"]["sensor"]["flare"];
  const double v = flare["veil"]["strength"], p = flare["veil_exponent"], b = flare["veil_scene"]["strength"];
  EXPECT_GT(b, 0.0);
  std::size_t sun_shown = 0;
  for (std::size_t k = 0; k < manifest.images.size(); ++k) {
    const auto& image = manifest.images[k];
    const json& t = truth["images"][k];
    const double fraction = t["sun_visible_fraction"];
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    if (t["sun_visible"].get<bool>()) EXPECT_GT(fraction, 0.0) << image.file;
    const skydome::RawImage labels = skydome::ReadImage(dir / "truth" / "labels" / image.file);
    if (t["sun_in_view"].get<bool>()) {
      // The renderer's own ray through the sun's pixel sees the sun exactly when the shadow rays do.
      const int x = static_cast<int>(std::lround(t["sun_pixel"][0].get<double>()));
      const int y = static_cast<int>(std::lround(t["sun_pixel"][1].get<double>()));
      const bool label_sun = labels.stored.At(x, y, 0) == 3.0f;
      if (fraction == 1.0) EXPECT_TRUE(label_sun) << image.file;
      if (fraction == 0.0) EXPECT_FALSE(label_sun) << image.file;
      sun_shown += label_sun ? 1 : 0;
    }
    const double cos_axis = std::cos(t["sun_angle_to_axis_deg"].get<double>() * M_PI / 180.0);
    const auto& spec = manifest.cameras.at(image.camera);
    const skydome::RawImage stored = skydome::ReadImage(image.path, {.bit_depth = 12});
    const skydome::RawImage flat = skydome::ReadImage(spec.flat_field);
    for (int c = 0; c < 3; ++c) {
      const double to_truth = t["relative_to_truth"][c];
      const double e_sun = truth["sun"]["direct_irradiance_rgb"][c];
      const double sun_part = cos_axis > 0 ? v * e_sun * fraction / M_PI * std::pow(cos_axis, p) / to_truth : 0.0;
      const double veil = t["veil_relative"][c];
      std::vector<double> rel;
      for (int y = 0; y < stored.stored.height_px; y += 2)
        for (int x = 0; x < stored.stored.width_px; x += 2)
          rel.push_back(stored.stored.At(x, y, c) /
                        (spec.white_balance[c] * image.exposure_s * image.gain * flat.stored.At(x, y, c)));
      std::nth_element(rel.begin(), rel.begin() + rel.size() / 2, rel.end());
      const double base = b * (rel[rel.size() / 2] - veil);
      EXPECT_NEAR(veil - sun_part, base, 0.15 * base + 1e-9) << image.file << " channel " << c;
    }
  }
  return sun_shown;
}

TEST_F(SynthSegment, VeilIsTheBasePartPlusTheVisibleSunsPart) {
  // Seed 1's street hides the sun from the rig: only the base veil, and no sun in any image.
  EXPECT_EQ(CheckVeil(kDir), 0u);
  for (const auto& t : truth_["images"]) EXPECT_EQ(t["sun_visible_fraction"].get<double>(), 0.0);
}

TEST(SampleSegment, LoadsAndItsHalfFloatFlatFieldIsTheVignetting) {
  // samples/street-clear: `skydome synth --size sample`, committed. Its one flat-field is half
  // float: within half's rounding (2^-11 relative) of the sensor's exact factors. (Core's
  // LoadFlatField reading it is tested in apps.SynthCommand.)
  const fs::path dir = fs::path(SKYDOME_SOURCE_DIR) / "samples" / "street-clear";
  const skydome::SegmentManifest m = skydome::LoadSegmentManifest(dir / "segment.json");
  EXPECT_EQ(m.images.size(), 6u);
  const json truth = ReadJson(dir / "truth" / "truth.json");
  EXPECT_EQ(truth["options"]["size"], "sample");
  std::set<fs::path> flats;
  for (const auto& [name, camera] : m.cameras) flats.insert(camera.flat_field);
  ASSERT_EQ(flats.size(), 1u);
  const skydome::RawImage flat = skydome::ReadImage(*flats.begin());
  EXPECT_EQ(flat.stored_type, skydome::StoredType::kHalf);
  const json& vignetting = truth["options"]["sensor"]["vignetting"];
  skydome::VignettingOptions o;
  o.enabled = vignetting["enabled"];
  o.strength = vignetting["strength"];
  o.corner_angle_deg = vignetting["corner_angle_deg"];
  const skydome::FlatField exact = skydome::MakeFlatField(flat.stored.width_px, flat.stored.height_px, o);
  ASSERT_EQ(flat.stored.rgb.size(), exact.factor.size());
  double worst = 0;
  for (std::size_t i = 0; i < exact.factor.size(); ++i)
    worst = std::max(worst, std::abs(double(flat.stored.rgb[i]) / exact.factor[i] - 1.0));
  EXPECT_LE(worst, std::ldexp(1.0, -11));
  EXPECT_GT(worst, 0.0);  // it is half, not float
  std::printf("half-float flat-field: largest relative error %.3g\n", worst);
}

TEST(SampleSegment, TheVisibleSunAddsItsVeil) {
  // Seed 4's street leaves the sun visible: right and up_right show its disk, and the veil holds
  // the sun's part on top of the base one.
  EXPECT_EQ(CheckVeil(fs::path(SKYDOME_SOURCE_DIR) / "samples" / "street-clear"), 2u);
}

}  // namespace
