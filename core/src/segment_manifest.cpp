// segment.json (CONTRACT.md) into typed values. Each reader below takes a JSON value and the key
// path that leads to it, so every message can name the file and the key.
#include "skydome/core/segment_manifest.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <system_error>

#include "skydome/core/camera.hpp"
#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"

namespace skydome {
namespace {

using nlohmann::json;

struct Context {
  std::string file;  ///< the manifest as the user named it, first word of every message
  std::filesystem::path folder;
  LoadOptions options;
  std::vector<std::string>* warnings;

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(file + ": " + key + ": " + what);
  }
  void Warn(const std::string& key, const std::string& what) const {
    warnings->push_back(file + ": " + key + ": " + what);
  }
};

std::string Join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}
std::string Index(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

std::string TypeName(const json& value) {
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_boolean()) return "a boolean";
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  return "null";
}

void RequireObject(const Context& ctx, const json& value, const std::string& key) {
  if (!value.is_object()) ctx.Fail(key, "must be an object, not " + TypeName(value));
}

const json& Required(const Context& ctx, const json& object, const std::string& parent,
                     const std::string& key) {
  const auto it = object.find(key);
  if (it == object.end()) ctx.Fail(Join(parent, key), "required key is missing");
  return *it;
}

const json* Optional(const json& object, const std::string& key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

void WarnUnknownKeys(const Context& ctx, const json& object, const std::string& parent,
                     const std::set<std::string>& known) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (!known.count(it.key())) ctx.Warn(Join(parent, it.key()), "unknown key, ignored");
  }
}

double Number(const Context& ctx, const json& value, const std::string& key) {
  if (!value.is_number()) ctx.Fail(key, "must be a number, not " + TypeName(value));
  const double number = value.get<double>();
  if (!std::isfinite(number)) ctx.Fail(key, "must be a finite number");
  return number;
}

double PositiveNumber(const Context& ctx, const json& value, const std::string& key) {
  const double number = Number(ctx, value, key);
  if (number <= 0) {
    std::ostringstream what;
    what << "must be > 0, not " << number;
    ctx.Fail(key, what.str());
  }
  return number;
}

int Integer(const Context& ctx, const json& value, const std::string& key) {
  if (value.is_number_float()) {
    std::ostringstream what;
    what << "must be an integer, not " << value.get<double>();
    ctx.Fail(key, what.str());
  }
  if (!value.is_number_integer()) ctx.Fail(key, "must be an integer, not " + TypeName(value));
  const auto number = value.get<std::int64_t>();
  if (number < -1000000000 || number > 1000000000) ctx.Fail(key, "integer out of range");
  return static_cast<int>(number);
}

std::string String(const Context& ctx, const json& value, const std::string& key) {
  if (!value.is_string()) ctx.Fail(key, "must be a string, not " + TypeName(value));
  return value.get<std::string>();
}

std::vector<double> Numbers(const Context& ctx, const json& value, const std::string& key,
                            std::optional<std::size_t> count) {
  if (!value.is_array()) ctx.Fail(key, "must be an array of numbers, not " + TypeName(value));
  if (count && value.size() != *count) {
    ctx.Fail(key, "must hold " + std::to_string(*count) + " numbers, not " +
                      std::to_string(value.size()));
  }
  std::vector<double> numbers;
  for (std::size_t i = 0; i < value.size(); ++i)
    numbers.push_back(Number(ctx, value[i], Index(key, i)));
  return numbers;
}

UtcTime Time(const Context& ctx, const json& value, const std::string& key) {
  const std::string text = String(ctx, value, key);
  try {
    return ParseIso8601(text);
  } catch (const InputError& e) {
    ctx.Fail(key, e.what());
  }
}

std::filesystem::path Resolve(const Context& ctx, const std::string& relative) {
  return ctx.folder / relative;
}

void RequireFileExists(const Context& ctx, const std::string& key, const std::string& relative,
                       const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    ctx.Fail(key, relative + " not found (looked for " + path.string() + ")");
  }
}

