// The light simulation's two probe points: the ground points of the street nearest to the segment's
// centre that lie in the sun's full disk and in the full shadow of a building.
#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <cmath>
#include <numeric>
#include <sstream>

#include "render_sampling.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "skydome/lidar/ray_scene.hpp"
#include "skydome/simulation/street_light.hpp"

namespace skydome {
namespace {

constexpr double kStep_m = 0.5;       ///< the candidates' grid
constexpr double kAlongHalf_m = 30.0;  ///< the search window about the centre
constexpr double kAcrossHalf_m = 12.0;
constexpr double kDropHeight_m = 3.0;  ///< candidates are found by rays down from this height
constexpr double kNeighbour_m = 0.5;   ///< the surroundings that must agree (away from shadow edges)
constexpr double kOffset_m = 2e-3;
/// Sun directions tested per point: the disk's centre and 4 points of its rim.
constexpr int kSunRays = 5;
/// Points tested per candidate: itself and its 4 neighbours.
constexpr int kPoints = 5;

bool IsGround(MaterialKind k) { return k == MaterialKind::kRoad || k == MaterialKind::kSidewalk; }

Ray MakeRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d, float t_far = std::numeric_limits<float>::infinity()) {
  Ray r;
  r.origin_enu = o;
  r.direction = d.cast<float>();
  r.t_far = t_far;
  return r;
}

struct Candidate {
  Eigen::Vector3d xy_enu;  ///< z: the centre's
  double distance_m = 0;
};

}  // namespace

