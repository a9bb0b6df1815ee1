#include "skydome/simulation/ply_writer.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <vector>

#include "skydome/core/error.hpp"

namespace skydome {
namespace {

template <typename T>
void Put(std::vector<char>& buffer, T value) {
  static_assert(std::endian::native == std::endian::little, "PLY writer assumes a little-endian host");
  const std::size_t at = buffer.size();
  buffer.resize(at + sizeof(T));
  std::memcpy(buffer.data() + at, &value, sizeof(T));
}

}  // namespace

void WritePly(const std::string& path, const PointCloud& cloud) {
  const std::size_t n = cloud.size();
  auto check = [&](std::size_t size, const char* name) {
    if (size != 0 && size != n)
      throw InputError("PLY file '" + path + "': " + name + " has " + std::to_string(size) + " entries for " +
                       std::to_string(n) + " points");
    return size == n && n > 0;
  };
  const bool intensity = check(cloud.intensity.size(), "intensity");
  const bool cls = check(cloud.las_class.size(), "classification");
  const bool time = check(cloud.gps_time_s.size(), "gps_time");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError("PLY file '" + path + "': cannot be written");
  out << "ply\nformat binary_little_endian 1.0\ncomment skydome synthetic lidar, ENU metres\n"
      << "element vertex " << n << "\nproperty double x\nproperty double y\nproperty double z\n";
  if (intensity) out << "property ushort intensity\n";
  if (cls) out << "property uchar classification\n";
  if (time) out << "property double gps_time\n";
  out << "end_header\n";
  std::vector<char> buffer;
  for (std::size_t i = 0; i < n; ++i) {
    Put(buffer, cloud.xyz[i].x());
    Put(buffer, cloud.xyz[i].y());
    Put(buffer, cloud.xyz[i].z());
    if (intensity) Put(buffer, cloud.intensity[i]);
    if (cls) Put(buffer, cloud.las_class[i]);
    if (time) Put(buffer, cloud.gps_time_s[i]);
    if (buffer.size() > (1 << 20)) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  out.flush();
  if (!out) throw InputError("PLY file '" + path + "': write failed");
}

}  // namespace skydome