ImageInfo InfoOrFail(const Context& ctx, const std::string& key,
                     const std::filesystem::path& path) {
  try {
    return ReadImageInfo(path);
  } catch (const InputError& e) {
    ctx.Fail(key, e.what());
  }
}

std::string Size(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

Geodetic ReadOrigin(const Context& ctx, const json& root) {
  const json& value = Required(ctx, root, "", "origin");
  RequireObject(ctx, value, "origin");
  WarnUnknownKeys(ctx, value, "origin", {"lat", "lon", "height"});
  Geodetic origin;
  origin.lat_deg = Number(ctx, Required(ctx, value, "origin", "lat"), "origin.lat");
  origin.lon_deg = Number(ctx, Required(ctx, value, "origin", "lon"), "origin.lon");
  origin.height_m = Number(ctx, Required(ctx, value, "origin", "height"), "origin.height");
  std::ostringstream what;
  if (std::abs(origin.lat_deg) > 90) {
    what << "latitude " << origin.lat_deg << " is outside [-90, 90] degrees";
    ctx.Fail("origin.lat", what.str());
  }
  if (std::abs(origin.lon_deg) > 180) {
    what << "longitude " << origin.lon_deg << " is outside [-180, 180] degrees";
    ctx.Fail("origin.lon", what.str());
  }
  if (origin.height_m < -11000 || origin.height_m > 100000) {
    what << "ellipsoidal height " << origin.height_m << " m is not on or near the Earth";
    ctx.Fail("origin.height", what.str());
  }
  return origin;
}

CameraModel ReadModel(const Context& ctx, const json& value, const std::string& key) {
  const std::string name = String(ctx, value, key);
  for (CameraModel model : {CameraModel::kPinhole, CameraModel::kOpenCV, CameraModel::kFisheye,
                            CameraModel::kEquirectangular}) {
    if (name == ToString(model)) return model;
  }
  ctx.Fail(key, "unknown camera model \"" + name +
                    "\" (expected pinhole, opencv, fisheye or equirectangular)");
}

void CheckFlatFieldFile(const Context& ctx, const CameraSpec& camera, const std::string& key,
                        const std::string& relative) {
  RequireFileExists(ctx, key, relative, camera.flat_field);
  const ImageInfo info = InfoOrFail(ctx, key, camera.flat_field);
  if (!info.IsFloat()) {
    ctx.Fail(key, relative + " must be a float EXR, not " + ToString(info.stored_type));
  }
  if (info.width_px != camera.intrinsics.width_px ||
      info.height_px != camera.intrinsics.height_px) {
    ctx.Fail(key, relative + " is " + Size(info.width_px, info.height_px) + " but camera \"" +
                      camera.name + "\" is " +
                      Size(camera.intrinsics.width_px, camera.intrinsics.height_px));
  }
}

CameraSpec ReadCamera(const Context& ctx, const std::string& name, const json& value,
                      const std::string& key) {
  RequireObject(ctx, value, key);
  WarnUnknownKeys(ctx, value, key,
                  {"model", "width", "height", "fx", "fy", "cx", "cy", "distortion", "bit_depth",
                   "saturation", "flat_field", "white_balance"});
  CameraSpec camera;
  camera.name = name;
  CameraIntrinsics& k = camera.intrinsics;
  k.model = ReadModel(ctx, Required(ctx, value, key, "model"), Join(key, "model"));
  k.width_px = Integer(ctx, Required(ctx, value, key, "width"), Join(key, "width"));
  k.height_px = Integer(ctx, Required(ctx, value, key, "height"), Join(key, "height"));
  if (k.width_px <= 0) ctx.Fail(Join(key, "width"), "must be > 0");
  if (k.height_px <= 0) ctx.Fail(Join(key, "height"), "must be > 0");
  if (k.model != CameraModel::kEquirectangular) {
    k.fx_px = PositiveNumber(ctx, Required(ctx, value, key, "fx"), Join(key, "fx"));
    k.fy_px = PositiveNumber(ctx, Required(ctx, value, key, "fy"), Join(key, "fy"));
    k.cx_px = Number(ctx, Required(ctx, value, key, "cx"), Join(key, "cx"));
    k.cy_px = Number(ctx, Required(ctx, value, key, "cy"), Join(key, "cy"));
  }
  if (const json* d = Optional(value, "distortion")) {
    k.distortion = Numbers(ctx, *d, Join(key, "distortion"), std::nullopt);
  }
  // The camera models own the rest: distortion counts per model, equirectangular W = 2H.
  Camera::Create(k, ctx.file + ": " + key);
  if (const json* b = Optional(value, "bit_depth")) {
    camera.bit_depth = Integer(ctx, *b, Join(key, "bit_depth"));
    if (!(camera.bit_depth >= 1 && camera.bit_depth <= 16) && camera.bit_depth != 32) {
      ctx.Fail(Join(key, "bit_depth"), "must be 1..16 (integer images) or 32 (float), not " +
                                           std::to_string(camera.bit_depth));
    }
  }
  if (const json* s = Optional(value, "saturation")) {
    camera.saturation = PositiveNumber(ctx, *s, Join(key, "saturation"));
    if (camera.bit_depth >= 1 && camera.bit_depth <= 16 &&
        *camera.saturation > std::ldexp(1.0, camera.bit_depth) - 1) {
      ctx.Fail(Join(key, "saturation"), "is above the largest " + std::to_string(camera.bit_depth) +
                                            "-bit value: it would never flag a pixel");
    }
  }
  if (const json* w = Optional(value, "white_balance")) {
    const std::vector<double> gains = Numbers(ctx, *w, Join(key, "white_balance"), 3);
    for (int c = 0; c < 3; ++c) {
      if (gains[c] <= 0) ctx.Fail(Index(Join(key, "white_balance"), c), "must be > 0");
      camera.white_balance[c] = gains[c];
    }
  }
  if (const json* f = Optional(value, "flat_field")) {
    const std::string relative = String(ctx, *f, Join(key, "flat_field"));
    if (relative.empty()) ctx.Fail(Join(key, "flat_field"), "must not be empty");
    camera.flat_field = Resolve(ctx, relative);
    if (ctx.options.check_files) CheckFlatFieldFile(ctx, camera, Join(key, "flat_field"), relative);
  }
  return camera;
}

std::map<std::string, CameraSpec> ReadCameras(const Context& ctx, const json& root) {
  const json& value = Required(ctx, root, "", "cameras");
  RequireObject(ctx, value, "cameras");
  if (value.empty()) ctx.Fail("cameras", "must hold at least one camera");
  std::map<std::string, CameraSpec> cameras;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (it.key().empty()) ctx.Fail("cameras", "a camera name must not be empty");
    cameras[it.key()] = ReadCamera(ctx, it.key(), it.value(), Join("cameras", it.key()));
  }
  return cameras;
}

