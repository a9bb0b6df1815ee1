// Two results of one synthetic segment compared over the directions they observe
// (docs/geometry_masks.md, "The cloudy dome"):
//   bench_compare_domes SEGMENT_DIR RESULT_A RESULT_B [--dome dome.exr|dome_uncorrected.exr|dome_model.exr]
//       [--map PNG] [--json]
// The relative RMSE (docs/evaluation.md) of each result's dome over the directions both observe,
// and of each over those only it observes, by elevation band, with the signed error
// sum w (D - T) / sum w T there. `skydome eval`'s observed RMSE is over a set that grows with the
// mask, so two results' figures do not compare like for like; these do. --map writes the dome
// grid's upper half (north in the middle, the zenith at the top) with B's signed relative error where only B
// observes (red: too bright, blue: too dark, full at +-20 %), A's where only A does (the same
// colours, dimmed), grey where both do, black where neither. --json prints one object instead of the
// bands: each result's RMSE over the directions both observe, over its own observed set, over
// those only B observes and over those either observes, with their solid angles
// (scripts/measure-mask-table's and scripts/compare-presets' like-for-like columns). Not a
// benchmark: a tool.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "skydome/core/image_io.hpp"
#include "skydome/fusion/evaluation.hpp"
#include "skydome/fusion/evaluation_dome.hpp"
#include "skydome/sky/dome_io.hpp"

using namespace skydome;
namespace fs = std::filesystem;

namespace {

struct Result {
  Dome dome;
  std::vector<std::uint8_t> observed;
};

Result Load(const fs::path& dir, const std::string& dome_file, const Eigen::Vector3d& to_truth, const DomeGrid& grid) {
  Result r;
  r.dome = ResampleDome(ScaleChannels(ReadDomeExr(dir / dome_file), to_truth), grid);
  DomeGrid cg;
  const std::vector<float> coverage = ReadExrChannel(dir / "coverage.exr", "Y", &cg.width_px, &cg.height_px);
  r.observed = ObservedOnGrid(coverage, cg, grid);
  return r;
}

// RMSE and signed error of `d` against `t` over the weights that `keep` lets through.
// `by_sun`: the band is of the angle to the sun, not of the elevation.
void Print(const char* what, const Dome& d, const Dome& t, const std::vector<double>& w,
           const std::vector<std::uint8_t>& keep, double lo_deg, double hi_deg, const Eigen::Vector3d* sun = nullptr) {
  std::vector<double> ws(w.size(), 0.0);
  double num = 0, den = 0;
  for (int y = 0; y < t.grid.height_px; ++y) {
    for (int x = 0; x < t.grid.width_px; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * t.grid.width_px + x;
      const Eigen::Vector3d dir = t.grid.DirectionEnu(x, y);
      const double e = (sun ? std::acos(std::clamp(dir.dot(sun->normalized()), -1.0, 1.0))
                            : std::asin(std::clamp(dir.z(), -1.0, 1.0))) * 180.0 / 3.14159265358979323846;
      if (!keep[i] || e < lo_deg || e >= hi_deg) continue;
      ws[i] = w[i];
      for (int c = 0; c < 3; ++c) {
        num += w[i] * (d.rgb[3 * i + c] - t.rgb[3 * i + c]);
        den += w[i] * t.rgb[3 * i + c];
      }
    }
  }
  const std::optional<RelativeRmse> r = ComputeRelativeRmse(d, t, ws);
  if (!r) {
    std::printf("  %-34s %s [%2.0f, %3.0f): nothing\n", what, sun ? "sun angle" : "elevation", lo_deg, hi_deg);
    return;
  }
  std::printf("  %-34s %s [%2.0f, %3.0f): %.4f sr, RMSE %.2f %%, signed %+.2f %%\n", what,
              sun ? "sun angle" : "elevation", lo_deg, hi_deg,
              r->solid_angle_sr, 100 * r->joint, den > 0 ? 100 * num / den : 0.0);
}

void WriteMap(const std::string& path, const Result& a, const Result& b, const Dome& t) {
  const int w = t.grid.width_px, h = t.grid.height_px / 2 + 1;  // the upper half
  cv::Mat image(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const bool oa = a.observed[i], ob = b.observed[i];
      if (!oa && !ob) continue;
      if (oa && ob) {
        image.at<cv::Vec3b>(y, x) = cv::Vec3b(110, 110, 110);
        continue;
      }
      const Dome& d = ob ? b.dome : a.dome;
      double sd = 0, st = 0;
      for (int c = 0; c < 3; ++c) sd += d.rgb[3 * i + c], st += t.rgb[3 * i + c];
      const double e = st > 0 ? std::clamp((sd - st) / st / 0.2, -1.0, 1.0) : 0.0;
      const double scale = ob ? 255.0 : 150.0;
      const auto hi = static_cast<std::uint8_t>(scale), lo = static_cast<std::uint8_t>(scale * (1 - std::abs(e)));
      image.at<cv::Vec3b>(y, x) = e >= 0 ? cv::Vec3b(lo, lo, hi) : cv::Vec3b(hi, lo, lo);  // BGR
    }
  }
  cv::resize(image, image, cv::Size(), 3.0, 3.0, cv::INTER_NEAREST);  // a 512-wide grid is small to look at
  if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write");
}

