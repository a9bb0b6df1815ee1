// Dome aggregation speed: the bilinear splat (samples per second) and FillHolesFromModel on the
// default 1024 x 512 dome with a street-canyon observation (about a third of the sky observed).
// Run: build/bin/bench_bench_dome_aggregation   (figures in docs/dome_aggregation.md)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "skydome/sky/dome_aggregation.hpp"
#include "skydome/sky/sky_model.hpp"

namespace {

using skydome::SkySample;
constexpr double kPi = std::numbers::pi;

std::vector<SkySample> UpperHemisphereSamples(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<SkySample> out(n);
  for (auto& s : out) {
    const double z = u(rng), phi = 2 * kPi * u(rng), r = std::sqrt(1 - z * z);
    s.dir_enu = {r * std::cos(phi), r * std::sin(phi), z};
    s.rgb = {0.5f, 0.7f, 1.0f};
    s.weight = float(0.5 + u(rng));
  }
  return out;
}

void BM_Splat(benchmark::State& state) {
  const auto samples = UpperHemisphereSamples(int(state.range(0)));
  for (auto _ : state) {
    skydome::DomeAccumulator acc(skydome::DomeGrid{1024, 512});
    acc.Add(samples);
    benchmark::DoNotOptimize(acc.WeightAt(0, 0));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The sky through a street canyon running north-east, 18 deg either side of its axis.
skydome::DomeAccumulator Canyon(const skydome::DomeGrid& g) {
  skydome::DomeAccumulator acc(g);
  const Eigen::Vector3d across = Eigen::Vector3d(1, -1, 0).normalized();
  const auto samples = UpperHemisphereSamples(2'000'000);
  for (const auto& s : samples) {
    const double across_rad = std::abs(std::asin(std::clamp(s.dir_enu.dot(across), -1.0, 1.0)));
    if (across_rad < 18 * kPi / 180 && s.dir_enu.z() > 0.34) acc.Add(s);
  }
  return acc;
}

void BM_FillHoles(benchmark::State& state) {
  const skydome::DomeGrid g{1024, 512};
  const skydome::DomeAccumulator acc = Canyon(g);
  const Eigen::Vector3d sun = skydome::EnuFromZenithAzimuth(50 * kPi / 180, 135 * kPi / 180);
  const skydome::SkyModel clear = skydome::SkyModel::Cie(12, {0.6, 0.8, 1.2});
  const skydome::SkyModelRgb model = [&](const Eigen::Vector3d& d) {
    return clear.RadianceRgb(d, sun);
  };
  std::size_t observed = 0;
  for (auto _ : state) {
    const auto out = skydome::FillHolesFromModel(acc, model);
    observed = out.observed_pixels;
    benchmark::DoNotOptimize(out.dome.rgb.data());
  }
  state.counters["observed_px"] = double(observed);
}

}  // namespace

BENCHMARK(BM_Splat)->Arg(1'000'000)->ArgName("samples")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FillHoles)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
