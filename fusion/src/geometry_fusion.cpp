#include "skydome/fusion/geometry_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bloom_source.hpp"
#include "city_dark_blue.hpp"
#include "city_only_checks.hpp"
#include "dim_colour_sky.hpp"
#include "fused_sky_rings.hpp"
#include "margin_sky_growth.hpp"
#include "open_sky_depth.hpp"
#include "pixel_colour.hpp"
#include "sky_growth.hpp"
#include "thin_dark_lines.hpp"
#include "sky_speckles.hpp"
#include "solid_edge_band.hpp"
#include "skydome/core/error.hpp"
#include "skydome/segmentation/morphology.hpp"
#include "skydome/segmentation/overexposure.hpp"

namespace skydome {

namespace {

// CityOnly::dark_max_spread: the share of a window's votes that gives a textured dark pixel its
// vote back (the neighbourhood vote's own bar is 1/3).
constexpr double kTexturedDarkWithinSkyShare = 2.0 / 3.0;

using fusion_internal::Balanced;
using fusion_internal::Brightest;
using fusion_internal::Warmth;

double Chroma(const std::array<double, 3>& c) {
  const double hi = Brightest(c), lo = std::min({c[0], c[1], c[2]});
  return hi > 0 ? (hi - lo) / hi : 0.0;
}

/// Eq. 1's ratio (R - B) / (max - min); 0 for a grey pixel.
double RedBlueRatio(const std::array<double, 3>& c) {
  const double hi = Brightest(c), lo = std::min({c[0], c[1], c[2]});
  return hi - lo > 1e-9 * hi && hi > 0 ? (c[0] - c[2]) / (hi - lo) : 0.0;
}

/// City alone: 1 where the colour's morphology removed a pixel under open sky that is plausibly
/// sky (`plausible`) and lies in an 8-connected component of at least the options' share of the
/// image's pixels of the fused sky before the morphology's removals are taken (the colour's sky
/// where the geometry is not solid, the other overturns that pass the vote), these candidates
/// included: the morphology's own small-component test asked again of the fused sky. A window
/// mirroring the sky stays an island in its wall; the eroded rim of a sky region and the sky
/// speckled around c_min, which the opening broke up, join the region the fusion made whole.
template <typename Plausible, typename Failure>
std::vector<std::uint8_t> AdmittedMorphology(const SkyMask& colour, const GeometryLabels& geometry,
                                             const fusion_internal::SkyVotes& votes,
                                             const std::vector<std::uint8_t>& holds,
                                             const FusionOptions::CityOnly& options, const Plausible& plausible,
                                             const Failure& colour_failure) {
  const std::size_t n = colour.labels.size();
  std::vector<std::uint8_t> sky(n, 0), candidate(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto g = static_cast<GeometryLabel>(geometry.labels[i]);
    if (IsSolid(g)) continue;
    const auto reason = static_cast<MaskReason>(colour.reasons[i]);
    if (IsSky(static_cast<MaskLabel>(colour.labels[i]))) {
      sky[i] = 1;
    } else if (g != GeometryLabel::kOpenSky) {
      continue;
    } else if (reason == MaskReason::kMorphology) {
      candidate[i] = sky[i] = plausible(i, reason) ? 1 : 0;
    } else if (colour_failure(reason) && votes[i] == 1 && (holds.empty() || holds[i] != 0)) {
      sky[i] = 1;
    }
  }
  const std::vector<std::uint8_t> kept =
      KeepLargeComponents(sky, colour.width_px, colour.height_px,
                          options.morphology_min_component_fraction * static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i) candidate[i] = candidate[i] != 0 && kept[i] != 0 ? 1 : 0;
  return candidate;
}

/// City alone, per pixel, why the bloom there may be taken: kExplained within the bloom radius
/// of an overexposed pixel whose glare the data explains (not open sky by the geometry, or near
/// the sun; with CityOnly::sun_glare_colour_sky only in a blob the colour's sky surrounds), else
/// kClippedSky within it of a blob surrounded by sky, else kUnexplained; empty when the rule is
/// off or cannot apply.
enum BloomSource : std::uint8_t { kUnexplained = 0, kExplained = 1, kClippedSky = 2 };
/// The sun's angular radius (0.533 deg across at the mean distance).
constexpr double kSunDiscRadiusDeg = 0.267;
std::vector<std::uint8_t> BloomSources(const SkyMask& colour, const GeometryLabels& geometry,
                                       const fusion_internal::SkyVotes& votes, const FusionOptions& options) {
  const std::size_t n = colour.labels.size();
  const FusionOptions::CityOnly& co = options.city_only;
  if (!co.bloom_needs_source || options.sun_angle_deg.size() != n) return {};
  const bool sun_test = co.sun_glare_colour_sky;
  std::optional<fusion_internal::OverexposedBlobs> blobs;
  if (co.bloom_sky_surround || sun_test) {
    blobs = fusion_internal::SurroundOverexposedBlobs(colour, votes, options.bloom_radius_px, co.bloom_surround_px);
  }
  // The sun's glare needs the sun in sight: behind a wall the model lacks, the glints of that
  // sunlit wall lie near its direction too, in a wall the colour refuses all around them.
  const std::vector<std::uint8_t> sun_blob_in_sky =
      sun_test ? fusion_internal::ColourSkySurroundedBlobs(*blobs, co.bloom_surround_min_pixels,
                                                           co.sun_glare_min_colour_sky_share,
                                                           fusion_internal::BlobClusters(colour, *blobs))
               : std::vector<std::uint8_t>{};
  // The sun's disc in the frame, under the model's open sky, and not clipped: something the model
  // lacks hides the sun, and there is no glare of it to explain.
  bool sun_hidden = false;
  if (co.sun_disc_must_clip) {
    std::size_t disc = 0, clipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(options.sun_angle_deg[i] <= kSunDiscRadiusDeg) ||
          static_cast<GeometryLabel>(geometry.labels[i]) != GeometryLabel::kOpenSky) {
        continue;
      }
      ++disc;
      clipped += static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kOverexposed ? 1 : 0;
    }
    sun_hidden = disc > 0 && 2 * clipped < disc;
  }
  std::vector<std::uint8_t> explained(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<MaskReason>(colour.reasons[i]) != MaskReason::kOverexposed) continue;
    const auto g = static_cast<GeometryLabel>(geometry.labels[i]);
    const bool near_sun = !sun_hidden && options.sun_angle_deg[i] <= options.sun_glare_deg &&
                          (!sun_test || sun_blob_in_sky[static_cast<std::size_t>(blobs->member[i])] != 0);
    explained[i] = (g != GeometryLabel::kOpenSky || near_sun) ? 1 : 0;
  }
  const int w = colour.width_px, h = colour.height_px;
  std::vector<std::uint8_t> source = GrowOverexposure(explained, w, h, options.bloom_radius_px);
  if (!co.bloom_sky_surround) return source;
  const std::vector<std::uint8_t> clipped_sky =
      GrowOverexposure(fusion_internal::SkySurroundedOverexposure(*blobs, co.bloom_surround_min_pixels,
                                                                  co.bloom_surround_min_coverage,
                                                                  co.bloom_surround_min_sky_share),
                       w, h, options.bloom_radius_px);
  for (std::size_t i = 0; i < n; ++i) {
    source[i] = source[i] != 0 ? kExplained : clipped_sky[i] != 0 ? kClippedSky : kUnexplained;
  }
  return source;
}

