#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "skydome/core/error.hpp"
#include "skydome/core/segment_manifest.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kW = 16;
constexpr int kH = 12;

void WriteFlatY(const fs::path& path, int width, int height, float value) {
  std::vector<float> values(static_cast<std::size_t>(width) * height, value);
  Imf::Header header(width, height);
  header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
  Imf::FrameBuffer frame;
  frame.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data()), sizeof(float),
                               sizeof(float) * width));
  Imf::OutputFile file(path.string().c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(height);
}

/// A valid two-camera segment in a temporary folder; each test breaks one thing in `manifest_`.
class SegmentManifestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("skydome_manifest_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_ / "images");
    fs::create_directories(folder_ / "calib");
    const cv::Mat image16(kH, kW, CV_16UC3, cv::Scalar(3000, 2000, 1000));
    const cv::Mat image8(kH, kW, CV_8UC3, cv::Scalar(30, 20, 10));
    for (const char* name : {"left_000.png", "left_001.png", "right_000.png"}) {
      ASSERT_TRUE(cv::imwrite((folder_ / "images" / name).string(), image16));
    }
    ASSERT_TRUE(cv::imwrite((folder_ / "images" / "small.png").string(), cv::Mat(8, 10, CV_16UC3)));
    ASSERT_TRUE(cv::imwrite((folder_ / "images" / "eight.png").string(), image8));
    WriteFlatY(folder_ / "calib" / "left_flat.exr", kW, kH, 0.9f);
    WriteFlatY(folder_ / "calib" / "small_flat.exr", 4, 3, 0.9f);
    { std::ofstream(folder_ / "lidar.las") << "stand-in"; }

    manifest_ = json::parse(R"({
      "version": 1,
      "name": "street-0042",
      "origin": {"lat": 48.8443, "lon": 2.4237, "height": 35.0},
      "time": "2011-07-19T09:12:31Z",
      "cameras": {
        "left": {"model": "opencv", "width": 16, "height": 12,
                 "fx": 11.0, "fy": 11.5, "cx": 7.5, "cy": 5.5,
                 "distortion": [-0.12, 0.03, 0.0, 0.0, 0.0],
                 "bit_depth": 12, "flat_field": "calib/left_flat.exr",
                 "white_balance": [1.9, 1.0, 1.6]},
        "right": {"model": "pinhole", "width": 16, "height": 12,
                  "fx": 10.0, "fy": 10.0, "cx": 7.5, "cy": 5.5, "saturation": 4000}
      },
      "images": [
        {"file": "images/left_000.png", "camera": "left", "time": "2011-07-19T09:12:31.250Z",
         "position": [12.3, -4.1, 2.6], "rotation_wxyz": [0.5, -0.5, 0.5, -0.5],
         "exposure_s": 0.002, "gain": 2.0},
        {"file": "images/left_001.png", "camera": "left",
         "position": [14.3, -4.1, 2.6], "rotation_wxyz": [0.5, -0.5, 0.5, -0.5],
         "exposure_s": 0.004},
        {"file": "images/right_000.png", "camera": "right", "time": "2011-07-19T09:12:33Z",
         "position": [12.3, -5.1, 2.6], "rotation_wxyz": [1, 0, 0, 0], "exposure_s": 0.001}
      ],
      "geometry": [
        {"type": "point_cloud", "file": "lidar.las", "crs": "lambert93", "height_offset": 45.5}
      ]
    })");
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path Write() const {
    const fs::path path = folder_ / "segment.json";
    std::ofstream(path) << manifest_.dump(2);
    return path;
  }
  fs::path WriteText(const std::string& text) const {
    const fs::path path = folder_ / "segment.json";
    std::ofstream(path) << text;
    return path;
  }
  /// The message of the InputError that loading throws; fails the test if none is thrown.
  std::string ErrorOf(const LoadOptions& options = {}) const {
    const fs::path path = Write();
    try {
      LoadSegmentManifest(path, options);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
  }
  static bool Has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  }

  fs::path folder_;
  json manifest_;
};

