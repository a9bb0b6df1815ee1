#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/radiometry.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;

class Radiometry : public test::ScratchFolderTest {};

using test::MessageOf;

/// A float EXR flat-field written with OpenEXR itself; `names` {"R","G","B"} or {"Y"}.
void WriteFlat(const fs::path& path, int width, int height, const std::vector<std::string>& names,
               std::vector<float> values) {
  Imf::Header header(width, height);
  Imf::FrameBuffer frame;
  const std::size_t n = names.size();
  for (std::size_t c = 0; c < n; ++c) {
    header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data() + c),
                                      sizeof(float) * n, sizeof(float) * n * width));
  }
  Imf::OutputFile file(path.string().c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(height);
}

RawImage OnePixel(float r, float g, float b) {
  RawImage raw;
  raw.stored = LinearImage(1, 1);
  raw.stored.rgb = {r, g, b};
  raw.source = "one.png";
  return raw;
}

TEST_F(Radiometry, ContractFormulaAgainstHandComputedNumbers) {
  // L_c = DN_c / (wb_c * t * gain * flat_c), by hand:
  //   R: 1000 / (2.0 * 0.01 * 2 * 0.5) = 50000
  //   G: 2000 / (1.0 * 0.01 * 2 * 1.0) = 100000
  //   B: 3000 / (1.5 * 0.01 * 2 * 0.8) = 125000
  FlatField flat;
  flat.width_px = flat.height_px = 1;
  flat.rgb = {0.5f, 1.0f, 0.8f};
  ExposureSettings settings;
  settings.white_balance = {2.0, 1.0, 1.5};
  settings.exposure_s = 0.01;
  settings.gain = 2.0;
  const LinearImage out = ToRelativeRadiance(OnePixel(1000, 2000, 3000), settings, &flat);
  EXPECT_FLOAT_EQ(out.rgb[0], 50000.0f);
  EXPECT_FLOAT_EQ(out.rgb[1], 100000.0f);
  EXPECT_FLOAT_EQ(out.rgb[2], 125000.0f);

  // Without a flat-field: 1000 / (2 * 0.01 * 2) = 25000, 2000 / 0.02 = 100000, 3000 / 0.03 =
  // 100000.
  const LinearImage plain = ToRelativeRadiance(OnePixel(1000, 2000, 3000), settings);
  EXPECT_FLOAT_EQ(plain.rgb[0], 25000.0f);
  EXPECT_FLOAT_EQ(plain.rgb[1], 100000.0f);
  EXPECT_FLOAT_EQ(plain.rgb[2], 100000.0f);
}

TEST_F(Radiometry, RosyArtifactFlagsComeFromStoredValues) {
  // Two 12-bit pixels in a 16-bit PNG. Pixel 0: blue clipped at 4095. Pixel 1: blue 3000, not
  // clipped. The flat-field darkens blue (0.6 and 0.5): after division pixel 1's blue is 6000,
  // above 4095, and pixel 0's 6825. Clipping is a property of the stored value: pixel 0 is flagged
  // on blue only, pixel 1 not at all, whatever the division did.
  cv::Mat bgr(1, 2, CV_16UC3);
  bgr.at<cv::Vec3w>(0, 0) = cv::Vec3w(4095, 3000, 2500);
  bgr.at<cv::Vec3w>(0, 1) = cv::Vec3w(3000, 2000, 1500);
  ASSERT_TRUE(cv::imwrite(Path("sky.png").string(), bgr));
  WriteFlat(Path("flat.exr"), 2, 1, {"R", "G", "B"}, {0.9f, 0.8f, 0.6f, 0.9f, 0.8f, 0.5f});
  ReadImageOptions options;
  options.bit_depth = 12;
  const RawImage raw = ReadImage(Path("sky.png"), options);
  const FlatField flat = LoadFlatField(Path("flat.exr"));
  const LinearImage out = ToRelativeRadiance(raw, ExposureSettings{}, &flat);
  EXPECT_EQ(out.saturated[0], kSaturatedB);
  EXPECT_EQ(out.saturated[1], 0);
  EXPECT_FLOAT_EQ(out.At(0, 0, 2), 4095.0f / 0.6f);
  EXPECT_FLOAT_EQ(out.At(1, 0, 2), 6000.0f);
  EXPECT_FLOAT_EQ(out.At(1, 0, 0), 1500.0f / 0.9f);
  EXPECT_GT(out.At(1, 0, 2), 4095.0f);  // a test on the result would have flagged it
}

