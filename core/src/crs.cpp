// Crs text forms and the conversion of source coordinates into the ENU world frame.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <string>

#include "enu_grid.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/geodesy.hpp"

namespace skydome {
namespace {

constexpr const char* kValidForms =
    "enu, ecef, wgs84, utm:<zone 1..60><N|S> (e.g. utm:31N), lambert93";

[[noreturn]] void RejectCrs(const std::string& text, const std::string& why) {
  throw InputError("crs '" + text + "': " + why + "; valid forms: " + kValidForms);
}

std::string Lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

Crs ParseUtm(const std::string& text, const std::string& body) {
  // body is what follows "utm:": one or two digits, then the hemisphere letter.
  std::size_t digits = 0;
  while (digits < body.size() && std::isdigit(static_cast<unsigned char>(body[digits]))) ++digits;
  if (digits == 0 || digits > 2 || body.size() != digits + 1) {
    RejectCrs(text, "a UTM crs is a zone number followed by N or S");
  }
  const char hemisphere = body.back();
  if (hemisphere != 'n' && hemisphere != 's') RejectCrs(text, "the UTM hemisphere is N or S");
  Crs crs;
  crs.kind = Crs::Kind::kUtm;
  crs.utm_zone = std::stoi(body.substr(0, digits));
  crs.utm_north = hemisphere == 'n';
  if (crs.utm_zone < 1 || crs.utm_zone > 60) RejectCrs(text, "UTM zone outside 1..60");
  return crs;
}

// Height offset along the normal through the point: via geodetic coordinates.
Eigen::Vector3d EnuFromEcefWithOffset(const EnuFrame& frame, const Eigen::Vector3d& ecef_m,
                                      double height_offset_m) {
  if (height_offset_m == 0.0) return frame.EnuFromEcef(ecef_m);
  Geodetic g = GeodeticFromEcef(ecef_m);
  g.height_m += height_offset_m;
  return frame.EnuFromGeodetic(g);
}

}  // namespace

Crs Crs::Parse(const std::string& text) {
  const std::string s = Lowercase(text);
  Crs crs;
  if (s == "enu") {
    crs.kind = Kind::kEnu;
  } else if (s == "ecef") {
    crs.kind = Kind::kEcef;
  } else if (s == "wgs84") {
    crs.kind = Kind::kWgs84;
  } else if (s == "lambert93") {
    crs.kind = Kind::kLambert93;
  } else if (s.rfind("utm:", 0) == 0) {
    crs = ParseUtm(text, s.substr(4));
  } else {
    RejectCrs(text, "unknown crs");
  }
  return crs;
}

std::string Crs::ToString() const {
  switch (kind) {
    case Kind::kEnu:
      return "enu";
    case Kind::kEcef:
      return "ecef";
    case Kind::kWgs84:
      return "wgs84";
    case Kind::kLambert93:
      return "lambert93";
    case Kind::kUtm:
      return "utm:" + std::to_string(utm_zone) + (utm_north ? "N" : "S");
  }
  return "unknown";
}

Eigen::Vector3d EnuFromCrs(const EnuFrame& frame, const Crs& crs, const Eigen::Vector3d& xyz,
                           double height_offset_m) {
  if (!xyz.allFinite()) {
    throw InputError("crs " + crs.ToString() + ": coordinate not finite");
  }
  if (!std::isfinite(height_offset_m)) throw InputError("height_offset not finite");
  switch (crs.kind) {
    case Crs::Kind::kEnu:
      return xyz + Eigen::Vector3d(0, 0, height_offset_m);
    case Crs::Kind::kEcef:
      return EnuFromEcefWithOffset(frame, xyz, height_offset_m);
    case Crs::Kind::kWgs84:
      return frame.EnuFromGeodetic({xyz.y(), xyz.x(), xyz.z() + height_offset_m});
    case Crs::Kind::kUtm: {
      const Eigen::Vector2d lat_lon =
          GeodeticFromUtm(crs.utm_zone, crs.utm_north, xyz.x(), xyz.y());
      return frame.EnuFromGeodetic({lat_lon.x(), lat_lon.y(), xyz.z() + height_offset_m});
    }
    case Crs::Kind::kLambert93: {
      const Eigen::Vector2d lat_lon = GeodeticFromLambert93(xyz.x(), xyz.y());
      return frame.EnuFromGeodetic({lat_lon.x(), lat_lon.y(), xyz.z() + height_offset_m});
    }
  }
  throw InputError("crs: unknown kind");
}

void EnuFromCrs(const EnuFrame& frame, const Crs& crs, std::span<const Eigen::Vector3d> in,
                double height_offset_m, std::vector<Eigen::Vector3d>& out) {
  if (const auto grid = core_internal::EnuGrid::Build(frame, crs, in, height_offset_m)) {
    out.resize(in.size());  // `in` may be `out`'s data: the same size, no reallocation
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, in.size(), 65536), [&](const auto& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) out[i] = grid->Enu(in[i]);
    });
    return;
  }
  out.resize(in.size());
  // Points are independent and written by index; the message names the first bad point, as
  // a serial loop would, whatever the threads.
  std::atomic<std::size_t> first_bad{in.size()};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, in.size(), 8192), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      try {
        out[i] = EnuFromCrs(frame, crs, in[i], height_offset_m);
      } catch (const InputError&) {
        std::size_t seen = first_bad.load();
        while (i < seen && !first_bad.compare_exchange_weak(seen, i)) {
        }
      }
    }
  });
  const std::size_t bad = first_bad.load();
  if (bad == in.size()) return;
  try {
    EnuFromCrs(frame, crs, in[bad], height_offset_m);
  } catch (const InputError& e) {
    throw InputError("point " + std::to_string(bad) + ": " + e.what());
  }
}

}  // namespace skydome
