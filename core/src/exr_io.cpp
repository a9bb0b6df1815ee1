// EXR through OpenEXR: reading RGB or Y, header attributes, and whole-or-nothing writing.
#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfEnvmapAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFloatVectorAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfTestFile.h>
#include <ImfVecAttribute.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <set>
#include <sstream>
#include <system_error>

#include "exr_internal.hpp"
#include "skydome/core/error.hpp"

namespace skydome {
namespace {

std::string Quoted(const std::filesystem::path& path) { return path.string(); }

void RequireFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(Quoted(path) + ": file not found");
  }
}

std::string ChannelNames(const Imf::ChannelList& channels) {
  std::string names;
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    if (!names.empty()) names += ", ";
    names += it.name();
  }
  return names.empty() ? "none" : names;
}

StoredType FromExrType(Imf::PixelType type) {
  switch (type) {
    case Imf::HALF:
      return StoredType::kHalf;
    case Imf::FLOAT:
      return StoredType::kFloat;
    default:
      return StoredType::kUint32;
  }
}

struct Window {
  Imath::Box2i data;
  int width = 0;
  int height = 0;
};

Window DataWindowOf(const Imf::Header& header) {
  Window window;
  window.data = header.dataWindow();
  window.width = window.data.max.x - window.data.min.x + 1;
  window.height = window.data.max.y - window.data.min.y + 1;
  return window;
}

/// Reads the named channels as float into `out`, interleaved with `stride` floats per pixel.
void ReadChannelsAsFloat(Imf::InputFile& file, const Window& window,
                         const std::vector<std::string>& names, std::vector<float>& out) {
  const std::size_t stride = names.size();
  out.assign(static_cast<std::size_t>(window.width) * window.height * stride, 0.0f);
  Imf::FrameBuffer frame;
  for (std::size_t c = 0; c < names.size(); ++c) {
    frame.insert(names[c],
                 Imf::Slice::Make(Imf::FLOAT, out.data() + c, window.data, sizeof(float) * stride,
                                  sizeof(float) * stride * window.width));
  }
  file.setFrameBuffer(frame);
  file.readPixels(window.data.min.y, window.data.max.y);
}

void InsertAttribute(Imf::Header& header, const std::string& name, const ExrAttribute& value) {
  static const std::set<std::string> kOwnedByWriter = {"channels",
                                                       "compression",
                                                       "dataWindow",
                                                       "displayWindow",
                                                       "lineOrder",
                                                       "pixelAspectRatio",
                                                       "screenWindowCenter",
                                                       "screenWindowWidth",
                                                       "tiles",
                                                       "type",
                                                       "name",
                                                       "version",
                                                       "chunkCount"};
  if (name.empty() || kOwnedByWriter.count(name)) {
    throw InputError("EXR attribute name \"" + name + "\" is reserved by the writer");
  }
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
          header.insert(name, Imf::StringAttribute(v));
        } else if constexpr (std::is_same_v<T, float>) {
          header.insert(name, Imf::FloatAttribute(v));
        } else if constexpr (std::is_same_v<T, double>) {
          header.insert(name, Imf::DoubleAttribute(v));
        } else if constexpr (std::is_same_v<T, int>) {
          header.insert(name, Imf::IntAttribute(v));
        } else if constexpr (std::is_same_v<T, Eigen::Vector3f>) {
          header.insert(name, Imf::V3fAttribute(Imath::V3f(v.x(), v.y(), v.z())));
        } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
          header.insert(name, Imf::V3dAttribute(Imath::V3d(v.x(), v.y(), v.z())));
        } else if constexpr (std::is_same_v<T, std::vector<float>>) {
          header.insert(name, Imf::FloatVectorAttribute(v));
        } else {
          header.insert(name, Imf::EnvmapAttribute(v == ExrEnvmap::kLatLong ? Imf::ENVMAP_LATLONG
                                                                            : Imf::ENVMAP_CUBE));
        }
      },
      value);
}

std::filesystem::path TemporaryNameFor(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  std::ostringstream name;
  name << "." << path.filename().string() << ".partial-" << ::getpid() << "-" << counter++;
  return path.parent_path() / name.str();
}