TEST_F(Radiometry, SingleChannelFlatFieldAppliesToAllChannels) {
  WriteFlat(Path("y.exr"), 1, 1, {"Y"}, {0.25f});
  const FlatField flat = LoadFlatField(Path("y.exr"));
  EXPECT_EQ(flat.rgb, (std::vector<float>{0.25f, 0.25f, 0.25f}));
  const LinearImage out = ToRelativeRadiance(OnePixel(1, 2, 3), ExposureSettings{}, &flat);
  EXPECT_FLOAT_EQ(out.rgb[0], 4.0f);
  EXPECT_FLOAT_EQ(out.rgb[1], 8.0f);
  EXPECT_FLOAT_EQ(out.rgb[2], 12.0f);
}

TEST_F(Radiometry, FlatFieldSizeMismatchNamesTheFile) {
  WriteFlat(Path("small_flat.exr"), 2, 2, {"Y"}, {1, 1, 1, 1});
  const FlatField flat = LoadFlatField(Path("small_flat.exr"));
  const std::string message =
      MessageOf([&] { ToRelativeRadiance(OnePixel(1, 1, 1), ExposureSettings{}, &flat); });
  EXPECT_NE(message.find("small_flat.exr"), std::string::npos);
  EXPECT_NE(message.find("2x2"), std::string::npos);
  EXPECT_THROW(ToRelativeRadiance(OnePixel(1, 1, 1), ExposureSettings{}, &flat), InputError);
}

TEST_F(Radiometry, FlatFieldZeroNegativeOrNonFiniteNamesTheFile) {
  const std::vector<std::pair<std::string, float>> bad = {{"zero.exr", 0.0f},
                                                          {"negative.exr", -0.5f},
                                                          {"nan.exr", std::nanf("")},
                                                          {"inf.exr", INFINITY}};
  for (const auto& [name, value] : bad) {
    WriteFlat(Path(name), 2, 1, {"R", "G", "B"}, {1, 1, 1, 1, value, 1});
    EXPECT_THROW(LoadFlatField(Path(name)), InputError) << name;
    const std::string message = MessageOf([&] { LoadFlatField(Path(name)); });
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find("(1, 0)"), std::string::npos) << message;
  }
}

TEST_F(Radiometry, FlatFieldMustBeAFloatExr) {
  cv::Mat png(1, 1, CV_16UC3, cv::Scalar(1, 1, 1));
  ASSERT_TRUE(cv::imwrite(Path("flat.png").string(), png));
  const std::string message = MessageOf([&] { LoadFlatField(Path("flat.png")); });
  EXPECT_NE(message.find("flat.png"), std::string::npos);
  EXPECT_NE(message.find("float EXR"), std::string::npos);
  EXPECT_THROW(LoadFlatField(Path("absent.exr")), InputError);
}

TEST_F(Radiometry, NonPositiveExposureGainOrWhiteBalanceIsRejected) {
  ExposureSettings settings;
  settings.exposure_s = 0;
  EXPECT_NE(MessageOf([&] { ToRelativeRadiance(OnePixel(1, 1, 1), settings); }).find("exposure_s"),
            std::string::npos);
  settings = {};
  settings.gain = -1;
  EXPECT_THROW(ToRelativeRadiance(OnePixel(1, 1, 1), settings), InputError);
  settings = {};
  settings.white_balance[2] = std::nan("");
  EXPECT_NE(
      MessageOf([&] { ToRelativeRadiance(OnePixel(1, 1, 1), settings); }).find("white_balance[2]"),
      std::string::npos);
}

}  // namespace
}  // namespace skydome
