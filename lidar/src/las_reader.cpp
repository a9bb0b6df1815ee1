#include "skydome/lidar/las_reader.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <vector>

#include "file_extension.hpp"
#include "las_bytes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/huge_pages.hpp"

namespace skydome {
namespace {

using las_bytes::Get;
using las_bytes::GetText;

constexpr std::size_t kVlrHeaderSize = 54;
constexpr std::size_t kEvlrHeaderSize = 60;
constexpr std::uint16_t kGeoKeyDirectoryRecord = 34735;
constexpr std::uint16_t kOgcWktRecord = 2112;
constexpr std::uint16_t kLaszipRecord = 22204;
constexpr std::uint16_t kProjectedCsTypeGeoKey = 3072;
constexpr std::uint16_t kGeographicTypeGeoKey = 2048;
constexpr std::uint16_t kUserDefinedGeoKeyValue = 32767;

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw InputError("LAS file '" + path + "': " + what);
}

[[noreturn]] void FailLaz(const std::string& path, const std::string& evidence) {
  Fail(path, "compressed LAS is not supported (LAZ: " + evidence +
                 "), decompress it first (laszip -i in.laz -o out.las, or pdal translate in.laz out.las)");
}

void ReadBytesInto(std::ifstream& in, const std::string& path, std::uint64_t offset, std::uint64_t size,
                   const std::string& what, std::vector<unsigned char>& bytes) {
  bytes.resize(size);
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in || static_cast<std::uint64_t>(in.gcount()) != size) {
    Fail(path, "truncated: " + what + " needs " + std::to_string(size) + " bytes at offset " +
                   std::to_string(offset));
  }
}

std::vector<unsigned char> ReadBytes(std::ifstream& in, const std::string& path, std::uint64_t offset,
                                     std::uint64_t size, const std::string& what) {
  std::vector<unsigned char> bytes;
  ReadBytesInto(in, path, offset, size, what, bytes);
  return bytes;
}

int MinimumHeaderSize(int minor) {
  if (minor >= 4) return 375;
  if (minor == 3) return 235;
  return 227;
}

/// GeoKeyDirectoryTag: 4 shorts of header then 4 shorts per key (id, location, count, value).
int EpsgFromGeoKeys(const std::vector<unsigned char>& data) {
  if (data.size() < 8) return 0;
  const std::size_t key_count = Get<std::uint16_t>(data.data(), 6);
  int geographic = 0;
  int projected = 0;
  for (std::size_t k = 0; k < key_count && 8 + 8 * (k + 1) <= data.size(); ++k) {
    const unsigned char* entry = data.data() + 8 + 8 * k;
    const auto id = Get<std::uint16_t>(entry, 0);
    const auto location = Get<std::uint16_t>(entry, 2);
    const auto value = Get<std::uint16_t>(entry, 6);
    if (location != 0 || value == 0 || value == kUserDefinedGeoKeyValue) continue;  // value stored elsewhere
    if (id == kProjectedCsTypeGeoKey) projected = value;
    if (id == kGeographicTypeGeoKey) geographic = value;
  }
  return projected != 0 ? projected : geographic;
}

/// The outermost CRS's EPSG code of a WKT1 (AUTHORITY["EPSG","n"]) or WKT2 (ID["EPSG",n]) text:
/// the outermost authority is the last one written.
int EpsgFromWkt(const std::string& wkt) {
  static const std::regex authority(R"re((?:AUTHORITY|ID)\[\s*"EPSG"\s*,\s*"?(\d+)"?\s*\])re",
                                    std::regex::icase);
  int epsg = 0;
  for (auto it = std::sregex_iterator(wkt.begin(), wkt.end(), authority); it != std::sregex_iterator(); ++it) {
    epsg = std::stoi((*it)[1].str());
  }
  return epsg;
}

std::string TrimWkt(std::string text) {
  while (!text.empty() && (text.back() == '\0' || std::isspace(static_cast<unsigned char>(text.back())))) {
    text.pop_back();
  }
  return text;
}

struct RecordKey {
  std::string user_id;
  std::uint16_t record_id;
};

void ApplyRecord(LasHeader& header, const std::string& path, const RecordKey& key,
                 const std::vector<unsigned char>& data) {
  if (key.user_id == "laszip encoded" && key.record_id == kLaszipRecord) FailLaz(path, "a laszip VLR");
  if (key.user_id != "LASF_Projection") return;
  if (key.record_id == kGeoKeyDirectoryRecord) header.epsg = EpsgFromGeoKeys(data);
  if (key.record_id == kOgcWktRecord) {
    header.wkt = TrimWkt(std::string(data.begin(), data.end()));
  }
}

