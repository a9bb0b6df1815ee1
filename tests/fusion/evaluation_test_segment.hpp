#pragma once
// A tiny fabricated synthetic segment with its truth, and results made from it, for the tests of
// `skydome eval` (tests/fusion/test_evaluation*.cpp and tests/apps/test_eval_command.cpp). Only
// the library's public API writes it (float EXR images, 8-bit PNGs through WriteMaskPng), so the
// command-line tests need no OpenCV.
//
// One pinhole camera, 8 x 6 pixels, fx = fy = 4, principal point (3.5, 2.5). The TRUE pose looks
// north, level: rows 0-2 look above the horizon, rows 3-5 below. The GIVEN pose of segment.json
// looks straight up (every pixel above the horizon), so a count that used it would differ.
// Saturation 4000: pixels (0,0) and (6,1) above the horizon and (1,4) below it are clipped.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "skydome/core/image_io.hpp"
#include "skydome/segmentation/sky_mask.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/dome_io.hpp"

namespace skydome::test {

inline constexpr int kSegW = 8;
inline constexpr int kSegH = 6;
inline constexpr int kTruthDomeHeight = 32;

// Truth labels (docs/synth.md values), rows 0-5.
inline constexpr std::array<std::uint8_t, kSegW * kSegH> kTruthLabels = {
    1, 1, 1, 1, 2, 2, 3, 4,  //
    1, 1, 1, 1, 2, 2, 4, 4,  //
    5, 6, 6, 1, 1, 4, 4, 8,  //
    1, 7, 7, 7, 7, 7, 7, 7,  // a sky label below the horizon (must not count)
    7, 7, 7, 7, 7, 7, 7, 7,  //
    0, 7, 7, 7, 7, 7, 7, 0};
// The result's mask (contract values: 0 not sky, 1 cloud, 2 blue sky).
inline constexpr std::array<std::uint8_t, kSegW * kSegH> kResultMask = {
    2, 2, 2, 0, 1, 1, 0, 0,  //
    2, 2, 2, 2, 1, 0, 2, 0,  //
    2, 0, 0, 2, 2, 0, 0, 0,  //
    2, 2, 2, 2, 2, 2, 2, 2,  // below the horizon: all "sky", all wrong, none counted
    2, 2, 2, 2, 2, 2, 2, 2,  //
    2, 2, 2, 2, 2, 2, 2, 2};
// Clipped pixels (x, y).
inline const std::vector<std::array<int, 2>> kClippedPixels = {{0, 0}, {6, 1}, {1, 4}};

inline const Eigen::Vector3d kRelativeToTruth(2e-7, 1e-7, 1.5e-7);
// The sun: zenith 40 deg, azimuth 120 deg (east-south-east).
inline Eigen::Vector3d TestSunEnu() {
  const double z = 40.0 * M_PI / 180, a = 120.0 * M_PI / 180;
  return {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
}

/// A smooth analytic sky in the truth's units, different per channel, > 0 above the horizon.
inline Eigen::Vector3d TruthRadiance(const Eigen::Vector3d& d) {
  const double shape = 1.0 + 0.8 * d.z() + 0.3 * d.x() - 0.2 * d.y() * d.y();
  return Eigen::Vector3d(0.9, 1.0, 1.3) * shape;
}

/// `f(direction)` at every pixel centre of the upper hemisphere of the grid of height `height`.
template <typename F>
Dome DomeOf(int height, F f) {
  Dome dome(DomeGrid::FromHeight(height));
  for (int y = 0; y < height; ++y) {
    if (dome.grid.UpperHemisphereShare(y) == 0) continue;
    for (int x = 0; x < dome.grid.width_px; ++x) {
      dome.Set(x, y, f(dome.grid.DirectionEnu(x, y), x, y).template cast<float>());
    }
  }
  return dome;
}

inline Dome TruthDome(int height = kTruthDomeHeight) {
  return DomeOf(height, [](const Eigen::Vector3d& d, int, int) { return TruthRadiance(d); });
}

/// An 8-bit one-channel PNG (WriteMaskPng writes any byte values).
inline void WriteBytePng(const std::filesystem::path& path, int width, int height,
                         const std::vector<std::uint8_t>& values) {
  std::filesystem::create_directories(path.parent_path());
  SkyMask mask;
  mask.width_px = width;
  mask.height_px = height;
  mask.labels = values;
  mask.reasons.assign(values.size(), 0);
  WriteMaskPng(path, mask);
}

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::trunc) << text;
}