std::vector<LightProbe> ChooseStreetProbes(const LightWorld& world, const Eigen::Vector3d& centre_enu,
                                           const Eigen::Vector2d& street_axis_enu, int threads) {
  if (!(world.sun_direction_enu.z() > 0) || !(world.sun_irradiance_rgb.maxCoeff() > 0)) {
    throw InputError("light probes: the sun is below the horizon or has no direct light: no sunlit or shadowed point");
  }
  if (!centre_enu.allFinite() || !street_axis_enu.allFinite() || !(street_axis_enu.norm() > 0)) {
    throw InputError("light probes: non-finite centre or zero street axis");
  }
  RaySceneOptions so;
  so.build_threads = threads;
  RayScene scene(so);
  scene.AddMesh(world.mesh, GeometryClass::kUnknown, "light world");
  scene.Commit();
  RayCasterOptions co;
  co.mode = RayCastMode::kStream;
  co.coherent = false;
  co.threads = threads;
  const RayCaster caster(scene, co);

  const Eigen::Vector2d along = street_axis_enu.normalized();
  const Eigen::Vector2d across(along.y(), -along.x());
  std::vector<Candidate> cand;
  const int na = int(std::lround(kAlongHalf_m / kStep_m)), nc = int(std::lround(kAcrossHalf_m / kStep_m));
  for (int a = -na; a <= na; ++a) {
    for (int c = -nc; c <= nc; ++c) {
      const Eigen::Vector2d p = centre_enu.head<2>() + a * kStep_m * along + c * kStep_m * across;
      cand.push_back({Eigen::Vector3d(p.x(), p.y(), centre_enu.z()), kStep_m * std::hypot(a, c)});
    }
  }
  // Nearest first; the grid order breaks ties, so the choice is deterministic.
  std::stable_sort(cand.begin(), cand.end(),
                   [](const Candidate& x, const Candidate& y) { return x.distance_m < y.distance_m; });
  const std::size_t n = cand.size();

  std::vector<Ray> down(n);
  for (std::size_t i = 0; i < n; ++i) {
    down[i] = MakeRay(cand[i].xy_enu + Eigen::Vector3d(0, 0, kDropHeight_m), -Eigen::Vector3d::UnitZ(),
                      float(2 * kDropHeight_m));
  }
  std::vector<Hit> ground(n);
  caster.Intersect(down, ground);

  // The sun's test directions: the centre and four rim points of the disk.
  Eigen::Vector3d t, b;
  render::Basis(world.sun_direction_enu, t, b);
  const double r = world.sun_angular_radius_rad;
  std::array<Eigen::Vector3d, kSunRays> sun_dirs{world.sun_direction_enu};
  for (int k = 0; k < 4; ++k) {
    const double phi = k * 0.5 * M_PI;
    sun_dirs[k + 1] =
        (std::cos(r) * world.sun_direction_enu + std::sin(r) * (std::cos(phi) * t + std::sin(phi) * b)).normalized();
  }
  const Eigen::Vector3d a3(along.x(), along.y(), 0), c3(across.x(), across.y(), 0);
  const std::array<Eigen::Vector3d, kPoints> shifts{Eigen::Vector3d::Zero(), kNeighbour_m * a3, -kNeighbour_m * a3,
                                                    kNeighbour_m * c3, -kNeighbour_m * c3};
  std::vector<Ray> up(n), sun(n * kPoints * kSunRays);
  std::vector<Eigen::Vector3d> point(n), normal(n);
  std::vector<std::uint8_t> valid(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Hit& h = ground[i];
    Eigen::Vector3d nh = h.normal_enu.cast<double>();
    if (nh.z() < 0) nh = -nh;
    valid[i] = h.hit() && IsGround(world.materials[world.triangle_material[h.primitive_id]].kind) && nh.z() > 0.99;
    point[i] = h.hit() ? Eigen::Vector3d(down[i].origin_enu - double(h.distance_m) * Eigen::Vector3d::UnitZ())
                       : cand[i].xy_enu;
    normal[i] = nh;
    const Eigen::Vector3d lifted = point[i] + kOffset_m * nh;
    up[i] = MakeRay(lifted, Eigen::Vector3d::UnitZ());
    for (int p = 0; p < kPoints; ++p) {
      for (int s = 0; s < kSunRays; ++s) sun[(i * kPoints + p) * kSunRays + s] = MakeRay(lifted + shifts[p], sun_dirs[s]);
    }
    if (!valid[i]) up[i].t_far = 0, up[i].t_near = 1;  // an empty interval: not traced
  }
  std::vector<Hit> overhead(n);
  caster.Intersect(up, overhead);
  std::vector<std::uint8_t> blocked(sun.size());
  caster.Occluded(sun, blocked);
  std::vector<Ray> centre_sun(n);
  for (std::size_t i = 0; i < n; ++i) centre_sun[i] = sun[i * kPoints * kSunRays];
  std::vector<Hit> caster_hit(n);
  caster.Intersect(centre_sun, caster_hit);

  auto is_building = [&](const Hit& h) {
    return h.hit() && ClassOf(world.materials[world.triangle_material[h.primitive_id]].kind) == GeometryClass::kBuilding;
  };
  auto make_probe = [&](std::size_t i, const std::string& name, bool sunlit) {
    LightProbe p;
    p.name = name;
    p.position_enu = point[i];
    p.normal_enu = normal[i];
    const MaterialInfo& m = world.materials[world.triangle_material[ground[i].primitive_id]];
    p.albedo_rgb = m.albedo_rgb.cast<double>();
    p.material = m.name;
    p.sunlit = sunlit;
    p.distance_to_centre_m = (point[i] - centre_enu).head<2>().norm();
    if (!sunlit) {
      const std::uint32_t tri = caster_hit[i].primitive_id;
      const auto& mesh = world.mesh;
      p.shadow_caster = tri < mesh.object_index.size() && mesh.object_index[tri] < mesh.object_ids.size()
                            ? mesh.object_ids[mesh.object_index[tri]]
                            : "building";
    }
    return p;
  };
  std::optional<std::size_t> lit, shadowed;
  for (std::size_t i = 0; i < n && !(lit && shadowed); ++i) {
    if (!valid[i] || is_building(overhead[i])) continue;
    const auto first = blocked.begin() + std::ptrdiff_t(i * kPoints * kSunRays);
    const auto last = first + kPoints * kSunRays;
    const bool all_clear = std::none_of(first, last, [](std::uint8_t v) { return v != 0; });
    const bool all_blocked = std::all_of(first, last, [](std::uint8_t v) { return v != 0; });
    if (all_clear && !lit) lit = i;
    if (all_blocked && !shadowed && is_building(caster_hit[i])) shadowed = i;
  }
  if (!lit || !shadowed) {
    std::ostringstream m;
    m << "light probes: no ground point of the street within " << kAlongHalf_m << " m along and " << kAcrossHalf_m
      << " m across the centre lies " << (!lit ? "in the sun" : "in a building's shadow");
    throw InputError(m.str());
  }
  return {make_probe(*lit, "A", true), make_probe(*shadowed, "B", false)};
}

}  // namespace skydome
