// The LatLongMap formulas of OpenEXR (ImfEnvmap.cpp) restated in double, in the ENU frame.
#include "skydome/sky/dome_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

void CheckDirection(const Eigen::Vector3d& d, const char* what) {
  if (!d.allFinite() || d.squaredNorm() == 0) {
    throw InputError(std::string(what) + ": the direction must be finite and non-zero");
  }
}

}  // namespace

ZenithAzimuth ZenithAzimuthFromEnu(const Eigen::Vector3d& dir_enu) {
  CheckDirection(dir_enu, "ZenithAzimuthFromEnu");
  const double horizontal = std::hypot(dir_enu.x(), dir_enu.y());
  ZenithAzimuth za;
  // atan2 keeps full precision near the zenith, where acos(up) would not.
  za.zenith_rad = std::atan2(horizontal, dir_enu.z());
  if (horizontal > 0) {
    za.azimuth_rad = std::atan2(dir_enu.x(), dir_enu.y());
    if (za.azimuth_rad < 0) za.azimuth_rad += 2 * kPi;
    if (za.azimuth_rad >= 2 * kPi) za.azimuth_rad = 0;
  }
  return za;
}

Eigen::Vector3d EnuFromZenithAzimuth(double zenith_rad, double azimuth_rad) {
  const double s = std::sin(zenith_rad);
  return {s * std::sin(azimuth_rad), s * std::cos(azimuth_rad), std::cos(zenith_rad)};
}

void DomeGrid::Validate() const {
  if (height_px < 2 || width_px != 2 * height_px) {
    throw InputError("dome grid " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                     ": the height must be >= 2 and the width twice the height");
  }
}

double DomeGrid::RowStepRad() const { return kPi / (height_px - 1); }
double DomeGrid::ColumnStepRad() const { return 2 * kPi / (width_px - 1); }
double DomeGrid::LatitudeRad(double y) const { return kPi / 2 - kPi * y / (height_px - 1); }
double DomeGrid::LongitudeRad(double x) const { return kPi - 2 * kPi * x / (width_px - 1); }

Eigen::Vector3d DomeGrid::DirectionEnu(double x, double y) const {
  const double lat = LatitudeRad(y);
  const double lon = LongitudeRad(x);
  const Eigen::Vector3d exr(std::sin(lon) * std::cos(lat), std::sin(lat),
                            std::cos(lon) * std::cos(lat));
  return EnuFromExr(exr);
}

Eigen::Vector2d DomeGrid::PixelFromDirectionEnu(const Eigen::Vector3d& dir_enu) const {
  CheckDirection(dir_enu, "DomeGrid::PixelFromDirectionEnu");
  const Eigen::Vector3d exr = ExrFromEnu(dir_enu);
  const double lat = std::atan2(exr.y(), std::hypot(exr.x(), exr.z()));
  const double lon = (exr.x() == 0 && exr.z() == 0) ? 0.0 : std::atan2(exr.x(), exr.z());
  const double x = (0.5 - lon / (2 * kPi)) * (width_px - 1);
  const double y = (0.5 - lat / kPi) * (height_px - 1);
  return {std::clamp(x, 0.0, double(width_px - 1)), std::clamp(y, 0.0, double(height_px - 1))};
}

double DomeGrid::SolidAngleWeight(int y) const {
  // The pole rows are exactly 0, not cos(pi/2) ~ 6e-17.
  if (y == 0 || y == height_px - 1) return 0.0;
  return std::cos(LatitudeRad(y));
}

double DomeGrid::PixelSolidAngleSr(int x, int y) const {
  const double h = RowStepRad();
  const double latitude_normalisation = std::tan(h / 2) / (h / 2);
  const double column_share = (x == 0 || x == width_px - 1) ? 0.5 : 1.0;
  return SolidAngleWeight(y) * h * ColumnStepRad() * latitude_normalisation * column_share;
}

double DomeGrid::UpperHemisphereShare(int y) const {
  const int twice = 2 * y;  // compare y with (H-1)/2 in integers
  if (twice < height_px - 1) return 1.0;
  if (twice == height_px - 1) return 0.5;
  return 0.0;
}

Dome::Dome(const DomeGrid& g) : grid(g) {
  grid.Validate();
  rgb.assign(std::size_t(3) * grid.PixelCount(), 0.0f);
}

Eigen::Vector3f Dome::At(int x, int y) const {
  const std::size_t i = 3 * (std::size_t(y) * grid.width_px + x);
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Dome::Set(int x, int y, const Eigen::Vector3f& value) {
  const std::size_t i = 3 * (std::size_t(y) * grid.width_px + x);
  rgb[i] = value.x();
  rgb[i + 1] = value.y();
  rgb[i + 2] = value.z();
}

Eigen::Vector3d Dome::LookupEnu(const Eigen::Vector3d& dir_enu) const {
  CheckDirection(dir_enu, "Dome::LookupEnu");
  if (rgb.size() != std::size_t(3) * grid.PixelCount()) {
    throw InputError("Dome::LookupEnu: rgb holds " + std::to_string(rgb.size()) +
                     " values, the grid needs " + std::to_string(3 * grid.PixelCount()));
  }
  if (dir_enu.z() < 0) return Eigen::Vector3d::Zero();
  Eigen::Vector2d p = grid.PixelFromDirectionEnu(dir_enu);
  const double last_sky_row = std::floor((grid.height_px - 1) / 2.0);
  p.y() = std::min(p.y(), last_sky_row);
  const int x0 = std::min(int(std::floor(p.x())), grid.width_px - 1);
  const int y0 = std::min(int(std::floor(p.y())), grid.height_px - 1);
  const int x1 = std::min(x0 + 1, grid.width_px - 1);
  const int y1 = std::min(y0 + 1, grid.height_px - 1);
  const double fx = p.x() - x0;
  const double fy = p.y() - y0;
  const Eigen::Vector3d top = (1 - fx) * At(x0, y0).cast<double>() + fx * At(x1, y0).cast<double>();
  const Eigen::Vector3d bottom =
      (1 - fx) * At(x0, y1).cast<double>() + fx * At(x1, y1).cast<double>();
  return (1 - fy) * top + fy * bottom;
}

}  // namespace skydome
