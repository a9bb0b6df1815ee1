#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "skydome/core/error.hpp"
#include "skydome/core/segment_images.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;

const fs::path kSample = fs::path(SKYDOME_SOURCE_DIR) / "samples" / "segment" / "segment.json";

/// The flat-field's Y channel read with OpenEXR itself.
std::vector<float> ReadFlatY(const fs::path& path, int width, int height) {
  std::vector<float> values(static_cast<std::size_t>(width) * height);
  Imf::InputFile file(path.string().c_str());
  Imf::FrameBuffer frame;
  frame.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data()), sizeof(float),
                               sizeof(float) * width));
  file.setFrameBuffer(frame);
  file.readPixels(0, height - 1);
  return values;
}

TEST(SegmentImages, SampleImageToRelativeRadianceMatchesTheFormulaOnOpenCVsValues) {
  const SegmentManifest manifest = LoadSegmentManifest(kSample);
  const ImageEntry& image = manifest.images.at(0);
  const CameraSpec& camera = manifest.cameras.at(image.camera);
  ASSERT_FALSE(camera.flat_field.empty());
  const FlatField flat = LoadFlatField(camera.flat_field);
  const LinearImage radiance = ReadRelativeRadiance(image, camera, &flat);

  const cv::Mat bgr = cv::imread(image.path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(bgr.type(), CV_16UC3);
  const std::vector<float> flat_y = ReadFlatY(camera.flat_field, bgr.cols, bgr.rows);
  ASSERT_EQ(radiance.width_px, bgr.cols);
  ASSERT_EQ(radiance.height_px, bgr.rows);
  for (int y = 0; y < bgr.rows; y += 7) {
    for (int x = 0; x < bgr.cols; x += 5) {
      const cv::Vec3w dn = bgr.at<cv::Vec3w>(y, x);
      const double f = flat_y[y * bgr.cols + x];
      for (int c = 0; c < 3; ++c) {
        const double expected =
            dn[2 - c] / (camera.white_balance[c] * image.exposure_s * image.gain * f);
        EXPECT_NEAR(radiance.At(x, y, c), expected, 1e-6 * expected) << x << "," << y << "," << c;
      }
    }
  }
}

TEST(SegmentImages, SampleGlareIsFlaggedOnStoredTwelveBitValues) {
  const SegmentManifest manifest = LoadSegmentManifest(kSample);
  const ImageEntry& image = manifest.images.at(1);  // right_000: the sun, clipped
  const CameraSpec& camera = manifest.cameras.at(image.camera);
  const LinearImage radiance = ReadRelativeRadiance(image, camera, nullptr);
  const cv::Mat bgr = cv::imread(image.path.string(), cv::IMREAD_UNCHANGED);
  int clipped_blue = 0, flagged_blue = 0, clipped_red = 0, flagged_red = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      clipped_blue += bgr.at<cv::Vec3w>(y, x)[0] >= 4095;
      clipped_red += bgr.at<cv::Vec3w>(y, x)[2] >= 4095;
      flagged_blue += radiance.IsChannelSaturated(x, y, 2);
      flagged_red += radiance.IsChannelSaturated(x, y, 0);
    }
  }
  EXPECT_GT(clipped_blue, 0);
  EXPECT_EQ(flagged_blue, clipped_blue);
  EXPECT_EQ(flagged_red, clipped_red);
  EXPECT_LT(clipped_red, clipped_blue);  // blue clips first, one channel at a time
}

TEST(SegmentImages, CameraWithFlatFieldNeedsIt) {
  const SegmentManifest manifest = LoadSegmentManifest(kSample);
  const ImageEntry& image = manifest.images.at(0);
  EXPECT_THROW(ReadRelativeRadiance(image, manifest.cameras.at(image.camera), nullptr), InputError);
}

TEST(SegmentImages, OptionsFollowTheCamera) {
  CameraSpec camera;
  camera.bit_depth = 12;
  camera.saturation = 4000;
  camera.white_balance = {2, 1, 3};
  EXPECT_EQ(ReadOptionsFor(camera).bit_depth, 12);
  EXPECT_EQ(ReadOptionsFor(camera).saturation, 4000.0);
  camera.bit_depth = 32;
  EXPECT_EQ(ReadOptionsFor(camera).bit_depth, 0);
  ImageEntry image;
  image.exposure_s = 0.01;
  image.gain = 4;
  const ExposureSettings settings = ExposureFor(camera, image);
  EXPECT_EQ(settings.white_balance, camera.white_balance);
  EXPECT_EQ(settings.exposure_s, 0.01);
  EXPECT_EQ(settings.gain, 4.0);
}

}  // namespace
}  // namespace skydome
