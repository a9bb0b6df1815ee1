// One building of the true world: walls with recessed windows, roof, and what LoD2 leaves out.
#include <algorithm>
#include <cmath>
#include <string>

#include "street_parts.hpp"

namespace skydome {
namespace {

using Eigen::Vector3d;

/// A wall from A to B (ground level), its outward normal n: P(s, z, off) = A + s t + z up + off n.
struct Wall {
  Vector3d a, t, n;
  double length = 0;
  Vector3d P(double s, double z, double off) const { return a + s * t + z * Vector3d::UnitZ() + off * n; }
};

Wall MakeWall(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Wall w;
  w.a = Vector3d(a.x(), a.y(), 0);
  const Eigen::Vector2d d = b - a;
  w.length = d.norm();
  w.t = Vector3d(d.x(), d.y(), 0) / w.length;
  w.n = Vector3d(w.t.y(), -w.t.x(), 0);  // outward for a counter-clockwise footprint
  return w;
}

struct Materials {
  std::uint16_t wall, window, roof;
};

void WallRect(StreetMeshBuilder& bld, const Wall& w, double s0, double s1, double z0, double z1, double off,
              std::uint16_t m, std::uint32_t obj) {
  if (s1 - s0 < 1e-6 || z1 - z0 < 1e-6) return;
  bld.Quad(w.P(s0, z0, off), w.P(s1, z0, off), w.P(s1, z1, off), w.P(s0, z1, off), m, obj);
}

/// The glass of a facade cell: its inset from the cell's sides (margin), bottom (sill) and top
/// (lintel), and how far it sits behind the wall's face.
struct Glazing {
  double margin_m, sill_m, lintel_m, recess_m;
};

/// A punched window: 56 % of the bay's width, sill and lintel from the floor's height.
Glazing PunchedWindow(double s0, double s1, double z0, double z1, double recess_m) {
  return {0.22 * (s1 - s0), std::min(0.9, 0.3 * (z1 - z0)), std::min(0.45, 0.15 * (z1 - z0)), recess_m};
}

/// A curtain wall's pane: all of the cell but a mullion each side and a spandrel above and below.
Glazing CurtainPane(const StreetSceneOptions& o) {
  return {o.curtain_mullion_m, o.curtain_spandrel_m, o.curtain_spandrel_m, o.curtain_recess_m};
}

/// A facade cell with a recessed window: four wall strips, the glass, four reveals.
void WindowCell(StreetMeshBuilder& bld, const Wall& w, double s0, double s1, double z0, double z1, const Glazing& g,
                const Materials& mat, std::uint32_t obj) {
  const double recess_m = g.recess_m;
  const double ws0 = s0 + g.margin_m, ws1 = s1 - g.margin_m, wz0 = z0 + g.sill_m, wz1 = z1 - g.lintel_m;
  WallRect(bld, w, s0, s1, z0, wz0, 0, mat.wall, obj);
  WallRect(bld, w, s0, s1, wz1, z1, 0, mat.wall, obj);
  WallRect(bld, w, s0, ws0, wz0, wz1, 0, mat.wall, obj);
  WallRect(bld, w, ws1, s1, wz0, wz1, 0, mat.wall, obj);
  WallRect(bld, w, ws0, ws1, wz0, wz1, -recess_m, mat.window, obj);
  const double d = -recess_m;
  bld.Quad(w.P(ws0, wz0, 0), w.P(ws0, wz0, d), w.P(ws0, wz1, d), w.P(ws0, wz1, 0), mat.wall, obj);
  bld.Quad(w.P(ws1, wz1, 0), w.P(ws1, wz1, d), w.P(ws1, wz0, d), w.P(ws1, wz0, 0), mat.wall, obj);
  bld.Quad(w.P(ws0, wz0, 0), w.P(ws1, wz0, 0), w.P(ws1, wz0, d), w.P(ws0, wz0, d), mat.wall, obj);
  bld.Quad(w.P(ws1, wz1, 0), w.P(ws0, wz1, 0), w.P(ws0, wz1, d), w.P(ws1, wz1, d), mat.wall, obj);
}

/// The wall's cell grid: whole floors and bays; windows arranged in columns, as facades are.
void Facade(StreetMeshBuilder& bld, const Wall& w, double height_m, double window_share, const StreetSceneOptions& o,
            const Materials& mat, std::uint32_t obj, street_random::Rng& rng) {
  const int bays = std::max(1, static_cast<int>(std::lround(w.length / o.bay_width_m)));
  const int floors = std::max(1, static_cast<int>(std::lround(height_m / o.floor_height_m)));
  const double bay = w.length / bays, floor = height_m / floors;
  for (int i = 0; i < bays; ++i) {
    const bool column = rng.Bernoulli(std::min(1.0, 1.2 * window_share));
    for (int f = 0; f < floors; ++f) {
      const double s0 = i * bay, s1 = (i + 1) * bay, z0 = f * floor, z1 = (f + 1) * floor;
      if (column && rng.Bernoulli(0.85) && bay > 1.2 && floor > 2.0) {
        WindowCell(bld, w, s0, s1, z0, z1, PunchedWindow(s0, s1, z0, z1, o.window_recess_m), mat, obj);
      } else {
        WallRect(bld, w, s0, s1, z0, z1, 0, mat.wall, obj);
      }
    }
  }
}

/// A curtain wall: every cell glazed, no random choice (a glazing system is uniform).
void CurtainFacade(StreetMeshBuilder& bld, const Wall& w, double height_m, const StreetSceneOptions& o,
                   const Materials& mat, std::uint32_t obj) {
  const int bays = std::max(1, static_cast<int>(std::lround(w.length / o.bay_width_m)));
  const int floors = std::max(1, static_cast<int>(std::lround(height_m / o.floor_height_m)));
  const double bay = w.length / bays, floor = height_m / floors;
  const Glazing pane = CurtainPane(o);
  // Cells too small for a pane (a narrow gable) stay wall, as the punched facade's do.
  const bool glazed = bay > 2 * pane.margin_m + 0.3 && floor > pane.sill_m + pane.lintel_m + 0.5;
  for (int i = 0; i < bays; ++i) {
    for (int f = 0; f < floors; ++f) {
      const double s0 = i * bay, s1 = (i + 1) * bay, z0 = f * floor, z1 = (f + 1) * floor;
      if (glazed) {
        WindowCell(bld, w, s0, s1, z0, z1, pane, mat, obj);
      } else {
        WallRect(bld, w, s0, s1, z0, z1, 0, mat.wall, obj);
      }
    }
  }
}

double RoofZ(const Building& b, const BuildingBox& box, double x) {
  if (!b.gabled) return b.eave_height_m;
  const double xm = 0.5 * (box.x0 + box.x1), half = 0.5 * (box.x1 - box.x0);
  return b.eave_height_m + (b.ridge_height_m - b.eave_height_m) * (1.0 - std::abs(x - xm) / half);
}

void Roof(StreetMeshBuilder& bld, const Building& b, const BuildingBox& x, const Materials& mat, std::uint32_t obj) {
  const double h = b.eave_height_m, r = b.ridge_height_m, xm = 0.5 * (x.x0 + x.x1);
  if (!b.gabled) {
    bld.Quad({x.x0, x.y0, h}, {x.x1, x.y0, h}, {x.x1, x.y1, h}, {x.x0, x.y1, h}, mat.roof, obj);
    return;
  }
  bld.Quad({x.x0, x.y0, h}, {xm, x.y0, r}, {xm, x.y1, r}, {x.x0, x.y1, h}, mat.roof, obj);
  bld.Quad({x.x1, x.y1, h}, {xm, x.y1, r}, {xm, x.y0, r}, {x.x1, x.y0, h}, mat.roof, obj);
  bld.Triangle({x.x0, x.y0, h}, {x.x1, x.y0, h}, {xm, x.y0, r}, mat.wall, obj);
  bld.Triangle({x.x1, x.y1, h}, {x.x0, x.y1, h}, {xm, x.y1, r}, mat.wall, obj);
}

/// Slabs with a solid railing in some bays of the street facade, floors 1 and up.
void Balconies(StreetMeshBuilder& bld, const Building& b, const BuildingBox& x, const StreetSceneOptions& o,
               const Materials& mat, std::uint32_t obj, street_random::Rng& rng) {
  const double face_x = b.side > 0 ? x.x0 : x.x1;
  const double out = b.side > 0 ? -1.0 : 1.0;  // towards the street
  const double depth = 1.3;
  const int bays = std::max(1, static_cast<int>(std::lround((x.y1 - x.y0) / o.bay_width_m)));
  const int floors = std::max(1, static_cast<int>(std::lround(b.eave_height_m / o.floor_height_m)));
  const double bay = (x.y1 - x.y0) / bays, floor = b.eave_height_m / floors;
  for (int i = 0; i < bays; ++i) {
    if (!rng.Bernoulli(0.45)) continue;
    const double y0 = x.y0 + i * bay + 0.15, y1 = x.y0 + (i + 1) * bay - 0.15;
    for (int f = 1; f < floors; ++f) {
      const double z = f * floor;
      const double xa = face_x, xb = face_x + out * depth;
      bld.Box({std::min(xa, xb), y0, z - 0.2}, {std::max(xa, xb), y1, z}, mat.wall, obj);
      const double xr = xb - out * 0.06;
      bld.Box({std::min(xb, xr), y0, z}, {std::max(xb, xr), y1, z + 1.0}, mat.wall, obj);
    }
  }
}

void RoofClutter(StreetMeshBuilder& bld, const Building& b, const BuildingBox& x, const Materials& mat,
                 std::uint32_t obj, street_random::Rng& rng) {
  for (int c = 0; c < b.chimneys; ++c) {
    const double cx = rng.Uniform(x.x0 + 1.5, x.x1 - 2.3), cy = rng.Uniform(x.y0 + 1.0, x.y1 - 1.8);
    const double top = std::max(RoofZ(b, x, cx), RoofZ(b, x, cx + 0.8)) + rng.Uniform(0.8, 1.5);
    bld.Box({cx, cy, b.eave_height_m - 0.5}, {cx + 0.8, cy + 0.8, top}, mat.roof, obj, false);
  }
  for (int k = 0; k < b.roof_boxes; ++k) {
    const double sx = rng.Uniform(1.0, 2.5), sy = rng.Uniform(1.0, 2.5), sz = rng.Uniform(0.8, 1.6);
    const double cx = rng.Uniform(x.x0 + 1.0, x.x1 - 1.0 - sx), cy = rng.Uniform(x.y0 + 1.0, x.y1 - 1.0 - sy);
    bld.Box({cx, cy, b.eave_height_m}, {cx + sx, cy + sy, b.eave_height_m + sz}, mat.roof, obj, false);
  }
}

}  // namespace

BuildingBox StreetBox(const Building& b) {
  BuildingBox box;
  box.x0 = b.side > 0 ? b.face_across_m : -(b.face_across_m + b.depth_m);
  box.x1 = box.x0 + b.depth_m;
  box.y0 = b.along_min_m;
  box.y1 = b.along_max_m;
  return box;
}

void AddBuildingMesh(StreetMeshBuilder& bld, const Building& b, const StreetSceneOptions& o, street_random::Rng& rng) {
  const std::uint32_t obj = bld.Object(b.id);
  const bool bright = rng.Bernoulli(o.bright_wall_probability);
  const float grey =
      static_cast<float>(bright ? rng.Uniform(0.8, 0.9) : rng.Uniform(o.min_wall_albedo, o.max_wall_albedo));
  const Eigen::Vector3f tint(static_cast<float>(rng.Uniform(0.95, 1.08)), 1.0f,
                             static_cast<float>(rng.Uniform(0.85, 1.0)));
  Materials mat;
  mat.wall = bld.Material(b.id + "_wall", MaterialKind::kWall, (grey * tint).cwiseMin(0.95f));
  mat.window = bld.Material(b.id + "_window", MaterialKind::kWindow, Eigen::Vector3f::Constant(0.08f), true);
  mat.roof = bld.Material(b.id + "_roof", MaterialKind::kRoof,
                          b.gabled ? Eigen::Vector3f(0.35f, 0.18f, 0.12f) : Eigen::Vector3f::Constant(0.25f));
  const BuildingBox x = StreetBox(b);
  const Eigen::Vector2d c[4] = {{x.x0, x.y0}, {x.x1, x.y0}, {x.x1, x.y1}, {x.x0, x.y1}};
  const double share = std::clamp(o.window_fraction + rng.Uniform(-0.15, 0.15), 0.0, 1.0);
  // Drawn only where curtain walls are asked for: the other presets' streets stay as they were.
  const bool curtain = o.curtain_wall_probability > 0 && rng.Bernoulli(o.curtain_wall_probability);
  for (int i = 0; i < 4; ++i) {
    const Wall wall = MakeWall(c[i], c[(i + 1) % 4]);
    if (curtain) {
      CurtainFacade(bld, wall, b.eave_height_m, o, mat, obj);
    } else {
      Facade(bld, wall, b.eave_height_m, share, o, mat, obj, rng);
    }
  }
  Roof(bld, b, x, mat, obj);
  if (b.balconies && !curtain) Balconies(bld, b, x, o, mat, obj, rng);
  RoofClutter(bld, b, x, mat, obj, rng);
}

}  // namespace skydome
