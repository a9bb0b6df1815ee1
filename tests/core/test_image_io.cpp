#include <ImfChannelList.h>
#include <ImfEnvmapAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfRgbaFile.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "support/scratch.hpp"

namespace skydome {
namespace {

namespace fs = std::filesystem;

class ImageIo : public test::ScratchFolderTest {};

using test::MessageOf;

/// Writes an EXR with OpenEXR's own API, channels of FLOAT or HALF from interleaved values.
void WriteExrByHand(const fs::path& path, int width, int height,
                    const std::vector<std::string>& names, std::vector<float> values,
                    Imf::PixelType type = Imf::FLOAT) {
  Imf::Header header(width, height);
  Imf::FrameBuffer frame;
  const std::size_t n = names.size();
  std::vector<half> halves(values.begin(), values.end());
  for (std::size_t c = 0; c < n; ++c) {
    header.channels().insert(names[c], Imf::Channel(type));
    char* base = type == Imf::FLOAT ? reinterpret_cast<char*>(values.data() + c)
                                    : reinterpret_cast<char*>(halves.data() + c);
    const std::size_t size = type == Imf::FLOAT ? sizeof(float) : sizeof(half);
    frame.insert(names[c], Imf::Slice(type, base, size * n, size * n * width));
  }
  Imf::OutputFile file(path.string().c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(height);
}

TEST_F(ImageIo, Reads8BitPngAsRgbFromOpenCVsBgr) {
  cv::Mat bgr(2, 3, CV_8UC3);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(10 * x + y, 100 + x, 200 + y);
  ASSERT_TRUE(cv::imwrite(Path("a.png").string(), bgr));
  const RawImage raw = ReadImage(Path("a.png"));
  ASSERT_EQ(raw.stored.width_px, 3);
  ASSERT_EQ(raw.stored.height_px, 2);
  EXPECT_EQ(raw.stored_type, StoredType::kUint8);
  EXPECT_EQ(raw.file_channels, 3);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      EXPECT_EQ(raw.stored.At(x, y, 0), 200.0f + y);  // R was OpenCV's third channel
      EXPECT_EQ(raw.stored.At(x, y, 1), 100.0f + x);
      EXPECT_EQ(raw.stored.At(x, y, 2), 10.0f * x + y);
      EXPECT_FALSE(raw.stored.IsOverexposed(x, y));
    }
  }
}

TEST_F(ImageIo, TwelveBitValuesInSixteenBitPngSaturateOneChannelOnly) {
  cv::Mat bgr(1, 3, CV_16UC3);
  bgr.at<cv::Vec3w>(0, 0) = cv::Vec3w(4095, 1234, 17);    // B clipped, G, R not
  bgr.at<cv::Vec3w>(0, 1) = cv::Vec3w(4094, 4094, 4094);  // one below the 12-bit maximum
  bgr.at<cv::Vec3w>(0, 2) = cv::Vec3w(0, 4095, 0);        // G clipped
  ASSERT_TRUE(cv::imwrite(Path("b.png").string(), bgr));
  ReadImageOptions options;
  options.bit_depth = 12;
  const RawImage raw = ReadImage(Path("b.png"), options);
  EXPECT_EQ(raw.stored_type, StoredType::kUint16);
  EXPECT_EQ(raw.stored.At(0, 0, 0), 17.0f);
  EXPECT_EQ(raw.stored.At(0, 0, 1), 1234.0f);
  EXPECT_EQ(raw.stored.At(0, 0, 2), 4095.0f);
  EXPECT_EQ(raw.stored.saturated[0], kSaturatedB);
  EXPECT_EQ(raw.stored.saturated[1], 0);
  EXPECT_EQ(raw.stored.saturated[2], kSaturatedG);
  EXPECT_TRUE(raw.stored.IsOverexposed(0, 0));
  EXPECT_TRUE(raw.stored.IsChannelSaturated(0, 0, 2));
  EXPECT_FALSE(raw.stored.IsChannelSaturated(0, 0, 0));

  // The same file read as full 16-bit: nothing reaches 65535.
  const RawImage full = ReadImage(Path("b.png"));
  EXPECT_EQ(full.stored.saturated[0], 0);
  EXPECT_EQ(full.stored.saturated[2], 0);
}

TEST_F(ImageIo, CameraSaturationValueOverridesTheBitDepthLimit) {
  cv::Mat bgr(1, 2, CV_16UC3, cv::Scalar(0, 0, 0));
  bgr.at<cv::Vec3w>(0, 0) = cv::Vec3w(3900, 3899, 0);
  ASSERT_TRUE(cv::imwrite(Path("c.png").string(), bgr));
  ReadImageOptions options;
  options.bit_depth = 12;
  options.saturation = 3900;
  const RawImage raw = ReadImage(Path("c.png"), options);
  EXPECT_EQ(raw.stored.saturated[0], kSaturatedB);
  EXPECT_EQ(raw.stored.saturated[1], 0);
}

TEST_F(ImageIo, ValueAboveTheBitDepthIsAnInputErrorNamingTheFile) {
  cv::Mat bgr(1, 1, CV_16UC3, cv::Scalar(5000, 0, 0));
  ASSERT_TRUE(cv::imwrite(Path("d.png").string(), bgr));
  ReadImageOptions options;
  options.bit_depth = 12;
  EXPECT_THROW(ReadImage(Path("d.png"), options), InputError);
  EXPECT_NE(MessageOf([&] { ReadImage(Path("d.png"), options); }).find("d.png"), std::string::npos);
}

TEST_F(ImageIo, BitDepthLargerThanTheContainerIsRejected) {
  cv::Mat bgr(1, 1, CV_8UC3, cv::Scalar(1, 2, 3));
  ASSERT_TRUE(cv::imwrite(Path("e.png").string(), bgr));
  ReadImageOptions options;
  options.bit_depth = 12;
  const std::string message = MessageOf([&] { ReadImage(Path("e.png"), options); });
  EXPECT_NE(message.find("e.png"), std::string::npos);
  EXPECT_NE(message.find("bit_depth 12"), std::string::npos);
}

TEST_F(ImageIo, GreyTiffSixteenBitGivesEqualChannels) {
  cv::Mat grey(2, 2, CV_16UC1);
  grey.at<std::uint16_t>(0, 0) = 0;
  grey.at<std::uint16_t>(0, 1) = 1;
  grey.at<std::uint16_t>(1, 0) = 40000;
  grey.at<std::uint16_t>(1, 1) = 65535;
  ASSERT_TRUE(cv::imwrite(Path("g.tif").string(), grey));
  const RawImage raw = ReadImage(Path("g.tif"));
  EXPECT_EQ(raw.file_channels, 1);
  const float expected[4] = {0, 1, 40000, 65535};
  for (int i = 0; i < 4; ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(raw.stored.rgb[i * 3 + c], expected[i]);
  }
  EXPECT_EQ(raw.stored.saturated[3], kSaturatedR | kSaturatedG | kSaturatedB);
  EXPECT_EQ(raw.stored.saturated[2], 0);
}

TEST_F(ImageIo, EightBitGreyPngAndRgbaPngIgnoringAlpha) {
  cv::Mat grey(1, 2, CV_8UC1);
  grey.at<std::uint8_t>(0, 0) = 255;
  grey.at<std::uint8_t>(0, 1) = 7;
  ASSERT_TRUE(cv::imwrite(Path("grey.png").string(), grey));
  const RawImage g = ReadImage(Path("grey.png"));
  EXPECT_EQ(g.stored.At(0, 0, 1), 255.0f);
  EXPECT_EQ(g.stored.At(1, 0, 2), 7.0f);
  EXPECT_EQ(g.stored.saturated[0], kSaturatedR | kSaturatedG | kSaturatedB);

  cv::Mat bgra(1, 1, CV_16UC4, cv::Scalar(3, 2, 1, 65535));
  ASSERT_TRUE(cv::imwrite(Path("rgba.png").string(), bgra));
  const RawImage a = ReadImage(Path("rgba.png"));
  EXPECT_EQ(a.file_channels, 4);
  EXPECT_EQ(a.stored.At(0, 0, 0), 1.0f);
  EXPECT_EQ(a.stored.At(0, 0, 2), 3.0f);
  EXPECT_EQ(a.stored.saturated[0], 0);  // the alpha at 65535 is not a colour channel
}

TEST_F(ImageIo, ImageInfoAgreesWithOpenCVsDecoding) {
  cv::Mat rgb16(5, 7, CV_16UC3, cv::Scalar(1, 2, 3));
  cv::Mat grey8(4, 9, CV_8UC1, cv::Scalar(5));
  cv::Mat rgba8(3, 2, CV_8UC4, cv::Scalar(1, 2, 3, 4));
  ASSERT_TRUE(cv::imwrite(Path("rgb16.png").string(), rgb16));
  ASSERT_TRUE(cv::imwrite(Path("grey8.png").string(), grey8));
  ASSERT_TRUE(cv::imwrite(Path("rgba8.png").string(), rgba8));
  ASSERT_TRUE(cv::imwrite(Path("rgb16.tif").string(), rgb16));
  for (const char* name : {"rgb16.png", "grey8.png", "rgba8.png", "rgb16.tif"}) {
    const cv::Mat decoded = cv::imread(Path(name).string(), cv::IMREAD_UNCHANGED);
    const ImageInfo info = ReadImageInfo(Path(name));
    EXPECT_EQ(info.width_px, decoded.cols) << name;
    EXPECT_EQ(info.height_px, decoded.rows) << name;
    EXPECT_EQ(info.channels, decoded.channels()) << name;
    EXPECT_EQ(info.stored_type,
              decoded.depth() == CV_16U ? StoredType::kUint16 : StoredType::kUint8)
        << name;
  }
  WriteExrByHand(Path("y.exr"), 6, 2, {"Y"}, std::vector<float>(12, 0.5f), Imf::HALF);
  const ImageInfo exr = ReadImageInfo(Path("y.exr"));
  EXPECT_EQ(exr.width_px, 6);
  EXPECT_EQ(exr.height_px, 2);
  EXPECT_EQ(exr.channels, 1);
  EXPECT_EQ(exr.stored_type, StoredType::kHalf);
  EXPECT_TRUE(exr.IsFloat());
}

TEST_F(ImageIo, FloatExrRgbReadsExactlyAndFlagsOnlyWithASaturationValue) {
  const std::vector<float> values = {0.25f, 1.5f, 1e6f, -0.125f, 3.0f, 7.75f};
  WriteExrByHand(Path("rgb.exr"), 2, 1, {"B", "G", "R"},
                 {values[2], values[1], values[0], values[5], values[4], values[3]});
  const RawImage raw = ReadImage(Path("rgb.exr"));
  EXPECT_EQ(raw.stored_type, StoredType::kFloat);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(raw.stored.rgb[i], values[i]);
  EXPECT_EQ(raw.stored.saturated[0], 0);  // 1e6 but no saturation value given
  ReadImageOptions options;
  options.saturation = 7.75;
  const RawImage flagged = ReadImage(Path("rgb.exr"), options);
  EXPECT_EQ(flagged.stored.saturated[0], kSaturatedB);
  EXPECT_EQ(flagged.stored.saturated[1], kSaturatedB);
}

TEST_F(ImageIo, HalfExrYGivesGreyRgb) {
  WriteExrByHand(Path("y.exr"), 2, 1, {"Y"}, {0.5f, 2.0f}, Imf::HALF);
  const RawImage raw = ReadImage(Path("y.exr"));
  EXPECT_EQ(raw.stored_type, StoredType::kHalf);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(raw.stored.At(0, 0, c), 0.5f);
    EXPECT_EQ(raw.stored.At(1, 0, c), 2.0f);
  }
}

