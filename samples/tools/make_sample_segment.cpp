// Writes the bundled sample segment (samples/segment/): a manifest, four 160x120 16-bit PNGs
// holding 12-bit values (a blue sky above a skyline of grey walls; the right camera sees the sun,
// clipped at its centre), and a flat-field EXR for the left camera, whose images carry its
// vignetting. Usage: make_sample_segment OUTPUT_FOLDER
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;
constexpr double kFocal_px = 120.0;
constexpr double kCx_px = (kWidth - 1) / 2.0;
constexpr double kCy_px = (kHeight - 1) / 2.0;
constexpr double kMaxDn = 4095.0;  // 12-bit
constexpr double kPi = 3.14159265358979323846;
// The sun at the segment's time and origin (2011-07-19T09:12:31Z, 48.8443 N, 2.4237 E, 35 m), as
// `skydome sun` gives it (NREL SPA with refraction): zenith 42.9117°, azimuth 115.7891°.
constexpr double kSunZenith_deg = 42.9117;
constexpr double kSunAzimuth_deg = 115.7891;

/// R_world_from_camera for a camera looking at azimuth `azimuth_deg` (from north, clockwise),
/// tilted up by `tilt_deg`, with no roll. Columns: camera x (right), y (down), z (forward) in ENU.
Eigen::Matrix3d LookAt(double azimuth_deg, double tilt_deg) {
  const double a = azimuth_deg * kPi / 180, t = tilt_deg * kPi / 180;
  const Eigen::Vector3d forward(std::sin(a) * std::cos(t), std::cos(a) * std::cos(t), std::sin(t));
  const Eigen::Vector3d right(std::cos(a), -std::sin(a), 0.0);
  Eigen::Matrix3d R;
  R.col(0) = right;
  R.col(1) = forward.cross(right);
  R.col(2) = forward;
  return R;
}

/// The left camera's vignetting: 1 at the centre, 0.7 in the corners.
double Vignetting(int x, int y) {
  const double dx = (x - kCx_px) / kCx_px, dy = (y - kCy_px) / kCy_px;
  return 1.0 - 0.15 * (dx * dx + dy * dy);
}

/// Elevation of the skyline (top of the walls) seen towards `azimuth_deg`, in degrees.
/// `east_m` shifts the blocks a little, a stand-in for parallax as the vehicle moves.
double SkylineElevation_deg(double azimuth_deg, double east_m) {
  const int block = static_cast<int>(std::floor((azimuth_deg + 3.0 * east_m) / 12.0));
  return 8.0 + 10.0 * ((block * 7919) % 5) / 4.0;  // a few building heights, 8..18 degrees
}

struct Shot {
  std::string file;
  std::string camera;
  double time_offset_s;
  Eigen::Vector3d position_enu;
  double azimuth_deg, tilt_deg;
  bool vignetted;
  bool sees_sun;
};

/// DN (B, G, R) of one pixel: sky brighter and whiter towards the horizon; grey walls with windows.
cv::Vec3w Shade(const Eigen::Vector3d& d_world, int x, int y, const Shot& shot) {
  const double elevation_deg = std::asin(std::clamp(d_world.z(), -1.0, 1.0)) * 180 / kPi;
  double azimuth_deg = std::atan2(d_world.x(), d_world.y()) * 180 / kPi;
  if (azimuth_deg < 0) azimuth_deg += 360;
  double r, g, b;
  const bool sky = elevation_deg > SkylineElevation_deg(azimuth_deg, shot.position_enu.x());
  if (sky) {
    const double h = std::clamp(elevation_deg / 90.0, 0.0, 1.0);  // 0 horizon .. 1 zenith
    r = 1700 - 1100 * h;
    g = 2300 - 900 * h;
    b = 3000 - 500 * h;
  } else {
    const bool window = (static_cast<int>(azimuth_deg) % 6 < 3) &&
                        (static_cast<int>(std::floor(elevation_deg + 90)) % 5 < 2);
    const double level = window ? 420 : 900 + 4 * elevation_deg;
    r = g = b = level;
  }
  if (shot.sees_sun && sky) {
    // A clipped disc and a glare around it, by the angle to the sun; blue saturates first.
    const double z = kSunZenith_deg * kPi / 180, a = kSunAzimuth_deg * kPi / 180;
    const Eigen::Vector3d sun(std::sin(a) * std::sin(z), std::cos(a) * std::sin(z), std::cos(z));
    const double gamma_deg = std::acos(std::clamp(d_world.dot(sun), -1.0, 1.0)) * 180 / kPi;
    const double boost =
        5000 * std::exp(-(gamma_deg / 2.5) * (gamma_deg / 2.5)) + 600 * std::exp(-gamma_deg / 10);
    r += boost, g += boost, b += 1.2 * boost;
  }
  if (shot.vignetted) {
    const double v = Vignetting(x, y);
    r *= v, g *= v, b *= v;
  }
  auto dn = [](double v) {
    return static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0, kMaxDn)));
  };
  return cv::Vec3w(dn(b), dn(g), dn(r));
}

