#pragma once
// The choice of the sky model a segment's domes are filled and corrected with: Perez fitted on
// the blue sky of the reliable images when there is enough of it, else the CIE overcast sky
// (Moon and Spencer) scaled on all sky samples, else the uniform sky; the model selection
// (skydome/model_selection.hpp) decides among uniform, the CIE skies and Perez.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "skydome/fusion/reconstruct_options.hpp"
#include "skydome/fusion/reconstruction_report.hpp"
#include "skydome/sky/dome_grid.hpp"
#include "skydome/sky/perez_fit.hpp"
#include "skydome/sky/sky_radiance_function.hpp"
#include "skydome/sky/sky_sample.hpp"

namespace skydome {

/// What the choice is made from.
struct ModelChoiceInputs {
  /// Blue-sky samples of the reliable images (or directions), already evenly subsampled.
  std::vector<SkySample> blue_fit_samples;
  /// All sky samples (every label), evenly subsampled.
  std::vector<SkySample> sky_fit_samples;
  long long sky_pixels = 0;
  long long blue_sky_pixels = 0;
  Eigen::Vector3d sun_dir_enu = Eigen::Vector3d::UnitZ();
  /// The colour masks' regime was overcast: the deck hides the sun, so the sun's side of a camera
  /// says little of its sky samples (ReconstructOptions::stand_in_few_reliable acts only then).
  bool overcast_regime = false;
};

struct ChosenSkyModel {
  SkyModelRgb radiance;  ///< RGB radiance towards an ENU direction, zero below the horizon
  ModelReport report;
  /// A chosen Perez sky's fits: the fit on all its samples, then the bags' (RefitPerezWarm
  /// starts from them). Empty for the other models.
  std::vector<PerezFitResult> perez_fits;
};

/// The model on the sky rows of `grid`, before any positivity handling (CheckModelOnGrid): true
/// when it is finite and >= 0 at every pixel. What it met is added to `guards`; a model that fails
/// is named, with its counts and its lowest value's direction, in `guards.refused`.
bool PassesDomeGridCheck(const ChosenSkyModel& model, const DomeGrid& grid, ModelGuardReport& guards);

/// ReconstructOptions::stand_in_thin_reliable_blue's test on `inputs.blue_fit_samples`: true when
/// it is on, some blue samples are reliable and some not, the reliable ones are fewer than
/// min_fit_samples or lie in fewer than thin_blue_min_cells dome cells, and every image's blue sky
/// together, evenly subsampled (fit_max_per_cell), meets both, with blue sky at least min_blue_share
/// and thin_blue_min_blue_share of the sky pixels. ChooseSkyModel
/// and RefitPerezWarm then fit on that pool, as with no reliable image.
bool ThinReliableBlueStandsIn(const ModelChoiceInputs& inputs, const ReconstructOptions& options);

/// The reliable blue-sky fit samples Perez needs: min_fit_samples, or with
/// perez_samples_within_cells_cap no more than min_fit_cells cells can hold at fit_max_per_cell
/// samples each (fast's 4 per cell: 48 in 12 cells).
int PerezMinFitSamples(const ReconstructOptions& options);

/// The fit's cap per dome cell for sky samples that cover `covered_cells` cells:
/// fit_max_per_cell, raised with fit_sparse_samples to ceil(fit_sparse_samples / covered_cells),
/// at most kSparseSkyMaxPerCell (never below fit_max_per_cell).
int FitMaxPerCell(const ReconstructOptions& options, int covered_cells);

/// The dome cells (DomeSubsamplingOptions' 512) that `samples` above the horizon fall in.
int CoveredDomeCells(const std::vector<SkySample>& samples);

/// The cap every image's own samples are thinned to before the fit's: the largest FitMaxPerCell
/// can give, so that thinning the images' union again at the fit's cap keeps what thinning all
/// samples at once would (a cell's first k in the hash order are among each image's first k).
int PerImageMaxPerCell(const ReconstructOptions& options);

/// The model selection; a chosen model that fails PassesDomeGridCheck on the run's dome grid is
/// refused (never clamped) and the scale models, all >= 0, compete again without Perez.
/// Throws ProcessingError when no model can be fitted at all (no sky sample).
ChosenSkyModel ChooseSkyModel(const ModelChoiceInputs& inputs, const ReconstructOptions& options);

/// The chosen Perez sky `previous` refitted on `inputs` (the same samples moved a little, e.g.
/// less their veil offsets) without the choice: the fit on all reliable blue samples (all of them
/// with none reliable or ThinReliableBlueStandsIn, as ChooseSkyModel) and each bag, dealt as the selection deals them, from
/// one start, its own previous fit's green shape. The candidates, reason and guards are
/// previous's. Empty when previous is no Perez sky with its fits, a bag is under 60 samples, a
/// fit is not usable or (with `check_grid`) the model fails PassesWarmGridCheck: the caller takes
/// ChooseSkyModel. Without `check_grid` the caller checks the last round's model alone (the check
/// evaluates the bags' mean on every sky pixel of the grid, about a third of a warm round).
std::optional<ChosenSkyModel> RefitPerezWarm(const ChosenSkyModel& previous, const ModelChoiceInputs& inputs,
                                             const ReconstructOptions& options, bool check_grid = true);

/// PassesDomeGridCheck on the run's dome grid for a refitted model: true, with `model`'s guards
/// set to this check's counts (its refusals kept), when it is finite and >= 0 everywhere.
bool PassesWarmGridCheck(ChosenSkyModel& model, const ReconstructOptions& options);

}  // namespace skydome