TEST_F(SegmentManifestTest, ValidManifestParsesIntoTheExpectedNumbers) {
  const SegmentManifest m = LoadSegmentManifest(Write());
  EXPECT_EQ(m.version, 1);
  EXPECT_EQ(m.name, "street-0042");
  EXPECT_DOUBLE_EQ(m.origin.lat_deg, 48.8443);
  EXPECT_DOUBLE_EQ(m.origin.lon_deg, 2.4237);
  EXPECT_DOUBLE_EQ(m.origin.height_m, 35.0);
  // 2011-07-19T09:12:31Z: 1311066751 s after the epoch (Python's calendar.timegm).
  EXPECT_EQ(m.time.unix_seconds, 1311066751);
  EXPECT_DOUBLE_EQ(m.time.fraction_s, 0.0);
  EXPECT_TRUE(m.warnings.empty());
  EXPECT_EQ(m.folder, folder_);

  ASSERT_EQ(m.cameras.size(), 2u);
  const CameraSpec& left = m.cameras.at("left");
  EXPECT_EQ(left.name, "left");
  EXPECT_EQ(left.intrinsics.model, CameraModel::kOpenCV);
  EXPECT_EQ(left.intrinsics.width_px, 16);
  EXPECT_EQ(left.intrinsics.height_px, 12);
  EXPECT_DOUBLE_EQ(left.intrinsics.fx_px, 11.0);
  EXPECT_DOUBLE_EQ(left.intrinsics.fy_px, 11.5);
  EXPECT_DOUBLE_EQ(left.intrinsics.cx_px, 7.5);
  EXPECT_DOUBLE_EQ(left.intrinsics.cy_px, 5.5);
  EXPECT_EQ(left.intrinsics.distortion, (std::vector<double>{-0.12, 0.03, 0.0, 0.0, 0.0}));
  EXPECT_EQ(left.bit_depth, 12);
  EXPECT_FALSE(left.saturation.has_value());
  EXPECT_EQ(left.flat_field, folder_ / "calib/left_flat.exr");
  EXPECT_EQ(left.white_balance, (std::array<double, 3>{1.9, 1.0, 1.6}));
  const CameraSpec& right = m.cameras.at("right");
  EXPECT_EQ(right.intrinsics.model, CameraModel::kPinhole);
  EXPECT_EQ(right.bit_depth, 0);  // absent: the container's depth
  ASSERT_TRUE(right.saturation.has_value());
  EXPECT_DOUBLE_EQ(*right.saturation, 4000.0);
  EXPECT_TRUE(right.flat_field.empty());
  EXPECT_EQ(right.white_balance, (std::array<double, 3>{1.0, 1.0, 1.0}));

  ASSERT_EQ(m.images.size(), 3u);
  const ImageEntry& first = m.images[0];
  EXPECT_EQ(first.file, "images/left_000.png");
  EXPECT_EQ(first.path, folder_ / "images/left_000.png");
  EXPECT_EQ(first.camera, "left");
  EXPECT_TRUE(first.has_own_time);
  EXPECT_EQ(first.time.unix_seconds, 1311066751);
  EXPECT_DOUBLE_EQ(first.time.fraction_s, 0.25);
  EXPECT_DOUBLE_EQ(first.exposure_s, 0.002);
  EXPECT_DOUBLE_EQ(first.gain, 2.0);
  EXPECT_EQ(first.pose.C_world, Eigen::Vector3d(12.3, -4.1, 2.6));
  EXPECT_DOUBLE_EQ(first.pose.R_world_from_camera.w(), 0.5);
  EXPECT_DOUBLE_EQ(first.pose.R_world_from_camera.x(), -0.5);
  EXPECT_DOUBLE_EQ(first.pose.R_world_from_camera.y(), 0.5);
  EXPECT_DOUBLE_EQ(first.pose.R_world_from_camera.z(), -0.5);
  const ImageEntry& second = m.images[1];
  EXPECT_FALSE(second.has_own_time);  // takes the segment's
  EXPECT_EQ(second.time.unix_seconds, 1311066751);
  EXPECT_DOUBLE_EQ(second.gain, 1.0);
  EXPECT_EQ(m.images[2].time.unix_seconds, 1311066753);

  ASSERT_EQ(m.geometry.size(), 1u);
  EXPECT_EQ(m.geometry[0].type, GeometrySource::Type::kPointCloud);
  EXPECT_EQ(m.geometry[0].file, "lidar.las");
  EXPECT_EQ(m.geometry[0].crs.kind, Crs::Kind::kLambert93);
  EXPECT_DOUBLE_EQ(m.geometry[0].height_offset_m, 45.5);
}

