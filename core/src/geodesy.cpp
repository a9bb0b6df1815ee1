#include "skydome/core/geodesy.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

std::string Describe(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

void CheckLatLon(double lat_deg, double lon_deg, const std::string& where) {
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg)) {
    throw InputError(where + ": latitude/longitude not finite");
  }
  if (std::abs(lat_deg) > 90.0) {
    throw InputError(where + ": latitude " + std::to_string(lat_deg) + " deg outside -90..90");
  }
  if (std::abs(lon_deg) > 180.0) {
    throw InputError(where + ": longitude " + std::to_string(lon_deg) + " deg outside -180..180");
  }
}

void CheckFinite(const Eigen::Vector3d& v, const std::string& where) {
  if (!v.allFinite()) throw InputError(where + ": coordinate " + Describe(v) + " not finite");
}

}  // namespace

// The ENU rotation is taken from GeographicLib's Geocentric (its M matrix: local ENU axes as
// columns, in ECEF), so EcefFromEnu / EnuFromEcef are one rotation and one shift, exact both ways.
struct EnuFrame::Impl {
  GeographicLib::LocalCartesian local;
  Eigen::Vector3d origin_ecef_m;
  Eigen::Matrix3d ecef_from_enu;

  explicit Impl(const Geodetic& o)
      : local(o.lat_deg, o.lon_deg, o.height_m, GeographicLib::Geocentric::WGS84()) {
    // M is row-major and maps local ENU components to ECEF ones.
    std::vector<double> m(9);
    double x = 0, y = 0, z = 0;
    GeographicLib::Geocentric::WGS84().Forward(o.lat_deg, o.lon_deg, o.height_m, x, y, z, m);
    origin_ecef_m = Eigen::Vector3d(x, y, z);
    ecef_from_enu << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  }
};

EnuFrame::EnuFrame(const Geodetic& origin) : origin_(origin) {
  CheckLatLon(origin.lat_deg, origin.lon_deg, "ENU origin");
  if (!std::isfinite(origin.height_m)) throw InputError("ENU origin: height not finite");
  impl_ = std::make_unique<Impl>(origin);
}

EnuFrame::~EnuFrame() = default;
EnuFrame::EnuFrame(const EnuFrame& other)
    : origin_(other.origin_), impl_(std::make_unique<Impl>(*other.impl_)) {}
EnuFrame& EnuFrame::operator=(const EnuFrame& other) {
  if (this != &other) {
    origin_ = other.origin_;
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}

Eigen::Vector3d EnuFrame::EnuFromGeodetic(const Geodetic& g) const {
  CheckLatLon(g.lat_deg, g.lon_deg, "geodetic point");
  if (!std::isfinite(g.height_m)) throw InputError("geodetic point: height not finite");
  double e = 0, n = 0, u = 0;
  impl_->local.Forward(g.lat_deg, g.lon_deg, g.height_m, e, n, u);
  return {e, n, u};
}

Geodetic EnuFrame::GeodeticFromEnu(const Eigen::Vector3d& enu_m) const {
  CheckFinite(enu_m, "ENU point");
  Geodetic g;
  impl_->local.Reverse(enu_m.x(), enu_m.y(), enu_m.z(), g.lat_deg, g.lon_deg, g.height_m);
  return g;
}

Eigen::Vector3d EnuFrame::EnuFromEcef(const Eigen::Vector3d& ecef_m) const {
  CheckFinite(ecef_m, "ECEF point");
  return impl_->ecef_from_enu.transpose() * (ecef_m - impl_->origin_ecef_m);
}

Eigen::Vector3d EnuFrame::EcefFromEnu(const Eigen::Vector3d& enu_m) const {
  CheckFinite(enu_m, "ENU point");
  return impl_->origin_ecef_m + impl_->ecef_from_enu * enu_m;
}

Eigen::Vector3d EcefFromGeodetic(const Geodetic& g) {
  CheckLatLon(g.lat_deg, g.lon_deg, "geodetic point");
  if (!std::isfinite(g.height_m)) throw InputError("geodetic point: height not finite");
  double x = 0, y = 0, z = 0;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_deg, g.lon_deg, g.height_m, x, y, z);
  return {x, y, z};
}

Geodetic GeodeticFromEcef(const Eigen::Vector3d& ecef_m) {
  CheckFinite(ecef_m, "ECEF point");
  Geodetic g;
  GeographicLib::Geocentric::WGS84().Reverse(ecef_m.x(), ecef_m.y(), ecef_m.z(), g.lat_deg,
                                             g.lon_deg, g.height_m);
  return g;
}

}  // namespace skydome
