#include "skydome/fusion/geometry_scene.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "skydome/core/error.hpp"
#include "skydome/lidar/point_thinning.hpp"

namespace skydome {

std::string ToString(GeometrySources sources) {
  switch (sources) {
    case GeometrySources::kLidar: return "lidar";
    case GeometrySources::kCity: return "city";
    case GeometrySources::kBoth: break;
  }
  return "both";
}

GeometrySources ParseGeometrySources(const std::string& text, const std::string& where) {
  if (text == "lidar") return GeometrySources::kLidar;
  if (text == "city") return GeometrySources::kCity;
  if (text == "both") return GeometrySources::kBoth;
  throw InputError(where + ": expected lidar, city or both, got '" + text + "'");
}

double LidarHeightGrid::MaxZWithin(const Eigen::Vector2d& xy, double radius_m) const {
  double best = -std::numeric_limits<double>::infinity();
  if (nx == 0 || ny == 0) return best;
  const int x0 = std::max(0, static_cast<int>(Floor(InCells(xy.x() - radius_m - min_xy.x()))));
  const int x1 = std::min(nx - 1, static_cast<int>(Floor(InCells(xy.x() + radius_m - min_xy.x()))));
  const int y0 = std::max(0, static_cast<int>(Floor(InCells(xy.y() - radius_m - min_xy.y()))));
  const int y1 = std::min(ny - 1, static_cast<int>(Floor(InCells(xy.y() + radius_m - min_xy.y()))));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      // The cell's nearest point to xy decides whether it lies within the radius.
      const Eigen::Vector2d lo = min_xy + Eigen::Vector2d(x, y) * cell_m;
      const Eigen::Vector2d nearest = xy.cwiseMax(lo).cwiseMin(lo + Eigen::Vector2d::Constant(cell_m));
      if ((nearest - xy).norm() > radius_m) continue;
      best = std::max(best, static_cast<double>(max_z[static_cast<std::size_t>(y) * nx + x]));
    }
  }
  return best;
}

double LidarHeightGrid::EmptyRadiusAt(const Eigen::Vector2d& xy) const {
  if (nx == 0 || ny == 0 || empty_reach_cells.size() != max_z.size()) return 0.0;
  const double margin = 1e-3 * cell_m;  // far above the rounding of xy and of MaxZAt's floor
  const Eigen::Vector2d max_xy = min_xy + Eigen::Vector2d(nx, ny) * cell_m;
  const double outside = std::max({min_xy.x() - xy.x(), xy.x() - max_xy.x(), min_xy.y() - xy.y(), xy.y() - max_xy.y()});
  if (outside > 0) return std::max(0.0, outside - margin);
  const double fx = Floor(InCells(xy.x() - min_xy.x())), fy = Floor(InCells(xy.y() - min_xy.y()));
  if (fx < 0 || fy < 0 || fx >= nx || fy >= ny) return 0.0;  // on the border: no leap
  const int d = empty_reach_cells[static_cast<std::size_t>(fy) * nx + static_cast<std::size_t>(fx)];
  // A point less than (d - 1) cells away lies at most d - 1 cells over in x and in y.
  return d <= 1 ? 0.0 : std::max(0.0, (d - 1) * cell_m - margin);
}

void LidarHeightGrid::IndexEmptyCells() {
  constexpr int kFar = std::numeric_limits<std::uint16_t>::max();
  empty_reach_cells.assign(max_z.size(), kFar);
  if (nx == 0 || ny == 0) return;
  auto at = [&](int x, int y) -> std::uint16_t& { return empty_reach_cells[static_cast<std::size_t>(y) * nx + x]; };
  auto relax = [&](int x, int y, int qx, int qy) {
    if (qx < 0 || qy < 0 || qx >= nx || qy >= ny) return;
    at(x, y) = static_cast<std::uint16_t>(std::min<int>(at(x, y), std::min(kFar, at(qx, qy) + 1)));
  };
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      if (std::isfinite(max_z[static_cast<std::size_t>(y) * nx + x])) at(x, y) = 0;
      relax(x, y, x - 1, y);
      relax(x, y, x - 1, y - 1);
      relax(x, y, x, y - 1);
      relax(x, y, x + 1, y - 1);
    }
  }
  for (int y = ny - 1; y >= 0; --y) {
    for (int x = nx - 1; x >= 0; --x) {
      relax(x, y, x + 1, y);
      relax(x, y, x + 1, y + 1);
      relax(x, y, x, y + 1);
      relax(x, y, x - 1, y + 1);
    }
  }
}

