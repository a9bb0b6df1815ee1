// The light simulation's path tracer: per probe, paths of up to `interreflections` diffuse
// reflections traced once through the world, each escape looked up in every dome (common random
// numbers), the sun's direct light through shadow rays at every vertex.
#include "skydome/simulation/street_light.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "render_sampling.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "skydome/simulation/counter_rng.hpp"

namespace skydome {
namespace {

/// Ray origins leave the surface by this much along its normal (self-intersection).
constexpr double kOffset_m = 2e-3;
/// Random streams of a path: one per vertex depth; the batches' rotations in their own stream.
constexpr std::uint32_t kBatchStream = 0xBA7Cu;

std::string DomeLabel(const NamedDome& d) {
  return "dome '" + d.name + "'" + (d.source.empty() ? "" : " (" + d.source + ")");
}

void CheckDome(const NamedDome& d) {
  const DomeGrid& g = d.dome.grid;
  if (g.height_px < 2 || g.width_px != 2 * g.height_px) {
    std::ostringstream m;
    m << DomeLabel(d) << ": grid " << g.width_px << " x " << g.height_px << " is not the contract's W = 2 H";
    throw InputError(m.str());
  }
  if (d.dome.rgb.size() != 3u * std::size_t(g.width_px) * std::size_t(g.height_px)) {
    throw InputError(DomeLabel(d) + ": holds " + std::to_string(d.dome.rgb.size()) + " values, not 3 W H");
  }
  for (int c = 0; c < 3; ++c) {
    if (!std::isfinite(d.to_truth_rgb[c]) || d.to_truth_rgb[c] < 0) {
      std::ostringstream m;
      m << DomeLabel(d) << ": factor relative_to_truth[" << c << "] = " << d.to_truth_rgb[c]
        << " is not a finite number >= 0";
      throw InputError(m.str());
    }
  }
  for (int y = 0; y < g.height_px; ++y) {
    if (g.LatitudeRad(y) < 0) break;
    for (int x = 0; x < g.width_px; ++x) {
      const Eigen::Vector3f v = d.dome.At(x, y);
      if (!v.allFinite() || v.minCoeff() < 0) {
        std::ostringstream m;
        m << DomeLabel(d) << ": pixel (" << x << ", " << y << ") is negative or not finite";
        throw InputError(m.str());
      }
    }
  }
}

void CheckWorld(const LightWorld& w) {
  if (w.triangle_material.size() != w.mesh.triangles.size()) {
    throw InputError("light world: " + std::to_string(w.triangle_material.size()) + " materials for " +
                     std::to_string(w.mesh.triangles.size()) + " triangles");
  }
  for (const auto m : w.triangle_material) {
    if (m >= w.materials.size()) throw InputError("light world: material index " + std::to_string(m) + " out of range");
  }
  for (const auto& m : w.materials) {
    if (!m.albedo_rgb.allFinite() || m.albedo_rgb.minCoeff() < 0 || m.albedo_rgb.maxCoeff() > 1) {
      throw InputError("light world: material '" + m.name + "' has an albedo outside [0, 1]");
    }
  }
  if (!w.sun_irradiance_rgb.allFinite() || w.sun_irradiance_rgb.minCoeff() < 0) {
    throw InputError("light world: the sun's direct irradiance is negative or not finite");
  }
  if (!w.sun_direction_enu.allFinite() || std::abs(w.sun_direction_enu.norm() - 1) > 1e-6) {
    throw InputError("light world: the sun's direction is not a unit vector");
  }
  if (!std::isfinite(w.sun_angular_radius_rad) || w.sun_angular_radius_rad < 0 || w.sun_angular_radius_rad > 0.1) {
    throw InputError("light world: the sun's angular radius is out of [0, 0.1] rad");
  }
}

void CheckProbe(const LightProbe& p) {
  if (!p.position_enu.allFinite() || !p.normal_enu.allFinite() || !(p.normal_enu.norm() > 0)) {
    throw InputError("probe '" + p.name + "': non-finite position or zero normal");
  }
  if (!p.albedo_rgb.allFinite() || p.albedo_rgb.minCoeff() < 0 || p.albedo_rgb.maxCoeff() > 1) {
    throw InputError("probe '" + p.name + "': albedo outside [0, 1]");
  }
}

/// One path's state at its current vertex.
struct Vertex {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< already offset off the surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< facing the side the path came from
  Eigen::Vector3d throughput = Eigen::Vector3d::Zero();  ///< product of the albedos so far
  bool alive = false;
};

/// What one probe's paths gave: per path the sun's part and each dome's part.
struct PathSums {
  std::vector<Eigen::Vector3d> sun;   ///< [path]
  std::vector<Eigen::Vector3d> dome;  ///< [path * domes + k]
};

class ProbeTracer {
 public:
  ProbeTracer(const LightWorld& w, const std::vector<NamedDome>& domes, const StreetLightOptions& o,
              const RayCaster& caster)
      : w_(w), domes_(domes), o_(o), caster_(caster),
        cos_exclusion_(o.sun_exclusion_deg > 0 ? std::cos(o.sun_exclusion_deg * std::numbers::pi / 180) : 2.0) {}

