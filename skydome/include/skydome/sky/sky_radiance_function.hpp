#pragma once
// A sky as a function of direction: what the veil correction and the hole filling compare the
// observed sky with. A fitted Perez sky, a scaled CIE sky or any SkyModel can be wrapped in one.
#include <Eigen/Core>
#include <functional>

namespace skydome {

/// The model sky's RGB radiance towards an ENU direction (any non-zero vector; zero below the
/// horizon).
using SkyModelRgb = std::function<Eigen::Vector3d(const Eigen::Vector3d& dir_enu)>;

}  // namespace skydome
