// Measures colour-only against fused masks on synthetic segments (docs/geometry_masks.md):
//   bench_geometry_masks DIR... [--sources lidar,city,both] [--margin-deg X] [--rays N]
//       [--city-miss open|unknown] [--holes] [--no-volume] [--volume-hulls [--hull-tolerance-m X] [--hull-margin-m X]] [--chroma X] [--max-ratio X] [--max-warmth X] [--min-brightness X]
//       [--no-city-only-checks] [--city-min-brightness X] [--city-sky-to-wall X] [--city-vote-radius N]
//       [--city-vote-share X] [--city-morphology-share X] [--no-bloom | --bloom] [--no-unscanned] [--no-unobserved]
//       [--bloom-any-source] [--no-bloom-sky-surround] [--bloom-surround-px N] [--bloom-surround-share X]
//       [--bloom-surround-coverage X] [--bloom-surround-min N] [--sun-glare-deg X]
//       [--[no-]sun-glare-colour-sky] [--sun-glare-colour-sky-share X] [--sun-disc-must-clip]
//       [--no-dark-blue-sky] [--dark-blue-no-bloom] [--dark-blue-warmth X] [--dark-blue-min-brightness X] [--dark-blue-share X]
//       [--unobserved-city | --no-unobserved-city] [--unobserved-city-allowance-m X] [--top-allowance-m X] [--beam-deg X]
//       [--no-unscanned-city-band] [--unscanned-city-band-m X] [--profiled-deg X] [--beam-tol-m X] [--no-thin] [--per-image] [--preview DIR]
//       [--growth-bloom] [--growth-step X] [--growth-dim | --no-growth-dim] [--growth-dim-brightness X] [--growth-dim-spread X]
//       [--pale-cloud | --no-pale-cloud] [--pale-cloud-depth-px D] [--pale-max-warmth X] [--growth-pale | --no-growth-pale] [--no-growth-pale-band] [--no-dark-blue-lidar] [--warmth-table] [--blob-table]
//       [--sky-ring | --no-sky-ring] [--sky-ring-margin | --sky-ring-no-margin] [--sky-ring-pale | --sky-ring-no-pale]
//       [--sky-ring-measured] [--sky-ring-lidar-alone] [--sky-ring-share X] [--sky-ring-coverage X]
//       [--margin-growth | --no-margin-growth] [--margin-growth-bloom | --no-margin-growth-bloom] [--margin-growth-no-pale]
//       [--margin-growth-pale-share X] [--margin-growth-measured-seeds] [--margin-growth-lidar-alone]
//       [--sky-speckles | --no-sky-speckles] [--sky-speckles-px N] [--sky-speckles-lidar-alone]
//       [--solid-edge | --no-solid-edge] [--solid-edge-depth N] [--solid-edge-colour-sky | --solid-edge-no-colour-sky] [--solid-edge-failures]
//       [--solid-edge-lidar-alone] [--solid-edge-sun-deg X]
//       [--solid-edge-local-share X] [--solid-edge-local-radius N] [--solid-edge-seed-share X]
//       [--solid-edge-local-ratio X] [--solid-edge-blue-gap X]
//       [--no-margin-colour-sky] [--[no-]margin-colour-sky-city] [--[no-]growth-city] [--overcast] [--no-colour-sky-segment-share]
//       [--thin-dark | --no-thin-dark] [--thin-dark-contrast X] [--thin-dark-half-width N] [--thin-dark-colour-sky]
//       [--reach-m X] [--trust-reach-m X] [--extrude] [--unobserved-everywhere]
//   (lidar alone before session 8: --trust-reach-m 30 --extrude --unobserved-everywhere)
// False and missed sky over the pixels above the horizon per the true pose, not overexposed,
// with a breakdown of the errors by geometry label and truth label. Not a benchmark: a tool.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/solar_position.hpp"
#include "skydome/fusion/geometry_fusion.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/fusion/geometry_mask_eval.hpp"
#include "skydome/fusion/geometry_preview.hpp"
#include "skydome/fusion/geometry_scene.hpp"
#include "skydome/segmentation/sky_regime.hpp"
#include "geometry_blob_table.hpp"

using namespace skydome;

