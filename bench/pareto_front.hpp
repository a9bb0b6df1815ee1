// The false-sky / missed-sky trade-off of a set of mask settings: which settings no other beats on
// both (the Pareto front), and what the best of them gives at a bound on one of the two. Used by
// bench_tune_colour_masks --front to put other masks (the fused ones) on the colour-only curve;
// tests/bench/test_pareto_front.cpp checks it on constructed lists.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace skydome::bench {

struct TradeOff {
  double false_sky = 0;   // share of the counted pixels (any unit, the same for all points)
  double missed_sky = 0;  // share of the counted pixels
  std::size_t index = 0;        // the caller's setting
  std::size_t second_index = 0;  // CombineFronts: the setting of the second part
};

// The points that no other point beats on both axes (at most as much of each, less of one), by
// increasing false sky. Of points equal on both axes the first in the list is kept, so the
// front holds no duplicates and does not depend on the sort's stability.
inline std::vector<TradeOff> ParetoFront(std::vector<TradeOff> points) {
  std::stable_sort(points.begin(), points.end(), [](const TradeOff& a, const TradeOff& b) {
    return a.false_sky < b.false_sky || (a.false_sky == b.false_sky && a.missed_sky < b.missed_sky);
  });
  std::vector<TradeOff> front;
  double least_missed = std::numeric_limits<double>::infinity();
  for (const TradeOff& p : points) {
    if (p.missed_sky < least_missed) {
      front.push_back(p);
      least_missed = p.missed_sky;
    }
  }
  return front;
}

// Two disjoint parts of a pool (e.g. the segments of two sky regimes), each free to take its own
// setting: every pair of a point of `a` and a point of `b`, its shares weighted by the parts'
// pixel counts, reduced to its front. Pairs off either part's front are beaten by a pair on both
// (weights are positive), so passing the parts' fronts gives the same front as all points.
// The result's index is a's, second_index b's index.
inline std::vector<TradeOff> CombineFronts(const std::vector<TradeOff>& a, double weight_a,
                                           const std::vector<TradeOff>& b, double weight_b) {
  std::vector<TradeOff> pairs;
  const double total = weight_a + weight_b;
  for (const TradeOff& p : a) {
    for (const TradeOff& q : b) {
      pairs.push_back({(weight_a * p.false_sky + weight_b * q.false_sky) / total,
                       (weight_a * p.missed_sky + weight_b * q.missed_sky) / total, p.index, q.index});
    }
  }
  return ParetoFront(std::move(pairs));
}

// The least false sky of the points whose missed sky is at most `missed`; NaN when none is.
inline double LeastFalseAtMissedAtMost(const std::vector<TradeOff>& points, double missed) {
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const TradeOff& p : points) {
    if (p.missed_sky <= missed && (std::isnan(best) || p.false_sky < best)) best = p.false_sky;
  }
  return best;
}

// The least missed sky of the points whose false sky is at most `false_sky`; NaN when none is.
inline double LeastMissedAtFalseAtMost(const std::vector<TradeOff>& points, double false_sky) {
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const TradeOff& p : points) {
    if (p.false_sky <= false_sky && (std::isnan(best) || p.missed_sky < best)) best = p.missed_sky;
  }
  return best;
}

}  // namespace skydome::bench
