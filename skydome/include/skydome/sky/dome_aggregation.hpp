#pragma once
// Aggregation of observed sky samples into the dome grid (paper section 3.1 and 3.3): each sample
// is splatted bilinearly into the four grid pixels around its direction, overlapping observations
// are averaged with their weights, the summed weight is the coverage map of the contract, and the
// directions nobody saw are filled from a sky model with no visible seam where the observed sky
// ends. docs/dome_aggregation.md.
#include <cstddef>
#include <span>
#include <vector>

#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/sky_radiance_function.hpp"
#include "skydome/sky/sky_sample.hpp"

namespace skydome {

struct ModelOnDome;

/// Sums of weight and weight x radiance per dome pixel, in double. Adding the same samples in
/// the same order gives the same bits; partial accumulators (one per image or per thread) merged
/// in a fixed order give a result that does not depend on the thread count.
class DomeAccumulator {
 public:
  /// Throws InputError on a bad grid.
  explicit DomeAccumulator(const DomeGrid& grid);

  /// Splats rgb * weight and weight bilinearly into the four pixels around the sample's
  /// LatLongMap position (wrapping in longitude: columns 0 and W-1 are the same meridian). A
  /// sample below the horizon (up < 0) is ignored. Throws InputError on a zero or non-finite
  /// direction, a non-finite or negative radiance, or a weight that is not finite and > 0.
  void Add(const SkySample& sample);
  void Add(std::span<const SkySample> samples);

  /// Adds `other`'s sums to this one's. Throws InputError if the grids differ.
  void Merge(const DomeAccumulator& other);

  /// Adds `other`'s sums only at the pixels where this one's summed weight is 0 (the two edge
  /// columns, one meridian, taken together): `other` holds a lower-priority source, an affected
  /// image whose veil could not be estimated, that only fills what the trusted images do not see.
  /// sample_count() adds all of `other`'s (a splat may land on both sides). Throws InputError if
  /// the grids differ.
  void MergeWhereUnseen(const DomeAccumulator& other);

  /// One accumulator per image merged so that, where several images see a pixel and disagree,
  /// those further from the model than the nearest one count less: image i's mean M_i at the
  /// pixel gets the factor 1 / (1 + ((r_i - r_min) / scale)^2) on its weight, r_i = |sum(M_i) /
  /// sum(m) - 1| its relative departure from the model m there (channels summed), r_min the least
  /// of the images seeing it. Images that agree keep their weights; a pixel one image sees keeps
  /// its mean. The summed weight (the coverage) is the plain sum. Where the model is 0 the plain
  /// mean is kept. `scale` > 0 and finite; parts on `model.grid`, non-null (InputError else).
  /// docs/dome_aggregation.md, "Overlaps weighed by their agreement with the model".
  static DomeAccumulator MergeNearModel(std::span<const DomeAccumulator* const> parts,
                                        const ModelOnDome& model, double scale);

  const DomeGrid& grid() const { return grid_; }
  /// Summed weight of pixel (x, y), row-major index y W + x.
  double WeightAt(int x, int y) const;
  /// Summed weight x radiance of pixel (x, y), per channel (the edge columns as WeightAt).
  Eigen::Vector3d WeightedSumAt(int x, int y) const;
  /// Number of samples added (those above the horizon).
  std::size_t sample_count() const { return sample_count_; }

  /// The weighted mean radiance where the summed weight is > 0, zero elsewhere.
  Dome Mean() const;
  /// The contract's coverage map: the summed weight per pixel, row-major, W H values.
  std::vector<float> Coverage() const;