  PathSums Trace(const LightProbe& probe, std::uint64_t probe_index) const {
    const std::size_t n = std::size_t(o_.paths_per_probe);
    const std::size_t per_batch = n / std::size_t(o_.batches);
    PathSums sums{std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero()),
                  std::vector<Eigen::Vector3d>(n * domes_.size(), Eigen::Vector3d::Zero())};
    std::vector<Vertex> v(n);
    const Eigen::Vector3d normal = probe.normal_enu.normalized();
    for (std::size_t i = 0; i < n; ++i) {
      v[i] = {probe.position_enu + kOffset_m * normal, normal, probe.albedo_rgb, true};
    }
    std::vector<double> rotation(std::size_t(o_.batches));
    for (int b = 0; b < o_.batches; ++b) {
      rotation[std::size_t(b)] = CounterRng(o_.seed, probe_index, std::uint64_t(b), kBatchStream).NextUniform();
    }
    std::vector<Ray> sun_rays(n), sky_rays(n);
    std::vector<std::uint8_t> sun_blocked(n), sky_blocked(n);
    std::vector<Hit> hits(n);
    for (int depth = 0; depth <= o_.interreflections; ++depth) {
      const bool last = depth == o_.interreflections;
      // Directions: the sun's ray to a point of its disk, the sky ray cosine-distributed about
      // the normal; at the probe the sky rays of a batch are stratified (radial strata, a Weyl
      // sequence in azimuth rotated per batch), deeper ones plain random.
      Parallel(n, [&](std::size_t i) {
        if (!v[i].alive) {  // an empty interval: not traced
          sun_rays[i].t_near = sky_rays[i].t_near = 1.0f;
          sun_rays[i].t_far = sky_rays[i].t_far = 0.0f;
          return;
        }
        CounterRng rng(o_.seed, probe_index, i, std::uint32_t(depth));
        const double s1 = rng.NextUniform(), s2 = rng.NextUniform();
        const Eigen::Vector3d sun = render::UniformCone(w_.sun_direction_enu, w_.sun_angular_radius_rad, s1, s2);
        sun_rays[i] = MakeRay(v[i].point, sun);
        double u1 = rng.NextUniform(), u2 = rng.NextUniform();
        if (depth == 0) {
          const std::size_t j = i % per_batch;
          u1 = (double(j) + u1) / double(per_batch);
          u2 = render::Weyl(j, rotation[i / per_batch]);
        }
        sky_rays[i] = MakeRay(v[i].point, render::CosineHemisphere(v[i].normal, u1, u2));
      });
      caster_.Occluded(sun_rays, sun_blocked);
      if (last) {
        caster_.Occluded(sky_rays, sky_blocked);
      } else {
        caster_.Intersect(sky_rays, hits);
      }
      Parallel(n, [&](std::size_t i) {
        if (!v[i].alive) return;
        Vertex& x = v[i];
        const double cos_sun = x.normal.dot(w_.sun_direction_enu);
        if (!sun_blocked[i] && cos_sun > 0) {
          sums.sun[i] += x.throughput.cwiseProduct(w_.sun_irradiance_rgb) * (cos_sun / std::numbers::pi);
        }
        const Eigen::Vector3d dir = sky_rays[i].direction.cast<double>().normalized();
        const bool escaped = last ? !sky_blocked[i] : !hits[i].hit();
        if (escaped) {
          AddSky(x.throughput, dir, &sums.dome[i * domes_.size()]);
          x.alive = false;
          return;
        }
        if (last) {
          x.alive = false;
          return;
        }
        const Hit& h = hits[i];
        const MaterialInfo& m = w_.materials[w_.triangle_material[h.primitive_id]];
        Eigen::Vector3d nh = h.normal_enu.cast<double>();
        if (nh.dot(dir) > 0) nh = -nh;
        x.throughput = x.throughput.cwiseProduct(m.albedo_rgb.cast<double>());
        x.point = x.point + double(h.distance_m) * dir + kOffset_m * nh;
        x.normal = nh;
        x.alive = x.throughput.maxCoeff() > 0;
      });
    }
    return sums;
  }