void ReadVlrs(std::ifstream& in, const std::string& path, std::uint64_t file_size, LasHeader& header) {
  std::uint64_t at = header.header_size;
  for (std::uint32_t i = 0; i < header.vlr_count; ++i) {
    const std::string which = "VLR " + std::to_string(i);
    if (at + kVlrHeaderSize > header.offset_to_points || at + kVlrHeaderSize > file_size) {
      Fail(path, which + " header at offset " + std::to_string(at) +
                     " runs past the point data offset " + std::to_string(header.offset_to_points));
    }
    const auto head = ReadBytes(in, path, at, kVlrHeaderSize, which + " header");
    const RecordKey key{GetText(head.data(), 2, 16), Get<std::uint16_t>(head.data(), 18)};
    const std::uint64_t length = Get<std::uint16_t>(head.data(), 20);
    if (at + kVlrHeaderSize + length > header.offset_to_points) {
      Fail(path, which + " (" + key.user_id + " " + std::to_string(key.record_id) + ") of " +
                     std::to_string(length) + " bytes runs past the point data offset " +
                     std::to_string(header.offset_to_points));
    }
    ApplyRecord(header, path, key, ReadBytes(in, path, at + kVlrHeaderSize, length, which));
    at += kVlrHeaderSize + length;
  }
}

void ReadEvlrs(std::ifstream& in, const std::string& path, std::uint64_t file_size, LasHeader& header) {
  std::uint64_t at = header.evlr_offset;
  for (std::uint32_t i = 0; i < header.evlr_count; ++i) {
    const std::string which = "EVLR " + std::to_string(i);
    if (at + kEvlrHeaderSize > file_size) {
      Fail(path, "truncated: " + which + " header at offset " + std::to_string(at) + " is beyond the file size " +
                     std::to_string(file_size));
    }
    const auto head = ReadBytes(in, path, at, kEvlrHeaderSize, which + " header");
    const RecordKey key{GetText(head.data(), 2, 16), Get<std::uint16_t>(head.data(), 18)};
    const std::uint64_t length = Get<std::uint64_t>(head.data(), 20);
    if (length > file_size || at + kEvlrHeaderSize + length > file_size) {
      Fail(path, "truncated: " + which + " of " + std::to_string(length) + " bytes at offset " +
                     std::to_string(at) + " is beyond the file size " + std::to_string(file_size));
    }
    // Only the CRS records matter here; skip reading big payloads (waveforms) we would ignore.
    if (key.user_id == "LASF_Projection") ApplyRecord(header, path, key, ReadBytes(in, path, at + kEvlrHeaderSize, length, which));
    at += kEvlrHeaderSize + length;
  }
}

void ParsePublicHeader(const std::vector<unsigned char>& h, const std::string& path, LasHeader& header) {
  header.global_encoding = Get<std::uint16_t>(h.data(), 6);
  header.version_major = h[24];
  header.version_minor = h[25];
  header.system_identifier = GetText(h.data(), 26, 32);
  header.generating_software = GetText(h.data(), 58, 32);
  header.header_size = Get<std::uint16_t>(h.data(), 94);
  header.offset_to_points = Get<std::uint32_t>(h.data(), 96);
  header.vlr_count = Get<std::uint32_t>(h.data(), 100);
  const int format_byte = h[104];
  header.record_length = Get<std::uint16_t>(h.data(), 105);
  header.legacy_point_count = Get<std::uint32_t>(h.data(), 107);
  header.point_count = header.legacy_point_count;
  for (int a = 0; a < 3; ++a) {
    header.scale[a] = Get<double>(h.data(), 131 + 8 * a);
    header.offset[a] = Get<double>(h.data(), 155 + 8 * a);
    header.max[a] = Get<double>(h.data(), 179 + 16 * a);
    header.min[a] = Get<double>(h.data(), 187 + 16 * a);
  }
  // LASzip marks compression by setting bit 7 (and historically bit 6) of the format byte.
  if (format_byte & 0xC0) {
    FailLaz(path, "point format byte " + std::to_string(format_byte) + " has the compression bit set");
  }
  header.point_format = format_byte;
}

void ParseHeader14(const std::vector<unsigned char>& h, LasHeader& header) {
  header.evlr_offset = Get<std::uint64_t>(h.data(), 235);
  header.evlr_count = Get<std::uint32_t>(h.data(), 243);
  const auto count64 = Get<std::uint64_t>(h.data(), 247);
  if (count64 != 0) header.point_count = count64;
}

