// Perez fit time against the sample count (1e3, 1e4, 1e5 samples of a clear sky with 1 % noise),
// with one start and with the 16 default starts, per-channel, covariance included.
// Run: build/bin/bench_bench_perez_fit   (figures in docs/perez_fit.md)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "skydome/sky/perez_fit.hpp"

namespace {

using skydome::SkySample;

const Eigen::Vector3d kSunEnu = Eigen::Vector3d(0.5, 0.3, 0.8).normalized();

std::vector<SkySample> ClearSky(int n) {
  const skydome::PerezCoefficients<double> k{-1.0, -0.32, 10.0, -3.0, 0.45};
  const double sun_zenith = std::acos(kSunEnu.z());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.01);
  std::vector<SkySample> out(n);
  for (auto& s : out) {
    const double z = u(rng), phi = 2 * std::numbers::pi * u(rng), r = std::sqrt(1 - z * z);
    s.dir_enu = {r * std::cos(phi), r * std::sin(phi), z};
    const double gamma = std::acos(std::clamp(s.dir_enu.dot(kSunEnu), -1.0, 1.0));
    const double v = skydome::PerezRelativeToZenith(k, z, gamma, sun_zenith);
    for (int c = 0; c < 3; ++c) s.rgb[c] = static_cast<float>(v * (1 + noise(rng)));
  }
  return out;
}

void BM_PerezFit(benchmark::State& state) {
  const auto samples = ClearSky(static_cast<int>(state.range(0)));
  skydome::PerezFitOptions o;
  if (state.range(1) == 1) o.starts = {{"cie-11", {-1.0, -0.55, 10.0, -3.0, 0.45}}};
  for (auto _ : state) benchmark::DoNotOptimize(skydome::FitPerezSky(samples, kSunEnu, o));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

}  // namespace

BENCHMARK(BM_PerezFit)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 16}})
    ->ArgNames({"samples", "starts"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_MAIN();
