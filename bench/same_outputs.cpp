// Whether two `skydome run` outputs hold the same results (docs/performance.md, "Fixed costs of
// small segments"):
//   bench_same_outputs OUT_A OUT_B
// The EXRs (dome.exr, dome_uncorrected.exr, dome_model.exr, coverage.exr) by their decoded values,
// bit for bit, whatever their compression; every mask PNG by its decoded pixels; report.json but
// for what measures the run (timings, resources, the cast and load seconds and what is derived
// from them) and the manifest's path. Prints each difference; exit 0 when there is none, 1 when
// there is, 2 on bad usage. Not a benchmark: a tool.
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "skydome/core/image_io.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

int differences = 0;

void Differs(const std::string& what) {
  std::printf("differs: %s\n", what.c_str());
  ++differences;
}

std::vector<std::string> ChannelsOf(const std::string& name) {
  if (name == "coverage.exr") return {"Y"};
  return {"R", "G", "B"};
}

void CompareExr(const fs::path& a, const fs::path& b, const std::string& name) {
  const bool in_a = fs::exists(a / name), in_b = fs::exists(b / name);
  if (in_a != in_b) return Differs(name + " exists in one output only");
  if (!in_a) return;
  for (const std::string& channel : ChannelsOf(name)) {
    int wa = 0, ha = 0, wb = 0, hb = 0;
    const std::vector<float> va = skydome::ReadExrChannel(a / name, channel, &wa, &ha);
    const std::vector<float> vb = skydome::ReadExrChannel(b / name, channel, &wb, &hb);
    if (wa != wb || ha != hb || va.size() != vb.size() ||
        std::memcmp(va.data(), vb.data(), va.size() * sizeof(float)) != 0) {
      Differs(name + " channel " + channel);
    }
  }
}

std::vector<fs::path> MasksOf(const fs::path& out) {
  std::vector<fs::path> masks;
  if (!fs::exists(out / "masks")) return masks;
  for (const auto& entry : fs::recursive_directory_iterator(out / "masks")) {
    if (entry.is_regular_file()) masks.push_back(fs::relative(entry.path(), out));
  }
  std::sort(masks.begin(), masks.end());
  return masks;
}

void CompareMasks(const fs::path& a, const fs::path& b) {
  const std::vector<fs::path> ma = MasksOf(a), mb = MasksOf(b);
  if (ma != mb) return Differs("the lists of masks");
  for (const fs::path& m : ma) {
    const cv::Mat ia = cv::imread((a / m).string(), cv::IMREAD_UNCHANGED);
    const cv::Mat ib = cv::imread((b / m).string(), cv::IMREAD_UNCHANGED);
    if (ia.empty() || ib.empty() || ia.size() != ib.size() || ia.type() != ib.type() ||
        cv::countNonZero(ia.reshape(1) != ib.reshape(1)) != 0) {
      Differs(m.string());
    }
  }
}

// What measures the run, not its results.
void DropMeasures(json& report) {
  for (const char* key : {"timings_ms", "resources", "manifest"}) report.erase(key);
  if (report.contains("geometry")) {
    for (const char* key : {"load_s", "cast_s", "mrays_per_s", "share_of_run"}) report["geometry"].erase(key);
  }
  if (report.contains("images")) {
    for (json& image : report["images"]) image.erase("geometry_cast_s");
  }
}

void CompareReports(const fs::path& a, const fs::path& b) {
  json ra = json::parse(std::ifstream(a / "report.json"));
  json rb = json::parse(std::ifstream(b / "report.json"));
  DropMeasures(ra);
  DropMeasures(rb);
  for (const auto& [key, value] : ra.items()) {
    if (!rb.contains(key) || rb[key] != value) Differs("report.json " + key);
  }
  for (const auto& [key, value] : rb.items()) {
    if (!ra.contains(key)) Differs("report.json " + key + " (in B only)");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench_same_outputs OUT_A OUT_B\n");
    return 2;
  }
  const fs::path a = argv[1], b = argv[2];
  try {
    for (const char* name : {"dome.exr", "dome_uncorrected.exr", "dome_model.exr", "coverage.exr"}) {
      CompareExr(a, b, name);
    }
    CompareMasks(a, b);
    CompareReports(a, b);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_same_outputs: %s\n", e.what());
    return 2;
  }
  if (differences == 0) std::printf("same results\n");
  return differences == 0 ? 0 : 1;
}