std::string KnownCameras(const std::map<std::string, CameraSpec>& cameras) {
  std::string names;
  for (const auto& [name, camera] : cameras) names += (names.empty() ? "" : ", ") + name;
  return names;
}

/// The file's storage must hold the camera's bit depth (CONTRACT.md: low bits of 8/16-bit files).
void CheckImageStorage(const Context& ctx, const std::string& key, const std::string& relative,
                       const ImageInfo& info, const CameraSpec& camera) {
  const int bits = camera.bit_depth;
  const std::string stored = ToString(info.stored_type);
  if (info.stored_type == StoredType::kUint32) ctx.Fail(key, relative + " stores uint32 samples");
  if (bits == 32 && !info.IsFloat()) {
    ctx.Fail(key, relative + " stores " + stored + " but camera \"" + camera.name +
                      "\" has bit_depth 32 (float)");
  }
  if (bits > 8 && bits <= 16 && info.stored_type == StoredType::kUint8) {
    ctx.Fail(key, relative + " stores uint8 but camera \"" + camera.name + "\" has bit_depth " +
                      std::to_string(bits));
  }
}

void CheckImageFile(const Context& ctx, const std::string& key, const ImageEntry& image,
                    const CameraSpec& camera) {
  RequireFileExists(ctx, key, image.file, image.path);
  const ImageInfo info = InfoOrFail(ctx, key, image.path);
  const CameraIntrinsics& k = camera.intrinsics;
  if (info.width_px != k.width_px || info.height_px != k.height_px) {
    ctx.Fail(key, image.file + " is " + Size(info.width_px, info.height_px) + " but camera \"" +
                      camera.name + "\" is " + Size(k.width_px, k.height_px));
  }
  CheckImageStorage(ctx, key, image.file, info, camera);
}