struct ChannelSource {
  std::string name;
  const float* first;  ///< value of pixel (0, 0)
  std::size_t stride;  ///< floats between neighbouring pixels
};

/// Writes under a temporary name, then renames: never a half-written file under `path`.
void WriteExrWhole(const std::filesystem::path& path, int width, int height,
                   const std::vector<ChannelSource>& channels, const ExrAttributes& attributes,
                   ExrCompression compression) {
  if (width <= 0 || height <= 0) {
    throw InputError(Quoted(path) + ": cannot write an empty image");
  }
  Imf::Header header(width, height);
  header.compression() =
      compression == ExrCompression::kRle ? Imf::RLE_COMPRESSION : Imf::ZIP_COMPRESSION;
  for (const auto& [name, value] : attributes) InsertAttribute(header, name, value);
  Imf::FrameBuffer frame;
  for (const ChannelSource& channel : channels) {
    header.channels().insert(channel.name, Imf::Channel(Imf::FLOAT));
    frame.insert(
        channel.name,
        Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(channel.first)),
                   sizeof(float) * channel.stride, sizeof(float) * channel.stride * width));
  }
  const std::filesystem::path temporary = TemporaryNameFor(path);
  try {
    {
      Imf::OutputFile file(temporary.string().c_str(), header);
      file.setFrameBuffer(frame);
      file.writePixels(height);
    }
    std::filesystem::rename(temporary, path);
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw ProcessingError(Quoted(path) + ": cannot write EXR: " + e.what());
  }
}

}  // namespace

namespace detail {

bool IsExrFile(const std::filesystem::path& path) {
  return Imf::isOpenExrFile(path.string().c_str());
}

ImageInfo ReadExrInfo(const std::filesystem::path& path) {
  RequireFile(path);
  try {
    Imf::InputFile file(path.string().c_str());
    const Imf::Header& header = file.header();
    const Window window = DataWindowOf(header);
    ImageInfo info;
    info.width_px = window.width;
    info.height_px = window.height;
    int count = 0;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) ++count;
    info.channels = count;
    const Imf::Channel* first = header.channels().findChannel("R");
    if (!first) first = header.channels().findChannel("Y");
    if (!first && count > 0) first = &header.channels().begin().channel();
    info.stored_type = first ? FromExrType(first->type) : StoredType::kFloat;
    return info;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(Quoted(path) + ": cannot read EXR header: " + e.what());
  }
}

RawImage ReadExrImage(const std::filesystem::path& path, const ReadImageOptions& options) {
  RequireFile(path);
  RawImage raw;
  raw.source = path;
  std::vector<float> values;
  bool grey = false;
  try {
    Imf::InputFile file(path.string().c_str());
    const Imf::ChannelList& channels = file.header().channels();
    const Window window = DataWindowOf(file.header());
    std::vector<std::string> names;
    if (channels.findChannel("R") && channels.findChannel("G") && channels.findChannel("B")) {
      names = {"R", "G", "B"};
    } else if (channels.findChannel("Y")) {
      names = {"Y"};
      grey = true;
    } else {
      throw InputError(Quoted(path) + ": EXR has neither R, G, B nor Y channels (it has " +
                       ChannelNames(channels) + ")");
    }
    const Imf::Channel* first = channels.findChannel(names.front());
    raw.stored_type = FromExrType(first->type);
    if (raw.stored_type == StoredType::kUint32) {
      throw InputError(Quoted(path) + ": EXR channel " + names.front() +
                       " holds integers, not half or float");
    }
    int count = 0;
    for (auto it = channels.begin(); it != channels.end(); ++it) ++count;
    raw.file_channels = count;
    raw.stored = LinearImage(window.width, window.height);
    // R, G, B interleaved is the image's own layout: read in place (no second buffer to fault
    // in and copy); a single Y is spread to R = G = B below.
    ReadChannelsAsFloat(file, window, names, grey ? values : raw.stored.rgb);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(Quoted(path) + ": cannot read EXR: " + e.what());
  }
  LinearImage& image = raw.stored;
  const std::size_t pixels = image.PixelCount();
  for (std::size_t i = 0; i < pixels; ++i) {
    std::uint8_t flags = 0;
    for (int c = 0; c < 3; ++c) {
      const float v = grey ? values[i] : image.rgb[i * 3 + c];
      if (!std::isfinite(v)) {
        std::ostringstream message;
        message << Quoted(path) << ": pixel (" << i % image.width_px << ", " << i / image.width_px
                << ") is not finite";
        throw InputError(message.str());
      }
      if (grey) image.rgb[i * 3 + c] = v;
      if (options.saturation && v >= *options.saturation) flags |= std::uint8_t(1u << c);
    }
    image.saturated[i] = flags;
  }
  return raw;
}

}  // namespace detail