 private:
  DomeGrid grid_;
  std::vector<double> weight_;        // W per upper row, rows 0 .. (H - 1) / 2
  std::vector<double> weighted_rgb_;  // 3 W per upper row
  std::size_t sample_count_ = 0;
};

struct HoleFillingOptions {
  /// A pixel counts as observed when its summed weight exceeds this share of the median summed
  /// weight of the observed pixels (so one stray splat corner does not count). Default 0.05.
  double min_relative_coverage = 0.05;
  /// When > 0, replaces min_relative_coverage: a pixel counts as observed when its summed weight
  /// (sr: the samples' solid angles) is at least this share of the pixel's own solid angle, i.e.
  /// the images cover at least that share of it (one image seen through it whole: 1). A pixel at
  /// the rim of an image's sky, fed by a few splat corners, is then a hole filled from the model
  /// pulled to its observed neighbours. Default 0 (off), as in every preset of the run
  /// (`skydome run --min-covered-share`; docs/performance.md "Accurate against the others,
  /// session 9").
  double min_covered_share = 0.0;
  /// Angular width (degrees) of the band around the observed sky over which the filled model is
  /// pulled towards the observations (and, inside the observed area, over which observation and
  /// model are blended), so that no step shows at the edge. Default 5 deg.
  double blend_width_deg = 5.0;
  /// When true, the model that fills the holes is first scaled per channel by the ratio of the
  /// observed sky to the model over the observed pixels (solid-angle weighted): a model fitted to
  /// the blue sky alone lies under a cloudy sky everywhere, and the directions no image saw are
  /// likelier to look like those seen than like the blue patches (docs/dome_aggregation.md, "The
  /// fill scaled to the observed sky"). Default false.
  bool scale_model_to_observed = false;
  /// Where the observed sky and the model are blended at the edge of the observed sky.
  enum class Blend {
    kBoth,     ///< on both sides: the observed band within blend_width_deg of a hole is pulled
               ///< towards the model (the default)
    kOutside,  ///< in the holes only: every observed pixel is its observed mean, the transition
               ///< is the smoothstep over [-blend, 0], still without a step at the edge
    kAdaptive  ///< kBoth where the model agrees with the sky seen round the pixel, kOutside where
               ///< it does not (model_agrees_within, model_disagrees_beyond), graded between
  };
  /// Under a cloudy sky a model fitted on the blue sky can lie at a third of the sky the fused
  /// masks add (labelled cloud, so never in the fit); the inner band then pulls those observations
  /// towards it (docs/dome_aggregation.md, "Where the model is off"). Default kBoth.
  Blend blend = Blend::kBoth;
  /// kAdaptive: the observed-to-model ratio Q round each observed pixel (its cell of about
  /// blend_width_deg and the 8 cells round it, weighted by the summed weights), per channel; the
  /// model agrees where every channel's Q lies within [1/a, a] (a = model_agrees_within), and
  /// disagrees where one lies beyond [1/b, b] (b = model_disagrees_beyond); in between the band's
  /// pull towards the model is scaled down linearly in max |ln Q|. 1 < a < b.
  /// The library's defaults; `skydome run` (ReconstructOptions::fill_agrees_within and
  /// fill_disagrees_beyond) sets 1.05 and 1.15 since session 20.
  double model_agrees_within = 1.25;
  double model_disagrees_beyond = 1.5;
  void Check() const;
};

struct AggregatedDome {
  /// Observed where covered, the model elsewhere, blended at the edges; lower hemisphere zero.
  Dome dome;
  /// The summed weight per pixel (the contract's coverage.exr), row-major.
  std::vector<float> coverage;
  /// Upper-hemisphere pixels that count as observed, and those filled from the model.
  std::size_t observed_pixels = 0;
  std::size_t filled_pixels = 0;
  /// Per channel, the factor the filling model was scaled by (HoleFillingOptions::
  /// scale_model_to_observed; 1 when off, with no observed pixel, or a zero model there).
  Eigen::Vector3d fill_scale = Eigen::Vector3d::Ones();
};

/// The aggregated dome: the accumulator's mean where observed, `model` in the holes, with no
/// visible seam at the edge of the observed sky (docs/dome_aggregation.md says how). With no
/// observed pixel at all the dome is the model. Throws InputError on bad options or a model
/// value that is not finite or negative.
AggregatedDome FillHolesFromModel(const DomeAccumulator& accumulator, const SkyModelRgb& model,
                                  const HoleFillingOptions& options = {});

/// A sky model at the pixel centres of a dome's upper rows 0 .. (H - 1) / 2 (the horizon row of
/// an odd H included, its direction's up component raised to 0 where rounding made it negative),
/// row-major, W per row: evaluated once for several fills and the model dome.
struct ModelOnDome {
  DomeGrid grid;
  std::vector<Eigen::Vector3d> dirs_enu;
  std::vector<Eigen::Vector3d> rgb;
};

/// The model on `grid`'s upper rows, the rows on the current TBB arena's threads (the values do
/// not depend on their count). Throws InputError on an empty model, or naming the first pixel in
/// row-major order whose value is not finite or negative (the message FillHolesFromModel gives).
ModelOnDome EvaluateModelOnDome(const DomeGrid& grid, const SkyModelRgb& model);

/// FillHolesFromModel of each accumulator (all on `model.grid`) against the model evaluated once;
/// those whose observed pixels are the same share the nearest-edge searches, which run on the
/// current TBB arena's threads. Each dome is bit for bit the one FillHolesFromModel gives alone.
std::vector<AggregatedDome> FillHolesFromModel(const std::vector<const DomeAccumulator*>& accumulators,
                                               const ModelOnDome& model,
                                               const HoleFillingOptions& options = {});

/// The model dome of `model` (RenderModelDome's layout: zero below the horizon): the model's
/// value at every pixel centre of latitude >= 0, cast to float, evaluated again only where
/// EvaluateModelOnDome raised the direction.
Dome ModelDome(const ModelOnDome& model, const SkyModelRgb& radiance);

}  // namespace skydome