TEST_F(ImageIo, ExrDataWindowAwayFromTheOriginReadsFromItsFirstPixel) {
  // A 3x2 data window starting at (10, 20) inside a larger display window.
  const Imath::Box2i display(Imath::V2i(0, 0), Imath::V2i(63, 63));
  const Imath::Box2i data(Imath::V2i(10, 20), Imath::V2i(12, 21));
  Imf::Header header(display, data);
  header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
  std::vector<float> values = {1, 2, 3, 4, 5, 6};
  Imf::FrameBuffer frame;
  frame.insert("Y", Imf::Slice::Make(Imf::FLOAT, values.data(), data));
  {
    Imf::OutputFile file(Path("offset.exr").string().c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(2);
  }
  const RawImage raw = ReadImage(Path("offset.exr"));
  ASSERT_EQ(raw.stored.width_px, 3);
  ASSERT_EQ(raw.stored.height_px, 2);
  EXPECT_EQ(raw.stored.At(0, 0, 0), 1.0f);
  EXPECT_EQ(raw.stored.At(2, 1, 1), 6.0f);
  EXPECT_EQ(ReadImageInfo(Path("offset.exr")).width_px, 3);
}

TEST_F(ImageIo, ExrWithoutRgbOrYOrWithNanIsRejected) {
  WriteExrByHand(Path("z.exr"), 1, 1, {"Z"}, {1.0f});
  const std::string no_rgb = MessageOf([&] { ReadImage(Path("z.exr")); });
  EXPECT_NE(no_rgb.find("z.exr"), std::string::npos);
  EXPECT_NE(no_rgb.find("Z"), std::string::npos);
  WriteExrByHand(Path("nan.exr"), 2, 1, {"Y"}, {1.0f, std::nanf("")});
  const std::string nan = MessageOf([&] { ReadImage(Path("nan.exr")); });
  EXPECT_NE(nan.find("nan.exr"), std::string::npos);
  EXPECT_NE(nan.find("(1, 0)"), std::string::npos);
  EXPECT_THROW(ReadImage(Path("nan.exr")), InputError);
}

void Truncate(const fs::path& path, double keep) {
  const auto size = fs::file_size(path);
  fs::resize_file(path, static_cast<std::uintmax_t>(size * keep));
}

TEST_F(ImageIo, MissingGarbageAndTruncatedFilesGiveInputErrorNamingTheFile) {
  for (const char* name : {"missing.png", "missing.exr"}) {
    EXPECT_THROW(ReadImage(Path(name)), InputError);
    EXPECT_NE(MessageOf([&] { ReadImageInfo(Path(name)); }).find(name), std::string::npos);
  }
  { std::ofstream(Path("garbage.png")) << "this is not an image"; }
  EXPECT_NE(MessageOf([&] { ReadImage(Path("garbage.png")); }).find("garbage.png"),
            std::string::npos);
  EXPECT_THROW(ReadImageInfo(Path("garbage.png")), InputError);

  cv::Mat noise(64, 64, CV_16UC3);
  cv::randu(noise, 0, 65535);
  ASSERT_TRUE(cv::imwrite(Path("cut.png").string(), noise));
  Truncate(Path("cut.png"), 0.5);
  EXPECT_THROW(ReadImage(Path("cut.png")), InputError);
  EXPECT_NE(MessageOf([&] { ReadImage(Path("cut.png")); }).find("cut.png"), std::string::npos);

  std::vector<float> values(64 * 64 * 3);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::sin(0.37f * i) + 2.0f;
  WriteExrByHand(Path("cut.exr"), 64, 64, {"R", "G", "B"}, values);
  Truncate(Path("cut.exr"), 0.5);
  EXPECT_THROW(ReadImage(Path("cut.exr")), InputError);
  EXPECT_NE(MessageOf([&] { ReadImage(Path("cut.exr")); }).find("cut.exr"), std::string::npos);
}

TEST_F(ImageIo, WrittenExrIsReadByOpenExrWithItsAttributes) {
  LinearImage image(3, 2);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = 0.5f * i - 1.0f;
  ExrAttributes attributes;
  attributes["envmap"] = ExrEnvmap::kLatLong;
  attributes["sunDirection"] = Eigen::Vector3f(0.1f, 0.8f, -0.2f);
  attributes["skyModel"] = std::string("perez");
  attributes["turbidity"] = 2.5f;
  attributes["perezR"] = std::vector<float>{-1.0f, -0.3f, 5.0f, -2.5f, 0.3f};
  WriteExr(Path("out.exr"), image, attributes);

  Imf::InputFile file(Path("out.exr").string().c_str());
  const Imf::Header& header = file.header();
  ASSERT_NE(header.findTypedAttribute<Imf::EnvmapAttribute>("envmap"), nullptr);
  EXPECT_EQ(header.findTypedAttribute<Imf::EnvmapAttribute>("envmap")->value(),
            Imf::ENVMAP_LATLONG);
  const auto* sun = header.findTypedAttribute<Imf::V3fAttribute>("sunDirection");
  ASSERT_NE(sun, nullptr);
  EXPECT_EQ(sun->value(), Imath::V3f(0.1f, 0.8f, -0.2f));
  ASSERT_NE(header.findTypedAttribute<Imf::StringAttribute>("skyModel"), nullptr);
  EXPECT_EQ(header.findTypedAttribute<Imf::StringAttribute>("skyModel")->value(), "perez");
  ASSERT_NE(header.findTypedAttribute<Imf::FloatAttribute>("turbidity"), nullptr);
  EXPECT_EQ(header.findTypedAttribute<Imf::FloatAttribute>("turbidity")->value(), 2.5f);
  for (const char* c : {"R", "G", "B"}) {
    ASSERT_NE(header.channels().findChannel(c), nullptr);
    EXPECT_EQ(header.channels().findChannel(c)->type, Imf::FLOAT);
  }
  std::vector<float> back(18);
  Imf::FrameBuffer frame;
  for (int c = 0; c < 3; ++c) {
    frame.insert(std::string(1, "RGB"[c]),
                 Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back.data() + c), 3 * sizeof(float),
                            9 * sizeof(float)));
  }
  file.setFrameBuffer(frame);
  file.readPixels(0, 1);
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_EQ(back[i], image.rgb[i]);

  // The library's own reader sees the same attributes.
  const ExrAttributes read = ReadExrAttributes(Path("out.exr"));
  EXPECT_EQ(std::get<ExrEnvmap>(read.at("envmap")), ExrEnvmap::kLatLong);
  EXPECT_EQ(std::get<std::vector<float>>(read.at("perezR")),
            std::get<std::vector<float>>(attributes["perezR"]));
  EXPECT_EQ(std::get<std::string>(read.at("skyModel")), "perez");
}

