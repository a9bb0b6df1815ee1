// One point per voxel, kept by index so that the LAS class and the other attributes go with it.
// Not PCL's VoxelGrid (it makes centroids, which have no class, and leaves the cloud as it is
// when the voxel count overflows an int: 500 x 500 x 60 m at 5 cm already does) nor its
// UniformSampling (the same int voxel index, and no kept indices out).
#include "skydome/lidar/point_thinning.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/core/huge_pages.hpp"

namespace skydome {
namespace {

template <class T>
void KeepIndices(const std::vector<T>& in, const std::vector<std::uint32_t>& kept, std::vector<T>& out) {
  if (in.empty()) return;
  ReserveOnHugePages(out, kept.size());
  out.resize(kept.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kept.size(), 16384), [&](const auto& range) {
    for (std::size_t r = range.begin(); r != range.end(); ++r) out[r] = in[kept[r]];
  });
}

Eigen::Array3d VoxelOf(const Eigen::Vector3d& p, double voxel_m) { return (p.array() / voxel_m).floor(); }

/// The lowest and highest voxel index per axis; min and max are exact, so the split over
/// threads does not show. Non-finite coordinates make them non-finite.
std::pair<Eigen::Array3d, Eigen::Array3d> VoxelBounds(const std::vector<Eigen::Vector3d>& xyz, double voxel_m) {
  using Bounds = std::pair<Eigen::Array3d, Eigen::Array3d>;
  const Eigen::Array3d inf = Eigen::Array3d::Constant(std::numeric_limits<double>::infinity());
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, xyz.size(), 65536), Bounds(inf, -inf),
      [&](const auto& range, Bounds b) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const Eigen::Array3d c = VoxelOf(xyz[i], voxel_m);
          if (!c.allFinite()) return Bounds(c, c);  // NaN or inf: reported by the caller
          b.first = b.first.min(c);
          b.second = b.second.max(c);
        }
        return b;
      },
      [](const Bounds& a, const Bounds& b) {
        if (!a.first.allFinite() || !a.second.allFinite()) return a;
        if (!b.first.allFinite() || !b.second.allFinite()) return b;
        return Bounds(a.first.min(b.first), a.second.max(b.second));
      });
}

struct Keyed {
  std::uint64_t voxel;
  std::uint32_t index;
};

// Voxels spread over buckets by a hash of their key, each bucket grouped alone: every point of a
// voxel lands in the same bucket, and a bucket of ~10^4 points is grouped in cache.
constexpr int kBucketBits = 8;
constexpr std::size_t kBuckets = std::size_t{1} << kBucketBits;
constexpr std::size_t kScatterBlock = 65536;  // fixed, so the scatter is one whatever the threads

std::size_t BucketOf(std::uint64_t voxel) { return static_cast<std::size_t>((voxel * 0x9E3779B97F4A7C15ull) >> (64 - kBucketBits)); }

/// The points grouped by bucket, in index order within each, and where each bucket begins
/// (kBuckets + 1 offsets): a counting sort by blocks of kScatterBlock points.
std::unique_ptr<Keyed[]> ByBucket(const std::uint64_t* voxels, std::size_t n, std::vector<std::size_t>& begin) {
  const std::size_t blocks = (n + kScatterBlock - 1) / kScatterBlock;
  std::vector<std::size_t> counts(blocks * kBuckets, 0);  // [block][bucket]
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::size_t* c = &counts[b * kBuckets];
    for (std::size_t i = b * kScatterBlock; i < std::min(n, (b + 1) * kScatterBlock); ++i) ++c[BucketOf(voxels[i])];
  });
  begin.assign(kBuckets + 1, 0);
  std::size_t at = 0;
  for (std::size_t k = 0; k < kBuckets; ++k) {  // offsets bucket-major, block order within
    begin[k] = at;
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t c = counts[b * kBuckets + k];
      counts[b * kBuckets + k] = at;
      at += c;
    }
  }
  begin[kBuckets] = at;
  auto keyed = std::make_unique_for_overwrite<Keyed[]>(n);  // every entry written below
  AdviseHugePages(keyed.get(), n * sizeof(Keyed));
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::size_t* next = &counts[b * kBuckets];
    for (std::size_t i = b * kScatterBlock; i < std::min(n, (b + 1) * kScatterBlock); ++i) {
      keyed[next[BucketOf(voxels[i])]++] = {voxels[i], static_cast<std::uint32_t>(i)};
    }
  });
  return keyed;
}

