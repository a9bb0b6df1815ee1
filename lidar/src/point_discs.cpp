// Discs from points: k-nearest neighbours by PCL's KdTreeFLANN, normals and curvature by PCL's
// covariance plane fit (the maths of pcl::NormalEstimation, run here per point in a TBB loop so
// the result is written by index and does not depend on the thread count; the points are
// visited in Morton order for the caches, which changes no result).
#include "skydome/lidar/point_discs.hpp"

// KdTreeFLANN compiled here rather than taken from libpcl_kdtree: the same FLANN search, but
// without the OpenMP parallel region (of one thread) that the library enters on every query,
// which cost more than a microsecond per point (this file is not built with OpenMP).
#define PCL_NO_PRECOMPILE
#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <utility>

#include "skydome/core/error.hpp"
#include "skydome/core/huge_pages.hpp"
#include "skydome/lidar/ray_scene.hpp"

namespace skydome {

void PointDiscOptions::Check() const {
  auto fail = [](const std::string& field, double v) {
    throw InputError("PointDiscOptions." + field + " out of range: " + std::to_string(v));
  };
  if (spacing_neighbours < 1 || spacing_neighbours > 64) fail("spacing_neighbours", spacing_neighbours);
  if (normal_neighbours < 3 || normal_neighbours > 128) fail("normal_neighbours", normal_neighbours);
  if (!(radius_factor > 0.0) || !std::isfinite(radius_factor)) fail("radius_factor", radius_factor);
  if (!(min_radius_m > 0.0) || !std::isfinite(min_radius_m)) fail("min_radius_m", min_radius_m);
  if (!(max_radius_m >= min_radius_m) || !std::isfinite(max_radius_m)) fail("max_radius_m", max_radius_m);
  if (!(max_planar_curvature >= 0.0) || max_planar_curvature > 1.0 / 3.0) {
    fail("max_planar_curvature", max_planar_curvature);
  }
  if (!(min_planar_spread >= 0.0) || min_planar_spread > 1.0) fail("min_planar_spread", min_planar_spread);
  if (!(vegetation_min_scattering > 0.0) || vegetation_min_scattering > 1.0) {
    fail("vegetation_min_scattering", vegetation_min_scattering);
  }
  if (!(vegetation_max_radius_m > 0.0) || !std::isfinite(vegetation_max_radius_m)) {
    fail("vegetation_max_radius_m", vegetation_max_radius_m);
  }
  if (!(thin_max_spread >= 0.0) || thin_max_spread > 1.0) fail("thin_max_spread", thin_max_spread);
  if (!(thin_radius_factor > 0.0) || !std::isfinite(thin_radius_factor)) fail("thin_radius_factor", thin_radius_factor);
}

namespace {

template <class T>
void AssignOnHugePages(std::vector<T>& v, std::size_t n, const T& value) {
  ReserveOnHugePages(v, n);
  v.assign(n, value);
}

struct LocalShape {
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  float curvature = 1.0f / 3.0f;  // lambda3 / sum: 0 on a plane, 1/3 for an isotropic blob
  float scattering = 1.0f;        // lambda3 / lambda1
  float spread = 0.0f;            // lambda2 / lambda1: 0 on a line
  bool valid = false;
};

LocalShape ShapeOf(const pcl::PointCloud<pcl::PointXYZ>& cloud, const pcl::Indices& neighbours) {
  LocalShape shape;
  if (neighbours.size() < 3) return shape;
  EIGEN_ALIGN16 Eigen::Matrix3f covariance;
  Eigen::Vector4f centroid;
  if (pcl::computeMeanAndCovarianceMatrix(cloud, neighbours, covariance, centroid) < 3) return shape;
  Eigen::Vector3f lambdas;  // ascending
  pcl::eigen33(covariance, lambdas);
  float nx = 0, ny = 0, nz = 0, curvature = 0;
  pcl::solvePlaneParameters(covariance, nx, ny, nz, curvature);
  const float l1 = lambdas[2];
  if (!(l1 > 0.0f) || !std::isfinite(nx)) return shape;
  shape.normal = Eigen::Vector3f(nx, ny, nz).normalized();
  shape.curvature = curvature;
  shape.scattering = std::max(0.0f, lambdas[0]) / l1;
  shape.spread = std::max(0.0f, lambdas[1]) / l1;
  shape.valid = shape.normal.allFinite();
  return shape;
}

bool MayBeThin(GeometryClass cls) {
  // A lone scan line on a wall or the ground is a line too; the grid and the volume rule close those.
  return cls != GeometryClass::kBuilding && cls != GeometryClass::kGround && cls != GeometryClass::kVegetation;
}

/// A neighbourhood as a line: its centroid, direction (the largest principal axis) and spread
/// across it, in double and two passes: a cable's variance along it is 10^4 times that across
/// it, which the single-pass float covariance and the closed-form 3x3 solver do not resolve.
struct LineFit {
  Eigen::Vector3d centroid_enu = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  double spread = 1.0;          // lambda2 / lambda1: 0 on a line
  double across_sigma_m = 0.0;  // sqrt(lambda2)
  bool valid = false;
};

LineFit FitLine(const std::vector<Eigen::Vector3d>& xyz, std::span<const std::size_t> members) {
  LineFit fit;
  if (members.size() < 3) return fit;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i : members) mean += xyz[i];
  mean /= static_cast<double>(members.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i : members) {
    const Eigen::Vector3d d = xyz[i] - mean;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(members.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success) return fit;
  const Eigen::Vector3d lambdas = solver.eigenvalues();  // ascending
  if (!(lambdas[2] > 0.0)) return fit;
  fit.centroid_enu = mean;
  fit.axis = solver.eigenvectors().col(2).normalized();
  fit.spread = std::max(0.0, lambdas[1]) / lambdas[2];
  fit.across_sigma_m = std::sqrt(std::max(0.0, lambdas[1]));
  fit.valid = fit.axis.allFinite() && std::isfinite(fit.spread);
  return fit;
}

bool IsThin(const LineFit& line, GeometryClass cls, const PointDiscOptions& o) {
  return o.thin_structures && line.valid && MayBeThin(cls) && line.spread < o.thin_max_spread;
}

/// A thin point as a chain of view-facing discs of radius `r` on its neighbourhood's line (the
/// point projected onto it, not the point: a post's points lie on its surface, a from the axis),
/// from -half_length to +half_length along it, one every r at most: consecutive discs overlap, so
/// the chain blocks every ray within r sqrt(3) / 2 of the line (between two centres r apart a ray
/// passes r / 2 from each along the line) and none beyond r.
void AddThinChain(PointDiscs& out, const Eigen::Vector3d& p, const LineFit& line, double half_length, double r,
                  GeometryClass cls) {
  const Eigen::Vector3d on_line = line.centroid_enu + (p - line.centroid_enu).dot(line.axis) * line.axis;
  const int gaps = std::max(1, static_cast<int>(std::ceil(2.0 * half_length / r)));
  for (int j = 0; j <= gaps; ++j) {
    const double t = -half_length + 2.0 * half_length * j / gaps;
    out.thin_centres_enu.push_back(on_line + t * line.axis);
    out.thin_radii_m.push_back(static_cast<float>(r));
    out.thin_classes.push_back(cls);
  }
  out.thin_discs += static_cast<std::size_t>(gaps) + 1;
}

/// Line fits of some of the points: fits[r] is point points[r]'s (ascending), or, with `all`,
/// fits[i] is point i's. Only the points that may be thin get one: a fit per point of the cloud
/// (72 bytes) would be most of the memory the discs touch.
struct PointLines {
  std::vector<std::uint32_t> points;
  std::vector<LineFit> fits;
  bool all = false;

