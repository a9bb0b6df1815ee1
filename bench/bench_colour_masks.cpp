// Per-image kernels in Mpixel/s on a 2048 x 1536 (3.1 MP, the `--size full` camera) street
// picture: the colour tests (eq. 1, eq. 2, bloom, morphology: ComputeColourSkyMask), and the
// aggregation of the image's sky into the dome (ImageSkySamples + DomeAccumulator::Add on the
// balanced 512 x 256 grid). One thread each (the run gives one image per thread), CPU time.
// Run: build/bin/bench_bench_colour_masks   (figures in docs/performance.md)
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "skydome/fusion/image_sky_samples.hpp"
#include "skydome/segmentation/sky_mask.hpp"
#include "skydome/sky/dome_aggregation.hpp"

namespace {

constexpr int kW = 2048, kH = 1536;
constexpr double kF = 1400.0;  // ~72 deg across

// A camera pitched 20 deg up along a street: sky over the upper part, facades left and right
// up to a skyline that steps every 128 columns, ground below. Unit rays, row-major.
struct Picture {
  skydome::LinearImage radiance{kW, kH};
  std::vector<Eigen::Vector3f> rays;
  std::vector<float> elevation_deg;
  std::vector<std::uint8_t> sky;  ///< 2 (blue sky) where the picture shows sky, else 0
};

const Picture& StreetPicture() {
  static const Picture p = [] {
    Picture out;
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0.0f, 0.01f);
    const double pitch = 20.0 * std::numbers::pi / 180.0;
    out.rays.resize(static_cast<std::size_t>(kW) * kH);
    out.elevation_deg.resize(out.rays.size());
    out.sky.resize(out.rays.size());
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * kW + x;
        const Eigen::Vector3d c((x - (kW - 1) / 2.0) / kF, ((kH - 1) / 2.0 - y) / kF, 1.0);  // right, up, fwd
        const Eigen::Vector3d d =
            Eigen::Vector3d(c.x(), std::cos(pitch) * c.z() - std::sin(pitch) * c.y(),
                            std::sin(pitch) * c.z() + std::cos(pitch) * c.y())
                .normalized();
        out.rays[i] = d.cast<float>();
        const double elevation = std::asin(d.z()) * 180.0 / std::numbers::pi;
        out.elevation_deg[i] = static_cast<float>(elevation);
        const double skyline = 25.0 + 8.0 * ((x / 128) % 3) - 20.0 * std::abs(x - kW / 2.0) / kW;
        float* rgb = &out.radiance.rgb[3 * i];
        if (elevation > skyline) {
          const float b = static_cast<float>(0.6 + 0.4 * (elevation / 90.0));
          rgb[0] = 0.25f * b, rgb[1] = 0.45f * b, rgb[2] = 0.95f * b;
          out.sky[i] = 2;
        } else {
          const float g = elevation > 0 ? 0.25f : 0.15f;
          rgb[0] = g * 1.1f, rgb[1] = g, rgb[2] = g * 0.9f;
        }
        for (int k = 0; k < 3; ++k) rgb[k] = std::max(0.0f, rgb[k] * (1.0f + noise(rng)));
      }
    }
    return out;
  }();
  return p;
}

void SetPixelRate(benchmark::State& state) {
  state.counters["Mpixel/s"] = benchmark::Counter(static_cast<double>(kW) * kH * 1e-6 * static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate);
}

void BM_ColourSkyMask(benchmark::State& state) {
  const Picture& p = StreetPicture();
  skydome::MaskInputs inputs;
  inputs.full_scale_dn = 4095.0;
  inputs.dn_per_radiance = {2500.0, 2500.0, 2500.0};
  inputs.elevation_deg = p.elevation_deg;
  std::size_t sky = 0;
  for (auto _ : state) {
    const skydome::SkyMask mask = skydome::ComputeColourSkyMask(p.radiance, inputs);
    sky = mask.SkyCount();
    benchmark::DoNotOptimize(mask.labels.data());
  }
  SetPixelRate(state);
  state.counters["sky_share"] = static_cast<double>(sky) / (static_cast<double>(kW) * kH);
}

void BM_AggregateImage(benchmark::State& state) {
  const Picture& p = StreetPicture();
  const std::vector<float> solid_angle = skydome::PixelSolidAnglesSr(p.rays, kW, kH);
  skydome::ImageSampling sampling;
  sampling.stride_px = static_cast<int>(state.range(0));
  const skydome::DomeGrid grid = skydome::DomeGrid::FromHeight(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    skydome::DomeAccumulator acc(grid);
    acc.Add(skydome::ImageSkySamples(p.radiance, p.sky, p.rays, solid_angle, sampling));
    benchmark::DoNotOptimize(acc.WeightAt(0, 0));
  }
  SetPixelRate(state);
}

}  // namespace

BENCHMARK(BM_ColourSkyMask)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AggregateImage)
    ->ArgNames({"stride", "dome_height"})
    ->ArgsProduct({{1, 2}, {128, 256, 512}})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
