// Nearest-seed propagation on the dome grid (see dome_aggregation_distance.hpp).
#include "dome_aggregation_distance.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace skydome::detail {
namespace {

class Propagation {
 public:
  Propagation(int width, int last_row, const std::vector<Eigen::Vector3d>& dirs,
              const std::vector<char>& is_seed)
      : w_(width), last_row_(last_row), dirs_(dirs) {
    const std::size_t n = dirs.size();
    seed_.assign(n, -1);
    best_dot_.assign(n, -2.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (is_seed[i]) {
        seed_[i] = int(i);
        best_dot_[i] = 2.0;  // a seed is its own nearest, whatever rounding says
      }
    }
  }

  // Columns 0 and W-1 are one meridian: the ring of a row runs 0, 1, ..., W-1 and back to 0.
  int Left(int x) const { return x == 0 ? w_ - 1 : x - 1; }
  int Right(int x) const { return x == w_ - 1 ? 0 : x + 1; }

  bool ForwardPass() {
    bool changed = false;
    for (int y = 0; y <= last_row_; ++y) {
      for (int x = 0; x < w_; ++x) {
        changed |= Relax(x, y, Left(x), y);
        if (y > 0) {
          changed |= Relax(x, y, Left(x), y - 1);
          changed |= Relax(x, y, x, y - 1);
          changed |= Relax(x, y, Right(x), y - 1);
        }
      }
      for (int x = w_ - 1; x >= 0; --x) changed |= Relax(x, y, Right(x), y);
    }
    return changed;
  }

  bool BackwardPass() {
    bool changed = false;
    for (int y = last_row_; y >= 0; --y) {
      for (int x = w_ - 1; x >= 0; --x) {
        changed |= Relax(x, y, Right(x), y);
        if (y < last_row_) {
          changed |= Relax(x, y, Right(x), y + 1);
          changed |= Relax(x, y, x, y + 1);
          changed |= Relax(x, y, Left(x), y + 1);
        }
      }
      for (int x = 0; x < w_; ++x) changed |= Relax(x, y, Left(x), y);
    }
    return changed;
  }

  // Angles by atan2 of the cross and dot products: exact for small angles, where acos is not.
  NearestSeeds Result() const {
    NearestSeeds out;
    out.seed = seed_;
    out.angle_rad.assign(seed_.size(), std::numbers::pi);
    for (std::size_t i = 0; i < seed_.size(); ++i) {
      if (seed_[i] < 0) continue;
      const Eigen::Vector3d& a = dirs_[i];
      const Eigen::Vector3d& b = dirs_[std::size_t(seed_[i])];
      out.angle_rad[i] = std::atan2(a.cross(b).norm(), a.dot(b));
    }
    return out;
  }

 private:
  // Takes the neighbour's seed when it is strictly closer (by the dot product of unit vectors).
  bool Relax(int x, int y, int nx, int ny) {
    const std::size_t i = std::size_t(y) * w_ + x;
    const int s = seed_[std::size_t(ny) * w_ + nx];
    if (s < 0 || s == seed_[i]) return false;
    const double dot = dirs_[i].dot(dirs_[std::size_t(s)]);
    if (dot <= best_dot_[i]) return false;
    best_dot_[i] = dot;
    seed_[i] = s;
    return true;
  }

  int w_;
  int last_row_;
  const std::vector<Eigen::Vector3d>& dirs_;
  std::vector<int> seed_;
  std::vector<double> best_dot_;
};

// Each pass only raises a pixel's best dot product, so the loop ends; the cap is a guard.
constexpr int kMaxPassPairs = 64;

}  // namespace

NearestSeeds NearestSeedOnSphere(const DomeGrid& grid, int last_row,
                                 const std::vector<Eigen::Vector3d>& dirs_enu,
                                 const std::vector<char>& is_seed) {
  Propagation p(grid.width_px, last_row, dirs_enu, is_seed);
  for (int pass = 0; pass < kMaxPassPairs; ++pass) {
    const bool forward_changed = p.ForwardPass();
    const bool backward_changed = p.BackwardPass();
    if (!forward_changed && !backward_changed) break;
  }
  return p.Result();
}

}  // namespace skydome::detail