namespace {

struct Tally {
  MaskScore score;
  std::map<std::string, std::size_t> false_by;   // "geometry/truth"
  std::map<std::string, std::size_t> missed_by;
  std::map<std::string, std::size_t> missed_by_geometry;  // the geometry label alone
  std::map<std::string, std::size_t> missed_by_reason;    // the colour mask's reason alone
  std::map<std::string, std::size_t> missed_bloom_by_sun;  // missed bloom pixels by angle to the sun
  std::size_t margin_truth_sky = 0, margin_truth_not_sky = 0;  // what the margin holds
  std::map<std::string, std::size_t> windows_by_reason;  // truth-window pixels: the colour's verdict
  std::map<std::string, std::size_t> refused_by_warmth;  // --warmth-table: "warmth/sun band/truth"
};

const char* SunBand(float deg);

// --warmth-table: the open-sky pixels the colour failed (dark or the ratio) and the fusion left
// out, by their warmth (R - B) / max of the white-balanced radiance, their angle to the sun and
// their truth class: where a warmth bar would part sunlit cloud from lit walls.
void TallyRefusedWarmth(Tally& t, const SkyMask& fused, const GeometryLabels& g, const SkyMask& colour,
                        const LinearImage& radiance, const std::array<double, 3>& wb,
                        const std::vector<std::uint8_t>& truth, const std::vector<std::uint8_t>& eval,
                        const std::vector<float>& sun_deg) {
  static const char* names[] = {"none", "sky", "cloud", "sun", "building", "window", "vegetation", "ground", "other"};
  for (std::size_t i = 0; i < eval.size(); ++i) {
    if (!eval[i] || fused.labels[i] != 0 || static_cast<GeometryLabel>(g.labels[i]) != GeometryLabel::kOpenSky) continue;
    const auto reason = static_cast<MaskReason>(colour.reasons[i]);
    if (reason != MaskReason::kColour && reason != MaskReason::kDark) continue;
    double c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::max(0.0f, radiance.rgb[3 * i + k]) * wb[k];
    const double hi = std::max({c[0], c[1], c[2]});
    const double warmth = hi > 0 ? (c[0] - c[2]) / hi : 0.0;
    char band[16];
    std::snprintf(band, sizeof band, "w%.2f", std::floor(warmth * 20) / 20);
    const std::string key = std::string(band) + "/" + ToString(reason) + "/" + SunBand(sun_deg[i]) + "/" +
                            (truth[i] <= 8 ? names[truth[i]] : "?");
    ++t.refused_by_warmth[key];
  }
}

// What the colour tests said of the glass (truth label window): "sky" where taken, else the
// reason (which of eq. 1's tests, the morphology, ... rejected the reflection).
void TallyWindows(Tally& t, const SkyMask& m, const std::vector<std::uint8_t>& truth,
                  const std::vector<std::uint8_t>& eval) {
  constexpr std::uint8_t kTruthWindow = 5;
  for (std::size_t i = 0; i < eval.size(); ++i) {
    if (!eval[i] || truth[i] != kTruthWindow) continue;
    ++t.windows_by_reason[m.labels[i] != 0 ? std::string("sky") : ToString(static_cast<MaskReason>(m.reasons[i]))];
  }
}

// Angle of each pixel's ray (given pose) to the sun, degrees; NaN without a ray.
std::vector<float> SunAnglesDeg(const Camera& camera, const ImageEntry& image, const Geodetic& origin) {
  const Eigen::Vector3d sun = SunDirectionEnu(ComputeSolarPosition(image.time, origin));
  std::vector<Eigen::Vector3d> rays;
  std::vector<std::uint8_t> valid;
  camera.UnprojectImage(rays, valid);
  std::vector<float> out(rays.size(), std::nanf(""));
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!valid[i]) continue;
    const double c = std::clamp(image.pose.WorldFromCameraDirection(rays[i]).normalized().dot(sun), -1.0, 1.0);
    out[i] = static_cast<float>(std::acos(c) * 180.0 / 3.14159265358979323846);
  }
  return out;
}

const char* SunBand(float deg) {
  return deg < 10 ? "<10deg" : deg < 20 ? "10-20deg" : deg < 40 ? "20-40deg" : ">=40deg";
}

const char* TruthName(int v) {
  static const char* names[] = {"none", "sky", "cloud", "sun", "building", "window", "vegetation", "ground", "other"};
  return v >= 0 && v <= 8 ? names[v] : "?";
}

