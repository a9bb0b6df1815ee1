#pragma once
// A LAS file builder for the tests, written from the ASPRS LAS 1.4 R15 tables independently of the
// reader: every field is placed at the offset the spec gives, so a reader bug shows as a mismatch.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/scratch.hpp"

namespace las_test {

inline void PutBytes(std::string& b, std::size_t at, const void* src, std::size_t n) {
  if (b.size() < at + n) b.resize(at + n, '\0');
  std::memcpy(b.data() + at, src, n);
}
template <typename T>
void Put(std::string& b, std::size_t at, T v) { PutBytes(b, at, &v, sizeof v); }

struct TestPoint {
  std::int32_t X = 0, Y = 0, Z = 0;
  std::uint16_t intensity = 0;
  int return_number = 1, number_of_returns = 1;
  std::uint8_t class_byte = 0;  // legacy formats: the whole byte 15 (flags in bits 5-7)
  double gps_time = 0;
  int scan_angle_raw = 0;       // legacy: int8 degrees; extended: int16 in 0.006 deg
};

struct Vlr {
  std::string user_id;
  std::uint16_t record_id;
  std::string payload;
};

struct LasSpec {
  int minor = 2;
  int format = 0;
  std::uint8_t format_byte_extra = 0;  // e.g. 0x80: the LAZ compression bit
  double scale[3] = {0.01, 0.01, 0.01};
  double offset[3] = {0, 0, 0};
  std::vector<TestPoint> points;
  std::vector<Vlr> vlrs;
  std::uint64_t claimed_count = UINT64_MAX;  // header count; default: points.size()
};

inline int HeaderSize(int minor) { return minor >= 4 ? 375 : minor == 3 ? 235 : 227; }
inline int RecordLength(int format) {
  static const int kLen[11] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  return kLen[format];
}

inline std::string Build(const LasSpec& s) {
  const int hs = HeaderSize(s.minor);
  const int rl = RecordLength(s.format);
  std::string vlr_bytes;
  for (const auto& v : s.vlrs) {
    std::string h(54, '\0');
    std::memcpy(h.data() + 2, v.user_id.data(), std::min<std::size_t>(16, v.user_id.size()));
    Put<std::uint16_t>(h, 18, v.record_id);
    Put<std::uint16_t>(h, 20, static_cast<std::uint16_t>(v.payload.size()));
    vlr_bytes += h + v.payload;
  }
  const std::uint64_t count = s.claimed_count == UINT64_MAX ? s.points.size() : s.claimed_count;
  std::string b(static_cast<std::size_t>(hs), '\0');
  std::memcpy(b.data(), "LASF", 4);
  b[24] = 1;
  b[25] = static_cast<char>(s.minor);
  Put<std::uint16_t>(b, 94, static_cast<std::uint16_t>(hs));
  Put<std::uint32_t>(b, 96, static_cast<std::uint32_t>(hs + vlr_bytes.size()));
  Put<std::uint32_t>(b, 100, static_cast<std::uint32_t>(s.vlrs.size()));
  b[104] = static_cast<char>(s.format | s.format_byte_extra);
  Put<std::uint16_t>(b, 105, static_cast<std::uint16_t>(rl));
  if (s.format < 6) Put<std::uint32_t>(b, 107, static_cast<std::uint32_t>(count));
  for (int a = 0; a < 3; ++a) {
    Put<double>(b, 131 + 8 * a, s.scale[a]);
    Put<double>(b, 155 + 8 * a, s.offset[a]);
  }
  if (s.minor >= 4) Put<std::uint64_t>(b, 247, count);
  b += vlr_bytes;
  const bool ext = s.format >= 6;
  for (const auto& p : s.points) {
    std::string r(static_cast<std::size_t>(rl), '\0');
    Put<std::int32_t>(r, 0, p.X);
    Put<std::int32_t>(r, 4, p.Y);
    Put<std::int32_t>(r, 8, p.Z);
    Put<std::uint16_t>(r, 12, p.intensity);
    if (ext) {
      r[14] = static_cast<char>(p.return_number | (p.number_of_returns << 4));
      r[16] = static_cast<char>(p.class_byte);
      Put<std::int16_t>(r, 18, static_cast<std::int16_t>(p.scan_angle_raw));
      Put<double>(r, 22, p.gps_time);
    } else {
      r[14] = static_cast<char>(p.return_number | (p.number_of_returns << 3));
      r[15] = static_cast<char>(p.class_byte);
      r[16] = static_cast<char>(static_cast<std::int8_t>(p.scan_angle_raw));
      if (s.format == 1 || s.format >= 3) Put<double>(r, 20, p.gps_time);
    }
    b += r;
  }
  return b;
}

inline std::string TempPath(const std::string& name) { return skydome::test::ScratchPath(name); }

inline std::string WriteFile(const std::string& name, const std::string& bytes) {
  const std::string path = TempPath(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

}  // namespace las_test