/// FusionOptions::sky_ring: the bloom the fusion left under the unknown (and the margin) that is
/// plausibly sky, taken where its blob sits in the fused sky.
template <typename Plausible>
void TakeSkyRings(const SkyMask& colour, const GeometryLabels& geometry, const FusionOptions& options,
                  const Plausible& plausible_sky, const LinearImage* radiance, SkyMask& fused, FusionCounts& counts) {
  const std::size_t n = colour.labels.size();
  std::vector<std::uint8_t> candidates(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto g = static_cast<GeometryLabel>(geometry.labels[i]);
    const bool where = g == GeometryLabel::kUnknown || (options.sky_ring_margin && g == GeometryLabel::kMargin);
    candidates[i] = where && static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kBloom &&
                            !IsSky(static_cast<MaskLabel>(fused.labels[i])) && plausible_sky(i)
                        ? 1
                        : 0;
  }
  const FusionOptions::CityOnly& co = options.city_only;
  const std::vector<std::uint8_t> ring = fusion_internal::FusedSkyRings(
      colour, fused, geometry, candidates,
      {options.bloom_radius_px, co.bloom_surround_px, co.bloom_surround_min_pixels,
       options.sky_ring_min_coverage, options.sky_ring_min_sky_share, radiance, options.sky_ring_max_step});
  // Not measured by default: the ring's values are the clip's spill (the bloom measured took the
  // development domes far off, "The fusion (`FuseSkyMask`)").
  const bool measured = options.sky_ring_measured;
  for (std::size_t i = 0; i < n; ++i) {
    if (ring[i] == 0) continue;
    fused.labels[i] = static_cast<std::uint8_t>(measured ? MaskLabel::kCloud : MaskLabel::kSkyNotMeasured);
    fused.reasons[i] = static_cast<std::uint8_t>(measured ? MaskReason::kNone : MaskReason::kBloom);
    ++counts.made_sky;
    counts.made_sky_not_measured += measured ? 0 : 1;
    ++counts.sky_ring;
  }
}

/// FusionOptions::thin_dark_lines: the sky the rules made against the colour (an overturn, the
/// growth, a ring, dark blue sky) goes back to the colour's verdict where the pixel is a thin dark
/// line: a cable or mast in front of the sky that neither source holds.
void RevertThinDarkLines(const SkyMask& colour, const LinearImage& radiance, const FusionOptions& options,
                         SkyMask& fused, FusionCounts& counts) {
  const std::vector<std::uint8_t> line = fusion_internal::ThinDarkLines(
      radiance, colour.width_px, colour.height_px, options.white_balance,
      {options.thin_dark_min_contrast, options.thin_dark_max_half_width_px});
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == 0 || !IsSky(static_cast<MaskLabel>(fused.labels[i]))) continue;
    if (!IsSky(static_cast<MaskLabel>(colour.labels[i]))) {
      fused.labels[i] = colour.labels[i];
      fused.reasons[i] = colour.reasons[i];
      ++counts.thin_dark_reverted;
    } else if (options.thin_dark_colour_sky) {
      // The colour's own sky on the line: a shape the colour tests do not see, as the opening's.
      fused.labels[i] = static_cast<std::uint8_t>(MaskLabel::kNotSky);
      fused.reasons[i] = static_cast<std::uint8_t>(MaskReason::kMorphology);
      ++counts.thin_dark_colour_sky;
    }
  }
}

/// Of the fused sky, the share the colour refused by eq. 1's ratio (reason kColour): the sunlit
/// cloud the overturns and the growth took; 0 without fused sky.
double RatioFailureShare(const SkyMask& colour, const SkyMask& fused) {
  std::size_t sky = 0, ratio = 0;
  for (std::size_t i = 0; i < fused.labels.size(); ++i) {
    if (!IsSky(static_cast<MaskLabel>(fused.labels[i]))) continue;
    ++sky;
    ratio += static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kColour ? 1 : 0;
  }
  return sky > 0 ? static_cast<double>(ratio) / static_cast<double>(sky) : 0.0;
}

/// The pixels `taken` (non-zero) become sky not measured, reason bloom where the colour's was
/// bloom, else geometry; counted in made_sky, made_sky_not_measured and `rule_count`.
void TakeSkyNotMeasured(const std::vector<std::uint8_t>& taken, const SkyMask& colour, SkyMask& fused,
                        FusionCounts& counts, std::size_t& rule_count) {
  for (std::size_t i = 0; i < taken.size(); ++i) {
    if (taken[i] == 0) continue;
    const bool bloom = static_cast<MaskReason>(colour.reasons[i]) == MaskReason::kBloom;
    fused.labels[i] = static_cast<std::uint8_t>(MaskLabel::kSkyNotMeasured);
    fused.reasons[i] = static_cast<std::uint8_t>(bloom ? MaskReason::kBloom : MaskReason::kGeometry);
    ++counts.made_sky;
    ++counts.made_sky_not_measured;
    ++rule_count;
  }
}