Eigen::Vector3d ReadPosition(const Context& ctx, const json& value, const std::string& key) {
  const std::vector<double> p = Numbers(ctx, value, key, 3);
  const Eigen::Vector3d position(p[0], p[1], p[2]);
  if (position.norm() > kMaxDistanceFromOrigin_m) {
    std::ostringstream what;
    what << "is " << position.norm() / 1000 << " km from the origin (limit "
         << kMaxDistanceFromOrigin_m / 1000
         << " km): positions are ENU metres relative to `origin`, not georeferenced coordinates";
    ctx.Fail(key, what.str());
  }
  return position;
}

ImageEntry ReadImageEntry(const Context& ctx, const json& value, const std::string& key,
                          const std::map<std::string, CameraSpec>& cameras,
                          const UtcTime& segment_time) {
  RequireObject(ctx, value, key);
  WarnUnknownKeys(ctx, value, key,
                  {"file", "camera", "time", "position", "rotation_wxyz", "exposure_s", "gain"});
  ImageEntry image;
  image.file = String(ctx, Required(ctx, value, key, "file"), Join(key, "file"));
  if (image.file.empty()) ctx.Fail(Join(key, "file"), "must not be empty");
  image.path = Resolve(ctx, image.file);
  image.camera = String(ctx, Required(ctx, value, key, "camera"), Join(key, "camera"));
  const auto camera = cameras.find(image.camera);
  if (camera == cameras.end()) {
    ctx.Fail(Join(key, "camera"),
             "unknown camera \"" + image.camera + "\" (cameras: " + KnownCameras(cameras) + ")");
  }
  image.time = segment_time;
  if (const json* t = Optional(value, "time")) {
    image.time = Time(ctx, *t, Join(key, "time"));
    image.has_own_time = true;
  }
  const Eigen::Vector3d position =
      ReadPosition(ctx, Required(ctx, value, key, "position"), Join(key, "position"));
  const std::vector<double> q =
      Numbers(ctx, Required(ctx, value, key, "rotation_wxyz"), Join(key, "rotation_wxyz"), 4);
  image.pose = MakePose(q[0], q[1], q[2], q[3], position, ctx.file + ": " + key);
  image.exposure_s =
      PositiveNumber(ctx, Required(ctx, value, key, "exposure_s"), Join(key, "exposure_s"));
  if (const json* g = Optional(value, "gain"))
    image.gain = PositiveNumber(ctx, *g, Join(key, "gain"));
  if (ctx.options.check_files) CheckImageFile(ctx, Join(key, "file"), image, camera->second);
  return image;
}

std::vector<ImageEntry> ReadImages(const Context& ctx, const json& root,
                                   const std::map<std::string, CameraSpec>& cameras,
                                   const UtcTime& segment_time) {
  const json& value = Required(ctx, root, "", "images");
  if (!value.is_array()) ctx.Fail("images", "must be an array, not " + TypeName(value));
  if (value.empty()) ctx.Fail("images", "must hold at least one image");
  std::vector<ImageEntry> images;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < value.size(); ++i) {
    images.push_back(ReadImageEntry(ctx, value[i], Index("images", i), cameras, segment_time));
    if (!seen.insert(images.back().file).second) {
      ctx.Warn(Index("images", i) + ".file", images.back().file + " is listed more than once");
    }
  }
  return images;
}