// Errors keyed "geometry label/colour mask's reason/truth class": which rule made each one.
void Breakdown(Tally& t, const SkyMask& m, const GeometryLabels* g, const std::vector<std::uint8_t>& truth_sky,
               const std::vector<std::uint8_t>& truth, const std::vector<std::uint8_t>& eval,
               const SkyMask* colour = nullptr, const std::vector<float>* sun_deg = nullptr) {
  for (std::size_t i = 0; i < eval.size(); ++i) {
    if (!eval[i]) continue;
    const bool ts = truth_sky[i] != 0, taken = m.labels[i] != 0;
    if (g != nullptr && static_cast<GeometryLabel>(g->labels[i]) == GeometryLabel::kMargin) {
      ++(ts ? t.margin_truth_sky : t.margin_truth_not_sky);
    }
    if (ts == taken) continue;
    const std::string key = (g ? ToString(static_cast<GeometryLabel>(g->labels[i])) : std::string("colour")) + "/" +
                            (colour ? ToString(static_cast<MaskReason>(colour->reasons[i])) + "/" : std::string()) +
                            TruthName(truth[i]);
    ++(taken ? t.false_by : t.missed_by)[key];
    if (!taken && g != nullptr) ++t.missed_by_geometry[ToString(static_cast<GeometryLabel>(g->labels[i]))];
    if (!taken && colour != nullptr) ++t.missed_by_reason[ToString(static_cast<MaskReason>(colour->reasons[i]))];
    if (!taken && colour != nullptr && sun_deg != nullptr &&
        static_cast<MaskReason>(colour->reasons[i]) == MaskReason::kBloom) {
      ++t.missed_bloom_by_sun[SunBand((*sun_deg)[i])];
    }
  }
}