/// FusionOptions::margin_growth: the margin's colour failures that are plausibly sky, taken as
/// sky not measured where they join the fused sky through smooth steps.
template <typename Plausible>
void TakeMarginGrowth(const SkyMask& colour, const GeometryLabels& geometry, const FusionOptions& options,
                      const Plausible& plausible_sky, const LinearImage* radiance, SkyMask& fused,
                      FusionCounts& counts) {
  const std::size_t n = colour.labels.size();
  std::vector<std::uint8_t> candidates(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<GeometryLabel>(geometry.labels[i]) != GeometryLabel::kMargin ||
        IsSky(static_cast<MaskLabel>(fused.labels[i]))) {
      continue;
    }
    const auto reason = static_cast<MaskReason>(colour.reasons[i]);
    const bool failure = reason == MaskReason::kDark || reason == MaskReason::kColour ||
                         reason == MaskReason::kMorphology || (options.margin_growth_bloom && reason == MaskReason::kBloom);
    candidates[i] = failure && plausible_sky(i, reason) ? 1 : 0;
  }
  const std::vector<std::uint8_t> grown = fusion_internal::GrowSkyIntoMargin(
      fused, candidates, radiance, options.unknown_growth_max_step, options.margin_growth_measured_seeds);
  TakeSkyNotMeasured(grown, colour, fused, counts, counts.margin_growth);
}

/// FusionOptions::solid_edge_growth: the band inside the geometry's silhouette that is plausibly
/// sky, taken as sky not measured where it joins the fused sky through smooth steps.
template <typename Plausible>
void TakeSolidEdgeGrowth(const SkyMask& colour, const GeometryLabels& geometry, const FusionOptions& options,
                         const Plausible& plausible_sky, const LinearImage* radiance, SkyMask& fused,
                         FusionCounts& counts) {
  const std::vector<std::uint8_t> depth =
      fusion_internal::SolidEdgeDepthPx(geometry, options.solid_edge_max_depth_px);
  const bool local_test = options.solid_edge_min_local_share > 0.0 || options.solid_edge_max_local_ratio > 0.0 ||
                          options.solid_edge_max_blue_gap > 0.0;
  const fusion_internal::LocalSky local_sky =
      local_test ? fusion_internal::LocalSkyAround(fused, *radiance, options.white_balance,
                                                   options.solid_edge_local_radius_px, 16)
                 : fusion_internal::LocalSky{};
  // Like the sky beside it: not much darker (a pane), not much brighter (a roof in the glare),
  // not of another colour (a grey roof under a blue sky); no sky near enough: no verdict, not taken.
  const auto like_local_sky = [&](std::size_t i) {
    const std::array<double, 3> c = fusion_internal::Balanced(*radiance, i, options.white_balance);
    const double v = fusion_internal::Brightest(c), sky = local_sky.brightness[i];
    if (!(sky > 0.0)) return false;
    if (options.solid_edge_min_local_share > 0.0 && !(v >= options.solid_edge_min_local_share * sky)) return false;
    if (options.solid_edge_max_local_ratio > 0.0 && !(v <= options.solid_edge_max_local_ratio * sky)) return false;
    return !(options.solid_edge_max_blue_gap > 0.0) ||
           std::abs(fusion_internal::BlueShare(c) - local_sky.blue_share[i]) <= options.solid_edge_max_blue_gap;
  };
  std::vector<std::uint8_t> candidates(depth.size(), 0);
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (depth[i] == 0 || IsSky(static_cast<MaskLabel>(fused.labels[i]))) continue;
    if (local_test && !like_local_sky(i)) continue;
    const auto reason = static_cast<MaskReason>(colour.reasons[i]);
    const bool colour_sky = IsSky(static_cast<MaskLabel>(colour.labels[i]));
    const bool failure = reason == MaskReason::kDark || reason == MaskReason::kColour ||
                         reason == MaskReason::kMorphology;
    const bool near_sun = options.solid_edge_min_sun_deg > 0.0 && options.sun_angle_deg.size() == depth.size() &&
                          !(options.sun_angle_deg[i] >= options.solid_edge_min_sun_deg);
    const bool wanted = (reason == MaskReason::kBloom && !near_sun) ||
                        (colour_sky && options.solid_edge_growth_colour_sky) ||
                        (failure && options.solid_edge_growth_failures);
    candidates[i] = wanted && plausible_sky(i, colour_sky ? MaskReason::kNone : reason) ? 1 : 0;
  }
  const auto min_seed_px =
      static_cast<std::size_t>(std::ceil(options.solid_edge_min_seed_share * static_cast<double>(depth.size())));
  const std::vector<std::uint8_t> seeds = fusion_internal::LargeSkyComponents(fused, min_seed_px);
  std::vector<fusion_internal::GrowthRole> roles(depth.size(), fusion_internal::GrowthRole::kNone);
  for (std::size_t i = 0; i < roles.size(); ++i) {
    roles[i] = seeds[i] != 0        ? fusion_internal::GrowthRole::kSeed
               : candidates[i] != 0 ? fusion_internal::GrowthRole::kCandidate
                                    : fusion_internal::GrowthRole::kNone;
  }
  const std::vector<std::uint8_t> grown = fusion_internal::GrowFromSeeds(
      roles, colour.width_px, colour.height_px, radiance, options.unknown_growth_max_step);
  TakeSkyNotMeasured(grown, colour, fused, counts, counts.solid_edge_growth);
}

/// FusionOptions::sky_speckles: the colour's refusals small enough to lie wholly inside the fused
/// sky, taken as sky not measured.
void TakeSkySpeckles(const SkyMask& colour, const GeometryLabels& geometry, const FusionOptions& options,
                     SkyMask& fused, FusionCounts& counts) {
  const std::size_t n = colour.labels.size();
  std::vector<std::uint8_t> candidates(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto g = static_cast<GeometryLabel>(geometry.labels[i]);
    const auto reason = static_cast<MaskReason>(colour.reasons[i]);
    const bool where = g == GeometryLabel::kOpenSky || g == GeometryLabel::kUnknown || g == GeometryLabel::kMargin;
    const bool failure = reason == MaskReason::kDark || reason == MaskReason::kColour ||
                         reason == MaskReason::kMorphology || reason == MaskReason::kBloom;
    candidates[i] = where && failure && !IsSky(static_cast<MaskLabel>(fused.labels[i])) ? 1 : 0;
  }
  const std::vector<std::uint8_t> speckles =
      fusion_internal::SkySpeckles(fused, candidates, static_cast<std::size_t>(options.sky_speckles_max_px));
  TakeSkyNotMeasured(speckles, colour, fused, counts, counts.sky_speckles);
}

}  // namespace