GeometrySource ReadGeometrySource(const Context& ctx, const json& value, const std::string& key) {
  RequireObject(ctx, value, key);
  WarnUnknownKeys(ctx, value, key, {"type", "file", "crs", "height_offset"});
  GeometrySource source;
  const std::string type = String(ctx, Required(ctx, value, key, "type"), Join(key, "type"));
  if (type == "point_cloud") {
    source.type = GeometrySource::Type::kPointCloud;
  } else if (type == "mesh") {
    source.type = GeometrySource::Type::kMesh;
  } else {
    ctx.Fail(Join(key, "type"), "unknown type \"" + type + "\" (expected point_cloud or mesh)");
  }
  source.file = String(ctx, Required(ctx, value, key, "file"), Join(key, "file"));
  if (source.file.empty()) ctx.Fail(Join(key, "file"), "must not be empty");
  source.path = Resolve(ctx, source.file);
  const std::string crs = String(ctx, Required(ctx, value, key, "crs"), Join(key, "crs"));
  try {
    source.crs = Crs::Parse(crs);
  } catch (const InputError& e) {
    ctx.Fail(Join(key, "crs"), e.what());
  }
  if (const json* h = Optional(value, "height_offset")) {
    source.height_offset_m = Number(ctx, *h, Join(key, "height_offset"));
  }
  if (ctx.options.check_files) RequireFileExists(ctx, Join(key, "file"), source.file, source.path);
  return source;
}

std::vector<GeometrySource> ReadGeometry(const Context& ctx, const json& root) {
  std::vector<GeometrySource> geometry;
  const json* value = Optional(root, "geometry");
  if (!value || value->is_null()) return geometry;
  if (!value->is_array()) ctx.Fail("geometry", "must be an array, not " + TypeName(*value));
  for (std::size_t i = 0; i < value->size(); ++i) {
    geometry.push_back(ReadGeometrySource(ctx, (*value)[i], Index("geometry", i)));
  }
  return geometry;
}

json ParseFile(const std::filesystem::path& json_path) {
  std::error_code ec;
  if (std::filesystem::is_directory(json_path, ec)) {
    throw InputError(json_path.string() + ": is a folder, not a manifest file (its segment.json?)");
  }
  if (!std::filesystem::is_regular_file(json_path, ec)) {
    throw InputError(json_path.string() + ": file not found");
  }
  std::ifstream in(json_path);
  if (!in) throw InputError(json_path.string() + ": cannot open");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(json_path.string() + ": not valid JSON: " + e.what());
  }
}

}  // namespace

std::string ToString(GeometrySource::Type type) {
  return type == GeometrySource::Type::kPointCloud ? "point_cloud" : "mesh";
}

SegmentManifest LoadSegmentManifest(const std::filesystem::path& json_path,
                                    const LoadOptions& options) {
  const json root = ParseFile(json_path);
  SegmentManifest manifest;
  manifest.folder =
      json_path.parent_path().empty() ? std::filesystem::path(".") : json_path.parent_path();
  const Context ctx{json_path.string(), manifest.folder, options, &manifest.warnings};
  if (!root.is_object()) throw InputError(ctx.file + ": must hold a JSON object");
  WarnUnknownKeys(ctx, root, "",
                  {"version", "name", "origin", "time", "cameras", "images", "geometry"});
  manifest.version = Integer(ctx, Required(ctx, root, "", "version"), "version");
  if (manifest.version != 1) {
    ctx.Fail("version", "version " + std::to_string(manifest.version) +
                            " is not supported (this program reads version 1)");
  }
  if (const json* name = Optional(root, "name")) {
    manifest.name = String(ctx, *name, "name");
  } else {
    std::filesystem::path folder = std::filesystem::absolute(manifest.folder).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();
    manifest.name = folder.filename().string();
  }
  manifest.origin = ReadOrigin(ctx, root);
  manifest.time = Time(ctx, Required(ctx, root, "", "time"), "time");
  manifest.cameras = ReadCameras(ctx, root);
  manifest.images = ReadImages(ctx, root, manifest.cameras, manifest.time);
  manifest.geometry = ReadGeometry(ctx, root);
  return manifest;
}

}  // namespace skydome
