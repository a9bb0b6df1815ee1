// Closed-form weighted least squares of a fixed sky shape's scale.
#include "skydome/sky/scale_fit.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "skydome/core/error.hpp"
#include "sky_sample_checks.hpp"

namespace skydome {

ScaleFitResult FitSkyScale(const std::vector<SkySample>& samples, const RelativeSkyShape& shape,
                           const ScaleFitOptions& options) {
  std::vector<double> m, w;
  std::vector<Eigen::Vector3d> y;
  double weight_sum = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SkySample& s = samples[i];
    detail::CheckSkySample(s, i, "FitSkyScale");
    if (!detail::IsUpperHemisphere(s) || (options.reliable_only && !s.reliable)) continue;
    const double mi = shape(s.dir_enu);
    if (!std::isfinite(mi))
      throw InputError("FitSkyScale: the shape is not finite at sample " + std::to_string(i));
    m.push_back(mi);
    w.push_back(s.weight);
    y.push_back(s.rgb.cast<double>());
    weight_sum += s.weight;
  }
  if (m.empty()) throw InputError("FitSkyScale: no usable sample (reliable, above the horizon)");
  const double n = static_cast<double>(m.size());
  ScaleFitResult r;
  r.sample_count = static_cast<int>(m.size());
  double wmm = 0;
  Eigen::Vector3d wmy = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double wi = w[i] * n / weight_sum;  // mean weight 1
    wmm += wi * m[i] * m[i];
    wmy += wi * m[i] * y[i];
  }
  if (!(wmm > 0)) throw InputError("FitSkyScale: the shape is zero at every sample");
  r.scale = wmy / wmm;
  Eigen::Vector3d wrr = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double wi = w[i] * n / weight_sum;
    wrr += wi * (r.scale * m[i] - y[i]).cwiseAbs2();
  }
  if (m.size() > 1) r.standard_error = (wrr / ((n - 1) * wmm)).cwiseSqrt();
  for (int c = 0; c < 3; ++c) {
    r.rms_relative[c] = r.scale[c] != 0 ? std::sqrt(wrr[c] / n) / std::abs(r.scale[c]) : 0.0;
  }
  return r;
}

ScaleFitResult FitUniformSkyScale(const std::vector<SkySample>& samples, const ScaleFitOptions& options) {
  return FitSkyScale(samples, [](const Eigen::Vector3d&) { return 1.0; }, options);
}

double CieOvercastRelative(const Eigen::Vector3d& dir_enu) {
  const double cos_zenith = dir_enu.z() / dir_enu.norm();
  return (1.0 + 2.0 * std::max(cos_zenith, 0.0)) / 3.0;
}

ScaleFitResult FitCieOvercastSkyScale(const std::vector<SkySample>& samples, const ScaleFitOptions& options) {
  return FitSkyScale(samples, CieOvercastRelative, options);
}

}  // namespace skydome
