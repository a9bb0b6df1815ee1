#include "skydome/simulation/sensor_io.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <Imath/half.h>

#include <exception>
#include <vector>
#include <opencv2/imgcodecs.hpp>

#include "skydome/core/error.hpp"

namespace skydome {

void WriteStoredImagePng(const std::string& path, const SensorOutput& out) {
  cv::Mat bgr(out.height_px, out.width_px, CV_16UC3);
  for (int y = 0; y < out.height_px; ++y) {
    auto* row = bgr.ptr<cv::Vec3w>(y);
    for (int x = 0; x < out.width_px; ++x)
      for (int c = 0; c < 3; ++c) row[x][2 - c] = out.dn[(static_cast<std::size_t>(y) * out.width_px + x) * 3 + c];
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr);
  } catch (const cv::Exception& e) {
    throw ProcessingError("WriteStoredImagePng: " + path + ": " + e.what());
  }
  if (!ok) throw ProcessingError("WriteStoredImagePng: cannot write " + path);
}

namespace {

// Writes three interleaved channels (R, G, B) of `type` from `base` (3 values of `value_size` bytes per pixel).
void WriteRgbExr(const std::string& path, int width, int height, Imf::PixelType type, const char* base,
                 std::size_t value_size, Imf::Compression compression) {
  Imf::Header header(width, height);
  header.compression() = compression;
  const char* names[3] = {"R", "G", "B"};
  for (const char* name : names) header.channels().insert(name, Imf::Channel(type));
  Imf::FrameBuffer frame;
  auto* data = const_cast<char*>(base);
  for (int c = 0; c < 3; ++c)
    frame.insert(names[c], Imf::Slice(type, data + c * value_size, 3 * value_size,
                                      3 * value_size * static_cast<std::size_t>(width)));
  Imf::OutputFile file(path.c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(height);
}

}  // namespace

void WriteFlatFieldExr(const std::string& path, const FlatField& flat) {
  try {
    WriteRgbExr(path, flat.width_px, flat.height_px, Imf::FLOAT, reinterpret_cast<const char*>(flat.factor.data()),
                sizeof(float), Imf::ZIP_COMPRESSION);
  } catch (const std::exception& e) {
    throw ProcessingError("WriteFlatFieldExr: " + path + ": " + e.what());
  }
}

void WriteFlatFieldHalfExr(const std::string& path, const FlatField& flat) {
  try {
    const std::vector<Imath::half> halves(flat.factor.begin(), flat.factor.end());
    WriteRgbExr(path, flat.width_px, flat.height_px, Imf::HALF, reinterpret_cast<const char*>(halves.data()),
                sizeof(Imath::half), Imf::ZIP_COMPRESSION);
  } catch (const std::exception& e) {
    throw ProcessingError("WriteFlatFieldHalfExr: " + path + ": " + e.what());
  }
}

}  // namespace skydome
