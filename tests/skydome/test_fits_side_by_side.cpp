// ForEachFit (skydome/sky/fits_side_by_side.hpp): every fit runs once, side by side or not, and
// the lowest index's exception is the one rethrown, as a loop would throw it.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <tbb/task_arena.h>
#include <vector>

#include "skydome/sky/fits_side_by_side.hpp"

namespace skydome {
namespace {

TEST(FitsSideBySide, EveryFitRunsOnceWhateverTheThreads) {
  for (int threads : {1, 2, 3}) {
    for (bool parallel : {false, true}) {
      std::vector<int> out(37, -1);
      std::vector<std::atomic<int>> runs(37);
      tbb::task_arena(threads).execute([&] {
        ForEachFit(out.size(), parallel, [&](std::size_t k) {
          out[k] = static_cast<int>(k * k);
          ++runs[k];
        });
      });
      for (std::size_t k = 0; k < out.size(); ++k) {
        EXPECT_EQ(out[k], static_cast<int>(k * k)) << threads << " threads, parallel " << parallel;
        EXPECT_EQ(runs[k].load(), 1);
      }
    }
  }
}

TEST(FitsSideBySide, TheLowestFailingFitsErrorIsThrown) {
  for (int threads : {1, 2, 4}) {
    std::vector<int> done(12, 0);
    std::string what;
    try {
      tbb::task_arena(threads).execute([&] {
        ForEachFit(done.size(), true, [&](std::size_t k) {
          // The later failure is made to come first in time: it does not sleep.
          if (k == 3 || k == 9) throw std::runtime_error("fit " + std::to_string(k));
          done[k] = 1;
        });
      });
    } catch (const std::runtime_error& e) {
      what = e.what();
    }
    EXPECT_EQ(what, "fit 3") << threads << " threads";
    // Side by side, the others still ran (a loop would have stopped at 3).
    for (std::size_t k = 0; k < done.size(); ++k) EXPECT_EQ(done[k], k == 3 || k == 9 ? 0 : 1);
  }
  std::vector<int> done(12, 0);
  EXPECT_THROW(ForEachFit(done.size(), false,
                          [&](std::size_t k) {
                            if (k == 3) throw std::runtime_error("fit 3");
                            done[k] = 1;
                          }),
               std::runtime_error);
  EXPECT_EQ(done[2], 1);
  EXPECT_EQ(done[4], 0);  // the loop stops at the first failure
}

}  // namespace
}  // namespace skydome