std::string Top(const std::map<std::string, std::size_t>& m, std::size_t most = 8) {
  std::vector<std::pair<std::size_t, std::string>> v;
  for (const auto& [k, n] : m) v.emplace_back(n, k);
  std::sort(v.rbegin(), v.rend());
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size() && i < most; ++i) s << " " << v[i].second << "=" << v[i].first;
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> dirs;
  std::vector<GeometrySources> modes = {GeometrySources::kLidar, GeometrySources::kCity, GeometrySources::kBoth};
  GeometryLabelOptions lo;
  FusionOptions fo;
  std::string preview;
  bool per_image = false;
  bool warmth_table = false;
  bool blob_rows = false;
  bool overcast = false;
  bool thin = true;
  double hull_margin_m = SegmentGeometryOptions{}.wall_hull_margin_m;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto next = [&]() -> std::string { return a + 1 < argc ? argv[++a] : ""; };
    if (arg == "--sources") {
      modes.clear();
      std::stringstream ss(next());
      for (std::string item; std::getline(ss, item, ',');) modes.push_back(ParseGeometrySources(item, "--sources"));
    } else if (arg == "--margin-deg") {
      lo.margin_deg = std::stod(next());
    } else if (arg == "--lidar-margin-m") {
      lo.lidar_margin_m = std::stod(next());
    } else if (arg == "--city-margin-m") {
      lo.city_margin_m = std::stod(next());
    } else if (arg == "--rays") {
      lo.rays_per_pixel = std::stoi(next());
    } else if (arg == "--edge-rays") {
      lo.edge_rays = true;
    } else if (arg == "--reach-m") {
      lo.lidar_full_reach_m = std::stod(next());
    } else if (arg == "--trust-reach-m") {
      lo.lidar_alone_trust_reach_m = std::stod(next());
    } else if (arg == "--extrude") {
      lo.lidar_alone_extrude_far_walls = true;
    } else if (arg == "--unobserved-everywhere") {
      lo.lidar_alone_unobserved_shadow_only = false;
    } else if (arg == "--city-miss") {
      lo.city_only_miss = next() == "unknown" ? CityOnlyMiss::kUnknown : CityOnlyMiss::kOpenSky;
    } else if (arg == "--chroma") {
      fo.open_sky_max_chroma = std::stod(next());
    } else if (arg == "--max-warmth") {
      fo.open_sky_max_warmth = std::stod(next());
    } else if (arg == "--max-ratio") {
      fo.open_sky_max_ratio = std::stod(next());
    } else if (arg == "--min-brightness") {
      fo.open_sky_min_relative_brightness = std::stod(next());
    } else if (arg == "--no-city-only-checks") {
      fo.city_only.on = false;
    } else if (arg == "--city-min-brightness") {
      fo.city_only.min_relative_brightness = std::stod(next());
    } else if (arg == "--city-sky-to-wall") {
      fo.city_only.min_sky_to_wall = std::stod(next());
    } else if (arg == "--city-vote-radius") {
      fo.city_only.vote_radius_px = std::stoi(next());
    } else if (arg == "--city-vote-share") {
      fo.city_only.vote_min_share = std::stod(next());
    } else if (arg == "--city-morphology-share") {
      fo.city_only.morphology_min_component_fraction = std::stod(next());
    } else if (arg == "--no-growth") {
      fo.unknown_growth = false;
    } else if (arg == "--bloom-any-source") {
      fo.city_only.bloom_needs_source = false;
    } else if (arg == "--no-bloom-sky-surround") {
      fo.city_only.bloom_sky_surround = false;
    } else if (arg == "--bloom-surround-px") {
      fo.city_only.bloom_surround_px = std::stoi(next());
    } else if (arg == "--bloom-surround-share") {
      fo.city_only.bloom_surround_min_sky_share = std::stod(next());
    } else if (arg == "--bloom-surround-coverage") {
      fo.city_only.bloom_surround_min_coverage = std::stod(next());
    } else if (arg == "--bloom-surround-min") {
      fo.city_only.bloom_surround_min_pixels = std::stoul(next());
    } else if (arg == "--no-dark-blue-sky") {
      fo.city_only.dark_blue_sky = false;
    } else if (arg == "--dark-blue-no-bloom") {
      fo.city_only.dark_blue_bloom = false;
    } else if (arg == "--dark-blue-warmth") {
      fo.city_only.dark_blue_max_warmth = std::stod(next());
    } else if (arg == "--dark-blue-min-brightness") {
      fo.city_only.dark_blue_min_relative_brightness = std::stod(next());
    } else if (arg == "--dark-blue-share") {
      fo.city_only.dark_blue_min_component_fraction = std::stod(next());
    } else if (arg == "--sun-glare-colour-sky") {
      fo.city_only.sun_glare_colour_sky = true;
    } else if (arg == "--no-sun-glare-colour-sky") {
      fo.city_only.sun_glare_colour_sky = false;
    } else if (arg == "--sun-disc-must-clip") {
      fo.city_only.sun_disc_must_clip = true;
    } else if (arg == "--sun-glare-colour-sky-share") {
      fo.city_only.sun_glare_min_colour_sky_share = std::stod(next());
    } else if (arg == "--sun-glare-deg") {
      fo.sun_glare_deg = std::stod(next());
    } else if (arg == "--growth-bloom") {
      fo.unknown_growth_bloom = true;
    } else if (arg == "--no-margin-colour-sky") {
      fo.margin_colour_sky_not_measured = false;
    } else if (arg == "--margin-colour-sky-city") {
      fo.city_only.margin_colour_sky = true;
    } else if (arg == "--no-margin-colour-sky-city") {
      fo.city_only.margin_colour_sky = false;
    } else if (arg == "--growth-city") {
      fo.city_only.unknown_growth = true;
    } else if (arg == "--no-growth-city") {
      fo.city_only.unknown_growth = false;
    } else if (arg == "--growth-dim") {
      fo.unknown_growth_dim = true;
    } else if (arg == "--no-growth-dim") {
      fo.unknown_growth_dim = false;
    } else if (arg == "--pale-max-warmth") {
      fo.open_sky_pale_max_warmth = std::stod(next());
    } else if (arg == "--growth-pale") {
      fo.unknown_growth_pale = true;
    } else if (arg == "--no-growth-pale") {
      fo.unknown_growth_pale = false;
    } else if (arg == "--no-dark-blue-lidar") {
      fo.dark_blue_with_lidar = false;
    } else if (arg == "--no-growth-pale-band") {
      fo.unknown_growth_pale_band = false;
    } else if (arg == "--sky-ring") {
      fo.sky_ring = true;
    } else if (arg == "--thin-dark") {
      fo.thin_dark_lines = true;
    } else if (arg == "--thin-dark-colour-sky") {
      fo.thin_dark_colour_sky = true;
    } else if (arg == "--no-thin-dark") {
      fo.thin_dark_lines = false;
    } else if (arg == "--thin-dark-contrast") {
      fo.thin_dark_min_contrast = std::stod(next());
    } else if (arg == "--thin-dark-half-width") {
      fo.thin_dark_max_half_width_px = std::stoi(next());
    } else if (arg == "--no-sky-ring") {
      fo.sky_ring = false;
    } else if (arg == "--sky-ring-margin") {
      fo.sky_ring_margin = true;
    } else if (arg == "--sky-ring-no-margin") {
      fo.sky_ring_margin = false;
    } else if (arg == "--sky-ring-no-pale") {
      fo.sky_ring_pale = false;
    } else if (arg == "--sky-ring-measured") {
      fo.sky_ring_measured = true;
    } else if (arg == "--sky-ring-coverage") {
      fo.sky_ring_min_coverage = std::stod(next());
    } else if (arg == "--sky-ring-step") {
      fo.sky_ring_max_step = std::stod(next());
    } else if (arg == "--margin-growth") {
      fo.margin_growth = true;
    } else if (arg == "--no-margin-growth") {
      fo.margin_growth = false;
    } else if (arg == "--margin-growth-bloom") {
      fo.margin_growth_bloom = true;
    } else if (arg == "--no-margin-growth-bloom") {
      fo.margin_growth_bloom = false;
    } else if (arg == "--margin-growth-lidar-alone") {
      fo.margin_growth_lidar_alone = true;
    } else if (arg == "--margin-growth-pale-share") {
      fo.margin_growth_pale_min_share = std::stod(next());
    } else if (arg == "--margin-growth-no-pale") {
      fo.margin_growth_pale = false;
    } else if (arg == "--margin-growth-measured-seeds") {
      fo.margin_growth_measured_seeds = true;
    } else if (arg == "--sky-speckles") {
      fo.sky_speckles = true;
    } else if (arg == "--no-sky-speckles") {
      fo.sky_speckles = false;
    } else if (arg == "--sky-speckles-px") {
      fo.sky_speckles_max_px = std::stoi(next());
    } else if (arg == "--solid-edge") {
      fo.solid_edge_growth = true;
    } else if (arg == "--no-solid-edge") {
      fo.solid_edge_growth = false;
    } else if (arg == "--solid-edge-depth") {
      fo.solid_edge_max_depth_px = std::stoi(next());
    } else if (arg == "--solid-edge-no-colour-sky") {
      fo.solid_edge_growth_colour_sky = false;
    } else if (arg == "--solid-edge-colour-sky") {
      fo.solid_edge_growth_colour_sky = true;
    } else if (arg == "--solid-edge-failures") {
      fo.solid_edge_growth_failures = true;
    } else if (arg == "--solid-edge-local-share") {
      fo.solid_edge_min_local_share = std::stod(next());
    } else if (arg == "--solid-edge-local-ratio") {
      fo.solid_edge_max_local_ratio = std::stod(next());
    } else if (arg == "--solid-edge-blue-gap") {
      fo.solid_edge_max_blue_gap = std::stod(next());
    } else if (arg == "--solid-edge-local-radius") {
      fo.solid_edge_local_radius_px = std::stoi(next());
    } else if (arg == "--solid-edge-seed-share") {
      fo.solid_edge_min_seed_share = std::stod(next());
    } else if (arg == "--solid-edge-sun-deg") {
      fo.solid_edge_min_sun_deg = std::stod(next());
    } else if (arg == "--solid-edge-lidar-alone") {
      fo.solid_edge_growth_lidar_alone = true;
    } else if (arg == "--sky-speckles-lidar-alone") {
      fo.sky_speckles_lidar_alone = true;
    } else if (arg == "--sky-ring-lidar-alone") {
      fo.sky_ring_lidar_alone = true;
    } else if (arg == "--sky-ring-pale") {
      fo.sky_ring_pale = true;
    } else if (arg == "--sky-ring-share") {
      fo.sky_ring_min_sky_share = std::stod(next());
    } else if (arg == "--growth-dim-brightness") {
      fo.unknown_growth_dim_min_relative_brightness = std::stod(next());
    } else if (arg == "--growth-dim-spread") {
      fo.unknown_growth_dim_max_spread = std::stod(next());
    } else if (arg == "--growth-step") {
      fo.unknown_growth_max_step = std::stod(next());
    } else if (arg == "--no-bloom") {
      fo.open_sky_bloom = FusionOptions::Bloom::kNotSky;
    } else if (arg == "--bloom") {
      fo.open_sky_bloom = FusionOptions::Bloom::kSky;
    } else if (arg == "--no-unobserved") {
      lo.lidar_unobserved_unknown = false;
    } else if (arg == "--top-allowance-m") {
      lo.lidar_top_allowance_m = std::stod(next());
    } else if (arg == "--no-unobserved-city") {
      lo.lidar_unobserved_with_city = false;
    } else if (arg == "--unobserved-city-allowance-m") {
      lo.lidar_unobserved_city_allowance_m = std::stod(next());
    } else if (arg == "--unobserved-city") {
      lo.lidar_unobserved_with_city = true;
    } else if (arg == "--no-unscanned") {
      lo.lidar_unscanned_tops = false;
    } else if (arg == "--no-unscanned-city-band") {
      lo.lidar_unscanned_city_band = false;
    } else if (arg == "--unscanned-city-band-m") {
      lo.lidar_unscanned_city_band_m = std::stod(next());
    } else if (arg == "--beam-deg") {
      lo.lidar_beam_top_deg = std::stod(next());
    } else if (arg == "--profiled-deg") {
      lo.lidar_profiled_above_deg = std::stod(next());
    } else if (arg == "--beam-tol-m") {
      lo.lidar_beam_tolerance_m = std::stod(next());
    } else if (arg == "--no-volume") {
      lo.lidar_volume = false;
    } else if (arg == "--volume-hulls") {
      lo.lidar_volume_hulls = true;
    } else if (arg == "--hull-tolerance-m") {
      lo.lidar_volume_hull_tolerance_m = std::stod(next());
    } else if (arg == "--hull-margin-m") {
      hull_margin_m = std::stod(next());
    } else if (arg == "--no-thin") {
      thin = false;
    } else if (arg == "--holes") {
      lo.close_lidar_holes = true;
    } else if (arg == "--no-colour-sky-segment-share") {
      fo.colour_sky_min_segment_share = false;
    } else if (arg == "--colour-sky-max-spread") {
      fo.colour_sky_max_spread = std::stod(next());
    } else if (arg == "--overcast") {
      overcast = true;
    } else if (arg == "--per-image") {
      per_image = true;
    } else if (arg == "--pale-cloud") {
      fo.open_sky_pale_ratio_failures = true;
    } else if (arg == "--no-pale-cloud") {
      fo.open_sky_pale_ratio_failures = false;
    } else if (arg == "--pale-cloud-depth-px") {
      fo.open_sky_pale_min_depth_px = std::stoi(next());
    } else if (arg == "--warmth-table") {
      warmth_table = true;
    } else if (arg == "--blob-table") {
      blob_rows = true;
    } else if (arg == "--preview") {
      preview = next();
    } else {
      dirs.push_back(arg);
    }
  }
  try {
    for (const std::string& dir : dirs) {
      const SegmentManifest manifest = LoadSegmentManifest(std::filesystem::path(dir) / "segment.json");
      const std::vector<SyntheticTruthImage> truth = ReadSyntheticTruth(dir);
      std::map<std::string, FlatField> flats;
      for (const auto& [name, cam] : manifest.cameras) {
        if (!cam.flat_field.empty()) flats.emplace(name, LoadFlatField(cam.flat_field));
      }
      struct ImageData {
        SkyMask colour;
        SkyMask colour_clear;  // --overcast: the run's first pass
        LinearImage radiance;
        std::vector<std::uint8_t> eval, truth_sky, truth;
      };
      std::vector<ImageData> images;
      Tally colour_tally;
      for (std::size_t k = 0; k < manifest.images.size(); ++k) {
        const ImageEntry& image = manifest.images[k];
        const CameraSpec& spec = manifest.cameras.at(image.camera);
        const FlatField* flat = flats.count(image.camera) ? &flats.at(image.camera) : nullptr;
        ImageData d;
        std::vector<std::uint8_t> over;
        d.colour = ComputeImageColourMask(manifest, image, flat, SkyMaskOptions{}, &over, &d.radiance);
        if (overcast) {
          // The run's second pass under an overcast sky: the cloud-accepting set.
          SkyMaskOptions cloudy;
          cloudy.sky = ColourOptionsFor(SkyRegime::kOvercast, SkyRegimeOptions{});
          d.colour_clear = std::move(d.colour);
          d.colour = ComputeImageColourMask(manifest, image, flat, cloudy, nullptr, nullptr);
        }
        const SyntheticTruthImage& t = truth.at(k);
        d.eval = AboveHorizon(spec, t.true_pose);
        for (std::size_t i = 0; i < d.eval.size(); ++i) d.eval[i] = d.eval[i] && !over[i];
        d.truth_sky = ReadLabelPng(t.labels_sky, spec.intrinsics.width_px, spec.intrinsics.height_px);
        std::filesystem::path labels = t.labels_sky;
        labels = std::filesystem::path(dir) / "truth" / "labels" / std::filesystem::relative(t.labels_sky, std::filesystem::path(dir) / "truth" / "labels_sky");
        d.truth = ReadLabelPng(labels, spec.intrinsics.width_px, spec.intrinsics.height_px);
        colour_tally.score += ScoreSkyMask(d.colour.labels, d.truth_sky, d.eval);
        Breakdown(colour_tally, d.colour, nullptr, d.truth_sky, d.truth, d.eval);
        TallyWindows(colour_tally, d.colour, d.truth, d.eval);
        images.push_back(std::move(d));
      }
      const MaskScore& c = colour_tally.score;
      std::printf("%s colour: evaluated %zu truth_sky %zu false_sky %.4f%% missed_sky %.4f%% (of sky %.2f%%)\n",
                  dir.c_str(), c.evaluated, c.truth_sky, 100 * c.FalseSkyRate(), 100 * c.MissedSkyRate(),
                  100 * c.MissedOfTruthSky());
      std::printf("   false:%s\n   missed:%s\n   windows by colour reason:%s\n", Top(colour_tally.false_by).c_str(),
                  Top(colour_tally.missed_by).c_str(), Top(colour_tally.windows_by_reason).c_str());
      for (GeometrySources mode : modes) {
        SegmentGeometryOptions go;
        go.sources = mode;
        go.required = true;
        go.discs.thin_structures = thin;
        go.wall_hull_margin_m = hull_margin_m;
        const SegmentGeometry geometry = LoadSegmentGeometry(manifest, go);
        Tally tally;
        std::size_t rays = 0;
        double cast_s = 0;
        std::size_t volume = 0, unscanned = 0;
        std::vector<GeometryLabels> labels;
        const auto options_for = [&](const ImageEntry& image, const std::vector<float>& sun_deg) {
          const CameraSpec& spec = manifest.cameras.at(image.camera);
          FusionOptions camera_fo = fo;
          camera_fo.white_balance = spec.white_balance;
          camera_fo.sun_angle_deg = sun_deg;
          camera_fo.bloom_radius_px = SkyMaskOptions{}.bloom_radius_px;
          return camera_fo;
        };
        for (std::size_t k = 0; k < manifest.images.size(); ++k) {
          const ImageEntry& image = manifest.images[k];
          const CameraSpec& spec = manifest.cameras.at(image.camera);
          const Camera camera = Camera::Create(spec.intrinsics, "cameras." + spec.name);
          labels.push_back(ComputeGeometryLabels(geometry, camera, image.pose, lo, image.file));
        }
        double segment_sky = std::nan("");
        if (overcast) {
          // As the run: the median brightest channel of the first pass's sky (here every measured
          // sky pixel, not the fit's samples per dome cell: close, not the same).
          std::vector<double> brightest;
          for (std::size_t k = 0; k < manifest.images.size(); ++k) {
            const ImageEntry& image = manifest.images[k];
            const Camera camera = Camera::Create(manifest.cameras.at(image.camera).intrinsics, "cameras." + image.camera);
            const SkyMask first = FuseSkyMask(images[k].colour_clear, labels[k], nullptr, &images[k].radiance,
                                              options_for(image, SunAnglesDeg(camera, image, manifest.origin)));
            for (std::size_t i = 0; i < first.labels.size(); ++i) {
              if (!IsMeasuredSky(static_cast<MaskLabel>(first.labels[i]))) continue;
              const float* v = &images[k].radiance.rgb[3 * i];
              brightest.push_back(std::max({v[0], v[1], v[2]}));
            }
          }
          if (brightest.size() >= 100) {
            const auto middle = brightest.begin() + static_cast<std::ptrdiff_t>(brightest.size() / 2);
            std::nth_element(brightest.begin(), middle, brightest.end());
            segment_sky = *middle;
          }
          std::printf("   overcast pass: segment sky brightness %.6g (%zu first-pass sky pixels)\n", segment_sky,
                      brightest.size());
        }
        for (std::size_t k = 0; k < manifest.images.size(); ++k) {
          const ImageEntry& image = manifest.images[k];
          const CameraSpec& spec = manifest.cameras.at(image.camera);
          const Camera camera = Camera::Create(spec.intrinsics, "cameras." + spec.name);
          const GeometryLabels& g = labels[k];
          for (const auto& w : g.warnings) std::printf("   warning: %s\n", w.c_str());
          const std::vector<float> sun_deg = SunAnglesDeg(camera, image, manifest.origin);
          FusionOptions camera_fo = options_for(image, sun_deg);
          camera_fo.segment_sky_brightness = segment_sky;
          const SkyMask fused = FuseSkyMask(images[k].colour, g, nullptr, &images[k].radiance, camera_fo);
          const MaskScore one = ScoreSkyMask(fused.labels, images[k].truth_sky, images[k].eval);
          tally.score += one;
          if (per_image) {
            std::printf("   %-5s %s: false_sky %.4f%% missed_sky %.4f%%\n", ToString(mode).c_str(), image.file.c_str(),
                        100 * one.FalseSkyRate(), 100 * one.MissedSkyRate());
          }
          Breakdown(tally, fused, &g, images[k].truth_sky, images[k].truth, images[k].eval, &images[k].colour, &sun_deg);
          if (blob_rows) {
            blob_table::Print(image.file.c_str(), images[k].colour, fused, g, images[k].truth_sky, images[k].eval,
                              sun_deg, images[k].radiance, camera_fo.bloom_radius_px, fo.city_only.bloom_surround_px, 30);
          }
          if (warmth_table) {
            TallyRefusedWarmth(tally, fused, g, images[k].colour, images[k].radiance, camera_fo.white_balance,
                               images[k].truth, images[k].eval, sun_deg);
          }
          rays += g.rays_cast + g.probe_rays;
          volume += g.volume_blocked;
          unscanned += g.unscanned_top;
          cast_s += g.cast_seconds;
          if (!preview.empty()) {
            const std::string stem = preview + "/" + std::filesystem::path(dir).filename().string() + "_" +
                                     ToString(mode) + "_" + std::filesystem::path(image.file).stem().string();
            WriteMaskPreviewPng(stem + "_fused.png", fused, nullptr, 0);
            WriteGeometryLabelsPng(stem + "_geometry.png", g, &fused, images[k].truth_sky, images[k].eval);
            if (mode == modes.front()) WriteMaskPreviewPng(stem + "_colour.png", images[k].colour, &images[k].radiance, 0);
          }
        }
        const MaskScore& f = tally.score;
        std::printf("%s fused %-5s: false_sky %.4f%% missed_sky %.4f%% (of sky %.2f%%) | load %.2f s, %zu rays, "
                    "%.2f s cast, %.2f Mrays/s, %zu points (%zu thin, %zu chain discs) %zu triangles\n",
                    dir.c_str(), ToString(mode).c_str(), 100 * f.FalseSkyRate(), 100 * f.MissedSkyRate(),
                    100 * f.MissedOfTruthSky(), geometry.load_seconds, rays, cast_s, rays / cast_s / 1e6,
                    geometry.points, geometry.thin_points, geometry.thin_discs, geometry.triangles);
        std::printf("   false:%s\n   missed:%s\n   missed by geometry label:%s\n   missed by colour reason:%s\n"
                    "   missed bloom by angle to the sun:%s\n   margin pixels: truth sky %zu, truth not sky %zu\n"
                    "   volume-blocked %zu, unscanned-top %zu\n",
                    Top(tally.false_by, 99).c_str(), Top(tally.missed_by).c_str(),
                    Top(tally.missed_by_geometry, 99).c_str(), Top(tally.missed_by_reason, 99).c_str(),
                    Top(tally.missed_bloom_by_sun, 99).c_str(), tally.margin_truth_sky, tally.margin_truth_not_sky,
                    volume, unscanned);
        for (const auto& w : geometry.warnings) std::printf("   warning: %s\n", w.c_str());
        for (const auto& [key, n] : tally.refused_by_warmth) std::printf("   refused %s %zu\n", key.c_str(), n);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