  /// Where the points from `i` on begin in `points` (for a walk in ascending order).
  std::size_t CursorAt(std::size_t i) const {
    return static_cast<std::size_t>(std::lower_bound(points.begin(), points.end(), i) - points.begin());
  }
  /// Point i's fit or nullptr; i ascending from the CursorAt that gave `cursor`.
  const LineFit* Of(std::size_t i, std::size_t& cursor) const {
    if (all) return i < fits.size() ? &fits[i] : nullptr;
    while (cursor < points.size() && points[cursor] < i) ++cursor;
    return cursor < points.size() && points[cursor] == i ? &fits[cursor] : nullptr;
  }
};

/// Each candidate point's neighbourhood as a line, among the candidates only (the points that
/// may be thin structures): a cable's nearest points in the whole cloud are the facades it hangs
/// from, a post's the ground at its foot, and a line among them is not a line any more. Others
/// get no fit (fewer than 3 candidates: none gets one).
PointLines LinesAmongCandidates(const PointCloud& cloud, const pcl::PointCloud<pcl::PointXYZ>& local, int neighbours) {
  PointLines lines;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (MayBeThin(GeometryClassFromLasCode(cloud.las_class[i]))) lines.points.push_back(static_cast<std::uint32_t>(i));
  }
  const std::vector<std::uint32_t>& index = lines.points;
  if (index.size() < 3) {
    lines.points.clear();
    return lines;
  }
  lines.fits.resize(index.size());
  auto subset = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  subset->resize(index.size());
  for (std::size_t j = 0; j < index.size(); ++j) (*subset)[j] = local[index[j]];
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setSortedResults(true);
  tree.setInputCloud(subset);
  const int k = std::min<int>(neighbours, static_cast<int>(index.size()));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, index.size(), 1024), [&](const auto& range) {
    pcl::Indices found;
    std::vector<float> sq_distances;
    std::vector<std::size_t> members;
    for (std::size_t j = range.begin(); j != range.end(); ++j) {
      tree.nearestKSearch((*subset)[j], k, found, sq_distances);
      members.clear();
      for (const auto f : found) members.push_back(index[static_cast<std::size_t>(f)]);
      lines.fits[j] = FitLine(cloud.xyz, members);
    }
  });
  return lines;
}