namespace {

LidarHeightGrid MakeHeightGrid(const std::vector<Eigen::Vector3d>& solid_points, double cell_m) {
  LidarHeightGrid grid;
  grid.cell_m = cell_m;
  if (solid_points.empty()) return grid;
  Eigen::AlignedBox2d box;
  for (const auto& p : solid_points) box.extend(p.head<2>());
  grid.min_xy = box.min();
  grid.nx = static_cast<int>(std::floor(box.sizes().x() / grid.cell_m)) + 1;
  grid.ny = static_cast<int>(std::floor(box.sizes().y() / grid.cell_m)) + 1;
  grid.max_z.assign(static_cast<std::size_t>(grid.nx) * grid.ny, -std::numeric_limits<float>::infinity());
  for (const auto& p : solid_points) {
    const int x = std::min(grid.nx - 1, static_cast<int>((p.x() - grid.min_xy.x()) / grid.cell_m));
    const int y = std::min(grid.ny - 1, static_cast<int>((p.y() - grid.min_xy.y()) / grid.cell_m));
    float& z = grid.max_z[static_cast<std::size_t>(y) * grid.nx + x];
    z = std::max(z, static_cast<float>(p.z()));
  }
  return grid;
}

/// A city-model triangle's horizontal projection (a wall's is a segment) and its highest vertex.
struct FootprintTriangle {
  std::array<Eigen::Vector2d, 3> xy;
  double top = 0;
};

/// The closed triangle `t` (possibly flat: a segment) and the closed box [lo, hi] overlap: no
/// separating axis among the box's two and the triangle's edge normals (2-D SAT). Touching counts.
bool Overlaps(const FootprintTriangle& t, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const Eigen::Vector2d c = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector2d edge = t.xy[(e + 1) % 3] - t.xy[e];
    const Eigen::Vector2d n(-edge.y(), edge.x());
    if (n.squaredNorm() == 0.0) continue;  // a repeated vertex: the other edges decide
    double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo;
    for (const auto& v : t.xy) {
      t_lo = std::min(t_lo, n.dot(v));
      t_hi = std::max(t_hi, n.dot(v));
    }
    // The box's extent along n: its centre's projection +- the half-sizes' projections.
    const double reach = std::abs(n.x()) * half.x() + std::abs(n.y()) * half.y();
    if (n.dot(c) - reach > t_hi || n.dot(c) + reach < t_lo) return false;
  }
  return true;  // the box axes: the triangle's bounds, which the caller's cells lie within
}

/// The triangles rasterised onto `cell_m` cells, each cell keeping the highest top of those whose
/// horizontal projection touches it. Not their bounding boxes: a wall of a street that does not
/// run north-south or east-west has a box metres wide, and a roof's box covers the ground beside
/// a rotated building, where the model has nothing (a building it dropped may stand there).
LidarHeightGrid MakeFootprintGrid(const std::vector<FootprintTriangle>& triangles, double cell_m) {
  LidarHeightGrid grid;
  grid.cell_m = cell_m;
  if (triangles.empty()) return grid;
  Eigen::AlignedBox2d all;
  for (const FootprintTriangle& t : triangles) {
    for (const auto& v : t.xy) all.extend(v);
  }
  grid.min_xy = all.min();
  grid.nx = static_cast<int>(std::floor(all.sizes().x() / cell_m)) + 1;
  grid.ny = static_cast<int>(std::floor(all.sizes().y() / cell_m)) + 1;
  grid.max_z.assign(static_cast<std::size_t>(grid.nx) * grid.ny, -std::numeric_limits<float>::infinity());
  for (const FootprintTriangle& t : triangles) {
    Eigen::AlignedBox2d box;
    for (const auto& v : t.xy) box.extend(v);
    const int x0 = static_cast<int>((box.min().x() - grid.min_xy.x()) / cell_m);
    const int y0 = static_cast<int>((box.min().y() - grid.min_xy.y()) / cell_m);
    const int x1 = std::min(grid.nx - 1, static_cast<int>((box.max().x() - grid.min_xy.x()) / cell_m));
    const int y1 = std::min(grid.ny - 1, static_cast<int>((box.max().y() - grid.min_xy.y()) / cell_m));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d lo = grid.min_xy + cell_m * Eigen::Vector2d(x, y);
        if (!Overlaps(t, lo, lo + Eigen::Vector2d::Constant(cell_m))) continue;
        float& z = grid.max_z[static_cast<std::size_t>(y) * grid.nx + x];
        z = std::max(z, static_cast<float>(t.top));
      }
    }
  }
  return grid;
}