TEST_F(SegmentManifestTest, QuaternionWithinToleranceIsNormalised) {
  manifest_["images"][2]["rotation_wxyz"] = {1.0005, 0, 0, 0};
  const SegmentManifest m = LoadSegmentManifest(Write());
  EXPECT_DOUBLE_EQ(m.images[2].pose.R_world_from_camera.w(), 1.0);
}

TEST_F(SegmentManifestTest, UnknownKeysGiveWarningsNotErrors) {
  manifest_["vehicle"] = "van 3";
  manifest_["cameras"]["left"]["lens"] = "8mm";
  manifest_["images"][1]["iso"] = 100;
  const SegmentManifest m = LoadSegmentManifest(Write());
  ASSERT_EQ(m.warnings.size(), 3u);
  std::string all;
  for (const auto& w : m.warnings) all += w + "\n";
  EXPECT_TRUE(Has(all, "segment.json: vehicle: unknown key")) << all;
  EXPECT_TRUE(Has(all, "cameras.left.lens")) << all;
  EXPECT_TRUE(Has(all, "images[1].iso")) << all;
}

TEST_F(SegmentManifestTest, MissingRequiredKeysAreNamed) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"version"}, "version"}, {{"origin"}, "origin"}, {{"time"}, "time"},
      {{"cameras"}, "cameras"}, {{"images"}, "images"},
  };
  for (const auto& [keys, named] : cases) {
    const json saved = manifest_;
    manifest_.erase(keys[0]);
    const std::string message = ErrorOf();
    EXPECT_TRUE(Has(message, "segment.json: " + named + ": required key is missing")) << message;
    manifest_ = saved;
  }
  manifest_["images"][1].erase("exposure_s");
  EXPECT_TRUE(Has(ErrorOf(), "images[1].exposure_s: required key is missing"));
  manifest_ = json::parse(manifest_.dump());
  manifest_["images"][1]["exposure_s"] = 0.004;
  manifest_["cameras"]["right"].erase("fx");
  EXPECT_TRUE(Has(ErrorOf(), "cameras.right.fx: required key is missing"));
  manifest_["cameras"]["right"]["fx"] = 10.0;
  manifest_["origin"].erase("height");
  EXPECT_TRUE(Has(ErrorOf(), "origin.height: required key is missing"));
  manifest_["origin"]["height"] = 35.0;
  manifest_["geometry"][0].erase("crs");
  EXPECT_TRUE(Has(ErrorOf(), "geometry[0].crs: required key is missing"));
}

