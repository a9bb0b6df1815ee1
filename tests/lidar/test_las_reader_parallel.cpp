// The LAS reader decodes the point block in chunks of 2^18 records, each in parallel (issue 7,
// docs/performance.md, "The geometry load, session 9"): every field of every point must still be
// the one written, across the chunk seams, whatever the threads; and a bad coordinate must be
// named by the first bad index of the file, as a serial reader would. The files come from the
// project's LAS writer and from the spec-table builder of las_test_bytes.hpp, with points made by
// closed formulas of their index.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "las_test_bytes.hpp"
#include "skydome/core/error.hpp"
#include "skydome/lidar/las_reader.hpp"
#include "skydome/lidar/las_writer.hpp"

namespace skydome {
namespace {

constexpr std::size_t kChunk = std::size_t{1} << 18;  // the reader's chunk, in records
// Three chunks and a part one: the seams at 2^18 and 2^19 and a short last chunk.
constexpr std::size_t kPoints = 3 * kChunk + 12345;

// Point i on a 1 mm lattice (the writer's default scale): exact in the file's integers.
Eigen::Vector3d KnownPoint(std::size_t i) {
  const auto k = static_cast<double>(i);
  return {1000.0 + 0.001 * static_cast<double>(i % 1000), 2000.0 + 0.001 * static_cast<double>((i / 1000) % 1000),
          0.001 * static_cast<double>(i / 1000000) + 0.5 * std::fmod(k, 7.0)};
}

PointCloud KnownCloud() {
  PointCloud c;
  for (std::size_t i = 0; i < kPoints; ++i) {
    c.xyz.push_back(KnownPoint(i));
    c.las_class.push_back(static_cast<std::uint8_t>(i % 19));
    c.intensity.push_back(static_cast<std::uint16_t>(i % 65521));
    c.number_of_returns.push_back(static_cast<std::uint8_t>(1 + i % 5));
    c.return_number.push_back(static_cast<std::uint8_t>(1 + (i / 5) % (1 + i % 5)));
    c.gps_time_s.push_back(1e5 + 1e-3 * static_cast<double>(i));
    c.scan_angle_deg.push_back(0.0f);
  }
  return c;
}

void ExpectKnown(const PointCloud& out) {
  ASSERT_EQ(out.size(), kPoints);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < kPoints && bad < 5; ++i) {
    const bool same = (out.xyz[i] - KnownPoint(i)).cwiseAbs().maxCoeff() < 1e-6 &&
                      out.las_class[i] == i % 19 && out.intensity[i] == i % 65521 &&
                      out.number_of_returns[i] == 1 + i % 5 && out.return_number[i] == 1 + (i / 5) % (1 + i % 5) &&
                      out.gps_time_s[i] == 1e5 + 1e-3 * static_cast<double>(i) && out.scan_angle_deg[i] == 0.0f;
    if (!same) {
      ADD_FAILURE() << "point " << i << " differs";
      ++bad;
    }
  }
}

TEST(LasParallel, EveryFieldOfEveryPointAcrossTheChunkSeamsWhateverTheThreads) {
  const std::string path = las_test::TempPath("parallel_known.las");
  WriteLas(path, KnownCloud());
  for (int threads : {1, 2, 5}) {
    SCOPED_TRACE(threads);
    tbb::task_arena arena(threads);
    arena.execute([&] { ExpectKnown(ReadLas(path)); });
  }
}

TEST(LasParallel, TheFirstBadPointOfTheFileIsNamedWhateverTheThreads) {
  // Format 1 from the spec tables; x scale 1e308: X = 0 gives x = 0, X = 1000 overflows. Bad
  // points in the second and the third chunk, and a later one in the second: the message names
  // the lowest, as reading the records one by one would.
  las_test::LasSpec s;
  s.format = 1;
  s.scale[0] = 1e308;
  s.points.resize(kPoints);
  for (std::size_t i = 0; i < kPoints; ++i) s.points[i].Y = static_cast<std::int32_t>(i);
  for (std::size_t i : {kChunk + 77, kChunk + 100000, 2 * kChunk + 5}) s.points[i].X = 1000;
  const std::string path = las_test::WriteFile("parallel_bad.las", las_test::Build(s));
  for (int threads : {1, 2, 5}) {
    SCOPED_TRACE(threads);
    tbb::task_arena arena(threads);
    std::string msg;
    arena.execute([&] {
      try {
        ReadLas(path);
      } catch (const InputError& e) {
        msg = e.what();
      }
    });
    EXPECT_NE(msg.find("point " + std::to_string(kChunk + 77) + " has a non-finite coordinate"), std::string::npos)
        << msg;
  }
  // The same points without the bad ones read back: y is the index (scale 0.01).
  for (auto& p : s.points) p.X = 0;
  const PointCloud good = ReadLas(las_test::WriteFile("parallel_good.las", las_test::Build(s)));
  ASSERT_EQ(good.size(), kPoints);
  for (std::size_t i : {std::size_t{0}, kChunk - 1, kChunk, 2 * kChunk, kPoints - 1}) {
    EXPECT_DOUBLE_EQ(good.xyz[i].y(), 0.01 * static_cast<double>(i)) << i;
  }
}

}  // namespace
}  // namespace skydome
