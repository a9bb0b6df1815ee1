// The images of a synthetic segment against its truth dome, by elevation (docs/dome_aggregation.md,
// "The agreement's bars, session 20"):
//   bench_image_truth_ratio SEGMENT_DIR [--channel 0|1|2] [--max-elevation-deg E] [--band-deg B]
// Per truth-sky pixel (label 1, not overexposed) of every image: the contract's relative radiance
// DN / (white balance * exposure * gain * flat field), less the image's true veil, times truth.json's
// relative_to_truth, over the truth dome along the pixel's true direction. Prints the median per
// elevation band, for the pixels at least 3 px from any other label and for those nearer, with the
// true veil's share of the sky there. A pipeline whose dome is off where these ratios are 1 is off by
// its own doing, not the images'. Not a benchmark: a tool.
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/segment_manifest.hpp"
#include "skydome/sky/dome_grid.hpp"

using namespace skydome;
namespace fs = std::filesystem;

namespace {

struct Band {
  std::vector<double> clean, near_edge, veil_share;
};

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

bool NearOtherLabel(const RawImage& labels, int x, int y, int radius) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if (labels.stored.At(x + dx, y + dy, 0) != 1.0f) return true;
    }
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_image_truth_ratio SEGMENT_DIR [--channel 0|1|2] [--max-elevation-deg E] [--band-deg B]\n");
    return 2;
  }
  int channel = 1;
  double max_elevation_deg = 90, band_deg = 0.5;
  for (int k = 2; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--channel")) channel = std::stoi(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--max-elevation-deg")) max_elevation_deg = std::stod(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--band-deg")) band_deg = std::stod(argv[k + 1]);
    else {
      std::fprintf(stderr, "bench_image_truth_ratio: unknown argument %s\n", argv[k]);
      return 2;
    }
  }
  if (channel < 0 || channel > 2 || !(band_deg > 0) || !(max_elevation_deg > 0)) {
    std::fprintf(stderr, "bench_image_truth_ratio: --channel 0..2, --band-deg and --max-elevation-deg > 0\n");
    return 2;
  }
  try {
    const fs::path dir = argv[1];
    const SegmentManifest m = LoadSegmentManifest(dir / "segment.json");
    nlohmann::json truth;
    std::ifstream(dir / "truth" / "truth.json") >> truth;
    const RawImage dome_image = ReadImage(dir / "truth" / "dome.exr");
    Dome dome(DomeGrid{dome_image.stored.width_px, dome_image.stored.height_px});
    dome.rgb = dome_image.stored.rgb;
    std::map<int, Band> bands;
    constexpr int kEdgeRadiusPx = 3;
    for (std::size_t k = 0; k < m.images.size(); ++k) {
      const ImageEntry& image = m.images[k];
      const nlohmann::json& t = truth.at("images").at(k);
      const CameraSpec& spec = m.cameras.at(image.camera);
      const Camera camera = Camera::Create(spec.intrinsics, image.camera);
      const RawImage stored = ReadImage(image.path, {.bit_depth = 12});
      const RawImage flat = ReadImage(spec.flat_field);
      const RawImage labels = ReadImage(dir / "truth" / "labels" / image.file);
      const auto& q = t.at("true_pose").at("rotation_wxyz");
      const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
      const double veil = t.at("veil_relative")[channel].get<double>();
      const double to_truth = t.at("relative_to_truth")[channel].get<double>();
      const int w = stored.stored.width_px, h = stored.stored.height_px;
      for (int y = kEdgeRadiusPx; y < h - kEdgeRadiusPx; ++y) {
        for (int x = kEdgeRadiusPx; x < w - kEdgeRadiusPx; ++x) {
          if (labels.stored.At(x, y, 0) != 1.0f || stored.stored.IsOverexposed(x, y)) continue;
          const auto ray = camera.Unproject(Eigen::Vector2d(x, y));
          if (!ray) continue;
          const Eigen::Vector3d d = (rotation * *ray).normalized();
          const double elevation_deg = std::asin(std::clamp(d.z(), -1.0, 1.0)) * 180 / std::numbers::pi;
          if (elevation_deg < 0 || elevation_deg >= max_elevation_deg) continue;
          const double sky = dome.LookupEnu(d)[channel];
          if (!(sky > 0)) continue;
          const double relative = stored.stored.At(x, y, channel) /
                                  (spec.white_balance[channel] * image.exposure_s * image.gain *
                                   flat.stored.At(x, y, channel));
          Band& band = bands[static_cast<int>(elevation_deg / band_deg)];
          const double ratio = (relative - veil) * to_truth / sky;
          if (NearOtherLabel(labels, x, y, kEdgeRadiusPx)) {
            band.near_edge.push_back(ratio);
          } else {
            band.clean.push_back(ratio);
            band.veil_share.push_back(veil * to_truth / sky);
          }
        }
      }
    }
    std::printf("elevation deg | pixels | median image / truth | true veil / sky | pixels within %d px of another label | their median\n",
                kEdgeRadiusPx);
    for (const auto& [b, band] : bands) {
      std::printf("%5.1f-%5.1f | %7zu | %.4f | %.4f | %7zu | %.4f\n", b * band_deg, (b + 1) * band_deg,
                  band.clean.size(), Median(band.clean), Median(band.veil_share), band.near_edge.size(),
                  Median(band.near_edge));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