 private:
  static Ray MakeRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) {
    Ray r;
    r.origin_enu = origin;
    r.direction = dir.cast<float>();
    return r;
  }

  /// T L_k(dir) into each dome's slot; nothing within the exclusion cone about the sun.
  void AddSky(const Eigen::Vector3d& throughput, const Eigen::Vector3d& dir, Eigen::Vector3d* out) const {
    if (dir.z() < 0 || dir.dot(w_.sun_direction_enu) > cos_exclusion_) return;
    for (std::size_t k = 0; k < domes_.size(); ++k) {
      const Eigen::Vector3d l = domes_[k].dome.LookupEnu(dir);
      const auto& f = domes_[k].to_truth_rgb;
      out[k] += throughput.cwiseProduct(Eigen::Vector3d(l.x() * f[0], l.y() * f[1], l.z() * f[2]));
    }
  }

  template <typename F>
  void Parallel(std::size_t n, const F& f) const {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i < r.end(); ++i) f(i);
    });
  }

  const LightWorld& w_;
  const std::vector<NamedDome>& domes_;
  const StreetLightOptions& o_;
  const RayCaster& caster_;
  double cos_exclusion_;
};

/// Mean and standard error over the batches; for k > 0 also the relative difference to dome 0
/// (delta method on the per-batch differences).
ProbeLight Summarise(const LightProbe& probe, const PathSums& s, const std::vector<NamedDome>& domes,
                     const StreetLightOptions& o) {
  const std::size_t nb = std::size_t(o.batches);
  const std::size_t per = std::size_t(o.paths_per_probe) / nb;
  const std::size_t nd = domes.size();
  // Per batch: the sun's mean and each dome's total mean, summed in path order (deterministic).
  std::vector<Eigen::Vector3d> sun_b(nb, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> tot_b(nb * nd, Eigen::Vector3d::Zero());
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t j = 0; j < per; ++j) {
      const std::size_t i = b * per + j;
      sun_b[b] += s.sun[i];
      for (std::size_t k = 0; k < nd; ++k) tot_b[b * nd + k] += s.sun[i] + s.dome[i * nd + k];
    }
    sun_b[b] /= double(per);
    for (std::size_t k = 0; k < nd; ++k) tot_b[b * nd + k] /= double(per);
  }
  ProbeLight out;
  out.probe = probe;
  for (const auto& x : sun_b) out.sun_part_rgb += x / double(nb);
  for (std::size_t k = 0; k < nd; ++k) {
    DomeLight d;
    d.dome = domes[k].name;
    for (std::size_t b = 0; b < nb; ++b) d.radiance_rgb += tot_b[b * nd + k] / double(nb);
    Eigen::Vector3d var = Eigen::Vector3d::Zero(), var_rel = Eigen::Vector3d::Zero();
    const Eigen::Vector3d ref = out.domes.empty() ? d.radiance_rgb : out.domes[0].radiance_rgb;
    for (int c = 0; c < 3; ++c) {
      d.relative_difference_rgb[c] = ref[c] > 0 ? d.radiance_rgb[c] / ref[c] - 1.0 : 0.0;
    }
    for (std::size_t b = 0; b < nb; ++b) {
      const Eigen::Vector3d dev = tot_b[b * nd + k] - d.radiance_rgb;
      var += dev.cwiseProduct(dev);
      // The ratio R = L_k / L_0 linearised: dR = (dL_k - R dL_0) / L_0.
      const Eigen::Vector3d dev0 = tot_b[b * nd] - ref;
      const Eigen::Vector3d ratio = d.relative_difference_rgb + Eigen::Vector3d::Ones();
      const Eigen::Vector3d lin = dev - ratio.cwiseProduct(dev0);
      var_rel += lin.cwiseProduct(lin);
    }
    const double norm = double(nb) * double(nb - 1);
    d.standard_error_rgb = (var / norm).cwiseSqrt();
    for (int c = 0; c < 3; ++c) {
      d.relative_difference_se_rgb[c] = ref[c] > 0 ? std::sqrt(var_rel[c] / norm) / ref[c] : 0.0;
    }
    out.domes.push_back(d);
  }
  return out;
}

}  // namespace

