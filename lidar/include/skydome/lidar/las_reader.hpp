#pragma once
// ASPRS LAS 1.0-1.4 reader (LAS 1.4 R15), point formats 0-10, read by hand: no LAS library.
// Compressed LAS (LAZ) is detected and refused with a message saying how to decompress it.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "skydome/lidar/point_cloud.hpp"

namespace skydome {

/// What a LAS public header block and its (E)VLRs say, as far as the readers need it.
struct LasHeader {
  int version_major = 1;
  int version_minor = 2;
  int point_format = 0;                 ///< 0..10, compression bits removed
  std::uint16_t header_size = 0;        ///< bytes
  std::uint16_t record_length = 0;      ///< bytes per point record (>= the format's minimum)
  std::uint32_t offset_to_points = 0;   ///< bytes from the file start
  std::uint64_t point_count = 0;        ///< the 64-bit count for 1.4 when set, else the legacy one
  std::uint32_t legacy_point_count = 0;
  std::uint16_t global_encoding = 0;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< header bounds, source CRS
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  std::uint32_t vlr_count = 0;
  std::uint64_t evlr_offset = 0;        ///< 1.4 only
  std::uint32_t evlr_count = 0;         ///< 1.4 only
  int epsg = 0;                         ///< from GeoKeyDirectory (34735): ProjectedCSTypeGeoKey, else GeographicTypeGeoKey
  std::string wkt;                      ///< OGC WKT record (2112) text, trailing NULs removed; "" if none
  std::string system_identifier;
  std::string generating_software;
};

/// The minimum record length of a point format 0..10 (ASPRS table), or 0 for an unknown format.
int LasMinimumRecordLength(int point_format);

/// Reads and validates the header and the (E)VLRs. Throws InputError naming the file and what is
/// wrong: not "LASF", a header too short for its version, a LAZ file, an unknown point format, a
/// record length too short, a zero or non-finite scale, points beyond the end of the file.
LasHeader ReadLasHeader(const std::string& path);

/// Reads all points: coordinates X*scale+offset in double in the file's CRS, classification
/// (formats 0-5: low 5 bits of byte 15; formats 6-10: the full byte 16), intensity, returns, GPS
/// time, scan angle. `crs_note` is the WKT text if there is one, else "EPSG:<code>" from the
/// GeoKeys, else ""; `crs_epsg` is the GeoKeys' code, else the WKT's outermost EPSG authority.
/// If `header_out` is given it receives the header. Throws InputError as ReadLasHeader does, and on
/// a non-finite coordinate or a truncated point block.
PointCloud ReadLas(const std::string& path, LasHeader* header_out = nullptr);

}  // namespace skydome
