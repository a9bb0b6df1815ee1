#pragma once
// Model selection (issue 6): the simplest sky the data supports. Candidates, simplest first:
// uniform, the 15 CIE standard skies (each fitted by its scale), Perez (Ceres, per channel) and
// Perez plus a per-image veil offset. Each is fitted on a training share of the samples and scored
// on the held-back rest by a BIC, n ln(mean squared relative residual) + k ln n, so a model with
// more parameters must earn them on data it was not fitted to. docs/model_selection.md.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "skydome/sky/perez_fit.hpp"
#include "skydome/sky/scale_fit.hpp"
#include "skydome/sky/sky_model.hpp"
#include "skydome/sky/sky_sample.hpp"
#include "skydome/sky/veil_correction.hpp"

namespace skydome {

struct ModelSelectionOptions {
  /// One sample in `holdout_every` (chosen by a seeded hash of its content, not its position)
  /// is held back for scoring. Default 4 (25 %). Must be >= 2.
  int holdout_every = 4;
  std::uint64_t seed = 0;
  /// Hold back whole cells of the dome (DomeSubsamplingOptions' 512 equal-area cells, one cell in
  /// `holdout_every` by a seeded hash of its index) rather than single samples, so that the model,
  /// which fills the dome where no camera saw the sky, is scored on directions it was not fitted
  /// near: a sample held back between its training neighbours only scores interpolation, which a
  /// flexible model wins even where it extrapolates badly. Falls back to single samples when the
  /// cells leave no training or no held-back sample. Default false: on the development segments
  /// it changed only overcast 103, for the worse (docs/model_selection.md).
  bool holdout_by_cell = false;
  /// Score every candidate on each of the `holdout_every` folds in turn (each fitted on the other
  /// folds), summing the held-back residuals, rather than on the first fold alone: every sample
  /// is held back once, so the choice does not hang on which cells one split happened to hold
  /// back. Costs `holdout_every` fits per candidate. Default false.
  bool cross_validate = false;
  /// Cross-validate anyway where one split would hold back fewer than this many samples of the
  /// scored set (a quarter of them, reliable or not, as `reason` counts them): a handful of held-back samples cannot tell the CIE skies apart, and the
  /// choice then hangs on which few were drawn (a deck clipped in 93 % of its pixels left 7, and
  /// one draw chose cie:9, 35 % off in irradiance, where 4 folds choose uniform). The folds cost
  /// little there: few samples make cheap fits. 0: never. Default 0 (the run sets 50).
  int min_split_heldout = 0;
  /// The Perez candidates need at least this many training samples and this share of blue sky
  /// among all sky samples; below either, the sky is treated as overcast and only the scale
  /// models compete. Defaults 60 and 0.05.
  int min_perez_samples = 60;
  double min_blue_share = 0.05;
  /// Where the blue sky passes the share but Perez is not a candidate (too few samples, or
  /// `try_perez` false), the scale models are still scored on the blue sky, with their veil twins,
  /// when its reliable training share holds at least this many samples: a scale needs far fewer
  /// samples than Perez's shape, and a clear sky scored on all sky (its veiled images and clouds
  /// included) is chosen as if it were overcast. 0: never (the sky is then scored as overcast, the
  /// rule before session 15). Default 30.
  int min_clear_scale_samples = 30;
  /// A relative residual is winsorised at this value before squaring, so a cloud among blue-sky
  /// samples counts as a bounded miss for every candidate alike. Default 0.5.
  double residual_cap = 0.5;
  /// When Perez is chosen, also fit it on `perez_bags` disjoint even subsamples of its samples
  /// (DealEvenlyOverDome: every cell dealt round-robin) and take the dome's model as the mean of
  /// their radiances. Where the samples pin the sky, the bags agree with the fit on all of them;
  /// where they do not (a canyon, one camera's view) the robust fit's optimum, and its
  /// extrapolation over the unseen dome, hangs on which samples it got, and the mean of such
  /// fits is no farther from any sky, by any norm, than their average distance is (convexity).
  /// 1: no bags (the default). Bagging is skipped, and said in `reason`, when a bag would hold
  /// fewer than `min_perez_samples` samples or a bag's fit is not finite.
  int perez_bags = 1;
  /// The chosen sky's bags start from the fit on all its samples (its three channels' shapes,
  /// the best after the screening run to the end) instead of `perez.starts`: a bag is a subsample
  /// of the same sky, so its optimum lies by the whole fit's, and the 16 starts' screening was
  /// most of the bags' cost (docs/perez_fit.md, "Bags started from the fit"). Default false.
  bool perez_bags_from_fit = false;
  /// The bags' fits side by side (and the fit on all the samples beside them when the bags do
  /// not start from it), each inside the caller's threads (perez.num_threads); false: one after
  /// the other. The same fits either way: a fit does not depend on the threads. Default true.
  bool parallel_fits = true;
  /// Score the Perez candidates (perez, perez+veil) as they will be used: the mean of
  /// `perez_bags` fits dealt from the training share (DealEvenlyOverDome, as the chosen sky's
  /// bags are), rather than one fit on it. Without it a bagged dome is chosen by a fit it does not
  /// use, and a few tens of edge pixels flip CIE against Perez (docs/performance.md, "Bag-scored
  /// selection, session 15"). The single fit is scored when `perez_bags` is 1 or a training
  /// share's bags are unusable (too small, not finite). Default false.
  bool score_perez_bags = false;
  bool try_cie = true;
  bool try_perez = true;
  bool try_perez_veil = true;
  PerezFitOptions perez;
  void Check() const;
};

struct CandidateScore {
  std::string name;  ///< "uniform", "cie:7", "perez", "perez+veil"
  int parameter_count = 0;
  int heldout_count = 0;
  /// Weighted RMS of the winsorised relative residuals on the held-back samples.
  double heldout_rms_relative = 0;
  double bic = 0;
};

struct ModelSelectionResult {
  /// The chosen sky, refitted on all the samples of its kind (scale models: the reliable samples
  /// of the set scored, `scored_on`; Perez: the reliable blue-sky samples).
  SkyModel model;
  std::string chosen;  ///< name of the chosen candidate
  /// Why: the scores, or why Perez was not tried (overcast, too few samples).
  std::string reason;
  /// Every candidate tried, in the order tried (simplest first).
  std::vector<CandidateScore> scores;
  /// The Perez fit when a Perez candidate was chosen (covariance, statistics).
  std::optional<PerezFitResult> perez;
  /// The bags' fits when Perez was chosen and `perez_bags` > 1 applied; the model is then their
  /// mean (PerezBagRadiance). Empty otherwise.
  std::vector<PerezFitResult> perez_bags;
  /// The scale fit when uniform or a CIE sky was chosen (standard errors, RMS).
  std::optional<ScaleFitResult> scale;
  /// True when the chosen model is Perez plus veil: the caller corrects the affected sources.
  bool veil_chosen = false;
  /// The data set scored on: "blue sky" or "all sky".
  std::string scored_on;
};

/// The mean of the fits' radiances towards `dir_enu` (the bagged Perez sky). Throws InputError
/// when `fits` is empty.
Eigen::Vector3d PerezBagRadiance(const std::vector<PerezFitResult>& fits, const Eigen::Vector3d& dir_enu);

/// `sky`: every sky sample (cloud and blue sky); `blue`: the blue-sky subset, both with source
/// ids and reliability set. Scale models are fitted on reliable `sky` when the sky is overcast and
/// on reliable `blue` otherwise; Perez on reliable `blue`; the veil offsets on the affected
/// sources' training samples. All are scored on the same held-back samples (of reliable and
/// affected sources). Throws InputError if no reliable sample above the horizon is given, on a
/// non-finite sample or bad options.
ModelSelectionResult SelectSkyModel(const std::vector<SkySample>& sky,
                                    const std::vector<SkySample>& blue,
                                    const Eigen::Vector3d& sun_dir_enu,
                                    const ModelSelectionOptions& options = {});

}  // namespace skydome
