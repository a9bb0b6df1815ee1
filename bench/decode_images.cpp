// The time needed just to decode a segment's images, the yardstick of issue 7's target
// ("balanced end to end <= 2x the decode time"). Every image of the manifest is decoded twice
// over: by OpenCV's imread alone (IMREAD_UNCHANGED: the codec and nothing else), and by the
// run's reader (ReadImage with the camera's bit depth and saturation: float values and
// saturation flags), over `--threads` threads (one image per task, as the run does). Best of
// `--repeat` passes, wall time and the process's CPU time.
//   build/bin/bench_decode_images SEGMENT.json [--threads N] [--repeat R]
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "skydome/core/error.hpp"
#include "skydome/core/image_io.hpp"
#include "skydome/core/segment_images.hpp"
#include "skydome/core/segment_manifest.hpp"

namespace {

struct Seconds {
  double wall = 1e300, cpu = 1e300;  ///< best of the passes; CPU: the process's, all threads
};

template <typename F>
Seconds Best(int repeat, F&& f) {
  Seconds best;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    best.cpu = std::min(best.cpu, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    best.wall = std::min(best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_decode_images SEGMENT.json [--threads N] [--repeat R]\n";
    return 2;
  }
  int threads = 2, repeat = 2;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--threads") threads = std::stoi(argv[i + 1]);
    else if (k == "--repeat") repeat = std::stoi(argv[i + 1]);
    else {
      std::cerr << "bench_decode_images: unknown option " << k << "\n";
      return 2;
    }
  }
  try {
    const skydome::SegmentManifest m = skydome::LoadSegmentManifest(argv[1]);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(std::max(1, threads)));
    double megapixels = 0;
    for (const auto& image : m.images) {
      const auto& k = m.cameras.at(image.camera).intrinsics;
      megapixels += 1e-6 * k.width_px * k.height_px;
    }
    const Seconds imread = Best(repeat, [&] {
      tbb::parallel_for(std::size_t{0}, m.images.size(), [&](std::size_t i) {
        const cv::Mat mat = cv::imread(m.images[i].path.string(), cv::IMREAD_UNCHANGED);
        if (mat.empty()) throw skydome::InputError(m.images[i].path.string() + ": imread cannot decode it");
      });
    });
    const Seconds reader = Best(repeat, [&] {
      tbb::parallel_for(std::size_t{0}, m.images.size(), [&](std::size_t i) {
        const skydome::RawImage raw =
            skydome::ReadImage(m.images[i].path, skydome::ReadOptionsFor(m.cameras.at(m.images[i].camera)));
        if (raw.stored.PixelCount() == 0) throw skydome::ProcessingError("empty image");
      });
    });
    std::cout << "{\"images\": " << m.images.size() << ", \"megapixels\": " << megapixels << ", \"threads\": " << threads
              << ", \"imread_s\": " << imread.wall << ", \"imread_cpu_s\": " << imread.cpu
              << ", \"read_image_s\": " << reader.wall << ", \"read_image_cpu_s\": " << reader.cpu << "}\n";
  } catch (const skydome::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
