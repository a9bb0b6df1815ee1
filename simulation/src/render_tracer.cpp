#include "render_tracer.hpp"

#include <tbb/task_arena.h>

#include <cmath>
#include <numbers>
#include <span>

#include "render_sampling.hpp"
#include "skydome/simulation/counter_rng.hpp"

namespace skydome::render {
namespace {

/// Metres a secondary ray starts off the surface it leaves (float scene coordinates hold ~1e-5 m
/// at the street's scale; the thinnest geometry, the window recess, is 0.18 m).
constexpr double kSurfaceOffsetM = 2e-3;
/// Stream id of a pixel's own numbers (the rotation of its stratified sky directions).
constexpr std::uint32_t kPixelStream = 0x7FFFFFFFu;

enum class PathKind : std::uint8_t {
  kCamera,   ///< straight from the camera: sees the sun's disk
  kDiffuse,  ///< a cosine-weighted sky ray: the sun is in the shadow rays instead
  kMirror,   ///< off a window: sees the sun's disk (its glint)
};

struct Path {
  Eigen::Vector3f throughput;
  std::uint32_t pixel;  ///< index within the tile
  std::uint32_t id;     ///< the sample index for camera paths, a hash of the lineage below them
  std::uint8_t bounce;  ///< reflections before this ray
  PathKind kind;
  CounterRng rng;
  bool indirect = false;  ///< below a sky ray of the first surface: the part the filter smooths
};

/// A ray whose value counts when nothing blocks it: a shadow ray or a last sky ray.
struct Query {
  Eigen::Vector3f value;
  std::uint32_t pixel;
  bool indirect;
};

/// Runs a ray cast without letting this thread pick up another tile while it waits (that tile
/// would share this thread's buffers).
template <typename F>
void Isolated(F&& f) {
  tbb::this_task_arena::isolate(f);
}

std::uint32_t ChildId(std::uint32_t parent, std::uint32_t child) {
  const std::uint64_t h = SplitMix64((std::uint64_t(parent) << 32) | (child + 1u));
  return std::uint32_t(h >> 32) | 0x80000000u;  // disjoint from the camera samples' ids
}

/// A tile's working memory, kept per thread between tiles (allocating it afresh for every tile
/// costs more in page faults than the tracing).
struct TileBuffers {
  std::vector<Eigen::Vector3d> sum, indirect;
  std::vector<int> centre_material, consistent;
  std::vector<int> valid, escaped;
  std::vector<double> rotation;
  std::vector<Ray> rays, next_rays, query_rays, label_rays;
  std::vector<Path> paths, next_paths;
  std::vector<Query> queries;
  std::vector<Hit> hits;
  std::vector<std::uint8_t> occluded;
  std::vector<std::uint32_t> label_pixels;
};

class TileTracer {
 public:
  TileTracer(const Frame& frame, int x0, int y0, int x1, int y1, TileBuffers& b)
      : f_(frame), o_(frame.options), x0_(x0), y0_(y0), w_(x1 - x0), h_(y1 - y0),
        sum_(b.sum), indirect_(b.indirect), centre_material_(b.centre_material),
        consistent_(b.consistent), valid_(b.valid), escaped_(b.escaped), rotation_(b.rotation), rays_(b.rays),
        next_rays_(b.next_rays), query_rays_(b.query_rays), label_rays_(b.label_rays),
        paths_(b.paths), next_paths_(b.next_paths), queries_(b.queries), hits_(b.hits),
        occluded_(b.occluded), label_pixels_(b.label_pixels) {
    const std::size_t n = std::size_t(w_) * h_;
    rays_.clear();
    paths_.clear();
    sum_.assign(n, Eigen::Vector3d::Zero());
    indirect_.assign(n, Eigen::Vector3d::Zero());
    centre_material_.assign(n, -1);
    consistent_.assign(n, 0);
    valid_.assign(n, 0);
    escaped_.assign(n, 0);
    rotation_.resize(n);
  }

  void Run(RenderedImage& out) {
    Labels(out);
    CameraSamples();
    for (int depth = 0; !rays_.empty(); ++depth) Step(depth == 0);
    Write(out);
  }

