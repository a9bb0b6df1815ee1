// bench/pareto_front.hpp on constructed lists whose front and bounds are known by hand.
#include "../../bench/pareto_front.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using skydome::bench::CombineFronts;
using skydome::bench::LeastFalseAtMissedAtMost;
using skydome::bench::LeastMissedAtFalseAtMost;
using skydome::bench::ParetoFront;
using skydome::bench::TradeOff;

std::vector<std::size_t> Indices(const std::vector<TradeOff>& points) {
  std::vector<std::size_t> out;
  for (const TradeOff& p : points) out.push_back(p.index);
  return out;
}

// A staircase 0 (0.0, 9), 2 (1, 5), 4 (3, 2), 6 (8, 0) among points each beaten by one of them:
// 1 (1, 6) by 2 on missed, 3 (4, 2) by 4 on false, 5 (9, 9) by all, 7 (8, 1) by 6.
std::vector<TradeOff> Staircase() {
  return {{0.0, 9, 0}, {1, 6, 1}, {1, 5, 2}, {4, 2, 3}, {3, 2, 4}, {9, 9, 5}, {8, 0, 6}, {8, 1, 7}};
}

TEST(ParetoFront, KeepsTheStaircaseByIncreasingFalseSky) {
  std::vector<TradeOff> shuffled = Staircase();
  std::swap(shuffled[0], shuffled[6]);
  std::swap(shuffled[2], shuffled[5]);
  EXPECT_EQ(Indices(ParetoFront(Staircase())), (std::vector<std::size_t>{0, 2, 4, 6}));
  EXPECT_EQ(Indices(ParetoFront(shuffled)), (std::vector<std::size_t>{0, 2, 4, 6}));
}

TEST(ParetoFront, EqualPointsKeepTheFirstOnly) {
  const std::vector<TradeOff> points = {{2, 3, 7}, {2, 3, 4}, {2, 3, 9}};
  EXPECT_EQ(Indices(ParetoFront(points)), (std::vector<std::size_t>{7}));
}

TEST(ParetoFront, ExtremesEmptyOneAndADiagonal) {
  EXPECT_TRUE(ParetoFront({}).empty());
  EXPECT_EQ(Indices(ParetoFront({{5, 5, 3}})), (std::vector<std::size_t>{3}));
  // On a line of slope -1 nothing is beaten: all are on the front.
  std::vector<TradeOff> line;
  for (std::size_t k = 0; k < 50; ++k) line.push_back({double(49 - k), double(k), k});
  EXPECT_EQ(ParetoFront(line).size(), 50u);
  // One point at (0, 0) beats every other.
  line.push_back({0, 0, 99});
  EXPECT_EQ(Indices(ParetoFront(line)), (std::vector<std::size_t>{99}));
}

TEST(ParetoFront, BoundsReadTheStaircase) {
  const std::vector<TradeOff> points = Staircase();
  EXPECT_EQ(LeastFalseAtMissedAtMost(points, 5), 1);    // point 2
  EXPECT_EQ(LeastFalseAtMissedAtMost(points, 4.9), 3);  // point 4
  EXPECT_EQ(LeastFalseAtMissedAtMost(points, 0), 8);    // point 6
  EXPECT_TRUE(std::isnan(LeastFalseAtMissedAtMost(points, -1)));
  EXPECT_EQ(LeastMissedAtFalseAtMost(points, 0), 9);    // point 0
  EXPECT_EQ(LeastMissedAtFalseAtMost(points, 3), 2);    // point 4
  EXPECT_EQ(LeastMissedAtFalseAtMost(points, 100), 0);  // point 6
  EXPECT_TRUE(std::isnan(LeastMissedAtFalseAtMost(points, -0.5)));
  // On the front alone the bounds give the same answers.
  const std::vector<TradeOff> front = ParetoFront(points);
  for (double bound : {0.0, 1.0, 2.5, 4.0, 5.0, 7.0, 9.0}) {
    EXPECT_EQ(LeastFalseAtMissedAtMost(front, bound), LeastFalseAtMissedAtMost(points, bound));
    EXPECT_EQ(LeastMissedAtFalseAtMost(front, bound), LeastMissedAtFalseAtMost(points, bound));
  }
}

// Part a (weight 1): (0, 4) #0, (2, 0) #1. Part b (weight 3): (0, 2) #0, (4, 0) #1, (5, 5) #2.
// The pooled pairs, shares (a + 3 b) / 4: (0,0) 0/10, (0,1) 12/4, (0,2) 15/19, (1,0) 2/6,
// (1,1) 14/0, (1,2) 17/15 (quarters). Front: (0,0) (0, 2.5), (1,0) (0.5, 1.5), (0,1) (3, 1),
// (1,1) (3.5, 0); (1,2) and (0,2) are beaten.
TEST(CombineFronts, WeightedPairsReducedToTheirFront) {
  const std::vector<TradeOff> a = {{0, 4, 0}, {2, 0, 1}};
  const std::vector<TradeOff> b = {{0, 2, 0}, {4, 0, 1}, {5, 5, 2}};
  const std::vector<TradeOff> front = CombineFronts(a, 1, b, 3);
  ASSERT_EQ(front.size(), 4u);
  const double expected[4][4] = {{0, 0, 0, 2.5}, {1, 0, 0.5, 1.5}, {0, 1, 3, 1}, {1, 1, 3.5, 0}};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(front[k].index, expected[k][0]) << k;
    EXPECT_EQ(front[k].second_index, expected[k][1]) << k;
    EXPECT_DOUBLE_EQ(front[k].false_sky, expected[k][2]) << k;
    EXPECT_DOUBLE_EQ(front[k].missed_sky, expected[k][3]) << k;
  }
  // Reducing the parts to their fronts first changes nothing (b's #2 is beaten).
  const std::vector<TradeOff> reduced = CombineFronts(ParetoFront(a), 1, ParetoFront(b), 3);
  ASSERT_EQ(reduced.size(), front.size());
  for (std::size_t k = 0; k < front.size(); ++k) EXPECT_EQ(reduced[k].index, front[k].index);
  // A part of weight 0 leaves the other part's front (every pair with b's least-false point first).
  const std::vector<TradeOff> only_a = CombineFronts(a, 1, b, 0);
  ASSERT_EQ(only_a.size(), 2u);
  EXPECT_EQ(only_a[0].missed_sky, 4);
  EXPECT_EQ(only_a[1].false_sky, 2);
}

}  // namespace
