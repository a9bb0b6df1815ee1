// Irradiance integrals over a dome and over a sky model.
#include "skydome/sky/irradiance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d CheckedUnitNormal(const Eigen::Vector3d& n) {
  if (!n.allFinite() || n.squaredNorm() == 0) {
    throw InputError("irradiance: the plane normal must be finite and non-zero");
  }
  return n.normalized();
}

struct GaussRule {
  std::vector<double> nodes;    ///< on [-1, 1]
  std::vector<double> weights;
};

// Gauss-Legendre nodes by Newton's iteration on P_n from Chebyshev starting points.
GaussRule GaussLegendre(int n) {
  GaussRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double derivative = 1;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.nodes[i] = x;
    rule.weights[i] = 2 / ((1 - x * x) * derivative * derivative);
  }
  return rule;
}

// The azimuth arc [start, start + length] (radians) where a plane of unit normal n sees the sky
// at zenith angle theta: n . w = nz cos(theta) + nh sin(theta) cos(phi - phi_n) > 0.
struct Arc {
  double start_rad = 0;
  double length_rad = 0;
};

Arc VisibleArc(const Eigen::Vector3d& n, double theta) {
  const double nh = std::hypot(n.x(), n.y());
  const double vertical = n.z() * std::cos(theta);
  const double horizontal = nh * std::sin(theta);
  if (horizontal <= std::abs(vertical) * 1e-15 || horizontal == 0) {
    return vertical > 0 ? Arc{0, 2 * kPi} : Arc{};
  }
  const double t = -vertical / horizontal;  // cos(phi - phi_n) > t
  if (t <= -1) return {0, 2 * kPi};
  if (t >= 1) return {};
  const double half = std::acos(t);
  const double phi_n = std::atan2(n.x(), n.y());
  return {phi_n - half, 2 * half};
}

}  // namespace

Eigen::Vector3d IrradianceOnPlane(const Dome& dome, const Eigen::Vector3d& normal_enu) {
  const Eigen::Vector3d n = CheckedUnitNormal(normal_enu);
  const DomeGrid& g = dome.grid;
  g.Validate();
  if (dome.rgb.size() != std::size_t(3) * g.PixelCount()) {
    throw InputError("irradiance: the dome holds " + std::to_string(dome.rgb.size()) +
                     " values, its grid needs " + std::to_string(3 * g.PixelCount()));
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int y = 0; y < g.height_px; ++y) {
    const double share = g.UpperHemisphereShare(y);
    if (share == 0) break;  // rows go downwards: all later rows are below the horizon
    Eigen::Vector3d row = Eigen::Vector3d::Zero();
    for (int x = 0; x < g.width_px; ++x) {
      const double cosine = n.dot(g.DirectionEnu(x, y));
      if (cosine <= 0) continue;
      row += dome.At(x, y).cast<double>() * (cosine * g.PixelSolidAngleSr(x, y));
    }
    sum += share * row;
  }
  return sum;
}

FacadeIrradiance ComputeFacadeIrradiance(const Dome& dome) {
  FacadeIrradiance f;
  f.horizontal = IrradianceOnPlane(dome, Eigen::Vector3d::UnitZ());
  f.north = IrradianceOnPlane(dome, Eigen::Vector3d::UnitY());
  f.east = IrradianceOnPlane(dome, Eigen::Vector3d::UnitX());
  f.south = IrradianceOnPlane(dome, -Eigen::Vector3d::UnitY());
  f.west = IrradianceOnPlane(dome, -Eigen::Vector3d::UnitX());
  return f;
}

Eigen::Vector3d IrradianceOnPlane(const SkyModel& model, const Eigen::Vector3d& sun_dir_enu,
                                  const Eigen::Vector3d& normal_enu,
                                  const ModelQuadratureOptions& options) {
  const Eigen::Vector3d n = CheckedUnitNormal(normal_enu);
  if (options.zenith_nodes < 2 || options.azimuth_nodes < 2 || options.zenith_nodes > 100000 ||
      options.azimuth_nodes > 100000) {
    throw InputError("irradiance: zenith_nodes and azimuth_nodes must be in 2..100000");
  }
  model.Validate();
  const GaussRule zenith_rule = GaussLegendre(options.zenith_nodes);
  const GaussRule azimuth_rule = GaussLegendre(options.azimuth_nodes);
  // A tilted plane sees whole rings up to (or none below) theta* = atan(|nz| / nh) and arcs
  // beyond it: the zenith integral is split there so that no interval holds that kink.
  const double nh = std::hypot(n.x(), n.y());
  const double split = nh > 0 ? std::atan2(std::abs(n.z()), nh) : 0.0;
  std::vector<std::pair<double, double>> pieces;
  if (split > 0 && split < kPi / 2) {
    pieces = {{0.0, split}, {split, kPi / 2}};
  } else {
    pieces = {{0.0, kPi / 2}};
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& [lo, hi] : pieces) {
    const double half = (hi - lo) / 2;
    for (int i = 0; i < options.zenith_nodes; ++i) {
      const double theta = lo + half * (zenith_rule.nodes[i] + 1);
      const double theta_weight = half * zenith_rule.weights[i] * std::sin(theta);
      const Arc arc = VisibleArc(n, theta);
      if (arc.length_rad <= 0) continue;
      Eigen::Vector3d ring = Eigen::Vector3d::Zero();
      for (int j = 0; j < options.azimuth_nodes; ++j) {
        const double phi = arc.start_rad + arc.length_rad / 2 * (azimuth_rule.nodes[j] + 1);
        const Eigen::Vector3d w = EnuFromZenithAzimuth(theta, phi);
        const double cosine = std::max(0.0, n.dot(w));
        ring += model.RadianceRgb(w, sun_dir_enu) * (cosine * azimuth_rule.weights[j]);
      }
      sum += ring * (arc.length_rad / 2 * theta_weight);
    }
  }
  return sum;
}

FacadeIrradiance ComputeFacadeIrradiance(const SkyModel& model,
                                         const Eigen::Vector3d& sun_dir_enu,
                                         const ModelQuadratureOptions& options) {
  FacadeIrradiance f;
  f.horizontal = IrradianceOnPlane(model, sun_dir_enu, Eigen::Vector3d::UnitZ(), options);
  f.north = IrradianceOnPlane(model, sun_dir_enu, Eigen::Vector3d::UnitY(), options);
  f.east = IrradianceOnPlane(model, sun_dir_enu, Eigen::Vector3d::UnitX(), options);
  f.south = IrradianceOnPlane(model, sun_dir_enu, -Eigen::Vector3d::UnitY(), options);
  f.west = IrradianceOnPlane(model, sun_dir_enu, -Eigen::Vector3d::UnitX(), options);
  return f;
}

}  // namespace skydome
