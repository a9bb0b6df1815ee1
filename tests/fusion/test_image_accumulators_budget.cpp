// The memory bound of the overlap weighting (--overlap-scale): the images' own dome accumulators
// are kept only while they fit kKeptAccumulatorsBudgetBytes. Their size is DomeAccumulator's
// storage, 4 doubles (weight, R, G, B) per pixel of the upper rows 0 .. (H - 1) / 2, counted here
// by hand.
#include <gtest/gtest.h>

#include "../../fusion/src/image_stage.hpp"

namespace skydome {
namespace {

using fusion_internal::ImageAccumulatorsBytes;
using fusion_internal::kKeptAccumulatorsBudgetBytes;

TEST(ImageAccumulatorsBudget, OneImageAt512RowsIs8MiBOfUpperRows) {
  // 1024 x 512: rows 0 .. 255 are stored, 1024 x 256 pixels of 32 bytes.
  EXPECT_EQ(ImageAccumulatorsBytes(1, DomeGrid::FromHeight(512)), std::size_t{1024} * 256 * 32);
  EXPECT_EQ(ImageAccumulatorsBytes(1, DomeGrid::FromHeight(512)), std::size_t{8} << 20);
}

TEST(ImageAccumulatorsBudget, AnOddHeightStoresTheHorizonRowToo) {
  // 1026 x 513: rows 0 .. 256, the horizon row 256 included.
  EXPECT_EQ(ImageAccumulatorsBytes(3, DomeGrid::FromHeight(513)), std::size_t{3} * 1026 * 257 * 32);
}

TEST(ImageAccumulatorsBudget, TheBudgetHolds128ImagesAt512RowsAndNotOneMore) {
  const DomeGrid grid = DomeGrid::FromHeight(512);
  EXPECT_LE(ImageAccumulatorsBytes(128, grid), kKeptAccumulatorsBudgetBytes);
  EXPECT_GT(ImageAccumulatorsBytes(129, grid), kKeptAccumulatorsBudgetBytes);
  // The contract's largest dome (8192 rows) does not fit one image: the plain mean is used.
  EXPECT_GT(ImageAccumulatorsBytes(1, DomeGrid::FromHeight(8192)), kKeptAccumulatorsBudgetBytes);
  EXPECT_EQ(ImageAccumulatorsBytes(0, grid), 0u);
}

}  // namespace
}  // namespace skydome
