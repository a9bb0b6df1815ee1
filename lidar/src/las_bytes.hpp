#pragma once
// Little-endian field access for the LAS reader and writer (LAS is little-endian by spec).
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

namespace skydome::las_bytes {

static_assert(std::endian::native == std::endian::little, "the LAS code assumes a little-endian host");

template <typename T>
T Get(const unsigned char* data, std::size_t offset) {
  T value;
  std::memcpy(&value, data + offset, sizeof(T));
  return value;
}

template <typename T>
void Put(std::string& buffer, std::size_t offset, T value) {
  std::memcpy(buffer.data() + offset, &value, sizeof(T));
}

/// A fixed-size char field up to its first NUL.
inline std::string GetText(const unsigned char* data, std::size_t offset, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data + offset), size);
  const auto nul = text.find('\0');
  if (nul != std::string::npos) text.resize(nul);
  return text;
}

}  // namespace skydome::las_bytes
