#include "microrov/scaleout/slice.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using microrov::scaleout::block;
using microrov::scaleout::Slice;

TEST(Block, OneRankTakesEverything) {
  EXPECT_EQ(block(0, 0, 1), (Slice{0, 0}));
  EXPECT_EQ(block(2000, 0, 1), (Slice{0, 2000}));
}

TEST(Block, TheFirstRemainderRanksTakeOneMore) {
  // 10 over 4: 3, 3, 2, 2.
  EXPECT_EQ(block(10, 0, 4), (Slice{0, 3}));
  EXPECT_EQ(block(10, 1, 4), (Slice{3, 6}));
  EXPECT_EQ(block(10, 2, 4), (Slice{6, 8}));
  EXPECT_EQ(block(10, 3, 4), (Slice{8, 10}));
}

TEST(Block, BlocksCoverTheItemsExactlyInRankOrderWithSizesDifferingByAtMostOne) {
  for (int size = 1; size <= 9; ++size)
    for (std::size_t n = 0; n <= 40; ++n) {
      std::size_t next = 0, smallest = n, largest = 0;
      for (int rank = 0; rank < size; ++rank) {
        const Slice s = block(n, rank, size);
        EXPECT_EQ(s.begin, next) << n << " items, rank " << rank << " of " << size;
        EXPECT_LE(s.begin, s.end);
        next = s.end;
        smallest = std::min(smallest, s.size());
        largest = std::max(largest, s.size());
      }
      EXPECT_EQ(next, n) << n << " items over " << size << " ranks";
      EXPECT_LE(largest - smallest, 1u) << n << " items over " << size << " ranks";
    }
}

TEST(Block, FewerItemsThanRanksLeavesTheLastRanksEmpty) {
  EXPECT_EQ(block(2, 0, 5), (Slice{0, 1}));
  EXPECT_EQ(block(2, 1, 5), (Slice{1, 2}));
  for (int rank = 2; rank < 5; ++rank) EXPECT_EQ(block(2, rank, 5).size(), 0u) << rank;
  EXPECT_EQ(block(0, 3, 5).size(), 0u);
}

TEST(Block, RefusesAnImpossibleRankOrSize) {
  EXPECT_THROW(block(10, 0, 0), std::invalid_argument);
  EXPECT_THROW(block(10, -1, 2), std::invalid_argument);
  EXPECT_THROW(block(10, 2, 2), std::invalid_argument);
}

}  // namespace