void ValidateHeader(const LasHeader& header, const std::string& path, std::uint64_t file_size) {
  const std::string version = std::to_string(header.version_major) + "." + std::to_string(header.version_minor);
  if (header.version_major != 1 || header.version_minor > 4) Fail(path, "unsupported LAS version " + version);
  const int min_header = MinimumHeaderSize(header.version_minor);
  if (header.header_size < min_header) {
    Fail(path, "header size " + std::to_string(header.header_size) + " is below the " +
                   std::to_string(min_header) + " bytes of LAS " + version);
  }
  const int min_record = LasMinimumRecordLength(header.point_format);
  if (min_record == 0) Fail(path, "unknown point data format " + std::to_string(header.point_format) + " (0-10 are defined)");
  if (header.record_length < min_record) {
    Fail(path, "point record length " + std::to_string(header.record_length) + " is below the " +
                   std::to_string(min_record) + " bytes of point format " + std::to_string(header.point_format));
  }
  static const char* kAxis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(header.scale[a]) || header.scale[a] == 0.0) {
      Fail(path, std::string(kAxis[a]) + " scale factor is " + std::to_string(header.scale[a]) +
                     " (header offset " + std::to_string(131 + 8 * a) + "): it must be finite and non-zero");
    }
    if (!std::isfinite(header.offset[a])) {
      Fail(path, std::string(kAxis[a]) + " offset is not finite (header offset " + std::to_string(155 + 8 * a) + ")");
    }
  }
  if (header.offset_to_points > file_size) {
    Fail(path, "truncated: the point data offset " + std::to_string(header.offset_to_points) +
                   " is beyond the file size " + std::to_string(file_size));
  }
  if (header.offset_to_points < header.header_size) {
    Fail(path, "offset to point data " + std::to_string(header.offset_to_points) + " is inside the " +
                   std::to_string(header.header_size) + "-byte header");
  }
  const std::uint64_t available = file_size > header.offset_to_points ? file_size - header.offset_to_points : 0;
  const bool overflow = header.point_count > UINT64_MAX / header.record_length;
  const std::uint64_t needed = overflow ? 0 : header.point_count * header.record_length;
  if (overflow || needed > available) {
    Fail(path, "the header's " + std::to_string(header.point_count) + " points of " +
                   std::to_string(header.record_length) + " bytes need " +
                   (overflow ? std::string("more") : std::to_string(needed)) +
                   " bytes after offset " + std::to_string(header.offset_to_points) + ", but the file has " +
                   std::to_string(available) + " (file size " + std::to_string(file_size) +
                   "): the point count is beyond the file, or the file is truncated");
  }
}

std::uint64_t FileSize(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError("LAS file '" + path + "': cannot be read (" + ec.message() + ")");
  return size;
}

/// Decodes records into the cloud by index, so that any number of threads may decode at once.
/// Field offsets are the ASPRS tables' for each format.
class RecordDecoder {
 public:
  RecordDecoder(const LasHeader& header, PointCloud& cloud) : h_(header), cloud_(cloud) {
    extended_ = header.point_format >= 6;
    const int f = header.point_format;
    // GPS time: at 20 for 1, 3, 4, 5; at 22 for all extended formats; absent for 0 and 2.
    gps_offset_ = extended_ ? 22 : (f == 1 || f == 3 || f == 4 || f == 5) ? 20 : -1;
  }

  void Resize(std::size_t n) {
    Resize(cloud_.xyz, n);
    Resize(cloud_.las_class, n);
    Resize(cloud_.intensity, n);
    Resize(cloud_.return_number, n);
    Resize(cloud_.number_of_returns, n);
    Resize(cloud_.scan_angle_deg, n);
    if (gps_offset_ >= 0) Resize(cloud_.gps_time_s, n);
  }

  /// Point `index` from record `r`; false when a coordinate is not finite (a huge scale).
  bool Decode(const unsigned char* r, std::size_t index) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = Get<std::int32_t>(r, 4 * a) * h_.scale[a] + h_.offset[a];
    cloud_.xyz[index] = p;
    cloud_.intensity[index] = Get<std::uint16_t>(r, 12);
    const std::uint8_t returns = r[14];
    if (extended_) {
      cloud_.return_number[index] = returns & 0x0F;
      cloud_.number_of_returns[index] = returns >> 4;
      cloud_.las_class[index] = r[16];
      cloud_.scan_angle_deg[index] = static_cast<float>(Get<std::int16_t>(r, 18) * 0.006);
    } else {
      cloud_.return_number[index] = returns & 0x07;
      cloud_.number_of_returns[index] = (returns >> 3) & 0x07;
      cloud_.las_class[index] = r[15] & 0x1F;
      cloud_.scan_angle_deg[index] = static_cast<float>(Get<std::int8_t>(r, 16));
    }
    if (gps_offset_ >= 0) cloud_.gps_time_s[index] = Get<double>(r, static_cast<std::size_t>(gps_offset_));
    return p.allFinite();
  }

 private:
  template <class T>
  static void Resize(std::vector<T>& v, std::size_t n) {
    ReserveOnHugePages(v, n);
    v.resize(n);
  }

  const LasHeader& h_;
  PointCloud& cloud_;
  bool extended_ = false;
  int gps_offset_ = -1;
};