bool Selected(GeometrySource::Type type, GeometrySources sources) {
  if (sources == GeometrySources::kBoth) return true;
  return (type == GeometrySource::Type::kPointCloud) == (sources == GeometrySources::kLidar);
}

struct Loader {
  const SegmentGeometryOptions& options;
  const EnuFrame frame;
  SegmentGeometry& out;
  std::vector<Eigen::Vector3d> solid_points;
  std::vector<Eigen::Vector3d> building_points;
  std::vector<FootprintTriangle> city_triangles;

  void AddCloud(const GeometrySource& source) {
    std::vector<std::string> warnings;
    PointCloud cloud = LoadPointCloudEnu(source.path.string(), source.crs, source.height_offset_m, frame,
                                         &warnings, options.enu);
    AddCloud(cloud, source.path.string());
    for (auto& w : warnings) out.warnings.push_back(std::move(w));
  }

  void AddCloud(const PointCloud& read, const std::string& name) {
    std::vector<std::string> warnings;
    if (read.size() == 0) throw InputError(name + ": the point cloud holds no points");
    std::optional<PointCloud> thinned;
    if (options.lidar_voxel_m > 0) thinned = ThinToVoxels(read, options.lidar_voxel_m, name);
    const PointCloud& cloud = thinned ? *thinned : read;
    if (cloud.dropped_non_finite > 0) {
      warnings.push_back(name + ": " + std::to_string(cloud.dropped_non_finite) +
                         " points with non-finite coordinates dropped");
    }
    PointDiscs discs = MakePointDiscs(cloud, options.discs, name, options.cast_rays ? &*options.cast_rays : nullptr);
    AddPointDiscs(out.scene, discs, name);
    // Room for every point: pages that stay unused are never touched, regrowth copies them all.
    solid_points.reserve(solid_points.size() + cloud.size());
    building_points.reserve(building_points.size() + cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const GeometryClass c = discs.classes[i];
      if (c != GeometryClass::kVegetation) solid_points.push_back(cloud.xyz[i]);
      // Walls for the volume rule: building points; unclassified ones only when the cloud has no
      // classes at all (LAS class 1 holds cars, posts and cables, which are no walls).
      if (c == GeometryClass::kBuilding || (c == GeometryClass::kUnknown && !cloud.has_classes())) {
        building_points.push_back(cloud.xyz[i]);
      }
    }
    out.points += cloud.size();
    out.points_read += read.size();
    out.points_unreached += discs.unreached_points;
    out.discs_oriented += discs.oriented_centres_enu.size();
    out.discs_facing += discs.facing_centres_enu.size();
    out.thin_points += discs.thin_points;
    out.thin_discs += discs.thin_discs;
    out.median_spacing_m = discs.median_spacing_m;
    out.has_lidar = true;
    for (auto& w : warnings) out.warnings.push_back(std::move(w));
  }

  void AddMesh(const GeometrySource& source) {
    std::vector<std::string> warnings;
    TriangleMesh mesh = LoadMeshEnu(source.path.string(), source.crs, source.height_offset_m, frame, &warnings,
                                    options.enu);
    AddMesh(mesh, source.path.string());
    for (auto& w : warnings) out.warnings.push_back(std::move(w));
  }

