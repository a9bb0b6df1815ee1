#include "skydome/simulation/sensor_model.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/simulation/counter_rng.hpp"

namespace skydome {
namespace {

void CheckInputs(const LinearRadianceImage& radiance, double exposure_s, double gain, const SensorContext& context) {
  if (radiance.width_px < 1 || radiance.height_px < 1 ||
      radiance.rgb.size() != 3 * static_cast<std::size_t>(radiance.width_px) * radiance.height_px)
    throw InputError("Expose: radiance image of " + std::to_string(radiance.width_px) + " x " +
                     std::to_string(radiance.height_px) + " px holds " + std::to_string(radiance.rgb.size()) +
                     " values, not 3 per pixel");
  if (!(std::isfinite(exposure_s) && exposure_s > 0.0))
    throw InputError("Expose: exposure_s must be finite and > 0, is " + std::to_string(exposure_s));
  if (!(std::isfinite(gain) && gain > 0.0))
    throw InputError("Expose: gain must be finite and > 0, is " + std::to_string(gain));
  for (std::size_t i = 0; i < radiance.rgb.size(); ++i) {
    const float v = radiance.rgb[i];
    if (std::isfinite(v) && v >= 0.0f) continue;
    const std::size_t pixel = i / 3;
    throw InputError("Expose: radiance at pixel (" + std::to_string(pixel % radiance.width_px) + ", " +
                     std::to_string(pixel / radiance.width_px) + ") channel " + std::to_string(i % 3) + " is " +
                     std::to_string(v) + ", must be finite and >= 0");
  }
  if (!context.sun_direction_camera.allFinite())
    throw InputError("Expose: SensorContext.sun_direction_camera is not finite");
  if (context.sun_px && !context.sun_px->allFinite()) throw InputError("Expose: SensorContext.sun_px is not finite");
  for (int c = 0; c < 3; ++c)
    if (!(std::isfinite(context.sun_irradiance[c]) && context.sun_irradiance[c] >= 0.0))
      throw InputError("Expose: SensorContext.sun_irradiance[" + std::to_string(c) + "] must be finite and >= 0");
}

// Per channel, the median of the radiance (the base veil's measure of the view's light).
std::array<double, 3> MedianRadiance(const LinearRadianceImage& radiance) {
  std::array<double, 3> median{0.0, 0.0, 0.0};
  std::vector<float> channel(radiance.rgb.size() / 3);
  for (int c = 0; c < 3; ++c) {
    for (std::size_t i = 0; i < channel.size(); ++i) channel[i] = radiance.rgb[3 * i + c];
    const auto mid = channel.begin() + static_cast<std::ptrdiff_t>(channel.size() / 2);
    std::nth_element(channel.begin(), mid, channel.end());
    median[c] = *mid;
  }
  return median;
}

double CosSunAxis(const SensorContext& context) {
  const double n = context.sun_direction_camera.norm();
  return n > 0.0 ? context.sun_direction_camera.z() / n : 0.0;
}

// The incident charge: light through the lens (vignetting), plus veil and glare, over the exposure.
ChargeImage IncidentCharge(const LinearRadianceImage& radiance, double exposure_s, const SensorContext& context,
                           const SensorOptions& options, const FlatField& flat, const std::array<double, 3>& veil) {
  const int w = radiance.width_px;
  ChargeImage charge(w, radiance.height_px);
  const bool glare = options.flare.glare.enabled && context.sun_px.has_value();
  tbb::parallel_for(tbb::blocked_range<int>(0, radiance.height_px), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        // The glare's profile is the same in every channel: one pow per pixel.
        const double profile =
            glare ? GlareRadiance(1.0, std::hypot(x - context.sun_px->x(), y - context.sun_px->y()), options.flare)
                  : 0.0;
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3 + c;
          const double light = radiance.rgb[i] + veil[c] + profile * context.sun_irradiance[c];
          charge.electrons[i] = options.radiance_to_electrons[c] * exposure_s * double(flat.factor[i]) * light;
        }
      }
  });
  return charge;
}