/// Decodes records [first, first + n) from `bytes` in parallel; the lowest index with a
/// non-finite coordinate, or none.
std::optional<std::uint64_t> DecodeChunk(RecordDecoder& decoder, const std::vector<unsigned char>& bytes,
                                         std::uint64_t first, std::uint64_t n, std::size_t record_length) {
  std::atomic<std::uint64_t> bad{UINT64_MAX};
  tbb::parallel_for(tbb::blocked_range<std::uint64_t>(0, n, 8192), [&](const auto& range) {
    for (std::uint64_t i = range.begin(); i != range.end(); ++i) {
      if (decoder.Decode(bytes.data() + i * record_length, first + i)) continue;
      std::uint64_t seen = bad.load();
      while (first + i < seen && !bad.compare_exchange_weak(seen, first + i)) {
      }
    }
  });
  if (bad.load() == UINT64_MAX) return std::nullopt;
  return bad.load();
}

std::string CrsNote(const LasHeader& header) {
  // Some writers leave a placeholder record (e.g. "''"): text without a bracket is no WKT.
  if (header.wkt.find('[') != std::string::npos) return header.wkt;
  if (header.epsg != 0) return "EPSG:" + std::to_string(header.epsg);
  return "";
}

}  // namespace

int LasMinimumRecordLength(int point_format) {
  static constexpr std::array<int, 11> kLength = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  if (point_format < 0 || point_format > 10) return 0;
  return kLength[static_cast<std::size_t>(point_format)];
}

LasHeader ReadLasHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("LAS file '" + path + "': cannot be opened");
  const std::uint64_t file_size = FileSize(path);
  if (file_size < 4) Fail(path, "truncated: " + std::to_string(file_size) + " bytes, no LAS signature");
  const auto signature = ReadBytes(in, path, 0, 4, "signature");
  if (std::string(signature.begin(), signature.end()) != "LASF") Fail(path, "not a LAS file (signature is not \"LASF\")");
  if (file_size < 227) {
    Fail(path, "truncated: " + std::to_string(file_size) + " bytes, shorter than the 227-byte LAS header");
  }
  LasHeader header;
  const auto h = ReadBytes(in, path, 0, std::min<std::uint64_t>(file_size, 375), "public header");
  ParsePublicHeader(h, path, header);
  // A 1.4 header whose size field is short is reported by ValidateHeader, not read further.
  if (header.version_major == 1 && header.version_minor >= 4 && header.header_size >= 375) {
    if (h.size() < 375) Fail(path, "truncated: a LAS 1.4 header needs 375 bytes, the file has " + std::to_string(file_size));
    ParseHeader14(h, header);
  }
  ValidateHeader(header, path, file_size);
  ReadVlrs(in, path, file_size, header);
  if (header.evlr_count > 0) ReadEvlrs(in, path, file_size, header);
  if (header.epsg == 0 && !header.wkt.empty()) header.epsg = EpsgFromWkt(header.wkt);
  return header;
}

PointCloud ReadLas(const std::string& path, LasHeader* header_out) {
  if (LowerExtension(path) == ".laz") FailLaz(path, "the .laz extension");
  const LasHeader header = ReadLasHeader(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("LAS file '" + path + "': cannot be opened");

  PointCloud cloud;
  cloud.crs_note = CrsNote(header);
  cloud.crs_epsg = header.epsg;
  RecordDecoder decoder(header, cloud);
  decoder.Resize(header.point_count);

  constexpr std::uint64_t kChunkPoints = 1 << 18;  // bounded memory for big files
  std::vector<unsigned char> bytes;
  for (std::uint64_t first = 0; first < header.point_count; first += kChunkPoints) {
    const std::uint64_t n = std::min(kChunkPoints, header.point_count - first);
    ReadBytesInto(in, path, header.offset_to_points + first * header.record_length, n * header.record_length,
                  "points " + std::to_string(first) + ".." + std::to_string(first + n - 1), bytes);
    // The first bad point of the file: chunks come in order, DecodeChunk gives its lowest.
    if (const auto bad = DecodeChunk(decoder, bytes, first, n, header.record_length)) {
      Fail(path, "point " + std::to_string(*bad) + " has a non-finite coordinate");
    }
  }
  if (header_out != nullptr) *header_out = header;
  return cloud;
}

}  // namespace skydome
