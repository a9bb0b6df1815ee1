// The fixed cost of the fused masks, stage by stage (issue 7, docs/performance.md):
//   bench_geometry_load SEGMENT.json [--threads N] [--voxel-m X] [--repeat R]
// For each point cloud of the manifest: the read (LAS/PLY to ENU), the discs (MakePointDiscs),
// and then the whole LoadSegmentGeometry (discs, BVH, height grids), wall seconds; and a digest
// of every disc output (FNV-1a over the bytes) so that two builds can be checked for identical
// discs without running the pipeline. Not a test: a tool.
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "skydome/core/segment_manifest.hpp"
#include "skydome/fusion/geometry_scene.hpp"
#include "skydome/lidar/point_discs.hpp"
#include "skydome/lidar/point_thinning.hpp"
#include "skydome/lidar/source_to_enu.hpp"

using namespace skydome;

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

struct Digest {
  std::uint64_t h = 1469598103934665603ull;
  template <class T>
  void Add(const std::vector<T>& v) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(v.data());
    for (std::size_t i = 0; i < v.size() * sizeof(T); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  }
};

std::uint64_t DigestOf(const PointDiscs& d) {
  Digest g;
  g.Add(d.oriented_centres_enu);
  g.Add(d.oriented_radii_m);
  g.Add(d.oriented_normals);
  g.Add(d.oriented_classes);
  g.Add(d.facing_centres_enu);
  g.Add(d.facing_radii_m);
  g.Add(d.facing_classes);
  g.Add(d.spacing_m);
  g.Add(d.radius_m);
  g.Add(d.curvature);
  g.Add(d.classes);
  return g.h;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_geometry_load SEGMENT.json [--threads N] [--voxel-m X] [--repeat R]\n");
    return 2;
  }
  int threads = 2, repeat = 1;
  PointDiscOptions discs;
  double voxel_m = 0;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat")) repeat = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--voxel-m")) voxel_m = std::stod(argv[i + 1]);
    else {
      std::fprintf(stderr, "bench_geometry_load: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  const SegmentManifest manifest = LoadSegmentManifest(argv[1], LoadOptions{.check_files = false});
  tbb::task_arena arena(threads);
  arena.execute([&] {
    const EnuFrame frame(manifest.origin);
    for (int r = 0; r < repeat; ++r) {
      for (const GeometrySource& source : manifest.geometry) {
        if (source.type != GeometrySource::Type::kPointCloud) continue;
        auto t0 = std::chrono::steady_clock::now();
        const PointCloud read = LoadPointCloudEnu(source.path.string(), source.crs, source.height_offset_m, frame);
        const double read_s = Seconds(t0);
        t0 = std::chrono::steady_clock::now();
        const PointCloud cloud = ThinToVoxels(read, voxel_m, source.file);
        const double thin_s = Seconds(t0);
        t0 = std::chrono::steady_clock::now();
        const PointDiscs d = MakePointDiscs(cloud, discs, source.file);
        const double discs_s = Seconds(t0);
        std::printf("%s: %zu points read, %zu discs (%zu oriented), median spacing %.4f m; read %.3f s, thin %.3f s, "
                    "discs %.3f s, "
                    "digest %016llx\n",
                    source.file.c_str(), read.size(), d.size(), d.oriented_centres_enu.size(), d.median_spacing_m,
                    read_s, thin_s, discs_s, static_cast<unsigned long long>(DigestOf(d)));
      }
      SegmentGeometryOptions go;
      go.build_threads = threads;
      go.discs = discs;
      go.lidar_voxel_m = voxel_m;
      const auto t0 = std::chrono::steady_clock::now();
      const SegmentGeometry g = LoadSegmentGeometry(manifest, go);
      std::printf("LoadSegmentGeometry: %.3f s (load_seconds %.3f), %zu points, %zu triangles\n", Seconds(t0),
                  g.load_seconds, g.points, g.triangles);
    }
  });
  return 0;
}