// Shot and read noise, the ADC and the white-balanced stored value, per pixel and channel.
void Digitise(const ChargeImage& charge, double gain, const SensorContext& context, const SensorOptions& options,
              SensorOutput& out) {
  const int w = charge.width_px;
  const double max_dn = std::ldexp(1.0, options.bit_depth) - 1.0;
  tbb::parallel_for(tbb::blocked_range<int>(0, charge.height_px), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t pixel = static_cast<std::size_t>(y) * w + x;
        std::uint8_t clipped = 0;
        for (int c = 0; c < 3; ++c) {
          const double mean_e = charge.electrons[pixel * 3 + c];
          bool lost = mean_e >= options.full_well_e;
          CounterRng rng(context.seed, context.image_index, pixel, static_cast<std::uint32_t>(c));
          double e = options.shot_noise ? std::min(SamplePoisson(mean_e, rng), options.full_well_e) : mean_e;
          if (options.read_noise_e > 0.0) e += options.read_noise_e * rng.NextNormal();
          double raw = std::round(e * gain / options.gain_e_per_dn);
          if (raw >= max_dn) lost = true;
          raw = std::clamp(raw, 0.0, max_dn);
          double stored = std::round(raw * options.white_balance[c]);
          if (stored >= max_dn) lost = true;
          stored = std::clamp(stored, 0.0, max_dn);
          out.dn[pixel * 3 + c] = static_cast<std::uint16_t>(stored);
          if (lost) clipped |= static_cast<std::uint8_t>(1u << c);
        }
        out.clipped[pixel] = clipped;
      }
  });
}

}  // namespace

SensorOutput Expose(const LinearRadianceImage& radiance, double exposure_s, double gain, const SensorContext& context,
                    const SensorOptions& options) {
  options.Check();
  CheckInputs(radiance, exposure_s, gain, context);
  SensorOutput out;
  out.width_px = radiance.width_px;
  out.height_px = radiance.height_px;
  out.bit_depth = options.bit_depth;
  out.relative_to_radiance = RelativeToRadiance(options);
  out.flat_field = MakeFlatField(radiance.width_px, radiance.height_px, options.vignetting);

  std::array<double, 3> veil = VeilRadiance(context.sun_irradiance, CosSunAxis(context), options.flare);
  if (options.flare.veil_scene.enabled) {
    const std::array<double, 3> base = SceneVeilRadiance(MedianRadiance(radiance), options.flare);
    for (int c = 0; c < 3; ++c) veil[c] += base[c];
  }
  for (int c = 0; c < 3; ++c) {
    out.veil_relative[c] = veil[c] / out.relative_to_radiance[c];
    out.veil_dn[c] = out.veil_relative[c] * options.white_balance[c] * exposure_s * gain;
  }

  const ChargeImage incident = IncidentCharge(radiance, exposure_s, context, options, out.flat_field, veil);
  ChargeImage charge = incident;
  ApplySmear(incident, options.smear, charge);
  ApplyFullWellAndBloom(options.full_well_e, options.bloom, charge);

  out.dn.assign(charge.electrons.size(), 0);
  out.clipped.assign(charge.electrons.size() / 3, 0);
  Digitise(charge, gain, context, options, out);
  return out;
}

double ChooseExposure(const LinearRadianceImage& radiance, double gain, const SensorOptions& options, double quantile,
                      double target_dn) {
  options.Check();
  if (!(quantile > 0.0 && quantile < 1.0)) throw InputError("ChooseExposure: quantile must be in (0, 1)");
  if (!(std::isfinite(target_dn) && target_dn > 0.0)) throw InputError("ChooseExposure: target_dn must be > 0");
  if (!(std::isfinite(gain) && gain > 0.0)) throw InputError("ChooseExposure: gain must be finite and > 0");
  std::vector<float> green;
  green.reserve(radiance.rgb.size() / 3);
  for (std::size_t i = 1; i < radiance.rgb.size(); i += 3)
    if (std::isfinite(radiance.rgb[i])) green.push_back(radiance.rgb[i]);
  if (green.empty()) throw InputError("ChooseExposure: empty radiance image");
  const auto nth = green.begin() + static_cast<std::ptrdiff_t>(quantile * double(green.size() - 1));
  std::nth_element(green.begin(), nth, green.end());
  if (!(*nth > 0.0f)) throw InputError("ChooseExposure: the green radiance at that quantile is 0");
  // stored = k_G * L * t * gain / gain_e_per_dn * wb_G
  return target_dn * options.gain_e_per_dn /
         (options.radiance_to_electrons[1] * double(*nth) * gain * options.white_balance[1]);
}

}  // namespace skydome
