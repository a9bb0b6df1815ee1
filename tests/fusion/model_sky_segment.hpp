#pragma once
// A segment written from a known model sky (the truth is the model itself): pinhole cameras at
// one place, each image the model's radiance along its pixels' rays (ground below the horizon),
// optionally painted over (walls, a cloud, the sun's disk), stored as float EXR or as 12- or 8-bit
// PNG. The sun is NREL SPA's at the segment's origin and time, as `skydome run` computes it.
#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/core/time.hpp"
#include "skydome/fusion/reconstruction.hpp"
#include "skydome/sky/sky_model.hpp"

namespace skydome::test {

struct ModelSkyShot {
  std::string name;           ///< file stem
  Eigen::Vector3d view;       ///< optical axis, ENU
  Eigen::Vector3d veil = Eigen::Vector3d::Zero();  ///< added to every pixel
};

enum class ModelSkyFormat { kFloatExr, kPng12, kPng8 };

/// Radiance of a pixel given its ENU ray and the sky's value there (the ground's below the
/// horizon), for shot `shot`.
using ModelSkyPaint =
    std::function<Eigen::Vector3d(const Eigen::Vector3d& dir_enu, const Eigen::Vector3d& sky, std::size_t shot)>;

struct ModelSkySpec {
  Geodetic origin{48.8443, 2.4237, 35.0};
  std::string time = "2011-07-19T09:12:31Z";
  /// Blue by eq. 2 everywhere (one shape in R, G, B).
  SkyModel sky = SkyModel::Cie(12, Eigen::Vector3d(0.25, 0.45, 1.0));
  std::vector<ModelSkyShot> shots;
  int width_px = 160, height_px = 120;
  double focal_px = 80;  // 90 deg across
  ModelSkyFormat format = ModelSkyFormat::kFloatExr;
  /// Stored value at which the camera clips (the manifest's `saturation`); 0: the default
  /// (none for float EXR, 2^bits - 1 for PNG). For PNG the exposure is chosen so that the
  /// brightest pixel of the segment stores 0.9 of full scale.
  double saturation = 0;
  /// PNG only: the stored value is radiance x this, clipped to full scale; 0: chosen as above.
  double exposure_s = 0;
  ModelSkyPaint paint;
};

inline Eigen::Vector3d SunOf(const ModelSkySpec& spec) {
  return SunDirectionEnu(ComputeSolarPosition(ParseIso8601(spec.time), spec.origin));
}

/// A camera looking along `view` (ENU), its x axis horizontal to the right.
inline Eigen::Quaterniond LookAlong(const Eigen::Vector3d& view) {
  const Eigen::Vector3d z = view.normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return Eigen::Quaterniond(R);
}

inline Eigen::Vector3d ViewAt(double elevation_deg, double azimuth_deg) {
  const double el = elevation_deg * std::numbers::pi / 180, az = azimuth_deg * std::numbers::pi / 180;
  return {std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)};
}

/// Eight cameras 20 deg up every 45 deg of azimuth and one looking up.
inline std::vector<ModelSkyShot> RingAndUp() {
  std::vector<ModelSkyShot> shots;
  for (int k = 0; k < 8; ++k) shots.push_back({"ring_" + std::to_string(k), ViewAt(20, 45.0 * k)});
  shots.push_back({"up", Eigen::Vector3d::UnitZ()});
  return shots;
}