TEST_F(ImageIo, SingleChannelExrRoundTrip) {
  const std::vector<float> coverage = {0.0f, 1.0f, 2.5f, 0.125f, 9.0f, 3.0f};
  WriteExrSingleChannel(Path("coverage.exr"), 3, 2, coverage, {{"units", std::string("weight")}});
  Imf::InputFile file(Path("coverage.exr").string().c_str());
  ASSERT_NE(file.header().channels().findChannel("Y"), nullptr);
  int width = 0, height = 0;
  EXPECT_EQ(ReadExrChannel(Path("coverage.exr"), "Y", &width, &height), coverage);
  EXPECT_EQ(width, 3);
  EXPECT_EQ(height, 2);
  const RawImage raw = ReadImage(Path("coverage.exr"));
  EXPECT_EQ(raw.stored.At(2, 0, 1), 2.5f);
  EXPECT_THROW(ReadExrChannel(Path("coverage.exr"), "R"), InputError);
}

TEST_F(ImageIo, FailedWriteLeavesNoFileBehind) {
  LinearImage image(2, 2);
  // The final name is taken by a non-empty folder: the rename fails after the data was written.
  fs::create_directories(Path("dome.exr") / "inside");
  EXPECT_THROW(WriteExr(Path("dome.exr"), image), ProcessingError);
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(folder_)) entries.push_back(entry.path());
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].filename(), "dome.exr");
  EXPECT_TRUE(fs::is_directory(entries[0]));

  // A folder that is not there.
  EXPECT_THROW(WriteExr(Path("nowhere") / "dome.exr", image), ProcessingError);
  EXPECT_FALSE(fs::exists(Path("nowhere")));

  // An image whose buffer does not match its size: nothing is written at all.
  LinearImage broken(2, 2);
  broken.rgb.pop_back();
  EXPECT_THROW(WriteExr(Path("broken.exr"), broken), InputError);
  EXPECT_FALSE(fs::exists(Path("broken.exr")));
  EXPECT_THROW(WriteExr(Path("reserved.exr"), image, {{"channels", 1.0f}}), InputError);
  EXPECT_FALSE(fs::exists(Path("reserved.exr")));
}

