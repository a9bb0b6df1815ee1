// The model on the dome grid's sky rows, counted before any positivity handling.
#include "skydome/sky/model_guards.hpp"

#include <cmath>
#include <tbb/parallel_for.h>
#include <vector>

#include "skydome/core/error.hpp"
#include "skydome/sky/perez.hpp"

namespace skydome {

namespace {

// One sky row, scanned in x order; most_negative_* is the row's first lowest value.
ModelGridCheck CheckRow(const DomeGrid& grid, const SkyModelRgb& model, int y) {
  ModelGridCheck check;
  for (int x = 0; x < grid.width_px; ++x) {
    Eigen::Vector3d d = grid.DirectionEnu(x, y);
    if (d.z() < 0) d.z() = 0;  // the horizon row of an odd H, as FillHolesFromModel takes it
    ++check.pixels;
    if (d.z() < kPerezMinCosZenith) ++check.horizon_guard_pixels;
    const Eigen::Vector3d v = model(d);
    bool negative = false;
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(v[c])) {
        ++check.non_finite_values;
      } else if (v[c] < 0) {
        ++check.negative_values;
        negative = true;
        if (v[c] < check.most_negative_value) {
          check.most_negative_value = v[c];
          check.most_negative_dir_enu = d;
        }
      }
    }
    check.negative_pixels += negative;
  }
  return check;
}

}  // namespace

// The rows side by side (the model is evaluated 2 x H^2 / 2 times: a bagged Perez sky's 4 fits
// made this a serial half second of the fit stage), folded in row order: the counts are sums, and
// a strictly lower value replaces the lowest as the row-by-row scan would, so the first lowest in
// scan order is kept, whatever the threads.
ModelGridCheck CheckModelOnGrid(const DomeGrid& grid, const SkyModelRgb& model) {
  grid.Validate();
  if (!model) throw InputError("CheckModelOnGrid: the sky model is empty");
  const int last_sky_row = (grid.height_px - 1) / 2;
  std::vector<ModelGridCheck> rows(static_cast<std::size_t>(last_sky_row + 1));
  tbb::parallel_for(0, last_sky_row + 1, [&](int y) { rows[static_cast<std::size_t>(y)] = CheckRow(grid, model, y); });
  ModelGridCheck check;
  for (const ModelGridCheck& row : rows) {
    check.pixels += row.pixels;
    check.horizon_guard_pixels += row.horizon_guard_pixels;
    check.non_finite_values += row.non_finite_values;
    check.negative_values += row.negative_values;
    check.negative_pixels += row.negative_pixels;
    if (row.most_negative_value < check.most_negative_value) {
      check.most_negative_value = row.most_negative_value;
      check.most_negative_dir_enu = row.most_negative_dir_enu;
    }
  }
  return check;
}

}  // namespace skydome
