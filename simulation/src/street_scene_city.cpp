#include "skydome/simulation/street_scene_city.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "skydome/core/error.hpp"
#include "skydome/lidar/ray_caster.hpp"
#include "street_mesh_builder.hpp"

namespace skydome {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Raster {
  Eigen::Vector2d origin;  // ENU of cell (0, 0)'s corner
  double cell = 1;
  cv::Mat occupied;   // CV_8U, 255 where a building covers the cell
  cv::Mat clearance;  // CV_32F, metres to the nearest building cell

  bool Cell(const Eigen::Vector2d& p, int& col, int& row) const {
    col = static_cast<int>(std::floor((p.x() - origin.x()) / cell));
    row = static_cast<int>(std::floor((p.y() - origin.y()) / cell));
    return col >= 0 && row >= 0 && col < occupied.cols && row < occupied.rows;
  }
};

Raster RasteriseBuildings(const TriangleMesh& m, const CityPathOptions& o, std::size_t& building_triangles) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(-o.search_radius_m - 30), hi = -lo;
  Raster r;
  r.cell = o.cell_m;
  r.origin = lo;
  const int cols = static_cast<int>(std::ceil((hi.x() - lo.x()) / o.cell_m));
  const int rows = static_cast<int>(std::ceil((hi.y() - lo.y()) / o.cell_m));
  r.occupied = cv::Mat::zeros(rows, cols, CV_8U);
  building_triangles = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    if (!m.geometry_class.empty() && m.geometry_class[t] != GeometryClass::kBuilding) continue;
    std::vector<cv::Point> pts;
    bool inside = false;
    for (auto i : m.triangles[t]) {
      const Eigen::Vector2d p = (m.vertices[i].head<2>() - lo) / o.cell_m;
      inside = inside || (p.x() >= 0 && p.y() >= 0 && p.x() < cols && p.y() < rows);
      pts.emplace_back(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
    }
    if (!inside) continue;
    ++building_triangles;
    cv::fillConvexPoly(r.occupied, pts, cv::Scalar(255));
  }
  cv::Mat free_cells = 255 - r.occupied;
  cv::distanceTransform(free_cells, r.clearance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  r.clearance *= o.cell_m;
  return r;
}

bool Open(const Raster& r, const Eigen::Vector2d& p, const CityPathOptions& o, double& clearance) {
  int c = 0, w = 0;
  if (!r.Cell(p, c, w)) return false;
  clearance = r.clearance.at<float>(w, c);
  return clearance >= o.min_clearance_m && clearance <= o.max_clearance_m;
}

/// Length of the open run from p along +dir (step: half a cell), at most `limit`.
double Run(const Raster& r, const Eigen::Vector2d& p, const Eigen::Vector2d& dir, double limit,
           const CityPathOptions& o, double& clearance_sum, int& samples) {
  const double step = 0.5 * r.cell;
  double s = 0, c = 0;
  while (s + step <= limit && Open(r, p + (s + step) * dir, o, c)) {
    s += step;
    clearance_sum += c;
    ++samples;
  }
  return s;
}

/// A street has buildings on both sides: from p, perpendicular to dir, a building within `reach`
/// either way.
bool FlankedBothSides(const Raster& r, const Eigen::Vector2d& p, const Eigen::Vector2d& dir, double reach) {
  const Eigen::Vector2d side(dir.y(), -dir.x());
  for (const double sign : {-1.0, 1.0}) {
    bool found = false;
    for (double s = 0; s <= reach && !found; s += 0.5 * r.cell) {
      int c = 0, w = 0;
      if (!r.Cell(p + sign * s * side, c, w)) break;
      found = r.occupied.at<std::uint8_t>(w, c) != 0;
    }
    if (!found) return false;
  }
  return true;
}

/// The ground under the path: the median of the lowest heights of the buildings within 50 m of
/// its middle (a model's terrain is not flat; one plane is the simplification of this world).
double GroundNear(const TriangleMesh& city, const CityPath& path) {
  const double h = path.heading_deg * kDeg;
  const Eigen::Vector2d mid =
      path.start_enu.head<2>() + 0.5 * path.length_m * Eigen::Vector2d(std::sin(h), std::cos(h));
  std::vector<double> lowest(std::max<std::size_t>(1, city.object_ids.size()), std::numeric_limits<double>::infinity());
  std::vector<bool> near(lowest.size(), false);
  for (std::size_t t = 0; t < city.triangle_count(); ++t) {
    if (!city.geometry_class.empty() && city.geometry_class[t] != GeometryClass::kBuilding) continue;
    const std::size_t object = t < city.object_index.size() ? city.object_index[t] : 0;
    for (auto i : city.triangles[t]) {
      lowest.at(object) = std::min(lowest[object], city.vertices[i].z());
      near[object] = near[object] || (city.vertices[i].head<2>() - mid).norm() < 50.0;
    }
  }
  std::vector<double> heights;
  for (std::size_t k = 0; k < lowest.size(); ++k)
    if (near[k] && std::isfinite(lowest[k])) heights.push_back(lowest[k]);
  if (heights.empty()) return 0.0;
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  return heights[heights.size() / 2];
}

}  // namespace

