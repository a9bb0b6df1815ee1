#pragma once
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace skydome {

/// The extension of `path` in lower case, with its dot (".las"), or "".
inline std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace skydome