 private:
  std::uint64_t GlobalPixel(std::uint32_t p) const {
    return std::uint64_t(y0_ + int(p) / w_) * f_.camera->width_px() + (x0_ + int(p) % w_);
  }
  Eigen::Vector2d PixelCentre(std::uint32_t p) const {
    return {double(x0_ + int(p) % w_), double(y0_ + int(p) / w_)};
  }
  Ray CameraRay(const Eigen::Vector3d& dir_camera) const {
    Ray r;
    r.origin_enu = f_.pose.C_world;
    r.direction = f_.pose.WorldFromCameraDirection(dir_camera).cast<float>();
    return r;
  }

  void CameraSamples() {
    const int spp = o_.samples_per_pixel;
    for (std::uint32_t p = 0; p < sum_.size(); ++p) {
      const std::uint64_t gp = GlobalPixel(p);
      rotation_[p] = CounterRng(o_.seed, f_.image_index, gp, kPixelStream).NextUniform();
      for (int s = 0; s < spp; ++s) {
        CounterRng rng(o_.seed, f_.image_index, gp, std::uint32_t(s));
        const double jx = rng.NextUniform() - 0.5, jy = rng.NextUniform() - 0.5;
        const auto dir = f_.camera->Unproject(PixelCentre(p) + Eigen::Vector2d(jx, jy));
        if (!dir) continue;
        ++valid_[p];
        rays_.push_back(CameraRay(*dir));
        paths_.push_back({Eigen::Vector3f::Ones(), p, std::uint32_t(s), 0, PathKind::kCamera, rng});
      }
    }
  }

  Eigen::Vector3d Escape(const Eigen::Vector3d& d, PathKind kind) const {
    if (d.z() < 0) return f_.far_ground_radiance;
    return kind == PathKind::kDiffuse ? f_.sky->Radiance(d) : f_.sky->RadianceWithSun(d);
  }

  /// One depth: intersect every live path, add what escapes, shade what hits.
  void Step(bool camera_rays) {
    hits_.resize(rays_.size());
    Isolated([&] { (camera_rays ? f_.primary_caster : f_.secondary_caster)->Intersect(rays_, hits_); });
    next_rays_.clear();
    next_paths_.clear();
    query_rays_.clear();
    queries_.clear();
    for (std::size_t i = 0; i < rays_.size(); ++i) {
      Path& path = paths_[i];
      const Eigen::Vector3d d = rays_[i].direction.cast<double>().normalized();
      if (!hits_[i].hit()) {
        if (path.kind == PathKind::kCamera && d.z() >= 0) ++escaped_[path.pixel];
        Add(path.pixel, path.throughput.cast<double>().cwiseProduct(Escape(d, path.kind)), path.indirect);
        continue;
      }
      if (camera_rays && MaterialOf(hits_[i]) == centre_material_[path.pixel]) ++consistent_[path.pixel];
      Shade(rays_[i], d, hits_[i], path);
    }
    occluded_.resize(query_rays_.size());
    Isolated([&] { f_.secondary_caster->Occluded(query_rays_, occluded_); });
    for (std::size_t i = 0; i < queries_.size(); ++i) {
      if (!occluded_[i]) Add(queries_[i].pixel, queries_[i].value.cast<double>(), queries_[i].indirect);
    }
    rays_.swap(next_rays_);
    paths_.swap(next_paths_);
  }

  int MaterialOf(const Hit& hit) const { return f_.surfaces->triangle_material[hit.primitive_id]; }

  void Add(std::uint32_t pixel, const Eigen::Vector3d& value, bool indirect) {
    sum_[pixel] += value;
    if (indirect) indirect_[pixel] += value;
  }

  void AddQuery(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Eigen::Vector3d& value,
                std::uint32_t pixel, bool indirect) {
    if (!(value.array() > 0).any()) return;
    Ray r;
    r.origin_enu = origin;
    r.direction = dir.cast<float>();
    query_rays_.push_back(r);
    queries_.push_back({value.cast<float>(), pixel, indirect});
  }

