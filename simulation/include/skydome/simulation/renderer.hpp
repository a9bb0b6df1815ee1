#pragma once
// TEMPORARY stand-in for the render branch's renderer (same interface); deleted before merging it.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "skydome/core/camera.hpp"
#include "skydome/core/pose.hpp"
#include "skydome/simulation/street_scene.hpp"
#include "skydome/simulation/true_sky.hpp"

namespace skydome {

enum class TruthLabel : std::uint8_t {
  kNone = 0, kSky = 1, kCloud = 2, kSun = 3, kBuilding = 4, kWindow = 5,
  kVegetation = 6, kGround = 7, kOther = 8
};
bool IsSkyInContract(TruthLabel l);
std::string ToString(TruthLabel l);

struct RenderOptions {
  int samples_per_pixel = 4;
  int bounces = 1;
  std::uint64_t seed = 1;
  int threads = 0;
  void Check() const;
};

struct RenderedImage {
  int width_px = 0, height_px = 0;
  std::vector<float> radiance_rgb;
  std::vector<TruthLabel> label;
  std::vector<float> sky_fraction;
  bool sun_in_view = false;
  Eigen::Vector2d sun_pixel = Eigen::Vector2d::Zero();
  double sun_angle_to_axis_deg = 0;
};

class StreetRenderer {
 public:
  StreetRenderer(const StreetScene& world, const TrueSky& sky);
  RenderedImage Render(const Camera& camera, const Pose& true_pose, const RenderOptions& options,
                       std::uint64_t image_index) const;

 private:
  const StreetScene& world_;
  const TrueSky& sky_;
};

}  // namespace skydome
