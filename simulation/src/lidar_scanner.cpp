#include "skydome/simulation/lidar_scanner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "street_random.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::size_t kChunk = 1 << 17;

struct Pulse {
  double time_s;
  Eigen::Vector3d origin_enu;
  Eigen::Vector3d direction_enu;
  LidarSource source;
  float scan_angle_deg;
};

void Require(bool ok, const std::string& what) {
  if (!ok) throw InputError("lidar option " + what);
}

/// Pulses are numbered in time order per scanner; this yields pulse i of one scanner.
class PulseSource {
 public:
  PulseSource(const LidarOptions& o, const Trajectory& t, LidarSource kind) : o_(o), trajectory_(t), kind_(kind) {
    const double t1 = o.end_time_s < 0 ? t.duration_s() : std::min(o.end_time_s, t.duration_s());
    if (kind == LidarSource::kMultiBeam) {
      per_turn_ = static_cast<std::size_t>(std::lround(360.0 / o.multi_beam.azimuth_step_deg));
      dt_ = 1.0 / (o.multi_beam.rotation_hz * per_turn_);
      group_ = static_cast<std::size_t>(o.multi_beam.beams);
    } else {
      per_turn_ = static_cast<std::size_t>(std::lround(360.0 / o.profiler.angle_step_deg));
      dt_ = 1.0 / (o.profiler.line_rate_hz * per_turn_);
      group_ = 1;
    }
    const double span = std::max(0.0, t1 - o.start_time_s);
    count_ = group_ * static_cast<std::size_t>(std::floor(span / dt_));
  }
  std::size_t count() const { return count_; }

  Pulse Get(std::size_t i) {
    const std::size_t firing = i / group_, beam = i % group_;
    Pulse p;
    p.time_s = o_.start_time_s + firing * dt_;
    p.source = kind_;
    if (firing != cached_firing_) {
      cached_firing_ = firing;
      vehicle_ = trajectory_.At(p.time_s);
    }
    const double turn_angle = 2 * std::numbers::pi * static_cast<double>(firing % per_turn_) / per_turn_;
    Eigen::Vector3d d_vehicle, at_vehicle;
    if (kind_ == LidarSource::kMultiBeam) {
      const MultiBeamOptions& m = o_.multi_beam;
      const double e =
          (m.beams == 1 ? m.max_elevation_deg
                        : m.min_elevation_deg + (m.max_elevation_deg - m.min_elevation_deg) * beam / (m.beams - 1)) *
          kDeg;
      d_vehicle = {std::cos(e) * std::cos(turn_angle), std::cos(e) * std::sin(turn_angle), std::sin(e)};
      at_vehicle = m.position_vehicle_m;
      p.scan_angle_deg = static_cast<float>(e / kDeg);
    } else {
      d_vehicle = {0.0, std::cos(turn_angle), std::sin(turn_angle)};
      at_vehicle = o_.profiler.position_vehicle_m;
      p.scan_angle_deg = static_cast<float>(std::remainder(turn_angle / kDeg, 360.0));
    }
    p.origin_enu = vehicle_.position_enu + vehicle_.R_world_from_vehicle * at_vehicle;
    p.direction_enu = vehicle_.R_world_from_vehicle * d_vehicle;
    return p;
  }

 private:
  const LidarOptions& o_;
  const Trajectory& trajectory_;
  LidarSource kind_;
  std::size_t per_turn_ = 1, group_ = 1, count_ = 0;
  double dt_ = 1;
  std::size_t cached_firing_ = static_cast<std::size_t>(-1);
  VehicleState vehicle_;
};

RayCasterOptions CasterOptions(const LidarOptions& o) {
  RayCasterOptions c;
  c.threads = o.threads;
  c.coherent = false;  // beams fan out
  return c;
}

