#include "skydome/fusion/wall_hulls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/fusion/geometry_scene.hpp"

namespace skydome {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

double SegmentSegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                              const Eigen::Vector2d& d) {
  const double d1 = Cross(a, b, c), d2 = Cross(a, b, d), d3 = Cross(c, d, a), d4 = Cross(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0.0;
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d), PointSegmentDistance(c, a, b),
                   PointSegmentDistance(d, a, b)});
}

/// Andrew's monotone chain: the hull of `p` counter-clockwise, collinear points dropped (a
/// straight wall's points give its two ends). `p` is sorted and deduplicated in place.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d>& p) {
  const auto less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(p.begin(), p.end(), less);
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() <= 2) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (const auto& q : p) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], q) <= 0) --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);  // the last point is the first
  return h;
}

}  // namespace

bool WallHulls::SegmentMeets(std::size_t cell, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             double tolerance_m) const {
  if (cell + 1 >= offsets.size()) return false;
  const std::uint32_t begin = offsets[cell], end = offsets[cell + 1];
  const std::size_t n = end - begin;
  if (n == 0) return false;
  const Eigen::Vector2d* v = vertices.data() + begin;
  if (n == 1) return PointSegmentDistance(v[0], a, b) <= tolerance_m;
  if (n >= 3) {
    bool inside = true;  // a within the counter-clockwise hull: left of (or on) every edge
    for (std::size_t i = 0; i < n && inside; ++i) inside = Cross(v[i], v[(i + 1) % n], a) >= 0;
    if (inside) return true;
  }
  const std::size_t edges = n == 2 ? 1 : n;
  for (std::size_t i = 0; i < edges; ++i) {
    if (SegmentSegmentDistance(v[i], v[(i + 1) % n], a, b) <= tolerance_m) return true;
  }
  return false;
}

WallHulls MakeWallHulls(const LidarHeightGrid& grid, const std::vector<Eigen::Vector3d>& points, double margin_m) {
  if (!(margin_m >= 0 && margin_m <= grid.cell_m)) {
    throw InputError("wall hulls: margin " + std::to_string(margin_m) + " m is outside 0.." +
                     std::to_string(grid.cell_m) + " m (the cell size)");
  }
  WallHulls out;
  out.margin_m = margin_m;
  const std::size_t cells = static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny);
  out.offsets.assign(cells + 1, 0);
  if (cells == 0) return out;
  // The cells a point reaches with the margin: a range in x and in y, clipped to the grid.
  const auto range = [&](double v, double lo, int n, int& first, int& last) {
    first = std::max(0, static_cast<int>(std::floor((v - margin_m - lo) / grid.cell_m)));
    last = std::min(n - 1, static_cast<int>(std::floor((v + margin_m - lo) / grid.cell_m)));
  };
  std::vector<std::uint32_t> count(cells + 1, 0);
  const auto each_cell = [&](const Eigen::Vector3d& p, auto&& f) {
    int x0, x1, y0, y1;
    range(p.x(), grid.min_xy.x(), grid.nx, x0, x1);
    range(p.y(), grid.min_xy.y(), grid.ny, y0, y1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) f(static_cast<std::size_t>(y) * grid.nx + x);
    }
  };
  for (const auto& p : points) each_cell(p, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
  std::vector<Eigen::Vector2d> bucketed(count[cells]);
  std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
  out.top_z.assign(cells, -std::numeric_limits<float>::infinity());
  for (const auto& p : points) {
    each_cell(p, [&](std::size_t c) {
      bucketed[fill[c]++] = p.head<2>();
      out.top_z[c] = std::max(out.top_z[c], static_cast<float>(p.z()));
    });
  }
  std::vector<Eigen::Vector2d> cell_points;
  for (std::size_t c = 0; c < cells; ++c) {
    cell_points.assign(bucketed.begin() + count[c], bucketed.begin() + count[c + 1]);
    // A cell with no point of its own is empty to the height field: no hull either.
    if (!cell_points.empty() && std::isfinite(grid.max_z[c])) {
      for (const auto& v : ConvexHull(cell_points)) out.vertices.push_back(v);
    } else {
      out.top_z[c] = -std::numeric_limits<float>::infinity();
    }
    out.offsets[c + 1] = static_cast<std::uint32_t>(out.vertices.size());
  }
  return out;
}

}  // namespace skydome