std::size_t FirstNonFinite(const std::vector<Eigen::Vector3d>& xyz) {
  std::atomic<std::size_t> first{xyz.size()};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, xyz.size(), 65536), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      if (xyz[i].allFinite()) continue;
      std::size_t seen = first.load();
      while (i < seen && !first.compare_exchange_weak(seen, i)) {
      }
      return;  // the rest of this range comes later
    }
  });
  return first.load();
}

Eigen::AlignedBox3d BoundsOf(const std::vector<Eigen::Vector3d>& xyz) {
  // min and max are exact, so the split over threads does not show in the result.
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, xyz.size(), 65536), Eigen::AlignedBox3d(),
      [&](const auto& range, Eigen::AlignedBox3d box) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) box.extend(xyz[i]);
        return box;
      },
      [](Eigen::AlignedBox3d a, const Eigen::AlignedBox3d& b) { return a.extend(b); });
}

/// The 21 low bits of v spread to every third bit (bit k to bit 3k).
std::uint64_t SpreadBits21(std::uint64_t v) {
  v &= 0x1FFFFF;
  v = (v | v << 32) & 0x1F00000000FFFFull;
  v = (v | v << 16) & 0x1F0000FF0000FFull;
  v = (v | v << 8) & 0x100F00F00F00F00Full;
  v = (v | v << 4) & 0x10C30C30C30C30C3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

/// Point indices along the Z-order (Morton) curve over `box`, 2^21 steps per axis; ties (one
/// cell) in index order, so the order is one whatever the threads.
std::vector<std::uint32_t> MortonOrder(const std::vector<Eigen::Vector3d>& xyz, const Eigen::AlignedBox3d& box) {
  const Eigen::Vector3d size = box.sizes().cwiseMax(1e-9);
  const Eigen::Vector3d steps = Eigen::Vector3d::Constant(double((1 << 21) - 1)).cwiseQuotient(size);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  ReserveOnHugePages(keyed, xyz.size());
  keyed.resize(xyz.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, xyz.size(), 16384), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const Eigen::Vector3d c = (xyz[i] - box.min()).cwiseProduct(steps);
      const auto cell = [&](int a) { return static_cast<std::uint64_t>(std::clamp(c[a], 0.0, double((1 << 21) - 1))); };
      keyed[i] = {SpreadBits21(cell(0)) | SpreadBits21(cell(1)) << 1 | SpreadBits21(cell(2)) << 2,
                  static_cast<std::uint32_t>(i)};
    }
  });
  tbb::parallel_sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order;
  ReserveOnHugePages(order, xyz.size());
  order.resize(xyz.size());
  for (std::size_t r = 0; r < keyed.size(); ++r) order[r] = keyed[r].second;
  return order;
}

// float discs in the BVH, float ray directions: a centimetre of slack against their rounding.
constexpr double kReachSlackM = 0.01;

double DiscTop(const Eigen::Vector3d& p_enu, double extent_m) { return p_enu.z() + extent_m + kReachSlackM; }

/// Whether rays may dip below the horizontal at all, and how steeply (height per metre, <= 0).
bool RaysMayGoAnywhere(const CastRays& cast) { return !(cast.min_elevation_rad > -0.5 * std::numbers::pi + 1e-9); }
double Dip(const CastRays& cast) { return std::min(0.0, std::tan(cast.min_elevation_rad)); }

