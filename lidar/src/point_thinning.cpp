// One point per voxel, kept by index so that the LAS class and the other attributes go with it.
// Not PCL's VoxelGrid (it makes centroids, which have no class, and leaves the cloud as it is
// when the voxel count overflows an int: 500 x 500 x 60 m at 5 cm already does) nor its
// UniformSampling (the same int voxel index, and no kept indices out).
#include "skydome/lidar/point_thinning.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

template <class T>
void KeepIndices(const std::vector<T>& in, const std::vector<std::uint32_t>& kept, std::vector<T>& out) {
  if (in.empty()) return;
  out.resize(kept.size());
  for (std::size_t r = 0; r < kept.size(); ++r) out[r] = in[kept[r]];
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
  Eigen::Array3d low = Eigen::Array3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Array3d high = -low;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Array3d c = (cloud.xyz[i].array() / voxel_m).floor();
    if (!c.allFinite()) throw InputError(name + ": non-finite coordinate at point " + std::to_string(i));
    low = low.min(c);
    high = high.max(c);
  }
  if (((high - low) >= kMaxSpan).any()) {
    std::ostringstream s;
    s << name << ": the cloud spans more than 2^21 voxels of " << voxel_m << " m along an axis";
    throw InputError(s.str());
  }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const Eigen::Array3d c = (cloud.xyz[i].array() / voxel_m).floor() - low;
      keyed[i] = {static_cast<std::uint64_t>(c[0]) | static_cast<std::uint64_t>(c[1]) << 21 |
                      static_cast<std::uint64_t>(c[2]) << 42,
                  static_cast<std::uint32_t>(i)};
    }
  });
  // Keys are unique (the index is in them): the sorted order is one, whatever the threads.
  tbb::parallel_sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> kept;
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = begin + 1;
    while (end < n && keyed[end].first == keyed[begin].first) ++end;
    const Eigen::Vector3d centre = ((cloud.xyz[keyed[begin].second].array() / voxel_m).floor() + 0.5).matrix() * voxel_m;
    std::uint32_t best = keyed[begin].second;
    double best_d2 = (cloud.xyz[best] - centre).squaredNorm();
    for (std::size_t r = begin + 1; r < end; ++r) {  // in index order: strict < keeps the lower
      const double d2 = (cloud.xyz[keyed[r].second] - centre).squaredNorm();
      if (d2 < best_d2) {
        best = keyed[r].second;
        best_d2 = d2;
      }
    }
    kept.push_back(best);
    begin = end;
  }
  std::sort(kept.begin(), kept.end());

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