void CityPathOptions::Check() const {
  for (double v : {cell_m, min_clearance_m, max_clearance_m, max_length_m, min_length_m, search_radius_m})
    if (!std::isfinite(v) || v <= 0) throw InputError("city path options: every value must be finite and > 0");
  if (max_clearance_m <= min_clearance_m)
    throw InputError("city path option 'max_clearance_m': must exceed min_clearance_m");
  if (search_radius_m / cell_m > 5000) throw InputError("city path option 'cell_m': too small for the search radius");
}

CityPath FindCityPath(const TriangleMesh& city, const CityPathOptions& o) {
  o.Check();
  std::size_t building_triangles = 0;
  const Raster r = RasteriseBuildings(city, o, building_triangles);
  if (building_triangles == 0)
    throw InputError("city model: no building within " + std::to_string(o.search_radius_m) +
                     " m of the origin (no street to drive along: check the origin and the model's crs)");
  CityPath best;
  double best_score = -1;
  const double stride = 4.0;
  for (double y = -o.search_radius_m; y <= o.search_radius_m; y += stride) {
    for (double x = -o.search_radius_m; x <= o.search_radius_m; x += stride) {
      const Eigen::Vector2d p(x, y);
      double c0 = 0;
      if (p.norm() > o.search_radius_m || !Open(r, p, o, c0)) continue;
      for (int a = 0; a < 36; ++a) {  // 0..175 deg: both ways along each line
        const double h = 5.0 * a * kDeg;
        const Eigen::Vector2d dir(std::sin(h), std::cos(h));
        double sum = c0;
        int n = 1;
        const double ahead = Run(r, p, dir, o.max_length_m, o, sum, n);
        const double back = Run(r, p, -dir, o.max_length_m - ahead, o, sum, n);
        const double length = ahead + back;
        // Longest first; among equals, the widest gap between the buildings.
        const double score = length + 1e-3 * sum / n;
        const Eigen::Vector2d start = p - back * dir;
        if (score > best_score && FlankedBothSides(r, start + 0.5 * length * dir, dir, o.max_clearance_m + 5.0)) {
          best_score = score;
          best.start_enu = Eigen::Vector3d(start.x(), start.y(), 0);
          best.heading_deg = 5.0 * a;
          best.length_m = length;
          best.mean_clearance_m = sum / n;
        }
      }
    }
  }
  if (best.length_m < o.min_length_m)
    throw InputError("city model: no open street of " + std::to_string(o.min_length_m) +
                     " m between buildings near the origin");
  best.start_enu.z() = GroundNear(city, best);
  return best;
}

