#include "skydome/simulation/sensor_artifacts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace skydome {

std::array<double, 3> VeilRadiance(const std::array<double, 3>& sun_irradiance, double cos_sun_axis,
                                   const FlareOptions& options) {
  std::array<double, 3> veil{0.0, 0.0, 0.0};
  if (!options.veil.enabled || !(cos_sun_axis > 0.0)) return veil;
  const double angular = std::pow(std::min(cos_sun_axis, 1.0), options.veil_exponent);
  for (int c = 0; c < 3; ++c) veil[c] = options.veil.strength * sun_irradiance[c] / std::numbers::pi * angular;
  return veil;
}

std::array<double, 3> SceneVeilRadiance(const std::array<double, 3>& median_radiance, const FlareOptions& options) {
  std::array<double, 3> veil{0.0, 0.0, 0.0};
  if (!options.veil_scene.enabled) return veil;
  for (int c = 0; c < 3; ++c) veil[c] = options.veil_scene.strength * median_radiance[c];
  return veil;
}

double GlareRadiance(double sun_irradiance_c, double r_px, const FlareOptions& options) {
  if (!options.glare.enabled) return 0.0;
  const double u = r_px / options.glare_radius_px;
  return options.glare.strength * sun_irradiance_c / std::numbers::pi * std::pow(1.0 + u * u, -1.5);
}

void ApplySmear(const ChargeImage& incident, const SmearOptions& options, ChargeImage& charge) {
  if (!options.artifact.enabled || options.artifact.strength == 0.0) return;
  const int w = incident.width_px;
  std::vector<double> column_sum(3 * static_cast<std::size_t>(w), 0.0);
  // Row by row in a fixed order: the sums, hence the bits, do not depend on threads.
  for (int y = 0; y < incident.height_px; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) column_sum[3 * x + c] += incident.At(x, y, c);
  for (int y = 0; y < charge.height_px; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) charge.At(x, y, c) += options.artifact.strength * column_sum[3 * x + c];
}

namespace {

struct Box {
  int x0, y0, x1, y1;  // inclusive
};

// Adds weight * (over blurred by a Gaussian of sigma_px) to charge; `over` covers `box` of the
// w x h image. Only the box grown by the kernel's reach is blurred: the sun is small, the image is not.
void SpreadOverflow(const cv::Mat& over, const Box& box, int w, int h, double sigma_px, double weight,
                    ChargeImage& charge) {
  const int reach = static_cast<int>(std::ceil(4.0 * sigma_px));
  const cv::Rect roi(cv::Point(std::max(0, box.x0 - reach), std::max(0, box.y0 - reach)),
                     cv::Point(std::min(w, box.x1 + reach + 1), std::min(h, box.y1 + reach + 1)));
  cv::Mat padded(roi.height, roi.width, CV_64FC3, cv::Scalar::all(0.0));
  over.copyTo(padded(cv::Rect(box.x0 - roi.x, box.y0 - roi.y, over.cols, over.rows)));
  cv::Mat spill;
  cv::GaussianBlur(padded, spill, cv::Size(2 * reach + 1, 2 * reach + 1), sigma_px, sigma_px, cv::BORDER_CONSTANT);
  for (int y = 0; y < roi.height; ++y) {
    const auto* row = spill.ptr<cv::Vec3d>(y);
    for (int x = 0; x < roi.width; ++x)
      for (int c = 0; c < 3; ++c) charge.At(roi.x + x, roi.y + y, c) += weight * row[x][c];
  }
}

}  // namespace

std::array<double, 3> ApplyFullWellAndBloom(double full_well_e, const BloomOptions& options, ChargeImage& charge) {
  const int w = charge.width_px;
  const int h = charge.height_px;
  std::array<double, 3> total{0.0, 0.0, 0.0};
  Box box{w, h, -1, -1};  // of the over-full pixels
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const double e = charge.At(x, y, c);
        if (e <= full_well_e) continue;
        total[c] += e - full_well_e;
        box = {std::min(box.x0, x), std::min(box.y0, y), std::max(box.x1, x), std::max(box.y1, y)};
      }
  const bool spill = options.artifact.enabled && options.artifact.strength > 0.0 && box.x1 >= 0;
  // The over-full charge, on the box only: a full-size image of it would mostly hold zeros.
  cv::Mat over;
  if (spill) over = cv::Mat(box.y1 - box.y0 + 1, box.x1 - box.x0 + 1, CV_64FC3, cv::Scalar::all(0.0));
  for (int y = std::max(0, box.y0); y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x)
      for (int c = 0; c < 3; ++c) {
        double& e = charge.At(x, y, c);
        if (e <= full_well_e) continue;
        if (spill) over.at<cv::Vec3d>(y - box.y0, x - box.x0)[c] = e - full_well_e;
        e = full_well_e;
      }
  if (!spill) return total;
  for (const double scale : {1.0, 3.0, 9.0})
    SpreadOverflow(over, box, w, h, scale * options.sigma_px, options.artifact.strength / 3.0, charge);
  for (double& e : charge.electrons) e = std::min(full_well_e, e);
  return total;
}

}  // namespace skydome