ExrAttributes ReadExrAttributes(const std::filesystem::path& path) {
  RequireFile(path);
  ExrAttributes attributes;
  try {
    Imf::InputFile file(path.string().c_str());
    const Imf::Header& header = file.header();
    for (auto it = header.begin(); it != header.end(); ++it) {
      const Imf::Attribute& a = it.attribute();
      const std::string name = it.name();
      if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&a)) {
        attributes[name] = s->value();
      } else if (auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a)) {
        attributes[name] = f->value();
      } else if (auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&a)) {
        attributes[name] = d->value();
      } else if (auto* n = dynamic_cast<const Imf::IntAttribute*>(&a)) {
        attributes[name] = n->value();
      } else if (auto* v3f = dynamic_cast<const Imf::V3fAttribute*>(&a)) {
        attributes[name] = Eigen::Vector3f(v3f->value().x, v3f->value().y, v3f->value().z);
      } else if (auto* v3d = dynamic_cast<const Imf::V3dAttribute*>(&a)) {
        attributes[name] = Eigen::Vector3d(v3d->value().x, v3d->value().y, v3d->value().z);
      } else if (auto* fv = dynamic_cast<const Imf::FloatVectorAttribute*>(&a)) {
        attributes[name] = fv->value();
      } else if (auto* env = dynamic_cast<const Imf::EnvmapAttribute*>(&a)) {
        attributes[name] =
            env->value() == Imf::ENVMAP_LATLONG ? ExrEnvmap::kLatLong : ExrEnvmap::kCube;
      }
    }
  } catch (const std::exception& e) {
    throw InputError(Quoted(path) + ": cannot read EXR header: " + e.what());
  }
  return attributes;
}

std::vector<float> ReadExrChannel(const std::filesystem::path& path,
                                  const std::string& channel_name, int* width_px, int* height_px) {
  RequireFile(path);
  std::vector<float> values;
  try {
    Imf::InputFile file(path.string().c_str());
    const Window window = DataWindowOf(file.header());
    if (!file.header().channels().findChannel(channel_name)) {
      throw InputError(Quoted(path) + ": EXR has no channel " + channel_name + " (it has " +
                       ChannelNames(file.header().channels()) + ")");
    }
    ReadChannelsAsFloat(file, window, {channel_name}, values);
    if (width_px) *width_px = window.width;
    if (height_px) *height_px = window.height;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(Quoted(path) + ": cannot read EXR: " + e.what());
  }
  return values;
}

void WriteExr(const std::filesystem::path& path, const LinearImage& image,
              const ExrAttributes& attributes, ExrCompression compression) {
  if (image.rgb.size() != image.PixelCount() * 3) {
    throw InputError(Quoted(path) + ": image holds " + std::to_string(image.rgb.size()) +
                     " values, not 3 x " + std::to_string(image.width_px) + " x " +
                     std::to_string(image.height_px));
  }
  const float* data = image.rgb.data();
  WriteExrWhole(path, image.width_px, image.height_px,
                {{"R", data, 3}, {"G", data + 1, 3}, {"B", data + 2, 3}}, attributes, compression);
}

void WriteExrSingleChannel(const std::filesystem::path& path, int width_px, int height_px,
                           std::span<const float> values, const ExrAttributes& attributes,
                           const std::string& channel_name, ExrCompression compression) {
  if (width_px < 0 || height_px < 0 ||
      values.size() != static_cast<std::size_t>(width_px) * height_px) {
    throw InputError(Quoted(path) + ": " + std::to_string(values.size()) + " values for a " +
                     std::to_string(width_px) + " x " + std::to_string(height_px) + " image");
  }
  WriteExrWhole(path, width_px, height_px, {{channel_name, values.data(), 1}}, attributes,
                compression);
}

}  // namespace skydome