TEST_F(SegmentManifestTest, WrongTypesAreNamed) {
  manifest_["cameras"]["left"]["width"] = "16";
  std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "cameras.left.width: must be an integer, not a string")) << message;
  manifest_["cameras"]["left"]["width"] = 16.5;
  EXPECT_TRUE(Has(ErrorOf(), "cameras.left.width: must be an integer, not 16.5"));
  manifest_["cameras"]["left"]["width"] = 16;
  manifest_["images"][0]["position"] = {1, 2};
  EXPECT_TRUE(Has(ErrorOf(), "images[0].position: must hold 3 numbers, not 2"));
  manifest_["images"][0]["position"] = {1, true, 3};
  EXPECT_TRUE(Has(ErrorOf(), "images[0].position[1]: must be a number, not a boolean"));
  manifest_["images"][0]["position"] = {1, 2, 3};
  manifest_["images"][0]["exposure_s"] = "fast";
  EXPECT_TRUE(Has(ErrorOf(), "images[0].exposure_s: must be a number, not a string"));
  manifest_["images"][0]["exposure_s"] = 0.002;
  manifest_["images"] = json::object();
  EXPECT_TRUE(Has(ErrorOf(), "images: must be an array"));
}

TEST_F(SegmentManifestTest, UnknownCameraNamesTheKeyAndTheKnownCameras) {
  manifest_["images"][2]["camera"] = "rear";
  const std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "images[2].camera: unknown camera \"rear\"")) << message;
  EXPECT_TRUE(Has(message, "left, right")) << message;
}

TEST_F(SegmentManifestTest, UnknownModelAndBadCameraValues) {
  manifest_["cameras"]["left"]["model"] = "kannala";
  EXPECT_TRUE(Has(ErrorOf(), "cameras.left.model: unknown camera model \"kannala\""));
  manifest_["cameras"]["left"]["model"] = "opencv";
  manifest_["cameras"]["left"]["height"] = 0;
  EXPECT_TRUE(Has(ErrorOf(), "cameras.left.height: must be > 0"));
  manifest_["cameras"]["left"]["height"] = 12;
  manifest_["cameras"]["left"]["bit_depth"] = 17;
  EXPECT_TRUE(Has(ErrorOf(), "cameras.left.bit_depth: must be 1..16"));
  manifest_["cameras"]["left"]["bit_depth"] = 12;
  manifest_["cameras"]["left"]["white_balance"] = {1.9, 1.0};
  EXPECT_TRUE(Has(ErrorOf(), "cameras.left.white_balance: must hold 3 numbers"));
  manifest_["cameras"]["left"]["white_balance"] = {1.9, 0.0, 1.6};
  EXPECT_TRUE(Has(ErrorOf(), "cameras.left.white_balance[1]: must be > 0"));
  manifest_["cameras"]["left"]["white_balance"] = {1.9, 1.0, 1.6};
  manifest_["cameras"]["left"]["saturation"] = 5000;
  EXPECT_TRUE(Has(ErrorOf(), "cameras.left.saturation: is above the largest 12-bit value"));
}

TEST_F(SegmentManifestTest, CameraModelRulesComeFromTheCameraModels) {
  manifest_["cameras"]["left"]["distortion"] = {-0.12, 0.03, 0.0};
  std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "segment.json: cameras.left: ")) << message;
  EXPECT_TRUE(Has(message, "opencv")) << message;
  manifest_["cameras"]["left"]["distortion"] = {-0.12, 0.03, 0.0, 0.0};
  manifest_["cameras"]["right"] = {{"model", "equirectangular"}, {"width", 16}, {"height", 12}};
  message = ErrorOf(LoadOptions{.check_files = false});
  EXPECT_TRUE(Has(message, "segment.json: cameras.right: ")) << message;
  EXPECT_TRUE(Has(message, "equirectangular")) << message;
  manifest_["cameras"]["right"]["width"] = 24;
  EXPECT_NO_THROW(LoadSegmentManifest(Write(), LoadOptions{.check_files = false}));
}