// Each result's RMSE (a fraction; null where the set is empty) with the set's solid angle, over the
// directions both observe, over its own observed set, over those only B observes (there A's dome is
// its model's fill and B's a measurement, so B's gain from its larger mask shows), and over the
// directions either observes: one set for both, each dome with what it holds there, measured or
// filled (scripts/compare-presets' like-for-like measure).
void PrintJson(const Result& a, const Result& b, const Dome& t, const std::vector<double>& w,
               const std::vector<std::uint8_t>& both, const std::vector<std::uint8_t>& only_b,
               const std::vector<std::uint8_t>& either) {
  const auto rmse = [&](const Dome& d, const std::vector<std::uint8_t>& keep) {
    std::vector<double> ws(w.size(), 0.0);
    for (std::size_t i = 0; i < w.size(); ++i) ws[i] = keep[i] ? w[i] : 0.0;
    return ComputeRelativeRmse(d, t, ws);
  };
  const auto field = [](const char* name, const std::optional<RelativeRmse>& r) {
    if (!r) return std::string("\"") + name + "\": null, \"" + name + "_sr\": 0";
    char text[160];
    std::snprintf(text, sizeof text, "\"%s\": %.6g, \"%s_sr\": %.6g", name, r->joint, name, r->solid_angle_sr);
    return std::string(text);
  };
  std::printf("{%s, %s, %s, %s, %s, %s, %s, %s}\n", field("a_over_both", rmse(a.dome, both)).c_str(),
              field("b_over_both", rmse(b.dome, both)).c_str(), field("a_over_own", rmse(a.dome, a.observed)).c_str(),
              field("b_over_own", rmse(b.dome, b.observed)).c_str(), field("a_over_b_only", rmse(a.dome, only_b)).c_str(),
              field("b_over_b_only", rmse(b.dome, only_b)).c_str(), field("a_over_either", rmse(a.dome, either)).c_str(),
              field("b_over_either", rmse(b.dome, either)).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_compare_domes SEGMENT_DIR RESULT_A RESULT_B [--dome FILE]\n");
    return 2;
  }
  const fs::path segment = argv[1], a_dir = argv[2], b_dir = argv[3];
  std::string dome_file = "dome.exr", map;
  bool json = false;
  for (int k = 4; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--json") json = true;
    else if (arg == "--dome" && k + 1 < argc) dome_file = argv[++k];
    else if (arg == "--map" && k + 1 < argc) map = argv[++k];
    else {
      std::fprintf(stderr, "bench_compare_domes: unknown or incomplete argument %s\n", arg.c_str());
      return 2;
    }
  }
  try {
    EvaluationOptions options;
    const Evaluation e = EvaluateResult(segment / "truth", a_dir, options);
    const Dome truth = ReadDomeExr(segment / "truth" / "dome.exr");
    const std::vector<double> w = HemisphereWeightsSr(truth.grid, e.sun_dir_enu);
    const Result a = Load(a_dir, dome_file, e.relative_to_truth, truth.grid);
    const Result b = Load(b_dir, dome_file, e.relative_to_truth, truth.grid);
    const std::size_t n = w.size();
    std::vector<std::uint8_t> both(n), only_a(n), only_b(n), neither(n), either(n), all(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
      neither[i] = !a.observed[i] && !b.observed[i];
      both[i] = a.observed[i] && b.observed[i];
      only_a[i] = a.observed[i] && !b.observed[i];
      only_b[i] = !a.observed[i] && b.observed[i];
      either[i] = !neither[i];
    }
    if (json) {
      PrintJson(a, b, truth, w, both, only_b, either);
      return 0;
    }
    std::printf("%s: A %s, B %s (%s)\n", segment.c_str(), a_dir.c_str(), b_dir.c_str(), dome_file.c_str());
    const double bands[] = {0, 5, 15, 30, 60, 91};
    for (int k = -1; k < 5; ++k) {
      const double lo = k < 0 ? 0 : bands[k], hi = k < 0 ? 91 : bands[k + 1];
      Print("A over both observed", a.dome, truth, w, both, lo, hi);
      Print("B over both observed", b.dome, truth, w, both, lo, hi);
      Print("A over A only", a.dome, truth, w, only_a, lo, hi);
      Print("B over B only", b.dome, truth, w, only_b, lo, hi);
      Print("B over neither observed", b.dome, truth, w, neither, lo, hi);
    }
    const double sun_bands[] = {0, 10, 20, 40, 60, 181};
    for (int k = 0; k < 5; ++k) {
      Print("A over both observed", a.dome, truth, w, both, sun_bands[k], sun_bands[k + 1], &e.sun_dir_enu);
      Print("B over both observed", b.dome, truth, w, both, sun_bands[k], sun_bands[k + 1], &e.sun_dir_enu);
      Print("A over A only", a.dome, truth, w, only_a, sun_bands[k], sun_bands[k + 1], &e.sun_dir_enu);
      Print("B over B only", b.dome, truth, w, only_b, sun_bands[k], sun_bands[k + 1], &e.sun_dir_enu);
      Print("A over neither observed", a.dome, truth, w, neither, sun_bands[k], sun_bands[k + 1], &e.sun_dir_enu);
      Print("B over neither observed", b.dome, truth, w, neither, sun_bands[k], sun_bands[k + 1], &e.sun_dir_enu);
      Print("B over the hemisphere", b.dome, truth, w, all, sun_bands[k], sun_bands[k + 1], &e.sun_dir_enu);
    }
    // The worst directions only B observes: where B's error comes from.
    std::vector<std::pair<double, std::size_t>> worst;
    for (std::size_t i = 0; i < n; ++i) {
      if (!only_b[i] || !(w[i] > 0)) continue;
      double sd = 0, st = 0;
      for (int c = 0; c < 3; ++c) sd += b.dome.rgb[3 * i + c], st += truth.rgb[3 * i + c];
      if (st > 0) worst.emplace_back(w[i] * (sd - st) * (sd - st) / (st * st), i);
    }
    std::sort(worst.rbegin(), worst.rend());
    // How concentrated B's own error is: the share of sum w |D - T|^2 in its worst 10 and 100 directions.
    {
      std::vector<double> per;
      double all = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (!only_b[i]) continue;
        double e2 = 0;
        for (int c = 0; c < 3; ++c) e2 += std::pow(b.dome.rgb[3 * i + c] - truth.rgb[3 * i + c], 2);
        per.push_back(w[i] * e2);
        all += w[i] * e2;
      }
      std::sort(per.rbegin(), per.rend());
      double top10 = 0, top100 = 0;
      for (std::size_t k = 0; k < per.size() && k < 100; ++k) {
        top100 += per[k];
        if (k < 10) top10 += per[k];
      }
      std::printf("  B only: %zu directions; the worst 10 hold %.1f %% of the squared error, the worst 100 %.1f %%\n",
                  per.size(), all > 0 ? 100 * top10 / all : 0.0, all > 0 ? 100 * top100 / all : 0.0);
    }
    for (std::size_t k = 0; k < worst.size() && k < 5; ++k) {
      const std::size_t i = worst[k].second;
      const int x = static_cast<int>(i % truth.grid.width_px), y = static_cast<int>(i / truth.grid.width_px);
      const Eigen::Vector3d d = truth.grid.DirectionEnu(x, y);
      std::printf("  B only, worst %zu: pixel (%d, %d), ENU (%.3f, %.3f, %.3f), B (%.4g %.4g %.4g) truth (%.4g %.4g %.4g)\n",
                  k, x, y, d.x(), d.y(), d.z(), b.dome.rgb[3 * i], b.dome.rgb[3 * i + 1], b.dome.rgb[3 * i + 2],
                  truth.rgb[3 * i], truth.rgb[3 * i + 1], truth.rgb[3 * i + 2]);
    }
    if (!map.empty()) WriteMap(map, a, b, truth);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "error: %s\n", ex.what());
    return 2;
  }
  return 0;
}