TEST_F(ImageIo, RewriteReplacesAnOlderFile) {
  LinearImage first(1, 1);
  first.rgb = {1, 2, 3};
  WriteExr(Path("x.exr"), first);
  LinearImage second(1, 1);
  second.rgb = {4, 5, 6};
  WriteExr(Path("x.exr"), second);
  EXPECT_EQ(ReadImage(Path("x.exr")).stored.rgb, second.rgb);
}

TEST(ImageIoRealData, MtTamWestHdrPhotoReads) {
  const fs::path path = fs::path(SKYDOME_SHARED_DATA_DIR) / "hdr" / "MtTamWest.exr";
  if (!fs::exists(path)) GTEST_SKIP() << path << " not present";
  // Reference size from OpenEXR's own reader.
  Imf::InputFile file(path.string().c_str());
  const Imath::Box2i window = file.header().dataWindow();
  const ImageInfo info = ReadImageInfo(path);
  EXPECT_EQ(info.width_px, window.max.x - window.min.x + 1);
  EXPECT_EQ(info.height_px, window.max.y - window.min.y + 1);
  EXPECT_TRUE(info.IsFloat());

  const RawImage raw = ReadImage(path);
  ASSERT_EQ(raw.stored.width_px, info.width_px);
  ASSERT_EQ(raw.stored.height_px, info.height_px);
  double sum = 0;
  std::size_t zeros = 0;
  for (float v : raw.stored.rgb) {
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_GE(v, 0.0f);
    if (v == 0) ++zeros;
    sum += v;
  }
  EXPECT_GT(sum, 0.0);

  // Outside reference: OpenEXR's RGBA reader (halves) gives the same values, zeros included (a
  // real photograph: positive everywhere but for a couple of samples that recorded nothing).
  Imf::RgbaInputFile rgba(path.string().c_str());
  const Imath::Box2i dw = rgba.dataWindow();
  const int width = dw.max.x - dw.min.x + 1;
  const int height = dw.max.y - dw.min.y + 1;
  std::vector<Imf::Rgba> pixels(static_cast<std::size_t>(width) * height);
  rgba.setFrameBuffer(pixels.data() - dw.min.x - dw.min.y * width, 1, width);
  rgba.readPixels(dw.min.y, dw.max.y);
  std::size_t reference_zeros = 0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const float reference[3] = {pixels[i].r, pixels[i].g, pixels[i].b};
    for (int c = 0; c < 3; ++c) {
      if (reference[c] == 0) ++reference_zeros;
      ASSERT_EQ(raw.stored.rgb[i * 3 + c], reference[c]) << "pixel " << i << " channel " << c;
    }
  }
  EXPECT_EQ(zeros, reference_zeros);
  EXPECT_LE(zeros, 10u);
  EXPECT_GT(sum, 0.0);
  for (std::uint8_t flags : raw.stored.saturated) ASSERT_EQ(flags, 0);

  const ExrAttributes attributes = ReadExrAttributes(path);
  ASSERT_TRUE(attributes.count("latitude"));
  ASSERT_TRUE(attributes.count("longitude"));
  EXPECT_NEAR(std::get<float>(attributes.at("latitude")), 37.929, 1e-3);
  EXPECT_NEAR(std::get<float>(attributes.at("longitude")), -122.579, 1e-3);
  EXPECT_EQ(std::get<std::string>(attributes.at("capDate")), "2002:06:23 16:00:00");
}

}  // namespace
}  // namespace skydome