TEST_F(SegmentManifestTest, MissingFilesAreNamed) {
  manifest_["images"][1]["file"] = "images/nope.png";
  std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "images[1].file: images/nope.png not found")) << message;
  manifest_["images"][1]["file"] = "images/left_001.png";
  manifest_["cameras"]["left"]["flat_field"] = "calib/none.exr";
  EXPECT_TRUE(Has(ErrorOf(), "cameras.left.flat_field: calib/none.exr not found"));
  manifest_["cameras"]["left"]["flat_field"] = "calib/left_flat.exr";
  manifest_["geometry"][0]["file"] = "lidar/absent.las";
  EXPECT_TRUE(Has(ErrorOf(), "geometry[0].file: lidar/absent.las not found"));
  // Without file checks the same manifest loads.
  LoadOptions no_files;
  no_files.check_files = false;
  manifest_["images"][1]["file"] = "images/nope.png";
  EXPECT_NO_THROW(LoadSegmentManifest(Write(), no_files));
}

TEST_F(SegmentManifestTest, ImageOrFlatFieldOfAnotherSizeIsNamed) {
  manifest_["images"][2]["file"] = "images/small.png";
  std::string message = ErrorOf();
  EXPECT_TRUE(
      Has(message, "images[2].file: images/small.png is 10x8 but camera \"right\" is 16x12"))
      << message;
  manifest_["images"][2]["file"] = "images/right_000.png";
  manifest_["cameras"]["left"]["flat_field"] = "calib/small_flat.exr";
  message = ErrorOf();
  EXPECT_TRUE(Has(message, "cameras.left.flat_field: calib/small_flat.exr is 4x3")) << message;
  manifest_["cameras"]["left"]["flat_field"] = "images/left_000.png";
  EXPECT_TRUE(Has(ErrorOf(), "must be a float EXR"));
}

TEST_F(SegmentManifestTest, EightBitFileForATwelveBitCameraIsRejected) {
  manifest_["images"][0]["file"] = "images/eight.png";
  const std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "images[0].file: images/eight.png stores uint8")) << message;
  EXPECT_TRUE(Has(message, "bit_depth 12")) << message;
}

TEST_F(SegmentManifestTest, NonFiniteNumbersAreRejected) {
  // JSON has no literal for infinity or NaN: an overflowing number is how one arrives.
  std::string text = manifest_.dump(2);
  text.replace(text.find("0.002"), 5, "1e999");
  fs::path path = WriteText(text);
  try {
    LoadSegmentManifest(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.what(), "segment.json")) << e.what();
    EXPECT_TRUE(Has(e.what(), "1e999")) << e.what();
  }
  text = manifest_.dump(2);
  text.replace(text.find("0.002"), 5, "NaN");
  path = WriteText(text);
  try {
    LoadSegmentManifest(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.what(), "segment.json: not valid JSON")) << e.what();
    EXPECT_TRUE(Has(e.what(), "line")) << e.what();
  }
}

TEST_F(SegmentManifestTest, QuaternionFarFromUnitLength) {
  manifest_["images"][1]["rotation_wxyz"] = {1.0, 0.5, 0.0, 0.0};
  const std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "segment.json: images[1]")) << message;
  EXPECT_TRUE(Has(message, "rotation_wxyz")) << message;
  EXPECT_TRUE(Has(message, "norm")) << message;
}

TEST_F(SegmentManifestTest, TimeWithoutZone) {
  manifest_["images"][0]["time"] = "2011-07-19T09:12:31.250";
  std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "segment.json: images[0].time: ")) << message;
  manifest_["images"][0]["time"] = "2011-07-19T09:12:31.250Z";
  manifest_["time"] = "2011-07-19 09:12";
  message = ErrorOf();
  EXPECT_TRUE(Has(message, "segment.json: time: ")) << message;
}

TEST_F(SegmentManifestTest, LatitudeOutOfRange) {
  manifest_["origin"]["lat"] = 95;
  const std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "segment.json: origin.lat: latitude 95")) << message;
  manifest_["origin"]["lat"] = 48.8;
  manifest_["origin"]["lon"] = -181;
  EXPECT_TRUE(Has(ErrorOf(), "origin.lon: longitude -181"));
}