  /// A reflected ray: traced on while reflections remain, else a last look at the sky.
  void Spawn(const Path& parent, std::uint32_t child, const Eigen::Vector3d& origin,
             const Eigen::Vector3d& dir, const Eigen::Vector3f& throughput, PathKind kind) {
    // What a camera path's first surface gets through its sky rays is the smooth, noisy part.
    const bool indirect = parent.indirect || (parent.bounce == 0 && kind == PathKind::kDiffuse);
    if (parent.bounce < o_.bounces) {
      Ray r;
      r.origin_enu = origin;
      r.direction = dir.cast<float>();
      next_rays_.push_back(r);
      const std::uint32_t id = ChildId(parent.id, child);
      next_paths_.push_back({throughput, parent.pixel, id, std::uint8_t(parent.bounce + 1), kind,
                             CounterRng(o_.seed, f_.image_index, GlobalPixel(parent.pixel), id),
                             indirect});
    } else {
      AddQuery(origin, dir, throughput.cast<double>().cwiseProduct(Escape(dir, kind)), parent.pixel,
               indirect);
    }
  }

  void Shade(const Ray& ray, const Eigen::Vector3d& d, const Hit& hit, Path& path) {
    const MaterialInfo& m =
        f_.surfaces->materials[f_.surfaces->triangle_material[hit.primitive_id]];
    Eigen::Vector3d n = hit.normal_enu.cast<double>().normalized();
    if (n.dot(d) > 0) n = -n;  // the side the ray came from
    const Eigen::Vector3d x = ray.origin_enu + double(hit.distance_m) * d + kSurfaceOffsetM * n;
    Eigen::Vector3f albedo = m.albedo_rgb;
    if (m.specular) {
      const double reflectance = Schlick(o_.window_normal_reflectance, -d.dot(n));
      const Eigen::Vector3d mirror = d - 2.0 * d.dot(n) * n;
      Spawn(path, 0, x, mirror, path.throughput * float(reflectance), PathKind::kMirror);
      albedo *= float(1.0 - reflectance);
    }
    if (!(albedo.array() > 0).any()) return;
    const Eigen::Vector3f throughput = path.throughput.cwiseProduct(albedo);
    SunLight(path, x, n, throughput);
    SkyLight(path, x, n, throughput);
  }

  /// The sun: albedo / pi * E * cos, if a shadow ray to a point of the disk gets through.
  void SunLight(Path& path, const Eigen::Vector3d& x, const Eigen::Vector3d& n,
                const Eigen::Vector3f& throughput) {
    const double u1 = path.rng.NextUniform(), u2 = path.rng.NextUniform();
    const double cos_sun = n.dot(f_.sun_direction);
    if (cos_sun <= 0 || !(f_.sun_irradiance.array() > 0).any()) return;
    const Eigen::Vector3d to_sun = UniformCone(f_.sun_direction, f_.sun_radius_rad, u1, u2);
    if (to_sun.dot(n) <= 0) return;
    const Eigen::Vector3d value =
        throughput.cast<double>().cwiseProduct(f_.sun_irradiance) * (cos_sun / std::numbers::pi);
    AddQuery(x, to_sun, value, path.pixel, path.indirect);
  }

  /// The sky (and, through bounces, the other surfaces): cosine-weighted rays, so each carries
  /// albedo times the radiance it finds. A camera path's first surface gets `sky_rays` per sample,
  /// stratified over the pixel's samples; deeper ones one.
  void SkyLight(Path& path, const Eigen::Vector3d& x, const Eigen::Vector3d& n,
                const Eigen::Vector3f& throughput) {
    const int k_rays = path.bounce == 0 ? o_.sky_rays : 1;
    const Eigen::Vector3f share = throughput / float(k_rays);
    const std::uint64_t strata = std::uint64_t(o_.samples_per_pixel) * k_rays;
    for (int k = 0; k < k_rays; ++k) {
      double u1 = path.rng.NextUniform(), u2 = path.rng.NextUniform();
      if (path.bounce == 0) {
        const std::uint64_t j = std::uint64_t(path.id) * k_rays + k;
        u1 = (double(j) + u1) / double(strata);
        u2 = Weyl(j, rotation_[path.pixel]);
      }
      Spawn(path, std::uint32_t(k + 1), x, CosineHemisphere(n, u1, u2), share, PathKind::kDiffuse);
    }
  }