/// DIR/segment.json, DIR/images/front_000.exr and DIR/truth/{truth.json, dome.exr, labels/}.
inline void WriteTestSegment(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir / "images");
  LinearImage image(kSegW, kSegH);
  for (float& v : image.rgb) v = 1000.0f;
  for (const auto& p : kClippedPixels) image.At(p[0], p[1], 2) = 4095.0f;
  WriteExr(dir / "images" / "front_000.exr", image);
  WriteText(dir / "segment.json", R"({
    "version": 1, "name": "eval-test",
    "origin": {"lat": 48.8443, "lon": 2.4237, "height": 35.0},
    "time": "2011-07-19T09:12:31Z",
    "cameras": {"front": {"model": "pinhole", "width": 8, "height": 6,
                          "fx": 4.0, "fy": 4.0, "cx": 3.5, "cy": 2.5, "saturation": 4000}},
    "images": [{"file": "images/front_000.exr", "camera": "front",
                "position": [0, 0, 2], "rotation_wxyz": [1, 0, 0, 0], "exposure_s": 0.01}]
  })");
  const Eigen::Vector3d sun = TestSunEnu();
  WriteText(dir / "truth" / "truth.json",
            R"({"version": 1, "relative_to_truth": [2e-7, 1e-7, 1.5e-7],
                "dome": {"file": "dome.exr", "grid": [64, 32]},
                "sun": {"direction_enu": [)" +
                std::to_string(sun.x()) + ", " + std::to_string(sun.y()) + ", " +
                std::to_string(sun.z()) + R"(]},
                "images": [{"file": "images/front_000.exr",
                            "labels": "labels/images/front_000.png",
                            "labels_sky": "labels_sky/images/front_000.png",
                            "true_pose": {"position": [0, 0, 2],
                                          "rotation_wxyz": [0.7071067811865476, -0.7071067811865476, 0, 0]},
                            "given_pose": {"position": [0, 0, 2], "rotation_wxyz": [1, 0, 0, 0]}}]})");
  WriteDomeExr(dir / "truth" / "dome.exr", TruthDome());
  WriteBytePng(dir / "truth" / "labels" / "images" / "front_000.png", kSegW, kSegH,
               {kTruthLabels.begin(), kTruthLabels.end()});
}

/// A result dome in the result's units: (1 + e_c) T_c / relative_to_truth_c.
inline Dome ResultDome(const Eigen::Vector3d& e, int height = kTruthDomeHeight) {
  return DomeOf(height, [&](const Eigen::Vector3d& d, int, int) {
    return Eigen::Vector3d(((Eigen::Vector3d::Ones() + e).array() * TruthRadiance(d).array() /
                            kRelativeToTruth.array())
                               .matrix());
  });
}

/// OUT/{dome.exr, dome_model.exr, dome_uncorrected.exr, coverage.exr, masks/...}: the corrected
/// dome off by e, the model by 2 e, the uncorrected by 3 e; everything observed.
inline void WriteTestResult(const std::filesystem::path& out, const Eigen::Vector3d& e,
                            bool domes = true, bool masks = true) {
  std::filesystem::create_directories(out);
  if (domes) {
    WriteDomeExr(out / "dome.exr", ResultDome(e));
    WriteDomeExr(out / "dome_model.exr", ResultDome(2 * e));
    WriteDomeExr(out / "dome_uncorrected.exr", ResultDome(3 * e));
    const DomeGrid grid = DomeGrid::FromHeight(kTruthDomeHeight);
    WriteExrSingleChannel(out / "coverage.exr", grid.width_px, grid.height_px,
                          std::vector<float>(grid.PixelCount(), 1.0f));
  }
  if (masks) {
    WriteBytePng(out / "masks" / "images" / "front_000.png", kSegW, kSegH,
                 {kResultMask.begin(), kResultMask.end()});
  }
}

}  // namespace skydome::test