class Scanner {
 public:
  Scanner(const StreetScene& scene, const RayScene& world, const LidarOptions& o, const Trajectory& t)
      : scene_(scene), caster_(world, CasterOptions(o)), o_(o) {
    pivot_ = t.At(0).position_enu;
    misregister_ = Eigen::AngleAxisd(o.misregistration_yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }

  /// Shoots pulses [first, first + n) of `src`, numbered globally from `base`.
  void Shoot(PulseSource& src, std::size_t first, std::size_t n, std::uint64_t base, LidarScan& out) {
    std::vector<Pulse> pulses(n);
    std::vector<Ray> rays(n);
    for (std::size_t k = 0; k < n; ++k) {
      pulses[k] = src.Get(first + k);
      rays[k].origin_enu = pulses[k].origin_enu;
      rays[k].direction = pulses[k].direction_enu.cast<float>();
      rays[k].t_near = static_cast<float>(o_.min_range_m);
      rays[k].t_far = static_cast<float>(o_.max_range_m);
    }
    std::vector<Hit> hits(n);
    std::vector<std::size_t> active(n);
    for (std::size_t k = 0; k < n; ++k) active[k] = k;
    for (int pass = 0; !active.empty(); ++pass) {
      std::vector<Ray> batch(active.size());
      for (std::size_t a = 0; a < active.size(); ++a) batch[a] = rays[active[a]];
      std::vector<Hit> h(active.size());
      caster_.Intersect(batch, h);
      std::vector<std::size_t> again;
      for (std::size_t a = 0; a < active.size(); ++a) {
        const std::size_t k = active[a];
        hits[k] = h[a];
        if (!h[a].hit() || scene_.KindOfTriangle(h[a].primitive_id) != MaterialKind::kLeaf) continue;
        const double u = street_random::UniformAt(o_.seed, base + k, 10 + pass);
        if (u < o_.leaf_return_probability) continue;
        ++out.leaf_passes;
        if (pass + 1 >= o_.max_pass_through) {
          hits[k] = Hit{};  // lost in the crown
          continue;
        }
        rays[k].t_near = h[a].distance_m + 1e-3f;
        again.push_back(k);
      }
      active.swap(again);
    }
    for (std::size_t k = 0; k < n; ++k) Keep(pulses[k], hits[k], base + k, out);
    out.pulses += n;
  }

 private:
  void Keep(const Pulse& p, const Hit& h, std::uint64_t id, LidarScan& out) {
    if (!h.hit()) {
      ++out.lost;
      return;
    }
    const MaterialInfo& m = scene_.materials[scene_.triangle_material[h.primitive_id]];
    if (!ReturnsLidar(m.kind)) {
      ++out.lost;
      ++out.glass;
      return;
    }
    const double range = h.distance_m + o_.range_noise_m * street_random::NormalAt(o_.seed, id, 1);
    const Eigen::Vector3d truth = p.origin_enu + range * p.direction_enu.normalized();
    out.cloud.xyz.push_back(misregister_ * (truth - pivot_) + pivot_ + o_.misregistration_m);
    out.cloud.las_class.push_back(LasCodeOf(m.kind));
    const double cosine = std::abs(h.normal_enu.cast<double>().dot(p.direction_enu.normalized()));
    const double reflect = m.albedo_rgb.cast<double>().mean() * cosine;
    out.cloud.intensity.push_back(static_cast<std::uint16_t>(std::clamp(65535.0 * reflect, 1.0, 65535.0)));
    out.cloud.gps_time_s.push_back(p.time_s);
    out.cloud.scan_angle_deg.push_back(p.scan_angle_deg);
    out.cloud.return_number.push_back(1);
    out.cloud.number_of_returns.push_back(1);
    out.source.push_back(p.source);
    out.material.push_back(m.kind);
    if (o_.keep_sensor_positions) out.sensor_enu.push_back(p.origin_enu);
  }

  const StreetScene& scene_;
  RayCaster caster_;
  const LidarOptions& o_;
  Eigen::Vector3d pivot_;
  Eigen::Matrix3d misregister_;
};

}  // namespace

