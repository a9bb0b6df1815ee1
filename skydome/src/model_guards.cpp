// The model on the dome grid's sky rows, counted before any positivity handling.
#include "skydome/sky/model_guards.hpp"

#include <cmath>

#include "skydome/core/error.hpp"
#include "skydome/sky/perez.hpp"

namespace skydome {

ModelGridCheck CheckModelOnGrid(const DomeGrid& grid, const SkyModelRgb& model) {
  grid.Validate();
  if (!model) throw InputError("CheckModelOnGrid: the sky model is empty");
  ModelGridCheck check;
  const int last_sky_row = (grid.height_px - 1) / 2;
  for (int y = 0; y <= last_sky_row; ++y) {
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
  }
  return check;
}

}  // namespace skydome
