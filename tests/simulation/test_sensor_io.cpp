// The files of an exposure read back with OpenCV and OpenEXR themselves: the 12-bit values in the
// low bits of a 16-bit PNG, in R, G, B order, and the flat-field's floats bit for bit.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/simulation/sensor_io.hpp"

namespace skydome {
namespace {

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("skydome_sensor_io_" + std::to_string(::getpid()) + "_" + name);
}

TEST(SensorIo, PngHoldsTheStoredValuesInRgbOrder) {
  SensorOutput out;
  out.width_px = 5;
  out.height_px = 3;
  out.dn.resize(45);
  for (std::size_t i = 0; i < out.dn.size(); ++i) out.dn[i] = static_cast<std::uint16_t>((i * 97) % 4096);
  out.dn[0] = 4095, out.dn[1] = 0, out.dn[2] = 17;
  const auto path = TempPath("image.png");
  WriteStoredImagePng(path.string(), out);
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_16UC3);
  ASSERT_EQ(back.cols, 5);
  ASSERT_EQ(back.rows, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(back.at<cv::Vec3w>(y, x)[2 - c], out.dn[(y * 5 + x) * 3 + c]);
  std::filesystem::remove(path);
}

TEST(SensorIo, ExrHoldsTheFlatFieldFloatsExactly) {
  VignettingOptions o;
  o.channel_scale = {1.2, 1.0, 0.7};
  const FlatField flat = MakeFlatField(33, 17, o);
  const auto path = TempPath("flat.exr");
  WriteFlatFieldExr(path.string(), flat);
  Imf::InputFile file(path.string().c_str());
  const Imath::Box2i window = file.header().dataWindow();
  const int w = window.max.x - window.min.x + 1, h = window.max.y - window.min.y + 1;
  ASSERT_EQ(w, 33);
  ASSERT_EQ(h, 17);
  std::vector<float> channels[3];
  Imf::FrameBuffer frame;
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    ASSERT_NE(file.header().channels().findChannel(names[c]), nullptr);
    EXPECT_EQ(file.header().channels().findChannel(names[c])->type, Imf::FLOAT);
    channels[c].resize(std::size_t(w) * h);
    frame.insert(names[c],
                 Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(channels[c].data()), sizeof(float), sizeof(float) * w));
  }
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(channels[c][y * w + x], flat.At(x, y, c));
  std::filesystem::remove(path);
}

TEST(SensorIo, UnwritablePathsAreProcessingErrors) {
  SensorOutput out;
  out.width_px = out.height_px = 1;
  out.dn = {1, 2, 3};
  EXPECT_THROW(WriteStoredImagePng("/nonexistent-dir/x.png", out), ProcessingError);
  EXPECT_THROW(WriteFlatFieldExr("/nonexistent-dir/x.exr", MakeFlatField(2, 2, {})), ProcessingError);
}

}  // namespace
}  // namespace skydome
