#include "skydome/core/radiometry.hpp"

#include <cmath>
#include <utility>
#include <sstream>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

void RequirePositive(const std::filesystem::path& image, const std::string& what, double value) {
  if (!std::isfinite(value) || value <= 0) {
    std::ostringstream message;
    message << image.string() << ": " << what << " must be a finite number > 0, not " << value;
    throw InputError(message.str());
  }
}

}  // namespace

FlatField LoadFlatField(const std::filesystem::path& path) {
  // ReadImage already rejects non-finite values and turns a single Y into R = G = B.
  RawImage raw = ReadImage(path);
  FlatField flat;
  flat.width_px = raw.stored.width_px;
  flat.height_px = raw.stored.height_px;
  flat.rgb = std::move(raw.stored.rgb);
  flat.source = path;
  if (raw.stored_type != StoredType::kHalf && raw.stored_type != StoredType::kFloat) {
    throw InputError(path.string() + ": a flat-field must be a float EXR, not " +
                     ToString(raw.stored_type));
  }
  for (std::size_t i = 0; i < flat.rgb.size(); ++i) {
    if (!(flat.rgb[i] > 0.0f)) {
      const std::size_t pixel = i / 3;
      std::ostringstream message;
      message << path.string() << ": flat-field value " << flat.rgb[i] << " at pixel ("
              << pixel % flat.width_px << ", " << pixel / flat.width_px << ") channel "
              << "RGB"[i % 3] << " is not > 0";
      throw InputError(message.str());
    }
  }
  return flat;
}

LinearImage ToRelativeRadiance(RawImage raw, const ExposureSettings& settings,
                               const FlatField* flat_field) {
  const LinearImage& in = raw.stored;
  for (int c = 0; c < 3; ++c) {
    RequirePositive(raw.source, std::string("white_balance[") + std::to_string(c) + "]",
                    settings.white_balance[c]);
  }
  RequirePositive(raw.source, "exposure_s", settings.exposure_s);
  RequirePositive(raw.source, "gain", settings.gain);
  if (flat_field && (flat_field->width_px != in.width_px || flat_field->height_px != in.height_px ||
                     flat_field->rgb.size() != in.rgb.size())) {
    std::ostringstream message;
    message << flat_field->source.string() << ": flat-field is " << flat_field->width_px << "x"
            << flat_field->height_px << " but image " << raw.source.string() << " is "
            << in.width_px << "x" << in.height_px;
    throw InputError(message.str());
  }
  LinearImage out = std::move(raw.stored);  // keeps the flags of the stored values
  std::array<double, 3> scale{};
  for (int c = 0; c < 3; ++c) {
    scale[c] = 1.0 / (settings.white_balance[c] * settings.exposure_s * settings.gain);
  }
  float* v = out.rgb.data();
  const std::size_t pixels = out.PixelCount();
  if (flat_field) {
    const float* flat = flat_field->rgb.data();
    for (std::size_t i = 0; i < 3 * pixels; i += 3) {
      for (int c = 0; c < 3; ++c) v[i + c] = static_cast<float>(static_cast<double>(v[i + c]) * scale[c] / flat[i + c]);
    }
  } else {
    for (std::size_t i = 0; i < 3 * pixels; i += 3) {
      for (int c = 0; c < 3; ++c) v[i + c] = static_cast<float>(static_cast<double>(v[i + c]) * scale[c]);
    }
  }
  return out;
}

}  // namespace skydome
