#include "skydome/simulation/sensor_io.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <exception>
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

void WriteFlatFieldExr(const std::string& path, const FlatField& flat) {
  try {
    Imf::Header header(flat.width_px, flat.height_px);
    const char* names[3] = {"R", "G", "B"};
    for (const char* name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    Imf::FrameBuffer frame;
    // The factors are RGB interleaved: each channel starts c floats in, 3 floats per pixel.
    auto* base = const_cast<char*>(reinterpret_cast<const char*>(flat.factor.data()));
    for (int c = 0; c < 3; ++c)
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), 3 * sizeof(float),
                                        3 * sizeof(float) * static_cast<std::size_t>(flat.width_px)));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(flat.height_px);
  } catch (const std::exception& e) {
    throw ProcessingError("WriteFlatFieldExr: " + path + ": " + e.what());
  }
}

}  // namespace skydome
