#pragma once
// A street-like test pattern for the sensor tests: a blue sky brightening towards the horizon and
// around a small, very bright sun in its upper part, grey walls with windows below.
#include <cmath>
#include <numbers>

#include "skydome/simulation/sensor_model.hpp"

namespace skydome::test {

struct TestPattern {
  LinearRadianceImage radiance;
  SensorContext context;
  double focal_px = 600.0;
};

inline bool IsWall(int x, int y, int w, int h) {
  if (y >= h * 0.65) return true;
  if (x < w * 0.22 && y >= h * 0.35) return true;
  if (x > w * 0.82 && y >= h * 0.5) return true;
  return false;
}

inline TestPattern MakeTestPattern(int w = 640, int h = 400) {
  TestPattern p;
  p.radiance.width_px = w;
  p.radiance.height_px = h;
  p.radiance.rgb.assign(3 * std::size_t(w) * h, 0.0f);
  const double sun_x = 0.67 * w, sun_y = 0.175 * h, sun_r_px = 3.0, sun_radiance = 2e5;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* px = &p.radiance.rgb[(std::size_t(y) * w + x) * 3];
      const double d = std::hypot(x - sun_x, y - sun_y);
      if (IsWall(x, y, w, h)) {
        const bool window = (x / 16) % 3 == 1 && (y / 20) % 2 == 1;
        const float grey = window ? 0.08f : 0.3f;
        px[0] = px[1] = px[2] = grey;
      } else if (d <= sun_r_px) {
        px[0] = px[1] = px[2] = static_cast<float>(sun_radiance);
      } else {
        const double t = double(y) / h;
        // A warm aureole (forward scattering by aerosols): near the sun red passes green, so that
        // blue clips first while red, above green, does not: the pink rim of the paper's figure 1.
        const double aureole = 2.5 * std::exp(-d / 25.0);
        px[0] = static_cast<float>(0.35 + 0.4 * t + 1.3 * aureole);
        px[1] = static_cast<float>(0.55 + 0.35 * t + aureole);
        px[2] = static_cast<float>(1.0 + 0.1 * t + aureole);
      }
    }
  const Eigen::Vector3d sun_ray((sun_x - (w - 1) / 2.0) / p.focal_px, (sun_y - (h - 1) / 2.0) / p.focal_px, 1.0);
  p.context.sun_direction_camera = sun_ray.normalized();
  p.context.sun_px = Eigen::Vector2d(sun_x, sun_y);
  const double sun_solid_angle_sr = std::numbers::pi * sun_r_px * sun_r_px / (p.focal_px * p.focal_px);
  p.context.sun_irradiance = {sun_radiance * sun_solid_angle_sr, sun_radiance * sun_solid_angle_sr,
                              sun_radiance * sun_solid_angle_sr};
  p.context.seed = 42;
  return p;
}

}  // namespace skydome::test
