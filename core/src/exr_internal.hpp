#pragma once
// EXR pieces that image_io.cpp dispatches to; not part of the public interface.
#include <filesystem>

#include "skydome/core/image_io.hpp"

namespace skydome::detail {

bool IsExrFile(const std::filesystem::path& path);
ImageInfo ReadExrInfo(const std::filesystem::path& path);
/// R, G, B or a single Y as float, all finite; saturation flags only where `saturation` is given.
RawImage ReadExrImage(const std::filesystem::path& path, const ReadImageOptions& options);

}  // namespace skydome::detail
