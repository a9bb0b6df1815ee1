// Peers on the same rays (issue 7): the ray caster (Embree packets of 16) against what a user of
// these libraries would write instead, CGAL's AABB_tree::first_intersection (Simple_cartesian<double>
// and Epick kernels, the tree built and accelerated before timing, the rays split over the same TBB
// threads), a single-ray rtcIntersect1 loop, and Embree's own peak (rtcOccluded1M on coherent rays).
// Scene: bench_city.hpp's 1M-triangle city; rays: a 960x540 street-level pinhole (518,400 rays).
// Run: build/bin/bench_bench_ray_peers --benchmark_min_time=1   (docs/performance.md)
// The counter `agree` is the share of rays whose CGAL hit distance is within 1 cm of Embree's (or
// both miss): a check that every peer answers the same question.
#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "bench_city.hpp"
#include "skydome/lidar/ray_scene.hpp"

namespace {

using namespace skydome_bench;
using skydome::Hit;
using skydome::RayCaster;
using skydome::RayCasterOptions;
using skydome::RayCastMode;
using skydome::RayScene;

constexpr int kWidth = 960, kHeight = 540;

const std::vector<Ray>& PeerRays() {
  static const std::vector<Ray> rays = CameraRays(kWidth, kHeight);
  return rays;
}

// Both peers see the city relative to its corner: CGAL in double, Embree relative to its own
// local origin in float, so neither pays for the 6.86e6 m northings.
std::vector<TriangleMesh> CityMeshes() { return {MakeTerrain(), MakeBuildings()}; }

const RayScene& EmbreeCity() {
  static const std::unique_ptr<RayScene> scene = [] {
    auto s = std::make_unique<RayScene>();
    for (const TriangleMesh& m : CityMeshes()) s->AddMesh(m, skydome::GeometryClass::kBuilding);
    s->Commit();
    return s;
  }();
  return *scene;
}

const std::vector<Hit>& EmbreeHits() {
  static const std::vector<Hit> hits = [] {
    std::vector<Hit> h(PeerRays().size());
    RayCaster(EmbreeCity(), {}).Intersect(PeerRays(), h);
    return h;
  }();
  return hits;
}

template <typename K>
struct CgalCity {
  using Triangle = typename K::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<K, typename std::vector<Triangle>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  std::vector<Triangle> triangles;
  std::unique_ptr<Tree> tree;

  CgalCity() {
    for (const TriangleMesh& m : CityMeshes()) {
      for (const auto& t : m.triangles) {
        auto p = [&](std::uint32_t i) {
          const Eigen::Vector3d v = m.vertices[i] - kCityCorner_enu;
          return typename K::Point_3(v.x(), v.y(), v.z());
        };
        triangles.emplace_back(p(t[0]), p(t[1]), p(t[2]));
      }
    }
    tree = std::make_unique<Tree>(triangles.begin(), triangles.end());
    tree->build();
    tree->accelerate_distance_queries();
  }

  // Distance to the first hit along a unit direction, +inf on a miss.
  double FirstHit_m(const Ray& r) const {
    const Eigen::Vector3d o = r.origin_enu - kCityCorner_enu;
    const Eigen::Vector3d d = r.direction.cast<double>();
    const typename K::Point_3 origin(o.x(), o.y(), o.z());
    const typename K::Ray_3 ray(origin, typename K::Vector_3(d.x(), d.y(), d.z()));
    const auto hit = tree->first_intersection(ray);
    if (!hit) return std::numeric_limits<double>::infinity();
    if (const auto* point = boost::get<typename K::Point_3>(&hit->first)) {
      return std::sqrt(CGAL::to_double(CGAL::squared_distance(origin, *point)));
    }
    const auto* segment = boost::get<typename K::Segment_3>(&hit->first);  // a coplanar graze
    return std::sqrt(std::min(CGAL::to_double(CGAL::squared_distance(origin, segment->source())),
                              CGAL::to_double(CGAL::squared_distance(origin, segment->target()))));
  }
};

template <typename K>
const CgalCity<K>& Cgal() {
  static const CgalCity<K> city;
  return city;
}

void SetRate(benchmark::State& state, std::size_t rays) {
  state.counters["Mrays/s"] = benchmark::Counter(
      static_cast<double>(rays) * static_cast<double>(state.iterations()) * 1e-6, benchmark::Counter::kIsRate);
}

template <typename K>
void BM_CgalFirstIntersection(benchmark::State& state) {
  const CgalCity<K>& city = Cgal<K>();
  const std::vector<Ray>& rays = PeerRays();
  std::vector<double> distance(rays.size());
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 1024),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i)
                          distance[i] = city.FirstHit_m(rays[i]);
                      });
    benchmark::DoNotOptimize(distance.data());
  }
  SetRate(state, rays.size());
  const std::vector<Hit>& embree = EmbreeHits();
  std::size_t agree = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const bool both_miss = !embree[i].hit() && !std::isfinite(distance[i]);
    agree += both_miss || std::abs(distance[i] - embree[i].distance_m) < 0.01;
  }
  state.counters["agree"] = static_cast<double>(agree) / static_cast<double>(rays.size());
}

void BM_EmbreeIntersect(benchmark::State& state) {
  RayCasterOptions options;
  options.mode = static_cast<RayCastMode>(state.range(0));
  options.threads = static_cast<int>(state.range(1));
  const RayCaster caster(EmbreeCity(), options);
  const std::vector<Ray>& rays = PeerRays();
  std::vector<Hit> hits(rays.size());
  for (auto _ : state) {
    caster.Intersect(rays, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  SetRate(state, rays.size());
}

void BM_EmbreeOccluded(benchmark::State& state) {
  RayCasterOptions options;
  options.mode = static_cast<RayCastMode>(state.range(0));
  options.threads = static_cast<int>(state.range(1));
  const RayCaster caster(EmbreeCity(), options);
  const std::vector<Ray>& rays = PeerRays();
  std::vector<std::uint8_t> occluded(rays.size());
  for (auto _ : state) {
    caster.Occluded(rays, occluded);
    benchmark::DoNotOptimize(occluded.data());
  }
  SetRate(state, rays.size());
}

}  // namespace

// Threads: 1 and 2 (the machine's cores). Modes: 0 packet16 (ours), 3 single-ray loop, 2 stream.
BENCHMARK(BM_CgalFirstIntersection<CGAL::Simple_cartesian<double>>)
    ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalFirstIntersection<CGAL::Exact_predicates_inexact_constructions_kernel>)
    ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmbreeIntersect)
    ->ArgNames({"mode", "threads"})->ArgsProduct({{0, 3}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmbreeOccluded)
    ->ArgNames({"mode", "threads"})->ArgsProduct({{0, 2}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
