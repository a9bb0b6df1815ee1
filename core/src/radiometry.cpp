#include "skydome/core/radiometry.hpp"

#include <cmath>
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
  const RawImage raw = ReadImage(path);
  FlatField flat;
  flat.width_px = raw.stored.width_px;
  flat.height_px = raw.stored.height_px;
  flat.rgb = raw.stored.rgb;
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

LinearImage ToRelativeRadiance(const RawImage& raw, const ExposureSettings& settings,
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
  LinearImage out = in;  // keeps the flags of the stored values
  std::array<double, 3> scale{};
  for (int c = 0; c < 3; ++c) {
    scale[c] = 1.0 / (settings.white_balance[c] * settings.exposure_s * settings.gain);
  }
  for (std::size_t i = 0; i < out.rgb.size(); ++i) {
    double value = static_cast<double>(in.rgb[i]) * scale[i % 3];
    if (flat_field) value /= flat_field->rgb[i];
    out.rgb[i] = static_cast<float>(value);
  }
  return out;
}

}  // namespace skydome