void FusionOptions::Check() const {
  auto fail = [](const std::string& field, double v) {
    throw InputError("FusionOptions." + field + " out of range: " + std::to_string(v));
  };
  if (!(open_sky_max_chroma >= 0.0 && open_sky_max_chroma <= 1.0)) fail("open_sky_max_chroma", open_sky_max_chroma);
  if (!(open_sky_max_ratio >= -1.0 && open_sky_max_ratio <= 1.0)) fail("open_sky_max_ratio", open_sky_max_ratio);
  if (!(open_sky_max_warmth >= -1.0 && open_sky_max_warmth <= 1.0)) fail("open_sky_max_warmth", open_sky_max_warmth);
  if (!(open_sky_pale_max_warmth >= -1.0 && open_sky_pale_max_warmth <= 1.0)) {
    fail("open_sky_pale_max_warmth", open_sky_pale_max_warmth);
  }
  if (open_sky_pale_min_depth_px < 0 || open_sky_pale_min_depth_px > 1024) {
    fail("open_sky_pale_min_depth_px", open_sky_pale_min_depth_px);
  }
  if (!(open_sky_min_relative_brightness >= 0.0 && open_sky_min_relative_brightness <= 10.0)) {
    fail("open_sky_min_relative_brightness", open_sky_min_relative_brightness);
  }
  const CityOnly& co = city_only;
  if (!(co.min_relative_brightness >= 0.0 && co.min_relative_brightness <= 10.0)) {
    fail("city_only.min_relative_brightness", co.min_relative_brightness);
  }
  if (!(co.min_sky_to_wall >= 0.0 && co.min_sky_to_wall <= 10.0)) fail("city_only.min_sky_to_wall", co.min_sky_to_wall);
  if (!(open_sky_min_segment_share >= 0.0 && open_sky_min_segment_share <= 1.0)) {
    fail("open_sky_min_segment_share", open_sky_min_segment_share);
  }
  if (!std::isnan(segment_sky_brightness) && !(std::isfinite(segment_sky_brightness) && segment_sky_brightness > 0.0)) {
    fail("segment_sky_brightness", segment_sky_brightness);
  }
  if (!(unknown_growth_dim_min_relative_brightness >= 0.0 && unknown_growth_dim_min_relative_brightness <= 10.0)) {
    fail("unknown_growth_dim_min_relative_brightness", unknown_growth_dim_min_relative_brightness);
  }
  if (!(unknown_growth_dim_max_spread >= 0.0 && unknown_growth_dim_max_spread <= 1.0)) {
    fail("unknown_growth_dim_max_spread", unknown_growth_dim_max_spread);
  }
  if (!(unknown_growth_max_step >= 0.0 && unknown_growth_max_step <= 1.0)) {
    fail("unknown_growth_max_step", unknown_growth_max_step);
  }
  if (!(sky_ring_min_sky_share >= 0.0 && sky_ring_min_sky_share <= 1.0)) {
    fail("sky_ring_min_sky_share", sky_ring_min_sky_share);
  }
  if (!(margin_growth_pale_min_share >= 0.0 && margin_growth_pale_min_share <= 1.0)) {
    fail("margin_growth_pale_min_share", margin_growth_pale_min_share);
  }
  if (sky_speckles_max_px < 1 || sky_speckles_max_px > 1024) fail("sky_speckles_max_px", sky_speckles_max_px);
  if (!(solid_edge_min_local_share >= 0.0 && solid_edge_min_local_share <= 10.0)) {
    fail("solid_edge_min_local_share", solid_edge_min_local_share);
  }
  if (!(solid_edge_min_seed_share >= 0.0 && solid_edge_min_seed_share <= 1.0)) {
    fail("solid_edge_min_seed_share", solid_edge_min_seed_share);
  }
  if (!(solid_edge_max_local_ratio >= 0.0 && solid_edge_max_local_ratio <= 100.0)) {
    fail("solid_edge_max_local_ratio", solid_edge_max_local_ratio);
  }
  if (!(solid_edge_max_blue_gap >= 0.0 && solid_edge_max_blue_gap <= 1.0)) {
    fail("solid_edge_max_blue_gap", solid_edge_max_blue_gap);
  }
  if (solid_edge_local_radius_px < 0 || solid_edge_local_radius_px > 255) {
    fail("solid_edge_local_radius_px", solid_edge_local_radius_px);
  }
  if (!(solid_edge_min_sun_deg >= 0.0 && solid_edge_min_sun_deg <= 180.0)) {
    fail("solid_edge_min_sun_deg", solid_edge_min_sun_deg);
  }
  if (solid_edge_max_depth_px < 0 || solid_edge_max_depth_px > 255) {
    fail("solid_edge_max_depth_px", solid_edge_max_depth_px);
  }
  if (!(sky_ring_max_step >= 0.0 && sky_ring_max_step <= 1.0)) fail("sky_ring_max_step", sky_ring_max_step);
  if (!(sky_ring_min_coverage >= 0.0 && sky_ring_min_coverage <= 100.0)) {
    fail("sky_ring_min_coverage", sky_ring_min_coverage);
  }
  if (!(sun_glare_deg >= 0.0 && sun_glare_deg <= 180.0)) fail("sun_glare_deg", sun_glare_deg);
  if (!(thin_dark_min_contrast > 0.0 && thin_dark_min_contrast < 1.0)) fail("thin_dark_min_contrast", thin_dark_min_contrast);
  if (thin_dark_max_half_width_px < 1 || thin_dark_max_half_width_px > 16) {
    fail("thin_dark_max_half_width_px", thin_dark_max_half_width_px);
  }
  if (!(co.sun_glare_min_colour_sky_share >= 0.0 && co.sun_glare_min_colour_sky_share <= 1.0)) {
    fail("city_only.sun_glare_min_colour_sky_share", co.sun_glare_min_colour_sky_share);
  }
  if (bloom_radius_px < 0 || bloom_radius_px > 1024) fail("bloom_radius_px", bloom_radius_px);
  if (co.bloom_surround_px < 0 || co.bloom_surround_px > 1024) {
    fail("city_only.bloom_surround_px", co.bloom_surround_px);
  }
  if (!(co.bloom_surround_min_sky_share >= 0.0 && co.bloom_surround_min_sky_share <= 1.0)) {
    fail("city_only.bloom_surround_min_sky_share", co.bloom_surround_min_sky_share);
  }
  if (!(co.bloom_surround_min_coverage >= 0.0 && co.bloom_surround_min_coverage <= 100.0)) {
    fail("city_only.bloom_surround_min_coverage", co.bloom_surround_min_coverage);
  }
  if (!(co.dark_max_spread >= 0.0 && co.dark_max_spread <= 1.0)) fail("city_only.dark_max_spread", co.dark_max_spread);
  if (!(co.dark_blue_max_warmth >= -1.0 && co.dark_blue_max_warmth <= 1.0)) {
    fail("city_only.dark_blue_max_warmth", co.dark_blue_max_warmth);
  }
  if (!(co.dark_blue_min_relative_brightness >= 0.0 && co.dark_blue_min_relative_brightness <= 10.0)) {
    fail("city_only.dark_blue_min_relative_brightness", co.dark_blue_min_relative_brightness);
  }
  if (!(co.dark_blue_min_component_fraction >= 0.0 && co.dark_blue_min_component_fraction <= 1.0)) {
    fail("city_only.dark_blue_min_component_fraction", co.dark_blue_min_component_fraction);
  }
  if (co.vote_radius_px < 0 || co.vote_radius_px > 64) fail("city_only.vote_radius_px", co.vote_radius_px);
  if (!(co.vote_min_share >= 0.0 && co.vote_min_share <= 1.0)) fail("city_only.vote_min_share", co.vote_min_share);
  if (!(co.morphology_min_component_fraction >= 0.0 && co.morphology_min_component_fraction <= 1.0)) {
    fail("city_only.morphology_min_component_fraction", co.morphology_min_component_fraction);
  }
  for (int c = 0; c < 3; ++c) {
    if (!std::isfinite(white_balance[c]) || !(white_balance[c] > 0.0)) fail("white_balance", white_balance[c]);
  }
}