  void Labels(RenderedImage& out) {
    std::vector<Ray>& rays = label_rays_;
    std::vector<std::uint32_t>& pixel = label_pixels_;
    rays.clear();
    pixel.clear();
    for (std::uint32_t p = 0; p < sum_.size(); ++p) {
      const auto dir = f_.camera->Unproject(PixelCentre(p));
      if (!dir) continue;
      rays.push_back(CameraRay(*dir));
      pixel.push_back(p);
    }
    std::vector<Hit>& hits = hits_;
    hits.resize(rays.size());
    Isolated([&] { f_.primary_caster->Intersect(rays, hits); });
    for (std::size_t i = 0; i < rays.size(); ++i) {
      TruthLabel label;
      if (hits[i].hit()) {
        const auto& s = *f_.surfaces;
        const int m = MaterialOf(hits[i]);
        label = LabelOf(s.materials[m].kind);
        centre_material_[pixel[i]] = m;
        if (f_.aux != nullptr) {
          const std::size_t g = GlobalPixel(pixel[i]);
          f_.aux->normal[g] = hits[i].normal_enu;
          f_.aux->depth_m[g] = hits[i].distance_m;
        }
      } else {
        label = EscapeLabel(f_, rays[i].direction.cast<double>().normalized());
      }
      out.label[GlobalPixel(pixel[i])] = label;
    }
  }

  void Write(RenderedImage& out) const {
    for (std::uint32_t p = 0; p < sum_.size(); ++p) {
      const std::size_t g = GlobalPixel(p);
      const double inv = valid_[p] > 0 ? 1.0 / valid_[p] : 0.0;
      for (int c = 0; c < 3; ++c) out.radiance_rgb[3 * g + c] = float(sum_[p][c] * inv);
      out.sky_fraction[g] = float(escaped_[p] * inv);
      if (f_.aux != nullptr) {
        // Only pixels whose every sample met the centre's material take part in the filter.
        const bool uniform = centre_material_[p] >= 0 && valid_[p] > 0 && consistent_[p] == valid_[p];
        f_.aux->material[g] = uniform ? centre_material_[p] : -1;
        for (int c = 0; c < 3; ++c) f_.aux->indirect_rgb[3 * g + c] = float(indirect_[p][c] * inv);
      }
    }
  }

  const Frame& f_;
  const RenderOptions& o_;
  int x0_, y0_, w_, h_;
  std::vector<Eigen::Vector3d>&sum_, &indirect_;
  std::vector<int>&centre_material_, &consistent_;
  std::vector<int>&valid_, &escaped_;
  std::vector<double>& rotation_;
  std::vector<Ray>&rays_, &next_rays_, &query_rays_, &label_rays_;
  std::vector<Path>&paths_, &next_paths_;
  std::vector<Query>& queries_;
  std::vector<Hit>& hits_;
  std::vector<std::uint8_t>& occluded_;
  std::vector<std::uint32_t>& label_pixels_;
};

}  // namespace

TruthLabel EscapeLabel(const Frame& frame, const Eigen::Vector3d& dir_enu) {
  if (dir_enu.z() < 0) return TruthLabel::kGround;
  if (frame.sky->InSunDisk(dir_enu)) return TruthLabel::kSun;
  if (frame.sky->CloudOpticalDepth(dir_enu) > frame.options.cloud_optical_depth_threshold) {
    return TruthLabel::kCloud;
  }
  return TruthLabel::kSky;
}

void TraceTile(const Frame& frame, int x0, int y0, int x1, int y1, RenderedImage& out) {
  thread_local TileBuffers buffers;
  TileTracer(frame, x0, y0, x1, y1, buffers).Run(out);
}

}  // namespace skydome::render