/// Per point, 1 where a cast ray may meet its disc. A thin structure's chain runs along its
/// neighbours' line, farther than its radius from the point, so candidates always count as
/// reached; the others' discs lie within max_radius_m of them. CanReach loops over every
/// origin; two bounds from the lowest origin and the circle around them all decide most points
/// without the loop (a long trajectory has hundreds of images), with the same answers.
std::vector<std::uint8_t> ReachedPoints(const PointCloud& cloud, const PointDiscOptions& options,
                                        const CastRays& cast) {
  std::vector<std::uint8_t> reached(cloud.size(), 1);
  if (RaysMayGoAnywhere(cast)) return reached;
  if (cast.origins_enu.empty()) return std::vector<std::uint8_t>(cloud.size(), 0);
  double z_low = std::numeric_limits<double>::infinity();
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector3d& c : cast.origins_enu) {
    z_low = std::min(z_low, c.z());
    box.extend(c.head<2>());
  }
  const Eigen::Vector2d centre = box.center();
  const double spread_m = 0.5 * box.diagonal().norm();  // every origin within it of the centre
  const double dip = Dip(cast);
  const double extent = options.max_radius_m;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cloud.size(), 16384), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      if (options.thin_structures && MayBeThin(GeometryClassFromLasCode(cloud.las_class[i]))) continue;
      const Eigen::Vector3d& p = cloud.xyz[i];
      const double top = DiscTop(p, extent);
      if (top >= z_low) continue;  // the lowest origin's level ray reaches it
      // Every origin's lowest ray lies above z_low + dip * (its distance + extent): no farther
      // than the centre's distance plus the spread.
      const double far_m = (p.head<2>() - centre).norm() + spread_m + extent;
      if (top < z_low + dip * far_m) {
        reached[i] = 0;
        continue;
      }
      reached[i] = cast.CanReach(p, extent) ? 1 : 0;
    }
  });
  return reached;
}

/// The points' classes and discs from [begin, end): per point into `out` by index, the disc
/// lists and the counts into `part` (appended in point order).
void ClassifyBlock(const PointCloud& cloud, const PointDiscOptions& options, bool classes_given,
                   const std::vector<LocalShape>& shapes, const PointLines& lines,
                   const std::vector<std::uint8_t>& reached, std::size_t begin, std::size_t end, PointDiscs& out,
                   PointDiscs& part) {
  std::size_t cursor = lines.CursorAt(begin);
  for (std::size_t i = begin; i < end; ++i) {
    const LocalShape& s = shapes[i];
    GeometryClass cls = GeometryClass::kUnknown;
    if (classes_given) {
      cls = GeometryClassFromLasCode(cloud.las_class[i]);
    } else if (s.valid && s.scattering >= options.vegetation_min_scattering) {
      cls = GeometryClass::kVegetation;
      ++part.vegetation_from_shape;
    }
    const LineFit* line = lines.Of(i, cursor);
    if (!reached.empty() && reached[i] == 0) {
      out.classes[i] = cls;
      ++part.unreached_points;
      continue;
    }
    double radius = std::clamp(options.radius_factor * out.spacing_m[i], options.min_radius_m,
                               options.max_radius_m);
    if (cls == GeometryClass::kVegetation) radius = std::min(radius, options.vegetation_max_radius_m);
    radius = std::max(radius, options.min_radius_m);
    out.curvature[i] = s.curvature;
    out.classes[i] = cls;
    if (line != nullptr && IsThin(*line, cls, options)) {
      const double across =
          std::clamp(options.thin_radius_factor * line->across_sigma_m, options.min_radius_m, radius);
      out.radius_m[i] = static_cast<float>(across);
      out.thin[i] = 1;
      ++part.thin_points;
      AddThinChain(part, cloud.xyz[i], *line, radius, across, cls);
      continue;
    }
    out.radius_m[i] = static_cast<float>(radius);
    const bool planar = s.valid && cls != GeometryClass::kVegetation &&
                        s.curvature <= options.max_planar_curvature && s.spread >= options.min_planar_spread;
    if (planar) {
      part.oriented_centres_enu.push_back(cloud.xyz[i]);
      part.oriented_radii_m.push_back(out.radius_m[i]);
      part.oriented_normals.push_back(s.normal);
      part.oriented_classes.push_back(cls);
    } else {
      part.facing_centres_enu.push_back(cloud.xyz[i]);
      part.facing_radii_m.push_back(out.radius_m[i]);
      part.facing_classes.push_back(cls);
    }
  }
}

