#include "enu_grid.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "skydome/core/error.hpp"

namespace skydome::core_internal {
namespace {

struct Extent {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = -Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  bool finite = true;

  void Add(const Eigen::Vector3d& p) {
    if (!p.allFinite()) {
      finite = false;
      return;
    }
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void Join(const Extent& o) {
    min = min.cwiseMin(o.min);
    max = max.cwiseMax(o.max);
    finite = finite && o.finite;
  }
};

Extent ExtentOf(std::span<const Eigen::Vector3d> points) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, points.size(), 65536), Extent{},
      [&](const auto& range, Extent e) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) e.Add(points[i]);
        return e;
      },
      [](Extent a, const Extent& b) {
        a.Join(b);
        return a;
      });
}

bool IsProjected(const Crs& crs) { return crs.kind == Crs::Kind::kUtm || crs.kind == Crs::Kind::kLambert93; }

// Heights far enough apart for the per-metre change to be well conditioned, near real ones.
constexpr double kSecondHeightM = 1000.0;

}  // namespace

std::optional<EnuGrid> EnuGrid::Build(const EnuFrame& frame, const Crs& crs, std::span<const Eigen::Vector3d> points,
                                      double height_offset_m, std::size_t min_points, double* max_error_m) {
  if (max_error_m != nullptr) *max_error_m = std::numeric_limits<double>::quiet_NaN();
  if (!IsProjected(crs) || points.size() < min_points || !std::isfinite(height_offset_m)) return std::nullopt;
  const Extent extent = ExtentOf(points);
  if (!extent.finite) return std::nullopt;  // the exact path names the bad point
  const Eigen::Vector3d span = extent.max - extent.min;
  // Coarser cells for sparser clouds, as long as the check below passes.
  const double max_nodes = static_cast<double>(points.size()) / 8.0;
  EnuGrid grid;
  grid.cell_m_ = kCellM;
  const auto nodes_along = [&](double extent_m) { return std::floor(extent_m / grid.cell_m_) + 2.0; };
  while (!(nodes_along(span.x()) * nodes_along(span.y()) <= max_nodes) && grid.cell_m_ < kMaxCellM) grid.cell_m_ *= 2.0;
  const double nx = nodes_along(span.x()), ny = nodes_along(span.y());
  if (!(nx * ny <= max_nodes)) return std::nullopt;

  grid.x0_ = extent.min.x();
  grid.y0_ = extent.min.y();
  grid.nx_ = static_cast<long>(nx);
  grid.ny_ = static_cast<long>(ny);
  grid.nodes_.resize(static_cast<std::size_t>(grid.nx_ * grid.ny_));
  std::atomic<bool> outside{false};
  tbb::parallel_for(tbb::blocked_range<long>(0, grid.ny_), [&](const auto& rows) {
    for (long j = rows.begin(); j != rows.end(); ++j) {
      for (long i = 0; i < grid.nx_; ++i) {
        const double x = grid.x0_ + static_cast<double>(i) * grid.cell_m_, y = grid.y0_ + static_cast<double>(j) * grid.cell_m_;
        try {
          const Eigen::Vector3d low = EnuFromCrs(frame, crs, {x, y, 0.0}, height_offset_m);
          const Eigen::Vector3d high = EnuFromCrs(frame, crs, {x, y, kSecondHeightM}, height_offset_m);
          grid.nodes_[static_cast<std::size_t>(j * grid.nx_ + i)] = {low, (high - low) / kSecondHeightM};
        } catch (const InputError&) {
          outside = true;
        }
      }
    }
  });
  if (outside) return std::nullopt;

  // The check: every cell's centre, or an even sample of them on big extents, at the lowest and
  // the highest point's height, against the exact conversion.
  const long cells = (grid.nx_ - 1) * (grid.ny_ - 1);
  const long stride = std::max(1L, cells / 16384);
  std::atomic<bool> failed{false};
  const double worst = tbb::parallel_reduce(
      tbb::blocked_range<long>(0, (cells + stride - 1) / stride), 0.0,
      [&](const auto& range, double w) {
        for (long k = range.begin(); k != range.end(); ++k) {
          const long c = k * stride, i = c % (grid.nx_ - 1), j = c / (grid.nx_ - 1);
          const double x = grid.x0_ + (static_cast<double>(i) + 0.5) * grid.cell_m_;
          const double y = grid.y0_ + (static_cast<double>(j) + 0.5) * grid.cell_m_;
          for (double z : {extent.min.z(), extent.max.z()}) {
            try {
              const Eigen::Vector3d exact = EnuFromCrs(frame, crs, {x, y, z}, height_offset_m);
              w = std::max(w, (grid.Enu({x, y, z}) - exact).norm());
            } catch (const InputError&) {
              failed = true;
            }
          }
        }
        return w;
      },
      [](double a, double b) { return std::max(a, b); });
  if (max_error_m != nullptr) *max_error_m = worst;
  if (failed || !(worst <= kMaxErrorM)) return std::nullopt;
  return grid;
}

Eigen::Vector3d EnuGrid::Enu(const Eigen::Vector3d& source) const {
  const double u = (source.x() - x0_) / cell_m_, v = (source.y() - y0_) / cell_m_;
  const long i = std::clamp(static_cast<long>(std::floor(u)), 0L, nx_ - 2);
  const long j = std::clamp(static_cast<long>(std::floor(v)), 0L, ny_ - 2);
  const double s = u - static_cast<double>(i), t = v - static_cast<double>(j);
  const Node &a = At(i, j), &b = At(i + 1, j), &c = At(i, j + 1), &d = At(i + 1, j + 1);
  const double wa = (1 - s) * (1 - t), wb = s * (1 - t), wc = (1 - s) * t, wd = s * t;
  const Eigen::Vector3d at_zero = wa * a.at_zero + wb * b.at_zero + wc * c.at_zero + wd * d.at_zero;
  const Eigen::Vector3d per_m = wa * a.per_m + wb * b.per_m + wc * c.per_m + wd * d.per_m;
  return at_zero + source.z() * per_m;
}

}  // namespace skydome::core_internal