/// Writes DIR/segment.json and DIR/images/; returns the manifest's path.
inline std::filesystem::path WriteModelSkySegment(const std::filesystem::path& dir, const ModelSkySpec& spec) {
  namespace fs = std::filesystem;
  using json = nlohmann::json;
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  CameraIntrinsics k;
  k.model = CameraModel::kPinhole;
  k.width_px = spec.width_px;
  k.height_px = spec.height_px;
  k.fx_px = k.fy_px = spec.focal_px;
  k.cx_px = (spec.width_px - 1) / 2.0;
  k.cy_px = (spec.height_px - 1) / 2.0;
  const Camera camera = Camera::Create(k, "test");
  const Eigen::Vector3d sun = SunOf(spec);
  std::vector<LinearImage> radiance;
  double brightest = 0;
  for (std::size_t s = 0; s < spec.shots.size(); ++s) {
    const Eigen::Quaterniond q = LookAlong(spec.shots[s].view);
    LinearImage image(spec.width_px, spec.height_px);
    for (int y = 0; y < spec.height_px; ++y) {
      for (int x = 0; x < spec.width_px; ++x) {
        const Eigen::Vector3d d = (q * *camera.Unproject(Eigen::Vector2d(x, y))).normalized();
        Eigen::Vector3d v = d.z() >= 0 ? spec.sky.RadianceRgb(d, sun) : Eigen::Vector3d(0.01, 0.01, 0.01);
        if (spec.paint) v = spec.paint(d, v, s);
        v += spec.shots[s].veil;
        for (int c = 0; c < 3; ++c) image.At(x, y, c) = static_cast<float>(v[c]);
        brightest = std::max(brightest, v.maxCoeff());
      }
    }
    radiance.push_back(std::move(image));
  }
  const bool png = spec.format != ModelSkyFormat::kFloatExr;
  const int bits = spec.format == ModelSkyFormat::kPng8 ? 8 : spec.format == ModelSkyFormat::kPng12 ? 12 : 32;
  const double full_scale = png ? std::pow(2.0, bits) - 1 : 1.0;
  // PNG: stored = radiance * exposure_s (relative radiance = DN / exposure_s).
  const double exposure_s = !png ? 1.0 : spec.exposure_s > 0 ? spec.exposure_s
                                 : brightest > 0 ? 0.9 * full_scale / brightest : 1.0;
  json images = json::array();
  for (std::size_t s = 0; s < spec.shots.size(); ++s) {
    const std::string file = "images/" + spec.shots[s].name + (png ? ".png" : ".exr");
    if (png) {
      cv::Mat m(spec.height_px, spec.width_px, bits == 8 ? CV_8UC3 : CV_16UC3);
      for (int y = 0; y < spec.height_px; ++y) {
        for (int x = 0; x < spec.width_px; ++x) {
          for (int c = 0; c < 3; ++c) {
            const double dn = std::clamp(std::round(radiance[s].At(x, y, c) * exposure_s), 0.0, full_scale);
            if (bits == 8) m.at<cv::Vec3b>(y, x)[2 - c] = static_cast<std::uint8_t>(dn);
            else m.at<cv::Vec3w>(y, x)[2 - c] = static_cast<std::uint16_t>(dn);
          }
        }
      }
      cv::imwrite((dir / file).string(), m);
    } else {
      WriteExr(dir / file, radiance[s]);
    }
    const Eigen::Quaterniond q = LookAlong(spec.shots[s].view);
    images.push_back({{"file", file}, {"camera", "pin"}, {"position", {0.0, 0.0, 2.0}},
                      {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}}, {"exposure_s", exposure_s}});
  }
  json cam = {{"model", "pinhole"}, {"width", spec.width_px}, {"height", spec.height_px},
              {"fx", spec.focal_px}, {"fy", spec.focal_px}, {"cx", k.cx_px}, {"cy", k.cy_px},
              {"bit_depth", bits}};
  if (spec.saturation > 0) cam["saturation"] = spec.saturation;
  const json manifest = {
      {"version", 1}, {"name", dir.filename().string()},
      {"origin", {{"lat", spec.origin.lat_deg}, {"lon", spec.origin.lon_deg}, {"height", spec.origin.height_m}}},
      {"time", spec.time}, {"cameras", {{"pin", cam}}}, {"images", images}};
  std::ofstream(dir / "segment.json") << manifest.dump(2);
  return dir / "segment.json";
}

/// RMS relative difference of `dome` and the true sky, weighted by solid angle, over the sky rows;
/// only where `coverage` > 0 when it is given, and more than `exclude_deg` from the sun.
inline double DomeRmseAgainstSky(const Dome& dome, const SkyModel& sky, const Eigen::Vector3d& sun,
                                 const std::vector<float>* coverage = nullptr, double exclude_deg = 3) {
  double num = 0, den = 0;
  for (int y = 0; y < dome.grid.height_px; ++y) {
    if (dome.grid.LatitudeRad(y) <= 0) continue;
    for (int x = 0; x < dome.grid.width_px; ++x) {
      if (coverage && !((*coverage)[static_cast<std::size_t>(y) * dome.grid.width_px + x] > 0)) continue;
      const Eigen::Vector3d d = dome.grid.DirectionEnu(x, y);
      if (std::acos(std::clamp(d.dot(sun.normalized()), -1.0, 1.0)) < exclude_deg * std::numbers::pi / 180) continue;
      const Eigen::Vector3d t = sky.RadianceRgb(d, sun);
      const double w = dome.grid.SolidAngleWeight(y);
      num += w * (dome.At(x, y).cast<double>() - t).squaredNorm();
      den += w * t.squaredNorm();
    }
  }
  return den > 0 ? std::sqrt(num / den) : 0.0;
}

}  // namespace skydome::test