  void AddMesh(const TriangleMesh& mesh, const std::string& name) {
    std::vector<std::string> warnings;
    if (mesh.triangle_count() == 0) {
      throw InputError(name + ": the mesh holds no usable triangles" +
                       (mesh.dropped_degenerate > 0
                            ? " (" + std::to_string(mesh.dropped_degenerate) + " degenerate ones dropped)"
                            : std::string(" (no geometry)")));
    }
    if (mesh.dropped_degenerate > 0) {
      warnings.push_back(name + ": " + std::to_string(mesh.dropped_degenerate) +
                         " degenerate triangles dropped");
    }
    // A mesh is a city model: buildings unless it says otherwise.
    out.scene.AddMesh(mesh, GeometryClass::kBuilding, name);
    for (const auto& v : mesh.vertices) out.city_bounds_enu.extend(v);
    for (const auto& t : mesh.triangles) {
      FootprintTriangle f;
      f.top = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& v = mesh.vertices[t[k]];
        f.xy[k] = v.head<2>();
        f.top = std::max(f.top, v.z());
      }
      city_triangles.push_back(f);
    }
    out.triangles += mesh.triangle_count();
    out.has_city = true;
    for (auto& w : warnings) out.warnings.push_back(std::move(w));
  }
};

void CheckOptions(const SegmentGeometryOptions& options) {
  options.discs.Check();
  // The voxel checked before any source is read: a bad value must not pass as a bad source.
  ThinToVoxels(PointCloud{}, options.lidar_voxel_m, "SegmentGeometryOptions.lidar_voxel_m");
  if (!(options.wall_hull_margin_m >= 0 && options.wall_hull_margin_m <= 1)) {
    throw InputError("SegmentGeometryOptions.wall_hull_margin_m: " + std::to_string(options.wall_hull_margin_m) +
                     " m is outside 0..1");
  }
}

void Finish(SegmentGeometry& out, const Loader& loader, const SegmentGeometryOptions& options,
            std::chrono::steady_clock::time_point start) {
  // Which geometry came from a point cloud, by its kind (robust to a source that failed halfway).
  for (std::uint32_t id = 0; id < out.scene.geometry_count(); ++id) {
    out.is_lidar.push_back(out.scene.geometry_kind(id) != SceneGeometryKind::kTriangles ? 1 : 0);
  }

  out.lidar_heights = MakeHeightGrid(loader.solid_points, 5.0);
  out.building_heights = MakeHeightGrid(loader.building_points, 1.0);
  out.building_heights.IndexEmptyCells();
  out.building_hulls = MakeWallHulls(out.building_heights, loader.building_points, options.wall_hull_margin_m);
  out.city_heights = MakeFootprintGrid(loader.city_triangles, 1.0);
  out.scene.Commit();
  out.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

SegmentGeometry LoadSegmentGeometry(const SegmentManifest& manifest, const SegmentGeometryOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CheckOptions(options);
  SegmentGeometry out;
  out.scene = RayScene(RaySceneOptions{.local_origin_enu = Eigen::Vector3d::Zero(),
                                       .build_threads = options.build_threads});
  Loader loader{options, EnuFrame(manifest.origin), out, {}, {}, {}};
  for (const GeometrySource& source : manifest.geometry) {
    if (!Selected(source.type, options.sources)) continue;
    // A failed source must leave no half-added geometry behind: check it before the scene
    // takes it (each Add* validates everything before attaching).
    try {
      if (source.type == GeometrySource::Type::kPointCloud) {
        loader.AddCloud(source);
      } else {
        loader.AddMesh(source);
      }
      out.sources_used.push_back(source.file);
    } catch (const InputError& e) {
      if (options.required) throw;
      out.warnings.push_back(std::string("geometry source skipped, masks go on without it: ") + e.what());
    }
  }
  Finish(out, loader, options, start);
  return out;
}

SegmentGeometry MakeSegmentGeometry(const std::vector<TriangleMesh>& meshes_enu,
                                    const std::vector<PointCloud>& clouds_enu,
                                    const SegmentGeometryOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CheckOptions(options);
  SegmentGeometry out;
  out.scene = RayScene(RaySceneOptions{.local_origin_enu = Eigen::Vector3d::Zero(),
                                       .build_threads = options.build_threads});
  Loader loader{options, EnuFrame(Geodetic{}), out, {}, {}, {}};
  if (options.sources != GeometrySources::kLidar) {
    for (std::size_t i = 0; i < meshes_enu.size(); ++i) loader.AddMesh(meshes_enu[i], "mesh " + std::to_string(i));
  }
  if (options.sources != GeometrySources::kCity) {
    for (std::size_t i = 0; i < clouds_enu.size(); ++i) {
      loader.AddCloud(clouds_enu[i], "point cloud " + std::to_string(i));
    }
  }
  Finish(out, loader, options, start);
  return out;
}

}  // namespace skydome