void WriteImage(const fs::path& path, const Shot& shot) {
  const Eigen::Matrix3d R = LookAt(shot.azimuth_deg, shot.tilt_deg);
  cv::Mat bgr(kHeight, kWidth, CV_16UC3);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Eigen::Vector3d d_camera((x - kCx_px) / kFocal_px, (y - kCy_px) / kFocal_px, 1.0);
      bgr.at<cv::Vec3w>(y, x) = Shade((R * d_camera).normalized(), x, y, shot);
    }
  }
  fs::create_directories(path.parent_path());
  if (!cv::imwrite(path.string(), bgr, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
    throw std::runtime_error("cannot write " + path.string());
  }
}

void WriteFlatField(const fs::path& path) {
  std::vector<float> y_values(kWidth * kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      y_values[y * kWidth + x] = static_cast<float>(Vignetting(x, y));
  fs::create_directories(path.parent_path());
  Imf::Header header(kWidth, kHeight);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.channels().insert("Y", Imf::Channel(Imf::HALF));
  std::vector<half> halves(y_values.begin(), y_values.end());
  Imf::FrameBuffer frame;
  frame.insert("Y", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(halves.data()), sizeof(half),
                               sizeof(half) * kWidth));
  Imf::OutputFile file(path.string().c_str(), header);
  file.setFrameBuffer(frame);
  file.writePixels(kHeight);
}

std::string Iso8601(double offset_s) {
  // The segment starts at 2011-07-19T09:12:31Z; shots are less than a minute apart.
  const int millis = static_cast<int>(std::lround(offset_s * 1000));
  char text[64];
  std::snprintf(text, sizeof text, "2011-07-19T09:12:%02d.%03dZ", 31 + millis / 1000,
                millis % 1000);
  return text;
}

ordered_json Camera(const std::string& model, bool flat) {
  ordered_json camera;
  camera["model"] = model;
  camera["width"] = kWidth;
  camera["height"] = kHeight;
  camera["fx"] = kFocal_px;
  camera["fy"] = kFocal_px;
  camera["cx"] = kCx_px;
  camera["cy"] = kCy_px;
  if (model == "opencv") camera["distortion"] = {-0.12, 0.03, 0.0, 0.0, 0.0};
  camera["bit_depth"] = 12;
  if (flat) camera["flat_field"] = "calib/left_flat.exr";
  camera["white_balance"] = {1.9, 1.0, 1.6};
  return camera;
}

double Rounded(double v) { return std::round(v * 1e9) / 1e9; }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_sample_segment OUTPUT_FOLDER\n";
    return 2;
  }
  const fs::path out = argv[1];
  // A vehicle driving east at 8 m/s with two oblique cameras, 25° up: the left one looks north-west,
  // the right one south-east, towards the sun. The images hold 12-bit values (0..4095) in 16-bit
  // PNG files.
  const std::vector<Shot> shots = {
      {"images/left_000.png", "left", 0.00, {0.0, 0.8, 2.6}, 315.0, 25.0, true, false},
      {"images/right_000.png", "right", 0.00, {0.0, -0.8, 2.6}, 135.0, 25.0, false, true},
      {"images/left_001.png", "left", 0.25, {2.0, 0.8, 2.6}, 315.0, 25.0, true, false},
      {"images/right_001.png", "right", 0.25, {2.0, -0.8, 2.6}, 135.0, 25.0, false, true},
  };
  ordered_json manifest;
  manifest["version"] = 1;
  manifest["name"] = "sample-street";
  manifest["origin"] = {{"lat", 48.8443}, {"lon", 2.4237}, {"height", 35.0}};
  manifest["time"] = "2011-07-19T09:12:31Z";
  manifest["cameras"]["left"] = Camera("opencv", true);
  manifest["cameras"]["right"] = Camera("pinhole", false);
  manifest["images"] = ordered_json::array();
  for (const Shot& shot : shots) {
    WriteImage(out / shot.file, shot);
    const Eigen::Quaterniond q(LookAt(shot.azimuth_deg, shot.tilt_deg));
    ordered_json image;
    image["file"] = shot.file;
    image["camera"] = shot.camera;
    image["time"] = Iso8601(shot.time_offset_s);
    image["position"] = {shot.position_enu.x(), shot.position_enu.y(), shot.position_enu.z()};
    image["rotation_wxyz"] = {Rounded(q.w()), Rounded(q.x()), Rounded(q.y()), Rounded(q.z())};
    image["exposure_s"] = 0.002;
    image["gain"] = 1.0;
    manifest["images"].push_back(image);
  }
  manifest["geometry"] = ordered_json::array();
  WriteFlatField(out / "calib" / "left_flat.exr");
  std::ofstream(out / "segment.json") << manifest.dump(2) << "\n";
  std::cout << "wrote " << out / "segment.json"
            << "\n";
  return 0;
}