template <class T>
void AppendAll(std::vector<T>& to, const std::vector<PointDiscs>& parts, std::vector<T> PointDiscs::*list) {
  std::size_t total = to.size();
  for (const PointDiscs& p : parts) total += (p.*list).size();
  if (to.empty()) ReserveOnHugePages(to, total);
  for (const PointDiscs& p : parts) to.insert(to.end(), (p.*list).begin(), (p.*list).end());
}

/// ClassifyBlock over blocks of a fixed size, in parallel, and the blocks' lists joined in block
/// order: the same lists as one loop over the points, whatever the threads.
void ClassifyPoints(const PointCloud& cloud, const PointDiscOptions& options, bool classes_given,
                    const std::vector<LocalShape>& shapes, const PointLines& lines,
                    const std::vector<std::uint8_t>& reached, PointDiscs& out) {
  constexpr std::size_t kBlock = 32768;
  const std::size_t n = cloud.size();
  std::vector<PointDiscs> parts((n + kBlock - 1) / kBlock);
  tbb::parallel_for(std::size_t{0}, parts.size(), [&](std::size_t b) {
    ClassifyBlock(cloud, options, classes_given, shapes, lines, reached, b * kBlock, std::min(n, (b + 1) * kBlock),
                  out, parts[b]);
  });
  AppendAll(out.oriented_centres_enu, parts, &PointDiscs::oriented_centres_enu);
  AppendAll(out.oriented_radii_m, parts, &PointDiscs::oriented_radii_m);
  AppendAll(out.oriented_normals, parts, &PointDiscs::oriented_normals);
  AppendAll(out.oriented_classes, parts, &PointDiscs::oriented_classes);
  AppendAll(out.facing_centres_enu, parts, &PointDiscs::facing_centres_enu);
  AppendAll(out.facing_radii_m, parts, &PointDiscs::facing_radii_m);
  AppendAll(out.facing_classes, parts, &PointDiscs::facing_classes);
  AppendAll(out.thin_centres_enu, parts, &PointDiscs::thin_centres_enu);
  AppendAll(out.thin_radii_m, parts, &PointDiscs::thin_radii_m);
  AppendAll(out.thin_classes, parts, &PointDiscs::thin_classes);
  for (const PointDiscs& p : parts) {
    out.vegetation_from_shape += p.vegetation_from_shape;
    out.unreached_points += p.unreached_points;
    out.thin_points += p.thin_points;
    out.thin_discs += p.thin_discs;
  }
}

}  // namespace

bool CastRays::CanReach(const Eigen::Vector3d& p_enu, double extent_m) const {
  if (RaysMayGoAnywhere(*this)) return true;
  const double dip = Dip(*this);
  const double top = DiscTop(p_enu, extent_m);
  for (const Eigen::Vector3d& c : origins_enu) {
    const double rho = (p_enu.head<2>() - c.head<2>()).norm() + extent_m;
    if (top >= c.z() + dip * rho) return true;
  }
  return false;
}

