// Ray-caster throughput on a 1M-triangle city (terrain + a grid of box buildings) and on 1M lidar
// discs, with coherent primary rays from a 1920x1080 pinhole at street level. Reports Mrays/s
// (wall time) per mode: packets of 16 and 8, 1M streams, single rays; closest hit and occlusion.
// Run: build/bin/bench_ray_caster --benchmark_min_time=2   (see docs/ray_casting.md)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "bench_city.hpp"

namespace {

using namespace skydome_bench;
using skydome::GeometryClass;
using skydome::Hit;
using skydome::Ray;
using skydome::RayCaster;
using skydome::RayCasterOptions;
using skydome::RayCastMode;
using skydome::RayScene;
using skydome::TriangleMesh;

const RayScene& TriangleCity() {
  static const std::unique_ptr<RayScene> scene = [] {
    auto s = std::make_unique<RayScene>();
    s->AddMesh(MakeTerrain(), GeometryClass::kGround, "terrain");
    s->AddMesh(MakeBuildings(), GeometryClass::kBuilding, "buildings");
    s->Commit();
    return s;
  }();
  return *scene;
}

const RayScene& DiscCity(bool oriented) {
  auto make = [oriented] {
    const Discs d = MakeDiscs();
    auto s = std::make_unique<RayScene>();
    s->AddDiscs(
        d.centres, d.radii,
        oriented ? std::span<const Eigen::Vector3f>(d.normals) : std::span<const Eigen::Vector3f>(),
        {}, "discs");
    s->Commit();
    return s;
  };
  if (oriented) {
    static const std::unique_ptr<RayScene> scene = make();
    return *scene;
  }
  static const std::unique_ptr<RayScene> scene = make();
  return *scene;
}

const std::vector<Ray>& PrimaryRays() {
  static const std::vector<Ray> rays = CameraRays();
  return rays;
}

// The same rays in a random order: what coherence buys.
const std::vector<Ray>& ShuffledRays() {
  static const std::vector<Ray> rays = [] {
    std::vector<Ray> r = CameraRays();
    std::shuffle(r.begin(), r.end(), std::mt19937(5));
    return r;
  }();
  return rays;
}

RayCasterOptions Options(int mode) {
  RayCasterOptions options;
  options.mode = static_cast<RayCastMode>(mode);
  return options;
}

void SetCounters(benchmark::State& state, std::size_t rays, double hit_fraction) {
  state.counters["Mrays/s"] =
      benchmark::Counter(static_cast<double>(rays) * static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate);
  state.counters["hit_fraction"] = hit_fraction;
}

double HitFraction(const std::vector<Hit>& hits) {
  return static_cast<double>(
             std::count_if(hits.begin(), hits.end(), [](const Hit& h) { return h.hit(); })) /
         static_cast<double>(hits.size());
}

void CastIntersect(benchmark::State& state, const RayScene& scene, const std::vector<Ray>& rays,
                   RayCasterOptions options) {
  const RayCaster caster(scene, options);
  std::vector<Hit> hits(rays.size());
  for (auto _ : state) {
    caster.Intersect(rays, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  SetCounters(state, rays.size(), HitFraction(hits));
  if (scene.stats().triangles > 0) {
    state.counters["triangles"] = static_cast<double>(scene.stats().triangles);
  }
}

void BM_TrianglesIntersect(benchmark::State& state) {
  CastIntersect(state, TriangleCity(), PrimaryRays(), Options(state.range(0)));
}

void BM_TrianglesIntersectIncoherent(benchmark::State& state) {
  RayCasterOptions options = Options(state.range(0));
  options.coherent = false;
  CastIntersect(state, TriangleCity(), ShuffledRays(), options);
}

void CastOccluded(benchmark::State& state, const RayScene& scene, const std::vector<Ray>& rays,
                  RayCasterOptions options) {
  const RayCaster caster(scene, options);
  std::vector<std::uint8_t> occluded(rays.size());
  for (auto _ : state) {
    caster.Occluded(rays, occluded);
    benchmark::DoNotOptimize(occluded.data());
  }
  SetCounters(state, rays.size(),
              static_cast<double>(std::count(occluded.begin(), occluded.end(), 1)) /
                  static_cast<double>(rays.size()));
}

void BM_TrianglesOccluded(benchmark::State& state) {
  CastOccluded(state, TriangleCity(), PrimaryRays(), Options(state.range(0)));
}

void BM_DiscsIntersect(benchmark::State& state) {
  CastIntersect(state, DiscCity(false), PrimaryRays(), Options(state.range(0)));
  state.counters["discs"] = static_cast<double>(DiscCity(false).stats().discs);
}

void BM_OrientedDiscsIntersect(benchmark::State& state) {
  CastIntersect(state, DiscCity(true), PrimaryRays(), Options(state.range(0)));
  state.counters["discs"] = static_cast<double>(DiscCity(true).stats().discs);
}

// One thread, timed by its CPU time: the per-core figure, much less sensitive than wall time to
// other work on a shared machine.
void BM_TrianglesIntersectOneThread(benchmark::State& state) {
  RayCasterOptions options = Options(state.range(0));
  options.threads = 1;
  CastIntersect(state, TriangleCity(), PrimaryRays(), options);
}

void BM_TrianglesOccludedOneThread(benchmark::State& state) {
  RayCasterOptions options = Options(state.range(0));
  options.threads = 1;
  CastOccluded(state, TriangleCity(), PrimaryRays(), options);
}

void BM_DiscsIntersectOneThread(benchmark::State& state) {
  RayCasterOptions options = Options(state.range(0));
  options.threads = 1;
  CastIntersect(state, DiscCity(false), PrimaryRays(), options);
}

// What the scene options cost or buy: robust (watertight) on/off, BVH quality medium/high.
// One thread, packets of 16, CPU time; the scene is rebuilt for each pair.
void BM_TrianglesSceneOptions(benchmark::State& state) {
  skydome::RaySceneOptions scene_options;
  scene_options.robust = state.range(0) != 0;
  scene_options.build_quality =
      state.range(1) != 0 ? skydome::SceneBuildQuality::kHigh : skydome::SceneBuildQuality::kMedium;
  RayScene scene(scene_options);
  scene.AddMesh(MakeTerrain(), GeometryClass::kGround, "terrain");
  scene.AddMesh(MakeBuildings(), GeometryClass::kBuilding, "buildings");
  scene.Commit();
  RayCasterOptions options = Options(0);
  options.threads = 1;
  CastIntersect(state, scene, PrimaryRays(), options);
}

// Rays per TBB task, for the two fastest modes.
void BM_TrianglesIntersectBlockSize(benchmark::State& state) {
  RayCasterOptions options = Options(state.range(0));
  options.block_size = static_cast<std::size_t>(state.range(1));
  CastIntersect(state, TriangleCity(), PrimaryRays(), options);
}

void BM_TrianglesCommit(benchmark::State& state) {
  const TriangleMesh terrain = MakeTerrain(), buildings = MakeBuildings();
  for (auto _ : state) {
    RayScene scene;
    scene.AddMesh(terrain, GeometryClass::kGround);
    scene.AddMesh(buildings, GeometryClass::kBuilding);
    scene.Commit();
    benchmark::DoNotOptimize(&scene);
  }
  state.counters["Mtriangles/s"] = benchmark::Counter(
      static_cast<double>(terrain.triangle_count() + buildings.triangle_count()) *
          static_cast<double>(state.iterations()) * 1e-6,
      benchmark::Counter::kIsRate);
}

// Modes: 0 packet16, 1 packet8, 2 stream, 3 single ray (RayCastMode's order).
void AllModes(benchmark::internal::Benchmark* b) {
  b->ArgName("mode")->Arg(0)->Arg(1)->Arg(2)->Arg(3)->UseRealTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_TrianglesIntersect)->Apply(AllModes);
BENCHMARK(BM_TrianglesIntersectIncoherent)->Apply(AllModes);
BENCHMARK(BM_TrianglesOccluded)->Apply(AllModes);
BENCHMARK(BM_DiscsIntersect)->Apply(AllModes);
BENCHMARK(BM_OrientedDiscsIntersect)->Apply(AllModes);
void AllModesCpuTime(benchmark::internal::Benchmark* b) {
  b->ArgName("mode")->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_TrianglesIntersectOneThread)->Apply(AllModesCpuTime);
BENCHMARK(BM_TrianglesOccludedOneThread)->Apply(AllModesCpuTime);
BENCHMARK(BM_DiscsIntersectOneThread)->Apply(AllModesCpuTime);
BENCHMARK(BM_TrianglesSceneOptions)
    ->ArgNames({"robust", "high_quality"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrianglesIntersectBlockSize)
    ->ArgNames({"mode", "block"})
    ->ArgsProduct({{0, 2}, {256, 1024, 4096, 16384}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrianglesCommit)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