StreetScene SceneFromCityMesh(const TriangleMesh& city, double ground_z_m) {
  StreetScene scene;
  scene.options.trees = scene.options.cars = scene.options.lamp_posts = scene.options.cables = 0;
  scene.options.crane = false;
  StreetMeshBuilder builder(scene);
  const std::uint16_t wall = builder.Material("city_wall", MaterialKind::kWall, Eigen::Vector3f::Constant(0.4f));
  const std::uint16_t roof = builder.Material("city_roof", MaterialKind::kRoof, Eigen::Vector3f(0.35f, 0.2f, 0.15f));
  const std::uint16_t ground =
      builder.Material("city_ground", MaterialKind::kSidewalk, Eigen::Vector3f::Constant(0.2f));
  std::vector<std::uint32_t> objects;
  for (const auto& id : city.object_ids) objects.push_back(builder.Object(id));
  if (objects.empty()) objects.push_back(builder.Object("city"));
  Eigen::AlignedBox3d box;
  for (std::size_t t = 0; t < city.triangle_count(); ++t) {
    if (!city.geometry_class.empty() && city.geometry_class[t] != GeometryClass::kBuilding) continue;
    const auto& tri = city.triangles[t];
    for (auto i : tri) box.extend(city.vertices[i]);
    const bool is_roof = !city.surface.empty() && city.surface[t] == SurfaceKind::kRoof;
    if (!city.surface.empty() && city.surface[t] == SurfaceKind::kGround) continue;  // under the ground plane
    const std::uint32_t object = t < city.object_index.size() ? objects.at(city.object_index[t]) : objects[0];
    builder.Triangle(city.vertices[tri[0]], city.vertices[tri[1]], city.vertices[tri[2]], is_roof ? roof : wall,
                     object);
  }
  if (box.isEmpty()) throw InputError("city model: no building triangles");
  const std::uint32_t g = builder.Object("ground");
  const Eigen::Vector3d lo = box.min() - Eigen::Vector3d::Constant(100),
                        hi = box.max() + Eigen::Vector3d::Constant(100);
  builder.Quad({lo.x(), lo.y(), ground_z_m}, {hi.x(), lo.y(), ground_z_m}, {hi.x(), hi.y(), ground_z_m},
               {lo.x(), hi.y(), ground_z_m}, ground, g);
  return scene;
}

double CityInsideShare(const RayScene& scene, const Eigen::Vector3d& point_enu, int rays) {
  if (!point_enu.allFinite()) throw InputError("CityInsideShare: the point is not finite");
  if (rays < 1) throw InputError("CityInsideShare: rays must be >= 1, is " + std::to_string(rays));
  constexpr int kMaxCrossings = 64;  // a ray through more surfaces is cut short (and counted as it stands)
  constexpr float kStep_m = 1e-3f;   // past a surface just met: a coincident twin counts as one
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double sin_min = std::sin(50.0 * kDeg);
  std::vector<Ray> batch(static_cast<std::size_t>(rays));
  for (int i = 0; i < rays; ++i) {
    // Equal solid angle per ray over the cap above 50 deg of elevation.
    const double z = sin_min + (1.0 - sin_min) * (i + 0.5) / rays;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i;
    batch[i].origin_enu = point_enu;
    batch[i].direction = Eigen::Vector3f(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
  }
  std::vector<int> crossings(batch.size(), 0);
  std::vector<std::size_t> live(batch.size());
  for (std::size_t i = 0; i < live.size(); ++i) live[i] = i;
  RayCasterOptions options;
  options.threads = 1;  // a few dozen rays, a few rounds
  const RayCaster caster(scene, options);
  for (int round = 0; round < kMaxCrossings && !live.empty(); ++round) {
    std::vector<Ray> now;
    for (const std::size_t i : live) now.push_back(batch[i]);
    std::vector<Hit> hits(now.size());
    caster.Intersect(now, hits);
    std::vector<std::size_t> next;
    for (std::size_t k = 0; k < live.size(); ++k) {
      if (!hits[k].hit()) continue;
      const std::size_t i = live[k];
      ++crossings[i];
      batch[i].t_near = hits[k].distance_m + kStep_m;
      next.push_back(i);
    }
    live = std::move(next);
  }
  int odd = 0;
  for (const int c : crossings) odd += c % 2;
  return double(odd) / rays;
}

}  // namespace skydome
