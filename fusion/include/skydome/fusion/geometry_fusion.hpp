#pragma once
// The fusion of an image's colour mask with its geometry labels (issue 5, docs/geometry_masks.md):
// - geometry solid (building, dense vegetation, ground, other, margin): not sky, whatever the
//   colour says (bright walls and windows pass eq. 1);
// - geometry open sky: sky even where eq. 1 fails (dark clouds, sky that c_min's brightness rank
//   throws away, bloom): the colour's label where it says sky, else cloud (bloom: sky not
//   measured, in the mask but not in the fit); but only where the pixel is plausibly sky by its
//   colour (not warm, not strongly coloured, not much darker than the image's open sky), and
//   never where it is overexposed;
// - unknown, foliage (sky through leaves) and not cast: the colour mask as it is;
// - open sky from a city model alone (GeometryLabels::open_sky_city_only) must pass stricter
//   colour checks (FusionOptions::CityOnly): the model lacks trees, cranes and whole buildings;
//   what the colour's morphology removed is taken there only inside a large fused sky region;
//   dark blue sky (and blue bloom) that only the brightness or the glare's source refused is
//   taken there, as sky not measured, where it forms a large region (CityOnly::dark_blue_sky);
//   with lidar the same test takes it under the open sky and the unknown
//   (FusionOptions::dark_blue_with_lidar).
#include <array>
#include <cstddef>
#include <span>

#include "skydome/core/linear_image.hpp"
#include "skydome/fusion/geometry_labels.hpp"
#include "skydome/segmentation/sky_mask.hpp"

