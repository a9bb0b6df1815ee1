#include "wall_hull_march.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skydome::fusion_internal {
namespace {

/// The horizontal distances [t0, t1] over which the ray from `c` along unit `u` lies inside the
/// grid's rectangle; t0 > t1 when it misses it.
void InsideGrid(const LidarHeightGrid& g, const Eigen::Vector2d& c, const Eigen::Vector2d& u, double& t0,
                double& t1) {
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d hi = g.min_xy + Eigen::Vector2d(g.nx, g.ny) * g.cell_m;
  for (int a = 0; a < 2; ++a) {
    if (std::abs(u[a]) < 1e-15) {
      if (c[a] < g.min_xy[a] || c[a] > hi[a]) t0 = std::numeric_limits<double>::infinity();
      continue;
    }
    double lo_t = (g.min_xy[a] - c[a]) / u[a], hi_t = (hi[a] - c[a]) / u[a];
    if (lo_t > hi_t) std::swap(lo_t, hi_t);
    t0 = std::max(t0, lo_t);
    t1 = std::min(t1, hi_t);
  }
}

/// Where the ray leaves the cell (fx, fy), horizontal distance.
double CellExit(const LidarHeightGrid& g, const Eigen::Vector2d& c, const Eigen::Vector2d& u, double fx, double fy) {
  double t = std::numeric_limits<double>::infinity();
  const double cell[2] = {fx, fy};
  for (int a = 0; a < 2; ++a) {
    if (u[a] > 1e-15) t = std::min(t, (g.min_xy[a] + (cell[a] + 1) * g.cell_m - c[a]) / u[a]);
    if (u[a] < -1e-15) t = std::min(t, (g.min_xy[a] + cell[a] * g.cell_m - c[a]) / u[a]);
  }
  return t;
}

}  // namespace

HullVerdict WalkHulls(const HullMarch& m, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  HullVerdict verdict;
  const LidarHeightGrid& g = m.walls;
  const double h = std::hypot(d.x(), d.y());
  if (h < 1e-6 || g.nx == 0 || g.ny == 0 || !std::isfinite(m.tallest_z)) return verdict;
  const Eigen::Vector2d c2 = c.head<2>(), u = d.head<2>() / h;
  const double slope = d.z() / h;
  double t, t_end;
  InsideGrid(g, c2, u, t, t_end);
  t = std::max(t, 0.0);
  t_end = std::min(t_end, m.max_range_m);
  // Above the tallest top nothing blocks: a rising ray is done there, or where the unscanned-top
  // rule stops looking.
  const bool unseen_on = static_cast<bool>(m.unseen);
  const double z_end = unseen_on ? std::max(m.tallest_z, m.unseen_z_stop) : m.tallest_z;
  if (slope > 0) t_end = std::min(t_end, (z_end - c.z()) / slope);
  const double nudge = 1e-9 * std::max(1.0, g.cell_m);  // into the next cell, past the border
  while (t < t_end) {
    const Eigen::Vector2d p = c2 + (t + nudge) * u;
    const double fx = LidarHeightGrid::Floor(g.InCells(p.x() - g.min_xy.x()));
    const double fy = LidarHeightGrid::Floor(g.InCells(p.y() - g.min_xy.y()));
    if (fx < 0 || fy < 0 || fx >= g.nx || fy >= g.ny) break;  // left the grid by rounding
    const double t_out = std::min(t_end, std::max(CellExit(g, c2, u, fx, fy), t + nudge));
    const std::size_t cell = static_cast<std::size_t>(fy) * g.nx + static_cast<std::size_t>(fx);
    if (!std::isfinite(g.max_z[cell])) {
      // Empty: leap as far as every cell is sure to be empty (at least out of this one).
      t = std::max(t_out, t + g.EmptyRadiusAt(p));
      continue;
    }
    // The hull's top: its points within the margin count, as they count for where it stands.
    const double top = m.hulls.top_z[cell];
    const double top_eff = t > m.full_reach_m ? std::max(top, m.tallest_z) : top;
    // The part of the crossing below the top, and the part above it.
    double lo = t, hi = t_out, above_lo = t, above_hi = t_out;
    if (slope > 0) above_lo = hi = std::clamp((top_eff - c.z()) / slope, t, t_out);
    if (slope < 0) above_hi = lo = std::clamp((top_eff - c.z()) / slope, t, t_out);
    const bool below_all = c.z() + (slope >= 0 ? t_out : t) * slope < top_eff;
    const bool above_all = c.z() + (slope >= 0 ? t : t_out) * slope >= top_eff;
    if (!above_all && m.hulls.SegmentMeets(cell, c2 + lo * u, c2 + hi * u, m.tolerance_m)) {
      verdict.blocked_m = lo / h;
      return verdict;
    }
    if (unseen_on && !verdict.over_unscanned_top && !below_all &&
        m.hulls.SegmentMeets(cell, c2 + above_lo * u, c2 + above_hi * u, m.tolerance_m)) {
      // Asked where the ray enters, crosses the middle of and leaves the cell over the hull, as
      // the march on samples asked every half metre: the rule's bounds move with the distance.
      for (const double ta : {above_lo, 0.5 * (above_lo + above_hi), above_hi}) {
        if (m.unseen(g.max_z[cell], ta, c2 + ta * u, c.z() + ta * slope)) {
          verdict.over_unscanned_top = true;
          break;
        }
      }
    }
    t = t_out;
  }
  return verdict;
}

}  // namespace skydome::fusion_internal