void StreetLightOptions::Check() const {
  if (interreflections < 0 || interreflections > 8) {
    throw InputError("StreetLightOptions.interreflections must lie in [0, 8]");
  }
  if (batches < 2 || batches > 4096) throw InputError("StreetLightOptions.batches must lie in [2, 4096]");
  if (paths_per_probe < batches || paths_per_probe % batches != 0 || paths_per_probe > (1 << 24)) {
    throw InputError("StreetLightOptions.paths_per_probe (" + std::to_string(paths_per_probe) +
                     ") must be a multiple of batches (" + std::to_string(batches) + ") and at most 2^24");
  }
  if (!std::isfinite(sun_exclusion_deg) || sun_exclusion_deg < 0 || sun_exclusion_deg > 20) {
    throw InputError("StreetLightOptions.sun_exclusion_deg must lie in [0, 20]");
  }
  if (threads < 0) throw InputError("StreetLightOptions.threads must be >= 0");
}

StreetLightResult SimulateLight(const LightWorld& world, const std::vector<LightProbe>& probes,
                                const std::vector<NamedDome>& domes, const StreetLightOptions& options) {
  options.Check();
  CheckWorld(world);
  if (domes.empty()) throw InputError("light simulation: no dome given");
  for (const auto& d : domes) CheckDome(d);
  for (const auto& p : probes) CheckProbe(p);

  RaySceneOptions scene_options;
  scene_options.build_threads = options.threads;
  RayScene scene(scene_options);
  scene.AddMesh(world.mesh, GeometryClass::kUnknown, "light world");
  scene.Commit();
  RayCasterOptions caster_options;
  caster_options.mode = RayCastMode::kStream;
  caster_options.coherent = false;
  caster_options.threads = options.threads;
  const RayCaster caster(scene, caster_options);

  StreetLightResult result;
  result.world = world.description;
  result.sun_direction_enu = world.sun_direction_enu;
  result.sun_irradiance_rgb = world.sun_irradiance_rgb;
  result.options = options;
  const ProbeTracer tracer(world, domes, options, caster);
  auto run = [&] {
    for (std::size_t p = 0; p < probes.size(); ++p) {
      result.probes.push_back(Summarise(probes[p], tracer.Trace(probes[p], p), domes, options));
    }
  };
  if (options.threads > 0) {
    tbb::task_arena arena(options.threads);
    arena.execute(run);
  } else {
    run();
  }
  return result;
}

}  // namespace skydome
