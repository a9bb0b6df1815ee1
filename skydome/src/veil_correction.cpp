// Per-source mean offset between the observed sky and the model, with its standard error.
#include "skydome/sky/veil_correction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/sky/perez_sky_radiance.hpp"
#include "sky_sample_checks.hpp"

namespace skydome {
namespace {

struct Accumulator {
  double w = 0, w2 = 0;
  Eigen::Vector3d wd = Eigen::Vector3d::Zero(), wdd = Eigen::Vector3d::Zero();
  int n = 0;
};

VeilOffset Finish(std::uint32_t id, const Accumulator& a) {
  VeilOffset v;
  v.source_id = id;
  v.sample_count = a.n;
  v.offset = a.wd / a.w;
  v.effective_count = a.w * a.w / a.w2;
  if (v.effective_count > 1) {
    // Weighted variance about the mean, made unbiased for n_eff, then the standard error.
    const Eigen::Vector3d variance =
        (a.wdd / a.w - v.offset.cwiseAbs2()).cwiseMax(0.0) * (v.effective_count / (v.effective_count - 1));
    v.standard_error = (variance / v.effective_count).cwiseSqrt();
  }
  return v;
}

}  // namespace

VeilCorrectionResult CorrectVeil(const std::vector<SkySample>& samples, const SkyModelRgb& model,
                                 const std::vector<std::uint32_t>& affected_sources) {
  const std::set<std::uint32_t> affected(affected_sources.begin(), affected_sources.end());
  std::map<std::uint32_t, Accumulator> sums;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SkySample& s = samples[i];
    detail::CheckSkySample(s, i, "CorrectVeil");
    if (!affected.count(s.source_id) || !detail::IsUpperHemisphere(s)) continue;
    const Eigen::Vector3d m = model(s.dir_enu);
    if (!m.allFinite()) throw InputError("CorrectVeil: the model is not finite at sample " + std::to_string(i));
    const Eigen::Vector3d d = s.rgb.cast<double>() - m;
    Accumulator& a = sums[s.source_id];
    a.w += s.weight;
    a.w2 += double(s.weight) * s.weight;
    a.wd += s.weight * d;
    a.wdd += s.weight * d.cwiseAbs2();
    ++a.n;
  }
  VeilCorrectionResult r;
  std::map<std::uint32_t, Eigen::Vector3f> offset_of;
  for (const auto& [id, a] : sums) {
    r.offsets.push_back(Finish(id, a));
    offset_of[id] = r.offsets.back().offset.cast<float>();
  }
  r.corrected = samples;
  for (SkySample& s : r.corrected) {
    const auto it = offset_of.find(s.source_id);
    if (it != offset_of.end()) s.rgb -= it->second;
  }
  return r;
}

VeilCorrectionResult CorrectVeil(const std::vector<SkySample>& samples, const PerezFitResult& model,
                                 const std::vector<std::uint32_t>& affected_sources) {
  return CorrectVeil(samples, PerezSkyRadiance(model), affected_sources);
}

std::string VeilCorrectionResult::Report() const {
  std::string out = "veil correction: " + std::to_string(offsets.size()) + " affected source(s)\n";
  char line[256];
  for (const VeilOffset& v : offsets) {
    std::snprintf(line, sizeof line,
                  "  source %u: n = %d (n_eff %.1f), offset R %.6g +- %.2g, G %.6g +- %.2g, B %.6g +- %.2g\n",
                  v.source_id, v.sample_count, v.effective_count, v.offset[0], v.standard_error[0], v.offset[1],
                  v.standard_error[1], v.offset[2], v.standard_error[2]);
    out += line;
  }
  return out;
}

Eigen::Vector3d PhysicalVeil(const Eigen::Vector3d& offset, int* negative_channels) {
  if (negative_channels != nullptr) *negative_channels = static_cast<int>((offset.array() < 0.0).count());
  return offset.cwiseMax(0.0);
}

}  // namespace skydome