namespace skydome {

struct FusionOptions {
  /// Open sky overturns a colour failure only where the pixel's chroma (max - min) / max of its
  /// white-balanced radiance is at most this, or blue is its brightest channel: bloom and haze
  /// warm the sky a little and deep blue sky is strongly coloured, but a strongly coloured pixel
  /// of another hue (a yellow crane the data does not know) is not sky. Default 0.4.
  double open_sky_max_chroma = 0.4;
  /// A pixel bright enough for c_min that failed eq. 1's ratio (R - B) / (max - min) < c_b is
  /// overturned only where its ratio is at most this relaxed bar (white-balanced radiance; 0 for
  /// a grey pixel): grey and bluish clouds pass, warm lit walls do not. In [-1, 1]; 1: always.
  double open_sky_max_ratio = 0.0;
  /// Under open sky the geometry vouches for (not the city model alone, not the growth into the
  /// unknown), a bright pixel that failed the ratio is overturned whatever its ratio when it passes
  /// the warmth bar (open_sky_max_warmth): a sunlit cloud a hair warm, (1, 0.95, 0.86), has ratio
  /// +1 like an ochre wall, and the warmth, not the ratio, tells a lit wall (0.25-0.37) from it
  /// (0.05-0.15; docs/geometry_masks.md, "Pale sunlit cloud"). Default on since session 13, with
  /// the depth below: dev seeds 105-108 have such cloud (cloudy 105 and 108: 21.7 and 17.0 %
  /// missed without it; "Switches on 48 development segments").
  bool open_sky_pale_ratio_failures = true;
  /// ... and only at least this many pixels (chessboard) inside the open sky, from the nearest
  /// pixel of another geometry label: a lit wall the lidar's discs missed is open sky only in a
  /// thin band beside the scan (dev seeds: clear 102-104 and worn-sensor 102-104 lost 0.3-0.9
  /// points of dome to such walls with the rule at every depth; none at 10 px), a sunlit cloud
  /// fills the open sky. 0: every depth. In [0, 1024]. Default 10 (docs/geometry_masks.md,
  /// "Switches on 48 development segments").
  int open_sky_pale_min_depth_px = 10;
  /// ... and there the warmth bar is this where it is above open_sky_max_warmth, for a dark or a pale
  /// failure alike: sunlit cloud under the sun of the development seeds reaches 0.15-0.20
  /// (cloudy 104, 105 and 108: 0.41 M of the 0.42 M open-sky pixels the colour failed in that
  /// band over the 48 dev segments, both sources, are cloud); the lit walls the discs missed
  /// that reach it lie in the thin band beside the scan (clear and worn-sensor 104: 1.1 % false
  /// sky with the bar at every depth, none from 10 px). In [-1, 1]. Default 0.20
  /// (docs/geometry_masks.md, "Warm sunlit cloud, session 14").
  double open_sky_pale_max_warmth = 0.20;
  /// Open sky overturns a colour failure only where the pixel is not warm: (R - B) / max(R, G, B)
  /// of its white-balanced radiance at most this. The sky is blue or grey (dark clouds, sky that
  /// c_min throws away: at or below 0 within the noise); a sunlit wall or balcony that neither
  /// source knows, above a roofline, is warm like the sun that lights it. Unlike eq. 1's ratio
  /// (R - B) / (max - min) it is stable on grey pixels, so it applies to dark ones too. In
  /// [-1, 1]; 1: no test. Default 0.15 (dev seeds: sky at most 0.05, the bloom-warmed overcast
  /// deck up to ~0.15, the walls it let through 0.25-0.37; docs/geometry_masks.md).
  double open_sky_max_warmth = 0.15;
  /// ... and only where its brightest white-balanced channel is at least this share of the
  /// median of the image's open-sky pixels (those the geometry calls open sky, not overexposed):
  /// a wall the data does not know, in the shadow of the street, is darker than the sky around
  /// it; a dark cloud is not that much darker; glass mirrors the sky at its reflectance (coated
  /// curtain-wall glass, R0 0.35: under 0.5 of the sky up to 75 deg of incidence). 0: no
  /// brightness test. Fewer than `open_sky_reference_min_pixels` open-sky pixels in the image: no
  /// test. Default 0.7, the city-only share (0.5 until session 7; docs/geometry_masks.md, "Glass
  /// facades").
  double open_sky_min_relative_brightness = 0.7;
  std::size_t open_sky_reference_min_pixels = 500;
  /// ... and at least `open_sky_min_segment_share` of the segment's sky brightness, where it is
  /// known: the median of the brightest radiance channel (not white-balanced) over every image's
  /// sky samples of a first pass (the run's second, cloud-accepting pass under an overcast sky
  /// has it). The sky is one sky for every image: a wall neither source knows can be all of a
  /// side camera's open sky, and so its own reference above, but it stays far below the sky the
  /// other images see (development seed cloudy 104: a shaded far wall at 1/20 of it). A cloud's
  /// base or the horizon's deck under the zenith's is a few times darker, not ten. NaN (default):
  /// unknown, no test. Share default 0.1.
  double segment_sky_brightness = std::numeric_limits<double>::quiet_NaN();
  double open_sky_min_segment_share = 0.2;
  /// Where the segment's sky brightness is known (the overcast regime's second pass), the
  /// colour's own sky under the unknown, foliage and margin labels is not sky (reason kDark)
  /// where its brightest channel is below `open_sky_min_segment_share` of it, as an open-sky
  /// overturn would be: the cloud-accepting set calls a wall above its scanned top cloud, and no
  /// wall under an overcast deck is lit like the sky (albedo rho: at most rho / 2 of it).
  /// Development seed overcast 101, lidar alone: those walls at 0.1-0.3 of the segment's sky,
  /// the sky under the unknown at 0.8 and above (docs/geometry_masks.md, "Walls under an
  /// overcast deck"). Default true.
  bool colour_sky_min_segment_share = true;
  /// ... and, there too, not sky where it is textured: the 3x3 spread (max - min) / max of the
  /// brightest channel over the pixel and its neighbours that the colour also calls sky is above
  /// this. The deck is smooth (render or sensor noise: 9 draws of 1-2 % span under 0.1); a pale
  /// wall above its scanned top, balconies, windows and the tone of its render are not (seeds 33
  /// and 34, lidar alone: such walls at 0.1-0.3; docs/geometry_masks.md, "Textured walls under an
  /// overcast deck"). 0: off. Default 0.15.
  double colour_sky_max_spread = 0.15;
  /// What open sky makes of the bloom (pixels within the bloom radius of an overexposed one, not
  /// overexposed themselves) where the colour plausibility holds. kSkyNotMeasured (default): sky
  /// in the mask (the rule: only overexposure is kept out), reason kept as kBloom, its
  /// radiance left out of the fit, the veil and the dome (the spill of a clipped neighbour and the
  /// glare are not the sky's values). kSky: cloud, measured like any sky. kNotSky: left as the
  /// colour said.
  enum class Bloom { kNotSky, kSkyNotMeasured, kSky };
  Bloom open_sky_bloom = Bloom::kSkyNotMeasured;
  /// Open sky that a city model alone vouches for (GeometryLabels::open_sky_city_only; never
  /// with lidar in the scene): a city model is incomplete by nature (LoD1/LoD2, buildings
  /// missing, no trees or cranes), so its open sky is weaker evidence and the colour must agree
  /// more (docs/geometry_masks.md, "City model alone"). Needs the radiance.
  struct CityOnly {
    bool on = true;
    /// The brightness test's share, in place of open_sky_min_relative_brightness, against a
    /// reference that keeps the image's clipped open sky at its stored values (a lower bound:
    /// where the true sky clips, the unclipped "open sky" left is mostly what the model lacks,
    /// and the sky must not be measured against the wall). Dev seeds: the overturns between 0.5
    /// and 0.7 of the reference were 95 % walls. Default 0.7.
    double min_relative_brightness = 0.7;
    /// The image's open sky is not taken at all (the colour decides) where its reference is
    /// below this share of the median of the pixels the model calls building (bloom left out,
    /// clipped at stored values): sky lights the walls, and a surface lit by the sun and the sky
    /// is at most a few times brighter than the sky (dev seeds: real sky 0.24-16 x the walls, a
    /// missing building filling a side camera's open sky 0.08). 0: no test. Default 0.15.
    double min_sky_to_wall = 0.15;
    /// A pixel is overturned only where at least `vote_min_share` of the open-sky pixels (not
    /// overexposed) within `vote_radius_px` (a square window) are sky by the colour or pass the
    /// checks: a sky region passes as a whole, a textured wall the model lacks here and there.
    /// Defaults 3 (7 x 7) and 1/3 (dev seeds: 1/2 lost 5 % of the overturned overcast deck).
    int vote_radius_px = 3;
    double vote_min_share = 1.0 / 3.0;
    /// What the colour's morphology removed (sky colour too thin for its opening or in a
    /// component too small: a window mirroring the sky, or the rim and speckle of a sky region)
    /// is overturned, where it passes the checks above, only inside an 8-connected component of
    /// the fused sky (the colour's sky, the other overturns and these candidates) of at least
    /// this share of the image's pixels: the morphology's own small-component test, asked again
    /// of the fused sky. A window of a building the model lacks stays an island in its wall; the
    /// eroded corner of a sky region, and sky speckled around c_min that the opening broke up,
    /// join the region the fusion made whole. A removal counts in the neighbourhood vote only
    /// once admitted (a window must not vouch for its wall). Default 0.01, MorphologyOptions'
    /// min_component_fraction. 0: every candidate (the rule before); 1: none but a whole-image sky.
    double morphology_min_component_fraction = 0.01;
    /// The bloom under the model's open sky is taken (as sky not measured) only within the bloom
    /// radius of an overexposed pixel whose glare the data explains: one the model calls solid
    /// (a clipped wall, a glint on glass it knows) or one within `sun_glare_deg` of the sun. An
    /// overexposed "open sky" pixel far from the sun may be a glint on the glass of a building
    /// the model dropped, and the ring around it is that building. It may also be clipped sky (a
    /// bright cloud, the overcast deck): that ring is lost, sky not measured either way, so the
    /// dome does not change, only the mask. Needs FusionOptions::sun_angle_deg (empty: off).
    /// docs/geometry_masks.md, "City model alone: the bloom's source".
    bool bloom_needs_source = true;
    /// With bloom_needs_source, a second source the data explains: clipped sky. An 8-connected
    /// blob of overexposed pixels whose surround (the open-sky pixels beyond the bloom radius,
    /// within `bloom_surround_px` more, nearer to it than to any other blob) holds at least
    /// `bloom_surround_min_pixels` pixels and `bloom_surround_min_coverage` times its ring's,
    /// and is sky by the votes (the colour's sky, or a failure plausibly sky) for at least
    /// `bloom_surround_min_sky_share` of them, has its ring taken: a bright cloud or the deck
    /// sits in sky, a glint on the glass of a dropped building in its facade. Those ring pixels
    /// do not count in the neighbourhood vote (their values are the glare's). Defaults 16 px
    /// (the bloom radius), 16, 0.5, 0.95. docs/geometry_masks.md, "City model alone: the ring's
    /// source per blob".
    bool bloom_sky_surround = true;
    int bloom_surround_px = 16;
    std::size_t bloom_surround_min_pixels = 16;
    double bloom_surround_min_coverage = 0.5;
    double bloom_surround_min_sky_share = 0.95;
    /// With bloom_needs_source, the sun explains an overexposed blob's glare only where the
    /// colour's own sky (eq. 1 and 2 passed) is at least `sun_glare_min_colour_sky_share` of
    /// the blob's surround (bloom_sky_surround's: the open-sky pixels beyond the ring). A blob
    /// with fewer than `bloom_surround_min_pixels` of its own is judged by its cluster (the
    /// 8-connected component of overexposed and bloom pixels together); with fewer there too (a
    /// clip between modelled roofs) the sun's explanation stands. The sun's disc, aureole and
    /// the clipped cloud near it lie in sky; a sunlit wall the model lacks, the sun behind it,
    /// glints in a wall that eq. 1 refuses all around them (seen seeds cloudy and glass-facades
    /// 37: the glints 1.5-40 deg from the hidden sun). A blob refused here may still be clipped
    /// sky by the test above. Off by default: on the development seeds it costs more missed sky
    /// than it saves false sky (docs/geometry_masks.md, "City model alone: the sun's glare needs
    /// the sun in sight").
    bool sun_glare_colour_sky = false;
    /// With bloom_needs_source, the sun explains no glare in an image where its disc (0.267 deg
    /// of its direction) lies under the model's open sky and under half of those pixels clipped:
    /// the sun is not in sight (a wall the model lacks, or a deck, hides it). Off by default
    /// (docs/geometry_masks.md, "City model alone: the sun's glare needs the sun in sight").
    bool sun_disc_must_clip = false;
    double sun_glare_min_colour_sky_share = 0.1;
    /// Dark blue sky: an open-sky pixel that eq. 1 failed as dark (or by its ratio) and that
    /// passes every check above but the brightness share is sky not measured (in the mask, out of
    /// the fit: a curtain wall the model lacks mirrors the sky as a large blue region too) where
    /// it is blue (white-balanced
    /// (R - B) / max(R, G, B) at most `dark_blue_max_warmth`), at least
    /// `dark_blue_min_relative_brightness` of the reference, and in an 8-connected component of
    /// such pixels of at least `dark_blue_min_component_fraction` of the image. A bright or
    /// clipped cloud sets the exposure and the reference; the blue sky beside it is dark and
    /// deep blue. A wall is grey or warm, or, lit by the blue sky alone, far darker (dev seeds:
    /// 99 % of such wall pixels below 0.07 of the reference); a pane of glass mirroring the sky
    /// is small. Not in an image whose open sky is darker than its walls. With `dark_blue_bloom`
    /// the bloom the rules above left (for its brightness or its glare's source) is a candidate
    /// too: a blue ring pixel in a region of the sky's size is sky, whatever lit it.
    /// Defaults on, -0.3, 0.2, 0.01, on (docs/geometry_masks.md, "City model alone: dark blue
    /// sky").
    bool dark_blue_sky = true;
    bool dark_blue_bloom = true;
    /// A pixel eq. 1 called dark votes for the sky (and is overturned) only where its 3x3 spread
    /// (max - min) / max of the brightest channel is at most this: the shaded wall of a building
    /// the model lacks is textured (seen clear 44: the false sky's spread 0.08 / 0.13 / 0.21 at the
    /// 10th / 50th / 90th percentile, the image's open sky 0.03 / 0.05 / 0.07). A textured dark
    /// pixel gets its vote back where two thirds of its window vote sky (the sky's own noise).
    /// 0 = off; default 0.07, the dim sky's bar (docs/geometry_masks.md, "City model alone:
    /// textured dark walls, session 20").
    double dark_max_spread = 0.07;
    double dark_blue_max_warmth = -0.3;
    double dark_blue_min_relative_brightness = 0.2;
    double dark_blue_min_component_fraction = 0.01;
    /// margin_colour_sky_not_measured where the city model alone made the labels: its margin
    /// follows edges the model knows (a building it dropped has none), so the colour's sky there
    /// is as trustworthy as with lidar. docs/geometry_masks.md, "The city model's margin, session 16".
    bool margin_colour_sky = true;
    /// The measured growth into the unknown (unknown_growth, not its bloom pass) where the city
    /// model alone made the labels, seeded by the open sky the checks above took: the unknown is
    /// then the street beyond the model's extent, below its tops. docs/geometry_masks.md, "The
    /// city model's margin, session 16".
    bool unknown_growth = true;
  };
  CityOnly city_only;
  /// Unknown pixels that failed the colour tests but are plausibly sky (the checks above) are
  /// sky where they join, 4-connected through such pixels and the colour's sky, the open sky the
  /// geometry vouches for, each step between two pixels whose brightest channels differ by at
  /// most `unknown_growth_max_step` of the larger (0: any step): the sky is one smooth region,
  /// and a roof line the data missed stands out of it by its colour or its edge. Not where a city
  /// model alone vouches for the open sky (weaker evidence). docs/geometry_masks.md, "Sky grown
  /// into the unknown".
  bool unknown_growth = true;
  double unknown_growth_max_step = 0.05;
  bool unknown_growth_bloom = false;
  /// Dim smooth sky (session 11): a measured candidate of the growth (not the bloom) that fails
  /// only the brightness test (open_sky_min_relative_brightness) is one still where its
  /// brightest channel is at least `unknown_growth_dim_min_relative_brightness` of the image's
  /// open-sky median and its 3x3 neighbourhood is smooth: (max - min) / max of the brightest
  /// channel at most `unknown_growth_dim_max_spread`. Under a deck the sky a few degrees up at
  /// the street's end is half the brightness of the sky at 45 deg (Moon and Spencer), below the
  /// 0.7 floor; a shaded wall as dark is textured (dev seeds: 3x3 spread median 0.29-0.75, open
  /// sky 0.03-0.05, its 90th percentile 0.04-0.07). Default on since session 13: dev seeds
  /// 105-108 have such sky (clear 105, cloudy 107 over 3 % missed without it; docs/geometry_masks.md,
  /// "Dim smooth sky and the margin's sky", "Switches on 48 development segments").
  bool unknown_growth_dim = true;
  /// Pale sunlit cloud in the unknown (session 14): with both a lidar scan and a city model in the
  /// scene, a growth candidate that failed eq. 1's ratio (bright enough for c_min) passes the
  /// ratio as under deep open sky (open_sky_pale_ratio_failures, with open_sky_pale_max_warmth):
  /// it still has to join the open sky through steps of at most unknown_growth_max_step. Not with
  /// lidar alone, whose unknown holds the lit walls above the scanned tops (dev seeds: false sky
  /// summed 1.07 -> 3.0 %), nor for the dark failures (a shaded wall the lidar missed took 5 %
  /// of clear 104's left camera). Default true (docs/geometry_masks.md, "Warm sunlit cloud,
  /// session 14").
  bool unknown_growth_pale = true;
  /// ... and, with it, the open sky's own band where the pale overturn does not act (within
  /// open_sky_pale_min_depth_px of another label): a pale failure of eq. 1's ratio there that
  /// passes the pale checks is a candidate of the same growth, taken only where it joins the deep
  /// open sky through steps of at most unknown_growth_max_step. The band is refused to keep out a
  /// lit wall the discs missed beside the scan; a wall stands out of the sky by the step at its
  /// edge, a sunlit cloud running across the band does not (dev seeds cloudy 105 and 108: the
  /// band cut the unknown's pale cloud off from the open sky). docs/geometry_masks.md, "Pale
  /// cloud across the band and dark blue sky, session 15". Default true.
  bool unknown_growth_pale_band = true;
  /// Dark blue sky where there is lidar (alone or with a city model; session 15): the city-only
  /// rule's test (CityOnly::dark_blue_max_warmth, _min_relative_brightness,
  /// _min_component_fraction) on the open-sky and unknown pixels the overturns and the growth
  /// left that failed eq. 1 as dark (or by its ratio) and pass every plausibility check but the
  /// brightness share: blue (warmth at most -0.3), at least 0.2 of the image's open sky, in an
  /// 8-connected component of such pixels of at least 1 % of the image; sky not measured. A
  /// bright sunlit cloud sets the open sky's median, and the blue sky between the clouds lies at
  /// 0.25-0.35 of it, under the 0.7 share, and beyond a step the growth cannot cross; a wall in
  /// the shade is far darker (dev seeds cloudy 105 and 107; docs/geometry_masks.md, "Pale cloud
  /// across the band and dark blue sky, session 15"). Default true.
  bool dark_blue_with_lidar = true;
  /// The ring of clipped sky where the geometry cannot tell (session 16): where there is lidar
  /// (alone or with a city model), after the growth, a bloom pixel under the unknown (and with
  /// `sky_ring_margin` the margin) that passes every plausibility check (with both sources and
  /// `sky_ring_pale` the warmth bar open_sky_pale_max_warmth, as sunlit cloud deep in the open
  /// sky) is sky where it lies in the ring of an overexposed blob whose surround
  /// (CityOnly::bloom_surround_px wide beyond the bloom radius, at least
  /// CityOnly::bloom_surround_min_pixels and `sky_ring_min_coverage` of its ring pixels; only
  /// pixels the geometry leaves to the colour count) the fused mask calls sky for at least
  /// `sky_ring_min_sky_share` of it, and joins the fused sky or that blob through such pixels,
  /// each step between two of them at most `sky_ring_max_step` of the larger brightest channel
  /// (0: any; a dark wall inside the glare stands out by the drop at its edge):
  /// the city-alone rule's per-blob test (CityOnly::bloom_sky_surround) asked of the fused sky.
  /// Clipped cloud and the sun's glare sit in sky; a glint sits in its wall. The ring's values
  /// climb toward the clip faster than the growth's steps allow. Sky not measured unless
  /// `sky_ring_measured`. Not with lidar alone unless `sky_ring_lidar_alone` (its unknown holds
  /// the lit walls above the scanned tops). Default on (dev seeds: missed sky falls on every
  /// segment it changes, false sky at most 0.198 %, the domes the same to the byte).
  /// docs/geometry_masks.md, "The ring of clipped sky in the unknown, session 16".
  bool sky_ring = true;
  bool sky_ring_margin = true;
  bool sky_ring_pale = true;
  bool sky_ring_measured = false;
  bool sky_ring_lidar_alone = false;
  double sky_ring_min_sky_share = 0.85;
  double sky_ring_min_coverage = 0.1;
  double sky_ring_max_step = 0.3;
  /// Thin dark lines (session 17): sky the rules made against the colour (the open-sky overturns,
  /// the growth, the rings, dark blue sky) goes back to the colour's verdict where the pixel is
  /// darker than the sky on both sides of it along one of four directions, by
  /// `thin_dark_min_contrast` of the darker side's brightest pixel within
  /// `thin_dark_max_half_width_px`: a cable, mast or pole 1-3 px wide in front of the sky that
  /// neither source holds (the sky is smooth at that scale: ramps and steps, no valleys).
  /// docs/geometry_masks.md, "Thin dark lines in the sky, session 17".
  bool thin_dark_lines = false;
  double thin_dark_min_contrast = 0.25;
  int thin_dark_max_half_width_px = 2;
  /// ... and the colour's own sky on such a line is not sky either (reason kMorphology).
  bool thin_dark_colour_sky = false;
  /// Where there is lidar (alone or with a city model): a safety-margin pixel the colour calls
  /// sky is sky not measured (MaskLabel::kSkyNotMeasured, reason kGeometry) instead of not sky:
  /// right in the mask where the colour is (the city model's margin, 0.6 m + 0.2 deg around edges
  /// it places within +-0.5 m, is two-thirds sky on the development seeds), out of the fit and the
  /// dome, which the margin protects. It seeds no growth. docs/geometry_masks.md, "Dim smooth sky
  /// and the margin's sky". Default on (session 11: the domes cannot change, and on the fresh
  /// seeds 25 and 26 it lowered missed sky on 9 of 12 segments with both sources and 7 of 12 with
  /// lidar alone, raising it on none).
  bool margin_colour_sky_not_measured = true;
  /// The margin's sky grown from the fused sky (session 17): where there is lidar (with both
  /// sources unless `margin_growth_lidar_alone`), after every other rule, a safety-margin pixel
  /// the colour refused as dark, by its ratio or by the morphology (with `margin_growth_bloom` the
  /// bloom too) that passes every plausibility check (the pale warmth bar of sunlit cloud deep in
  /// the open sky for the ratio's failures) and joins the fused sky through such pixels, each step
  /// at most unknown_growth_max_step of the larger brightest channel, is sky not measured (reason
  /// kGeometry, the bloom keeps kBloom), as the margin's colour sky is: over a roofline beyond the
  /// scanner's reach the margin is mostly sky, and a wall's edge stands out of it by its step.
  /// With `margin_growth_measured_seeds` only measured sky seeds it. docs/geometry_masks.md, "The
  /// margin's sky grown from the fused sky, session 17". Default on (48 dev seeds, bench: missed
  /// 70.94 -> 60.72 summed, false 1.040 -> 1.101, the domes byte-identical end to end).
  bool margin_growth = true;
  bool margin_growth_bloom = true;
  bool margin_growth_lidar_alone = false;
  bool margin_growth_measured_seeds = false;
  /// ... the ratio's failures judged by the pale warmth bar (true) or by the ratio itself (false).
  bool margin_growth_pale = true;
  /// ... and only in an image whose fused sky holds at least this share of the colour's ratio
  /// failures (sunlit cloud the pale rules took): in a clear sky the margin's ratio failures are
  /// lit walls (dev seeds clear 101, 107, 108), under sunlit cumulus mostly the cloud (0: always).
  double margin_growth_pale_min_share = 0.1;
  /// Speckles inside the fused sky (session 17): where there is lidar (with both sources unless
  /// `sky_speckles_lidar_alone`), last of all, an 8-connected component of at most
  /// `sky_speckles_max_px` pixels the fusion left that the colour refused as dark, by its ratio, by
  /// the morphology or as bloom, under the open sky, the unknown or the margin, whose every
  /// 8-neighbour is fused sky, is sky not measured (reason kGeometry, the bloom keeps kBloom): a
  /// pixel or two of a sunlit cloud's noise that failed the plausibility on its own. A wall, a
  /// pole or a cable is no such island (the geometry calls them solid, or they touch what it
  /// does). Default off: on the 48 dev seeds (bench) it takes 2.0 points of missed sky for 1.7 %
  /// more false sky, the poorest trade of the session's rules. docs/geometry_masks.md, "The margin's sky grown from the fused
  /// sky, session 17".
  bool sky_speckles = false;
  bool sky_speckles_lidar_alone = false;
  int sky_speckles_max_px = 4;
  /// The silhouette's overhang (session 18): with both sources (lidar alone too with
  /// `solid_edge_growth_lidar_alone`), after the margin's growth, a building pixel at most
  /// `solid_edge_max_depth_px` inside the geometry's silhouette (4-connected, from the margin,
  /// the open sky, the unknown or foliage) that the colour refused as bloom (with
  /// `solid_edge_growth_failures` also dark, by its ratio or by the morphology) or took as sky
  /// (`solid_edge_growth_colour_sky`), that passes every plausibility check and joins the fused
  /// sky through such pixels, each step at most unknown_growth_max_step of the larger brightest
  /// channel, is sky not measured (reason kGeometry, the bloom keeps kBloom). The geometry's solid
  /// is wider than the building: a lidar disc reaches up to its radius past the last scanned
  /// point, the wall hulls 0.5 m past a cell's points, the LoD2 roofs are placed within
  /// +-0.5 m; the margin lies outside that. A real roofline stands out of the sky by the step
  /// at its edge, which the growth does not cross. docs/geometry_masks.md, "The silhouette's
  /// overhang, session 18". Default off here (the library and the bench; `skydome run` decides).
  bool solid_edge_growth = false;
  int solid_edge_max_depth_px = 8;
  bool solid_edge_growth_colour_sky = false;
  bool solid_edge_growth_failures = false;
  bool solid_edge_growth_lidar_alone = false;
  /// ... the bloom only at least this far from the sun, degrees (`sun_angle_deg`; 0, or no sun
  /// angles: everywhere). Near the sun its glare outshines the step at a real wall's edge.
  double solid_edge_min_sun_deg = 40.0;
  /// ... and only where its brightest channel is at least this share of the mean of the fused
  /// sky within `solid_edge_local_radius_px` (at least 16 sky pixels there; 0: no test): a pane
  /// that mirrors the sky is 0.35-0.6 of it, the sky the silhouette overhangs is the sky.
  double solid_edge_min_local_share = 0.8;
  int solid_edge_local_radius_px = 12;
  /// ... and at most this many times as bright (0: no bound; a roof in the glare is brighter
  /// than the sky beside it), its blue share B / (R + G + B) at most `solid_edge_max_blue_gap`
  /// from the sky's beside it (0: no test; a grey roof 0.30 under a sky of 0.44).
  double solid_edge_max_local_ratio = 0.0;
  double solid_edge_max_blue_gap = 0.05;
  /// ... grown only from fused sky in 4-connected components of at least this share of the image's
  /// pixels (0: any): a pane that mirrors the sky, taken as sky between its frames, seeds nothing.
  double solid_edge_min_seed_share = 0.0065;
  double unknown_growth_dim_min_relative_brightness = 0.5;
  /// 0.07 since session 20 (0.1 before): the open sky's 90th percentile of the spread is 0.04-0.07
  /// on the development images, and a worn sensor's blur smooths a shaded wall the scan did not
  /// reach to 0.07-0.1 (seen worn-sensor 43, lidar alone: 0.694 -> 0.103 % false sky).
  double unknown_growth_dim_max_spread = 0.07;
  /// For CityOnly::bloom_needs_source: per pixel, the angle between its ray and the sun, degrees
  /// (empty: unknown, the rule is off); overexposed pixels within `sun_glare_deg` of the sun are
  /// its own; the colour mask's bloom radius (SkyMaskOptions::bloom_radius_px at the image's size).
  std::span<const float> sun_angle_deg;
  double sun_glare_deg = 60.0;
  int bloom_radius_px = 16;
  /// The camera's white balance (CameraSpec::white_balance), applied to the relative radiance
  /// before the colour plausibility: relative radiance is the sensor's colour space, where a grey
  /// wall is not neutral. ComputeFusedImageMask sets it from the camera.
  std::array<double, 3> white_balance{1.0, 1.0, 1.0};
  /// Throws InputError naming the field when a value is out of range.
  void Check() const;
};

struct FusionCounts {
  std::size_t made_not_sky = 0;  ///< colour said sky, geometry solid
  std::size_t made_sky = 0;      ///< colour said not sky, geometry open sky (measured or not)
  std::size_t made_sky_not_measured = 0;  ///< of them, sky not measured (the bloom)
  std::size_t grown_into_unknown = 0;     ///< of them, unknown pixels grown from open sky
  std::size_t margin_sky_not_measured = 0;  ///< margin pixels the colour's sky kept, not measured
  /// The colour's sky under unknown, foliage or margin set aside as far below the segment's sky
  /// (FusionOptions::colour_sky_min_segment_share).
  std::size_t colour_sky_below_segment = 0;
  /// ... of them, those set aside as textured (FusionOptions::colour_sky_max_spread).
  std::size_t colour_sky_textured = 0;
  /// City model alone: open-sky pixels not overturned by the neighbourhood vote alone, and
  /// whether the whole image's open sky was set aside as darker than its walls.
  std::size_t city_only_vote_refused = 0;
  bool city_only_darker_than_walls = false;
  /// City model alone: of made_sky, the dark blue sky (CityOnly::dark_blue_sky).
  std::size_t city_only_dark_blue = 0;
  /// With lidar: of made_sky, the dark blue sky (FusionOptions::dark_blue_with_lidar).
  std::size_t lidar_dark_blue = 0;
  /// With lidar: of made_sky, the rings of clipped sky (FusionOptions::sky_ring).
  std::size_t sky_ring = 0;
  /// Sky the rules made that went back to the colour's verdict as a thin dark line
  /// (FusionOptions::thin_dark_lines); not subtracted from the counts above.
  std::size_t thin_dark_reverted = 0;
  /// The colour's sky on a thin dark line set to not sky (FusionOptions::thin_dark_colour_sky).
  std::size_t thin_dark_colour_sky = 0;
  /// With lidar: of made_sky, the margin's sky grown from the fused sky (FusionOptions::margin_growth).
  std::size_t margin_growth = 0;
  /// With lidar: of made_sky, the speckles inside the fused sky (FusionOptions::sky_speckles).
  std::size_t sky_speckles = 0;
  /// Both sources: of made_sky, the band inside the silhouette grown from the fused sky
  /// (FusionOptions::solid_edge_growth).
  std::size_t solid_edge_growth = 0;
};

/// The fused mask: labels and reasons as in SkyMask (MaskReason::kGeometry where the geometry
/// removed a pixel; MaskLabel::kSkyNotMeasured with MaskReason::kBloom where open sky took a bloom
/// pixel without its radiance), counts recomputed. Throws InputError if the sizes differ.
/// `radiance` (the image's relative radiance) is needed for the colour plausibility; nullptr: none
/// (every colour failure under open sky that is not overexposure is overturned).
SkyMask FuseSkyMask(const SkyMask& colour, const GeometryLabels& geometry, FusionCounts* counts = nullptr,
                    const LinearImage* radiance = nullptr, const FusionOptions& options = {});

}  // namespace skydome