TEST_F(SegmentManifestTest, PositionFarFromTheOriginLooksGeoreferenced) {
  manifest_["images"][2]["position"] = {1000e3, 0, 0};
  std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "images[2].position: is 1000 km from the origin")) << message;
  manifest_["images"][2]["position"] = {652000.0, 6862000.0, 35.0};  // Lambert-93 by mistake
  EXPECT_TRUE(Has(ErrorOf(), "images[2].position"));
  manifest_["images"][2]["position"] = {99e3, 0, 0};  // within the limit
  EXPECT_NO_THROW(LoadSegmentManifest(Write()));
}

TEST_F(SegmentManifestTest, VersionMustBeOne) {
  manifest_["version"] = 2;
  EXPECT_TRUE(Has(ErrorOf(), "segment.json: version: version 2 is not supported"));
  manifest_["version"] = "1";
  EXPECT_TRUE(Has(ErrorOf(), "version: must be an integer"));
}

TEST_F(SegmentManifestTest, NonPositiveExposureOrGain) {
  manifest_["images"][0]["exposure_s"] = 0;
  EXPECT_TRUE(Has(ErrorOf(), "images[0].exposure_s: must be > 0"));
  manifest_["images"][0]["exposure_s"] = 0.002;
  manifest_["images"][0]["gain"] = -1;
  EXPECT_TRUE(Has(ErrorOf(), "images[0].gain: must be > 0"));
}

TEST_F(SegmentManifestTest, GeometryTypeAndCrsAreChecked) {
  manifest_["geometry"][0]["type"] = "voxels";
  EXPECT_TRUE(Has(ErrorOf(), "geometry[0].type: unknown type \"voxels\""));
  manifest_["geometry"][0]["type"] = "mesh";
  manifest_["geometry"][0]["crs"] = "epsg:4326";
  const std::string message = ErrorOf();
  EXPECT_TRUE(Has(message, "geometry[0].crs: ")) << message;
  EXPECT_TRUE(Has(message, "epsg:4326")) << message;
}

TEST_F(SegmentManifestTest, EmptyImagesOrCamerasAndGeometryAbsent) {
  manifest_.erase("geometry");
  EXPECT_TRUE(LoadSegmentManifest(Write()).geometry.empty());
  manifest_["images"] = json::array();
  EXPECT_TRUE(Has(ErrorOf(), "images: must hold at least one image"));
  manifest_["cameras"] = json::object();
  EXPECT_TRUE(Has(ErrorOf(), "cameras: must hold at least one camera"));
}

TEST_F(SegmentManifestTest, MissingOrBrokenManifestFile) {
  try {
    LoadSegmentManifest(folder_ / "absent.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.what(), "absent.json: file not found")) << e.what();
  }
  try {
    LoadSegmentManifest(folder_);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.what(), "is a folder, not a manifest file")) << e.what();
  }
  const fs::path path = WriteText("{\"version\": 1,\n \"name\": }");
  try {
    LoadSegmentManifest(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.what(), "segment.json: not valid JSON")) << e.what();
    EXPECT_TRUE(Has(e.what(), "line 2")) << e.what();
  }
  WriteText("[1, 2]");
  try {
    LoadSegmentManifest(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.what(), "must hold a JSON object")) << e.what();
  }
}

TEST(SampleSegment, BundledSampleIsValidWithoutWarnings) {
  const fs::path path = fs::path(SKYDOME_SOURCE_DIR) / "samples" / "segment" / "segment.json";
  const SegmentManifest m = LoadSegmentManifest(path);
  EXPECT_EQ(m.cameras.size(), 2u);
  EXPECT_EQ(m.images.size(), 4u);
  EXPECT_TRUE(m.warnings.empty());
  EXPECT_DOUBLE_EQ(m.origin.lat_deg, 48.8443);
  EXPECT_FALSE(m.cameras.at("left").flat_field.empty());
}

}  // namespace
}  // namespace skydome
