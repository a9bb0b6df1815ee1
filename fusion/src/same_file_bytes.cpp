// Two files compared byte for byte (same_file_bytes.hpp).
#include "same_file_bytes.hpp"

#include <algorithm>
#include <fstream>
#include <system_error>
#include <vector>

namespace skydome::fusion_internal {

bool SameFileBytes(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec_a, ec_b;
  const auto size_a = std::filesystem::file_size(a, ec_a), size_b = std::filesystem::file_size(b, ec_b);
  if (ec_a || ec_b || size_a != size_b) return false;
  std::ifstream in_a(a, std::ios::binary), in_b(b, std::ios::binary);
  if (!in_a || !in_b) return false;
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  std::vector<char> chunk_a(kChunk), chunk_b(kChunk);
  for (std::uintmax_t left = size_a; left > 0;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uintmax_t>(left, kChunk));
    if (!in_a.read(chunk_a.data(), static_cast<std::streamsize>(n)) ||
        !in_b.read(chunk_b.data(), static_cast<std::streamsize>(n)))
      return false;
    if (!std::equal(chunk_a.begin(), chunk_a.begin() + static_cast<std::ptrdiff_t>(n), chunk_b.begin())) return false;
    left -= n;
  }
  return true;
}

}  // namespace skydome::fusion_internal