/// Marks in `keep` the point of each voxel among keyed[0, count) nearest the voxel's centre, ties
/// the lower index: the points come in index order (ByBucket keeps it) and a strict < keeps the
/// first, as a pass over each voxel's points in index order does. The bucket's voxels in an
/// open-addressing table, which stays in cache, instead of sorting its points.
void KeepNearestCentres(const PointCloud& cloud, double voxel_m, const Keyed* keyed, std::size_t count,
                        std::vector<std::uint8_t>& keep) {
  constexpr std::uint32_t kEmpty = UINT32_MAX;
  struct Slot {
    std::uint64_t voxel = 0;
    std::uint32_t best = kEmpty;
    double best_d2 = 0;
  };
  int bits = 4;
  while ((std::size_t{1} << bits) < 2 * count) ++bits;
  std::vector<Slot> table(std::size_t{1} << bits);
  const std::size_t mask = table.size() - 1;
  for (std::size_t r = 0; r < count; ++r) {
    const Keyed& k = keyed[r];
    const Eigen::Vector3d& p = cloud.xyz[k.index];
    // Another multiplier than BucketOf's: the bucket's voxels share that hash's top bits.
    std::size_t at = static_cast<std::size_t>((k.voxel * 0xD6E8FEB86659FD93ull) >> (64 - bits));
    while (table[at].best != kEmpty && table[at].voxel != k.voxel) at = (at + 1) & mask;
    const double d2 = (p - ((VoxelOf(p, voxel_m) + 0.5).matrix() * voxel_m)).squaredNorm();
    Slot& slot = table[at];
    if (slot.best == kEmpty) {
      slot = {k.voxel, k.index, d2};
    } else if (d2 < slot.best_d2) {
      slot.best = k.index;
      slot.best_d2 = d2;
    }
  }
  for (const Slot& slot : table) {
    if (slot.best != kEmpty) keep[slot.best] = 1;
  }
}

}  // namespace

PointCloud ThinToVoxels(const PointCloud& cloud, double voxel_m, std::string_view source) {
  const std::string name(source);
  if (!std::isfinite(voxel_m) || voxel_m < 0 || voxel_m > kMaxThinVoxelM) {
    std::ostringstream s;
    s << name << ": thinning voxel " << voxel_m << " m is outside 0.." << kMaxThinVoxelM << " m (0: every point kept)";
    throw InputError(s.str());
  }
  if (voxel_m == 0 || cloud.size() == 0) return cloud;
  const std::size_t n = cloud.size();
  if (n > UINT32_MAX) throw InputError(name + ": more than 2^32 points cannot be thinned");
  // Voxel indices per axis, relative to the lowest: 21 bits each, packed into one key.
  constexpr double kMaxSpan = double(1 << 21);
  const auto [low, high] = VoxelBounds(cloud.xyz, voxel_m);
  if (!low.allFinite() || !high.allFinite()) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!VoxelOf(cloud.xyz[i], voxel_m).allFinite()) {
        throw InputError(name + ": non-finite coordinate at point " + std::to_string(i));
      }
    }
  }
  if (((high - low) >= kMaxSpan).any()) {
    std::ostringstream s;
    s << name << ": the cloud spans more than 2^21 voxels of " << voxel_m << " m along an axis";
    throw InputError(s.str());
  }
  // Left uninitialised (every entry written below): zeroing it first costs a serial pass.
  const auto voxels = std::make_unique_for_overwrite<std::uint64_t[]>(n);
  AdviseHugePages(voxels.get(), n * sizeof(std::uint64_t));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const Eigen::Array3d c = VoxelOf(cloud.xyz[i], voxel_m) - low;
      voxels[i] = static_cast<std::uint64_t>(c[0]) | static_cast<std::uint64_t>(c[1]) << 21 |
                  static_cast<std::uint64_t>(c[2]) << 42;
    }
  });
  std::vector<std::size_t> begin;
  const std::unique_ptr<Keyed[]> keyed = ByBucket(voxels.get(), n, begin);
  std::vector<std::uint8_t> keep;
  ReserveOnHugePages(keep, n);
  keep.assign(n, 0);
  // Each bucket alone: its voxels are nobody else's, so the kept points are one whatever the
  // threads.
  tbb::parallel_for(std::size_t{0}, kBuckets, [&](std::size_t k) {
    KeepNearestCentres(cloud, voxel_m, keyed.get() + begin[k], begin[k + 1] - begin[k], keep);
  });
  std::vector<std::uint32_t> kept;
  ReserveOnHugePages(kept, n);
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) kept.push_back(static_cast<std::uint32_t>(i));
  }

  PointCloud out;
  out.crs_note = cloud.crs_note;
  out.crs_epsg = cloud.crs_epsg;
  out.dropped_non_finite = cloud.dropped_non_finite;
  KeepIndices(cloud.xyz, kept, out.xyz);
  KeepIndices(cloud.las_class, kept, out.las_class);
  KeepIndices(cloud.normals, kept, out.normals);
  KeepIndices(cloud.intensity, kept, out.intensity);
  KeepIndices(cloud.return_number, kept, out.return_number);
  KeepIndices(cloud.number_of_returns, kept, out.number_of_returns);
  KeepIndices(cloud.gps_time_s, kept, out.gps_time_s);
  KeepIndices(cloud.scan_angle_deg, kept, out.scan_angle_deg);
  return out;
}

}  // namespace skydome