SkyMask FuseSkyMask(const SkyMask& colour_in, const GeometryLabels& geometry, FusionCounts* counts,
                    const LinearImage* radiance, const FusionOptions& options) {
  options.Check();
  if (radiance != nullptr && radiance->rgb.size() != 3 * colour_in.labels.size()) {
    throw InputError("FuseSkyMask: the radiance has another size than the mask");
  }
  if (colour_in.width_px != geometry.width_px || colour_in.height_px != geometry.height_px ||
      colour_in.labels.size() != geometry.labels.size() || colour_in.reasons.size() != colour_in.labels.size()) {
    throw InputError("FuseSkyMask: colour mask " + std::to_string(colour_in.width_px) + "x" +
                     std::to_string(colour_in.height_px) + " and geometry labels " + std::to_string(geometry.width_px) +
                     "x" + std::to_string(geometry.height_px) + " differ in size");
  }
  FusionCounts local;
  // Under an overcast deck the cloud-accepting set calls walls cloud where the geometry lets the
  // colour decide; everything below reads the colour with those walls taken out.
  std::optional<SkyMask> refused_dim;
  if (options.colour_sky_min_segment_share && radiance != nullptr && !std::isnan(options.segment_sky_brightness)) {
    refused_dim = fusion_internal::RefuseDimColourSky(colour_in, geometry, *radiance, options,
                                                      &local.colour_sky_below_segment, &local.colour_sky_textured);
  }
  const SkyMask& colour = refused_dim ? *refused_dim : colour_in;
  const bool city_only = geometry.open_sky_city_only && options.city_only.on && radiance != nullptr;
  const double min_relative_brightness =
      city_only ? options.city_only.min_relative_brightness : options.open_sky_min_relative_brightness;
  double reference = std::nan("");
  if (radiance != nullptr && min_relative_brightness > 0.0) {
    // What the sky looks like in this image; the city-only checks count its clipped part too.
    reference = fusion_internal::MedianBrightness(colour, geometry, GeometryLabel::kOpenSky, *radiance,
                                                  options.white_balance, options.open_sky_reference_min_pixels,
                                                  /*censored=*/city_only);
  }
  // Every plausibility check but the brightness share against the image's open sky.
  // `pale_ratio_ok`: an open-sky overturn where the ratio yields to the warmth bar.
  auto plausible_colour = [&](std::size_t i, MaskReason reason, bool pale_ratio_ok = false) {
    if (radiance == nullptr) return true;
    const std::array<double, 3> c = Balanced(*radiance, i, options.white_balance);
    // Bright enough for c_min but failing the ratio: warm (a lit wall) unless below the relaxed bar.
    if (reason == MaskReason::kColour && !pale_ratio_ok && !(RedBlueRatio(c) <= options.open_sky_max_ratio)) {
      return false;
    }
    // Warm like a sunlit wall: the sky is blue or grey.
    // Deep inside the open sky the bar is relaxed, never tightened.
    const double warmth_bar = pale_ratio_ok ? std::max(options.open_sky_max_warmth, options.open_sky_pale_max_warmth)
                                            : options.open_sky_max_warmth;
    if (!(Warmth(c) <= warmth_bar)) return false;
    // Strongly coloured and not blue (the sky's own strong colour): a thing, not sky.
    if (Chroma(c) > options.open_sky_max_chroma && !(c[2] >= c[0] && c[2] >= c[1])) return false;
    // Far below the sky every other image sees: a wall, whatever this image's open sky says.
    if (!std::isnan(options.segment_sky_brightness)) {
      const float* v = &radiance->rgb[3 * i];
      if (!(std::max({v[0], v[1], v[2]}) >= options.open_sky_min_segment_share * options.segment_sky_brightness)) {
        return false;
      }
    }
    return true;
  };
  auto bright_enough = [&](std::size_t i) {
    return radiance == nullptr || std::isnan(reference) ||
           Brightest(Balanced(*radiance, i, options.white_balance)) >= min_relative_brightness * reference;
  };
  auto plausible_sky = [&](std::size_t i, MaskReason reason) {
    return plausible_colour(i, reason) && bright_enough(i);
  };
  const bool pale_ratio_ok = options.open_sky_pale_ratio_failures && !city_only && !geometry.open_sky_city_only;
  // A wall the discs missed is open sky only in a band beside what the scan saw (dev seeds:
  // clear 102's up-right camera, a wall's corner at the edge of the open sky); a cloud fills it.
  const std::vector<int> pale_depth_px = pale_ratio_ok && options.open_sky_pale_min_depth_px > 0
                                             ? fusion_internal::OpenSkyDepthPx(geometry)
                                             : std::vector<int>{};
  const auto pale_ratio_ok_at = [&](std::size_t i) {
    return pale_ratio_ok && (pale_depth_px.empty() || pale_depth_px[i] >= options.open_sky_pale_min_depth_px);
  };
  const bool bloom_taken = options.open_sky_bloom != FusionOptions::Bloom::kNotSky;
  // City alone: the morphology's removals wait for the component test below.
  const bool morphology_taken = !city_only;
  auto colour_failure = [&](MaskReason reason) {
    return reason == MaskReason::kDark || reason == MaskReason::kColour ||
           (reason == MaskReason::kMorphology && morphology_taken) || (reason == MaskReason::kBloom && bloom_taken);
  };
  // City alone: a dark pixel under the model's open sky is sky only where it is as smooth as sky;
  // the shaded wall of a building the model lacks is textured.
  const bool dark_smoothness = city_only && options.city_only.dark_max_spread > 0.0;
  const std::vector<float> dark_spread =
      dark_smoothness ? fusion_internal::LocalSpread(*radiance) : std::vector<float>{};
  const auto textured_dark = [&](std::size_t i, MaskReason reason) {
    return dark_smoothness && reason == MaskReason::kDark && dark_spread[i] > options.city_only.dark_max_spread;
  };
  // What the colour says of each open-sky pixel, for the city-only checks (votes) and the overturns.
  fusion_internal::SkyVotes votes(colour.labels.size(), -1);
  for (std::size_t i = 0; i < votes.size(); ++i) {
    if (static_cast<GeometryLabel>(geometry.labels[i]) != GeometryLabel::kOpenSky) continue;
    const auto reason = static_cast<MaskReason>(colour.reasons[i]);
    if (IsSky(static_cast<MaskLabel>(colour.labels[i]))) {
      votes[i] = 1;
    } else if (colour_failure(reason)) {
      votes[i] = plausible_colour(i, reason, pale_ratio_ok_at(i)) && bright_enough(i) && !textured_dark(i, reason)
                     ? 1
                     : 0;
    }
  }
  // The blobs' surrounds are read from the votes beyond the bloom, which the bloom rule leaves be.
  const std::vector<std::uint8_t> bloom_source =
      city_only ? BloomSources(colour, geometry, votes, options) : std::vector<std::uint8_t>{};
  // A ring taken for the sky around its blob does not count in the neighbourhood vote: its values
  // are the glare's, and it must not vouch for the pixels next to it (dev seeds: counted, the
  // glass next to glass-facades 104's rings came in, 0.29 -> 0.38 % false sky). Its own vote is
  // kept for the overturns, which still need the vote of the sky beyond it.
  std::vector<std::pair<std::size_t, std::int8_t>> silent_votes;
  for (std::size_t i = 0; i < votes.size() && !bloom_source.empty(); ++i) {
    if (static_cast<GeometryLabel>(geometry.labels[i]) != GeometryLabel::kOpenSky ||
        static_cast<MaskReason>(colour.reasons[i]) != MaskReason::kBloom) {
      continue;
    }
    if (bloom_source[i] == kUnexplained) {
      votes[i] = 0;  // the ring of a glare the data cannot explain
    } else if (bloom_source[i] == kClippedSky) {
      silent_votes.emplace_back(i, votes[i]);
      votes[i] = -1;
    }
  }
  std::vector<std::uint8_t> holds;
  if (city_only) {
    const double walls = options.city_only.min_sky_to_wall > 0.0
                             ? fusion_internal::MedianBrightness(colour, geometry, GeometryLabel::kBuilding, *radiance,
                                                                 options.white_balance,
                                                                 options.open_sky_reference_min_pixels,
                                                                 /*censored=*/true)
                             : std::nan("");
    // Sky lights the walls: an image whose "open sky" is far darker than its walls sees a wall.
    local.city_only_darker_than_walls = reference < options.city_only.min_sky_to_wall * walls;
    if (options.city_only.vote_min_share > 0.0) {
      holds = fusion_internal::NeighbourhoodHolds(votes, colour.width_px, colour.height_px,
                                                  options.city_only.vote_radius_px, options.city_only.vote_min_share);
    }
  }
  std::vector<std::uint8_t> morphology_admitted;
  if (city_only && !local.city_only_darker_than_walls) {
    morphology_admitted = AdmittedMorphology(colour, geometry, votes, holds, options.city_only, plausible_sky,
                                             colour_failure);
    // An admitted removal is the sky's colour in a sky region: evidence for its neighbours' vote.
    if (!holds.empty()) {
      for (std::size_t i = 0; i < votes.size(); ++i) votes[i] = morphology_admitted[i] ? 1 : votes[i];
      holds = fusion_internal::NeighbourhoodHolds(votes, colour.width_px, colour.height_px,
                                                  options.city_only.vote_radius_px, options.city_only.vote_min_share);
    }
  }
  if (dark_smoothness) {
    // A textured dark pixel deep inside a sky region is the sky's noise: it gets its vote back
    // where two thirds of its window vote sky (a wall the model lacks is textured as a whole).
    const std::vector<std::uint8_t> within_sky = fusion_internal::NeighbourhoodHolds(
        votes, colour.width_px, colour.height_px, options.city_only.vote_radius_px, kTexturedDarkWithinSkyShare);
    for (std::size_t i = 0; i < votes.size(); ++i) {
      const auto reason = static_cast<MaskReason>(colour.reasons[i]);
      if (votes[i] == 0 && within_sky[i] && textured_dark(i, reason) &&
          plausible_colour(i, reason, pale_ratio_ok_at(i)) && bright_enough(i)) {
        votes[i] = 1;
      }
    }
  }
  for (const auto& [i, vote] : silent_votes) votes[i] = vote;
  SkyMask fused = colour;
  // A colour failure overturned: cloud, or sky not measured for the bloom (its values carry a
  // clipped neighbour's spill: sky, but not a measurement of it).
  auto take_as_sky = [&](std::size_t i, MaskReason reason) {
    const bool measured = reason != MaskReason::kBloom || options.open_sky_bloom == FusionOptions::Bloom::kSky;
    fused.labels[i] = static_cast<std::uint8_t>(measured ? MaskLabel::kCloud : MaskLabel::kSkyNotMeasured);
    fused.reasons[i] = static_cast<std::uint8_t>(measured ? MaskReason::kNone : MaskReason::kBloom);
    ++local.made_sky;
    local.made_sky_not_measured += measured ? 0 : 1;
  };
  const bool margin_sky_not_measured =
      options.margin_colour_sky_not_measured && (!geometry.open_sky_city_only || options.city_only.margin_colour_sky);
  // With the model alone nothing vetoes a pale wall beside its edges that eq. 1 calls cloud:
  // only the margin's blue sky (eq. 2) is taken there.
  const auto margin_sky = [&](MaskLabel label) {
    return geometry.open_sky_city_only ? label == MaskLabel::kBlueSky : IsSky(label);
  };
  for (std::size_t i = 0; i < fused.labels.size(); ++i) {
    const auto g = static_cast<GeometryLabel>(geometry.labels[i]);
    const bool colour_sky = IsSky(static_cast<MaskLabel>(colour.labels[i]));
    const auto reason = static_cast<MaskReason>(colour.reasons[i]);
    if (g == GeometryLabel::kMargin && margin_sky_not_measured && margin_sky(static_cast<MaskLabel>(colour.labels[i]))) {
      // The colour's sky in the safety margin: sky in the mask, not in the fit (its edge may be a
      // wall's, which is why the margin is there).
      fused.labels[i] = static_cast<std::uint8_t>(MaskLabel::kSkyNotMeasured);
      fused.reasons[i] = static_cast<std::uint8_t>(MaskReason::kGeometry);
      ++local.margin_sky_not_measured;
    } else if (IsSolid(g)) {
      if (colour_sky) ++local.made_not_sky;
      fused.labels[i] = static_cast<std::uint8_t>(MaskLabel::kNotSky);
      // Keep the colour's own reason where it already said not sky for a radiometric or
      // horizon reason; otherwise the geometry is why.
      if (colour_sky || reason == MaskReason::kDark || reason == MaskReason::kColour ||
          reason == MaskReason::kMorphology) {
        fused.reasons[i] = static_cast<std::uint8_t>(MaskReason::kGeometry);
      }
    } else if (g == GeometryLabel::kOpenSky && !colour_sky && colour_failure(reason) && votes[i] == 1) {
      if (local.city_only_darker_than_walls) continue;
      if (!holds.empty() && holds[i] == 0) {
        ++local.city_only_vote_refused;
        continue;
      }
      take_as_sky(i, reason);
    } else if (!morphology_admitted.empty() && morphology_admitted[i] != 0) {
      if (!holds.empty() && holds[i] == 0) {
        ++local.city_only_vote_refused;
        continue;
      }
      fused.labels[i] = static_cast<std::uint8_t>(MaskLabel::kCloud);
      fused.reasons[i] = static_cast<std::uint8_t>(MaskReason::kNone);
      ++local.made_sky;
    }
  }
  // The candidates that DarkBlueSky keeps become sky not measured (the bloom keeps its reason):
  // they failed the brightness check, so the dome does not take their values.
  const auto take_dark_blue = [&](const std::vector<std::uint8_t>& candidates, std::size_t& counter) {
    const FusionOptions::CityOnly& co = options.city_only;
    const std::vector<std::uint8_t> blue = fusion_internal::DarkBlueSky(
        candidates, colour.width_px, colour.height_px, *radiance, options.white_balance, reference,
        {co.dark_blue_max_warmth, co.dark_blue_min_relative_brightness, co.dark_blue_min_component_fraction});
    for (std::size_t i = 0; i < blue.size(); ++i) {
      if (blue[i] == 0) continue;
      const auto reason = static_cast<MaskReason>(colour.reasons[i]);
      fused.labels[i] = static_cast<std::uint8_t>(MaskLabel::kSkyNotMeasured);
      fused.reasons[i] = static_cast<std::uint8_t>(reason == MaskReason::kBloom ? MaskReason::kBloom
                                                                                : MaskReason::kGeometry);
      ++local.made_sky;
      ++local.made_sky_not_measured;
      ++counter;
    }
  };
  if (city_only && options.city_only.dark_blue_sky && !local.city_only_darker_than_walls) {
    const FusionOptions::CityOnly& co = options.city_only;
    // The open sky the fusion left that passes every plausibility check but the brightness share:
    // eq. 1 said dark (or failed its ratio) and the share refused it; or the bloom, refused for
    // its brightness or its glare's source (whether a glint or the sky's own clip lit it, a blue
    // ring pixel in a region of the sky's size is sky).
    std::vector<std::uint8_t> candidates(fused.labels.size(), 0);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const auto reason = static_cast<MaskReason>(colour.reasons[i]);
      if (static_cast<GeometryLabel>(geometry.labels[i]) != GeometryLabel::kOpenSky ||
          IsSky(static_cast<MaskLabel>(fused.labels[i])) || !plausible_colour(i, reason)) {
        continue;
      }
      const bool dark = (reason == MaskReason::kDark || reason == MaskReason::kColour) && !bright_enough(i);
      const bool bloom = co.dark_blue_bloom && bloom_taken && reason == MaskReason::kBloom;
      candidates[i] = dark || bloom ? 1 : 0;
    }
    // Not measured also because the model alone vouches for it, and a curtain wall the model lacks
    // mirrors the blue sky as one large region too (held-out glass-facades 21: 0.27 points of
    // false sky, its dome 1.73 -> 2.09 % when taken as measured).
    take_dark_blue(candidates, local.city_only_dark_blue);
  }
  if (options.unknown_growth && (!city_only || options.city_only.unknown_growth)) {
    // The measured sky first, then the bloom from all of it: a path through the bloom would
    // reach sky beyond it that the measured growth did not join (the bloom's values are a
    // clipped neighbour's spill, not the sky's steps), and that would change the dome.
    // Dim smooth sky: the measured growth's candidates that fail only the brightness floor.
    const bool dim = options.unknown_growth_dim && radiance != nullptr && !std::isnan(reference);
    const std::vector<float> spread = dim ? fusion_internal::LocalSpread(*radiance) : std::vector<float>{};
    const auto dim_smooth_sky = [&](std::size_t i, MaskReason reason) {
      return dim && spread[i] <= options.unknown_growth_dim_max_spread && plausible_colour(i, reason) &&
             Brightest(Balanced(*radiance, i, options.white_balance)) >=
                 options.unknown_growth_dim_min_relative_brightness * reference;
    };
    const bool pale_growth = options.unknown_growth_pale && pale_ratio_ok && geometry.lidar_and_city;
    // The open sky's band that the pale overturn leaves: pale cloud that runs across it joins the
    // unknown's to the deep open sky; a wall there stands out by its step.
    const bool pale_band = pale_growth && options.unknown_growth_pale_band && !pale_depth_px.empty();
    const auto pale_band_candidate = [&](std::size_t i) {
      const auto reason = static_cast<MaskReason>(colour.reasons[i]);
      return pale_band && static_cast<GeometryLabel>(geometry.labels[i]) == GeometryLabel::kOpenSky &&
             !IsSky(static_cast<MaskLabel>(fused.labels[i])) && reason == MaskReason::kColour &&
             !pale_ratio_ok_at(i) && plausible_colour(i, reason, /*pale_ratio_ok=*/true) && bright_enough(i);
    };
    const auto unknown_candidate = [&](std::size_t i, bool bloom, bool band) {
      const auto reason = static_cast<MaskReason>(colour.reasons[i]);
      if (band && pale_band_candidate(i)) return true;
      if (static_cast<GeometryLabel>(geometry.labels[i]) != GeometryLabel::kUnknown) return false;
      if (IsSky(static_cast<MaskLabel>(colour.labels[i]))) return true;
      if (!colour_failure(reason) || (reason == MaskReason::kBloom) != bloom) return false;
      if (pale_growth && reason == MaskReason::kColour && plausible_colour(i, reason, /*pale_ratio_ok=*/true) &&
          bright_enough(i)) {
        return true;
      }
      return plausible_sky(i, reason) || (!bloom && dim_smooth_sky(i, reason));
    };
    const auto grow = [&](bool bloom, bool band) {
      std::vector<fusion_internal::GrowthRole> roles(fused.labels.size(), fusion_internal::GrowthRole::kNone);
      for (std::size_t i = 0; i < roles.size(); ++i) {
        const auto g = static_cast<GeometryLabel>(geometry.labels[i]);
        const bool sky = IsSky(static_cast<MaskLabel>(fused.labels[i]));
        const bool overturned = fused.labels[i] != colour.labels[i] && g != GeometryLabel::kMargin;
        if (band && sky && g == GeometryLabel::kOpenSky && !pale_ratio_ok_at(i)) {
          // Through the band the growth starts from the deep open sky only, and the band's sky
          // passes it on: a wall the discs missed may hold a pixel eq. 1 took.
          roles[i] = fusion_internal::GrowthRole::kCandidate;
        } else if (sky && (g == GeometryLabel::kOpenSky || (bloom && overturned))) {
          roles[i] = fusion_internal::GrowthRole::kSeed;
        } else if (unknown_candidate(i, bloom, band)) {
          roles[i] = fusion_internal::GrowthRole::kCandidate;
        }
      }
      const std::vector<std::uint8_t> grown = fusion_internal::GrowFromSeeds(
          roles, colour.width_px, colour.height_px, radiance, options.unknown_growth_max_step);
      for (std::size_t i = 0; i < grown.size(); ++i) {
        if (grown[i] == 0 || IsSky(static_cast<MaskLabel>(fused.labels[i]))) continue;
        take_as_sky(i, static_cast<MaskReason>(colour.reasons[i]));
        ++local.grown_into_unknown;
      }
    };
    grow(/*bloom=*/false, /*band=*/false);
    // A second measured pass across the band adds to the first and takes nothing from it.
    if (pale_band) grow(/*bloom=*/false, /*band=*/true);
    if (options.unknown_growth_bloom && !city_only) grow(/*bloom=*/true, /*band=*/false);
  }
  // Not with lidar alone by default: its unknown holds the lit walls above the scanned tops, whose
  // clipped windows sit in the wall's own glare (dev seeds: clear 101 and 107, 0.02-0.04 -> 0.20-0.23 %
  // false sky, the rings of glints taken as sky).
  const bool ring_sources = geometry.lidar_and_city || options.sky_ring_lidar_alone;
  if (options.sky_ring && ring_sources && !city_only && !geometry.open_sky_city_only && radiance != nullptr) {
    // With both sources the ring may be as warm as sunlit cloud deep in the open sky (the pale bar).
    const bool pale_ring = options.sky_ring_pale && geometry.lidar_and_city;
    const auto plausible_ring = [&](std::size_t i) {
      return plausible_colour(i, MaskReason::kBloom, pale_ring) && bright_enough(i);
    };
    TakeSkyRings(colour, geometry, options, plausible_ring, radiance, fused, local);
  }
  if (options.dark_blue_with_lidar && !city_only && !geometry.open_sky_city_only && radiance != nullptr) {
    // Blue sky between bright clouds: under the open sky's share, past a step no growth crosses.
    std::vector<std::uint8_t> candidates(fused.labels.size(), 0);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const auto g = static_cast<GeometryLabel>(geometry.labels[i]);
      const auto reason = static_cast<MaskReason>(colour.reasons[i]);
      if ((g != GeometryLabel::kOpenSky && g != GeometryLabel::kUnknown) ||
          IsSky(static_cast<MaskLabel>(fused.labels[i])) || !plausible_colour(i, reason)) {
        continue;
      }
      candidates[i] = (reason == MaskReason::kDark || reason == MaskReason::kColour) && !bright_enough(i) ? 1 : 0;
    }
    take_dark_blue(candidates, local.lidar_dark_blue);  // no bloom among them: reason kGeometry
  }
  const bool margin_sources = geometry.lidar_and_city || options.margin_growth_lidar_alone;
  if (options.margin_growth && margin_sources && !city_only && !geometry.open_sky_city_only && radiance != nullptr) {
    // With both sources a ratio failure may be as warm as sunlit cloud deep in the open sky.
    const bool pale = options.margin_growth_pale && pale_ratio_ok && geometry.lidar_and_city &&
                      RatioFailureShare(colour, fused) >= options.margin_growth_pale_min_share;
    const auto plausible_margin = [&](std::size_t i, MaskReason reason) {
      return plausible_colour(i, reason, pale && reason == MaskReason::kColour) && bright_enough(i);
    };
    TakeMarginGrowth(colour, geometry, options, plausible_margin, radiance, fused, local);
  }
  const bool edge_sources = geometry.lidar_and_city || options.solid_edge_growth_lidar_alone;
  if (options.solid_edge_growth && edge_sources && !city_only && !geometry.open_sky_city_only && radiance != nullptr) {
    const auto plausible_edge = [&](std::size_t i, MaskReason reason) {
      return plausible_colour(i, reason) && bright_enough(i);
    };
    TakeSolidEdgeGrowth(colour, geometry, options, plausible_edge, radiance, fused, local);
  }
  const bool speckle_sources = geometry.lidar_and_city || options.sky_speckles_lidar_alone;
  if (options.sky_speckles && speckle_sources && !city_only && !geometry.open_sky_city_only) {
    TakeSkySpeckles(colour, geometry, options, fused, local);
  }
  if (options.thin_dark_lines && radiance != nullptr) {
    RevertThinDarkLines(colour, *radiance, options, fused, local);
  }
  fused.label_counts = {};
  fused.reason_counts = {};
  for (std::size_t i = 0; i < fused.labels.size(); ++i) {
    ++fused.label_counts.at(fused.labels[i]);
    ++fused.reason_counts.at(fused.reasons[i]);
  }
  if (counts != nullptr) *counts = local;
  return fused;
}

}  // namespace skydome
