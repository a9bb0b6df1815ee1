#pragma once
// Morphological filtering of the sky set (the paper, section 3.1: "removes most of the small
// areas detected among the buildings"): opening with a disc, then removal of the 8-connected
// components smaller than a share of the image. Deterministic (no thread-dependent step).
#include <cstdint>
#include <vector>

namespace skydome {

struct MorphologyOptions {
  /// Radius of the disc of the opening (erode then dilate); 0: none. Removes detections thinner
  /// than 2r + 1 pixels (window reflections, wires of sky between branches).
  int opening_radius_px = 6;
  /// Components (8-connected) with fewer pixels than this share of the image are removed.
  double min_component_fraction = 0.01;
  /// Radius of a closing (dilate then erode) that fills narrow gaps inside the sky; 0 (default):
  /// none. Only pixels rejected by colour (kDark, kColour) may be filled, never overexposed ones
  /// or those below the horizon: see ComputeColourSkyMask.
  int closing_radius_px = 0;
  void Check() const;
};

/// A disc structuring element of `radius_px`: 1 where dx^2 + dy^2 <= r^2, (2r + 1)^2 bytes.
std::vector<std::uint8_t> DiscKernel(int radius_px);

/// Filters `sky` (width x height, non-zero = sky) in place: opening, then small components.
/// Throws InputError if the sizes disagree.
void FilterSkyMorphology(std::vector<std::uint8_t>& sky, int width_px, int height_px,
                         const MorphologyOptions& options);

/// `set` (non-zero = in it) with its 8-connected components of fewer than `min_pixels` pixels
/// removed: 1 kept, 0 not (the small-component half of FilterSkyMorphology). Throws InputError
/// if the sizes disagree or `min_pixels` is negative or NaN.
std::vector<std::uint8_t> KeepLargeComponents(const std::vector<std::uint8_t>& set, int width_px,
                                              int height_px, double min_pixels);

/// `set` closed by a disc of `radius_px` (dilate, then erode); 1 inside, 0 outside. Pixels
/// beyond the image border count as outside.
std::vector<std::uint8_t> CloseSet(const std::vector<std::uint8_t>& set, int width_px,
                                   int height_px, int radius_px);

}  // namespace skydome