void LidarOptions::Check() const {
  const MultiBeamOptions& m = multi_beam;
  const std::pair<const char*, double> numbers[] = {{"multi_beam.min_elevation_deg", m.min_elevation_deg},
                                                    {"multi_beam.max_elevation_deg", m.max_elevation_deg},
                                                    {"multi_beam.rotation_hz", m.rotation_hz},
                                                    {"multi_beam.azimuth_step_deg", m.azimuth_step_deg},
                                                    {"profiler.line_rate_hz", profiler.line_rate_hz},
                                                    {"profiler.angle_step_deg", profiler.angle_step_deg},
                                                    {"max_range_m", max_range_m},
                                                    {"min_range_m", min_range_m},
                                                    {"range_noise_m", range_noise_m},
                                                    {"leaf_return_probability", leaf_return_probability},
                                                    {"misregistration_yaw_deg", misregistration_yaw_deg},
                                                    {"start_time_s", start_time_s},
                                                    {"end_time_s", end_time_s}};
  for (const auto& [name, value] : numbers) Require(std::isfinite(value), std::string("'") + name + "': is not finite");
  Require(m.position_vehicle_m.allFinite() && profiler.position_vehicle_m.allFinite() && misregistration_m.allFinite(),
          "'multi_beam.position_vehicle_m', 'profiler.position_vehicle_m' or 'misregistration_m': not finite");
  Require(m.beams >= 1 && m.beams <= 256, "'multi_beam.beams': must be in [1, 256]");
  Require(m.min_elevation_deg >= -90 && m.max_elevation_deg <= 90 && m.min_elevation_deg <= m.max_elevation_deg,
          "'multi_beam.min/max_elevation_deg': need -90 <= min <= max <= 90");
  Require(m.rotation_hz > 0 && m.azimuth_step_deg >= 0.01 && m.azimuth_step_deg <= 90,
          "'multi_beam.rotation_hz/azimuth_step_deg': rate > 0, step in [0.01, 90]");
  Require(profiler.line_rate_hz > 0 && profiler.angle_step_deg >= 0.01 && profiler.angle_step_deg <= 90,
          "'profiler.line_rate_hz/angle_step_deg': rate > 0, step in [0.01, 90]");
  Require(max_range_m > min_range_m && min_range_m >= 0, "'max_range_m/min_range_m': need 0 <= min < max");
  Require(range_noise_m >= 0 && range_noise_m < 1, "'range_noise_m': must be in [0, 1) m");
  Require(leaf_return_probability >= 0 && leaf_return_probability <= 1, "'leaf_return_probability': must be in [0, 1]");
  Require(max_pass_through >= 1, "'max_pass_through': must be >= 1");
  Require(start_time_s >= 0, "'start_time_s': must be >= 0");
  Require(threads >= 0, "'threads': must be >= 0");
}

LidarOptions LidarOptions::Light() {
  LidarOptions o;
  o.multi_beam.azimuth_step_deg = 1.0;
  o.profiler.line_rate_hz = 50.0;
  o.profiler.angle_step_deg = 0.5;
  return o;
}

LidarScan ScanStreet(const StreetScene& scene, const RayScene& world, const Trajectory& trajectory,
                     const LidarOptions& options) {
  options.Check();
  LidarScan scan;
  Scanner scanner(scene, world, options, trajectory);
  std::uint64_t base = 0;
  for (const LidarSource kind : {LidarSource::kMultiBeam, LidarSource::kProfiler}) {
    if (kind == LidarSource::kMultiBeam ? !options.use_multi_beam : !options.use_profiler) continue;
    PulseSource src(options, trajectory, kind);
    for (std::size_t first = 0; first < src.count(); first += kChunk)
      scanner.Shoot(src, first, std::min(kChunk, src.count() - first), base + first, scan);
    base += src.count();
  }
  return scan;
}

}  // namespace skydome