PointDiscs MakePointDiscs(const PointCloud& cloud, const PointDiscOptions& options, std::string_view source,
                          const CastRays* cast) {
  options.Check();
  const std::size_t n = cloud.size();
  const std::size_t bad = FirstNonFinite(cloud.xyz);
  if (bad < n) {
    throw InputError(std::string(source) + ": non-finite coordinate at point " + std::to_string(bad));
  }
  const bool classes_given = options.use_las_classes && cloud.has_classes();
  if (classes_given && cloud.las_class.size() != n) {
    throw InputError(std::string(source) + ": " + std::to_string(cloud.las_class.size()) +
                     " classification codes for " + std::to_string(n) + " points");
  }
  const std::vector<std::uint8_t> reached =
      cast != nullptr && classes_given ? ReachedPoints(cloud, options, *cast) : std::vector<std::uint8_t>{};
  const auto is_reached = [&](std::size_t i) { return reached.empty() || reached[i] != 0; };
  PointDiscs out;
  AssignOnHugePages(out.spacing_m, n, 0.0f);
  AssignOnHugePages(out.radius_m, n, static_cast<float>(options.min_radius_m));
  AssignOnHugePages(out.curvature, n, 1.0f / 3.0f);
  AssignOnHugePages(out.classes, n, GeometryClass::kUnknown);
  AssignOnHugePages(out.thin, n, std::uint8_t{0});
  if (n == 0) return out;

  // Float coordinates relative to the centre of the bounds (PCL works in float).
  const Eigen::AlignedBox3d box = BoundsOf(cloud.xyz);
  const Eigen::Vector3d centre = box.center();
  auto pcl_cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  ReserveOnHugePages(pcl_cloud->points, n);
  pcl_cloud->resize(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const Eigen::Vector3f q = (cloud.xyz[i] - centre).cast<float>();
      (*pcl_cloud)[i] = pcl::PointXYZ(q.x(), q.y(), q.z());
    }
  });

  std::vector<LocalShape> shapes;
  AssignOnHugePages(shapes, n, LocalShape{});
  // Lines of the thin-structure rule: without classes every point may be thin, and its
  // neighbours among all points are those of the search below.
  PointLines lines;
  lines.all = options.thin_structures && !classes_given && n >= 3;
  if (lines.all) {
    ReserveOnHugePages(lines.fits, n);
    lines.fits.resize(n);
  }
  if (n >= 3) {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setSortedResults(true);
    std::vector<std::uint32_t> query_order;
    // The tree (one thread in FLANN), the query order and, with LAS classes, the lines among
    // the points that may be thin (a second search, in a tree of its own) at once.
    tbb::parallel_invoke([&] { tree.setInputCloud(pcl_cloud); },
                         [&] {
                           query_order = MortonOrder(cloud.xyz, box);
                           if (!reached.empty()) std::erase_if(query_order, [&](std::uint32_t i) { return !reached[i]; });
                         },
                         [&] {
                           if (options.thin_structures && classes_given) {
                             lines = LinesAmongCandidates(cloud, *pcl_cloud, options.normal_neighbours);
                           }
                         });
    const int k_spacing = std::min<int>(options.spacing_neighbours, static_cast<int>(n) - 1);
    const int k_query = std::max(k_spacing + 1, std::min<int>(options.normal_neighbours, static_cast<int>(n)));
    // Queries in space-filling-curve order, so that neighbouring queries walk the same tree
    // nodes and points while they are in cache; each query's result is its own (the tree does
    // not change), written by index: the same discs as in cloud order.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, query_order.size(), 4096), [&](const auto& range) {
      pcl::Indices indices;
      std::vector<float> sq_distances;
      std::vector<std::size_t> members;
      for (std::size_t r = range.begin(); r != range.end(); ++r) {
        const std::size_t i = query_order[r];
        const int found = tree.nearestKSearch((*pcl_cloud)[i], k_query, indices, sq_distances);
        // indices[0] is the point itself (distance 0) or a duplicate of it: both count as 0.
        double sum = 0;
        int used = 0;
        for (int j = 1; j < found && used < k_spacing; ++j, ++used) sum += std::sqrt(sq_distances[j]);
        out.spacing_m[i] = used > 0 ? static_cast<float>(sum / used) : 0.0f;
        if (static_cast<int>(indices.size()) > options.normal_neighbours) {
          indices.resize(options.normal_neighbours);
        }
        shapes[i] = ShapeOf(*pcl_cloud, indices);
        if (lines.all) {
          members.assign(indices.begin(), indices.end());
          lines.fits[i] = FitLine(cloud.xyz, members);
        }
      }
    });
  }
  ClassifyPoints(cloud, options, classes_given, shapes, lines, reached, out);
  std::vector<float> sorted;
  sorted.reserve(n - out.unreached_points);
  for (std::size_t i = 0; i < n; ++i) {
    if (is_reached(i)) sorted.push_back(out.spacing_m[i]);
  }
  if (sorted.empty()) return out;
  const std::size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(mid), sorted.end());
  out.median_spacing_m = sorted[mid];
  return out;
}

std::vector<std::uint32_t> AddPointDiscs(RayScene& scene, const PointDiscs& discs, std::string_view source) {
  const std::string name(source);
  std::vector<std::uint32_t> ids;
  ids.push_back(scene.AddDiscs(discs.oriented_centres_enu, discs.oriented_radii_m, discs.oriented_normals,
                               discs.oriented_classes, name + " (oriented discs)"));
  ids.push_back(scene.AddDiscs(discs.facing_centres_enu, discs.facing_radii_m, {}, discs.facing_classes,
                               name + " (view-facing discs)"));
  ids.push_back(scene.AddDiscs(discs.thin_centres_enu, discs.thin_radii_m, {}, discs.thin_classes,
                               name + " (thin structures)"));
  return ids;
}

}  // namespace skydome
