// How a campaign's n items (samples, runs) are split over the ranks: contiguous blocks in rank
// order, so that gathering each rank's results in rank order gives them in item order.
#pragma once

#include <cstddef>

namespace microrov::scaleout {

struct Slice {
  std::size_t begin = 0;  // the first item
  std::size_t end = 0;    // one past the last
  std::size_t size() const { return end - begin; }
  bool operator==(const Slice&) const = default;
};

// Rank `rank`'s block of items 0 .. n - 1 split over `size` ranks: the first n % size ranks get
// n / size + 1 items, the others n / size (empty blocks when n < size). Throws
// std::invalid_argument for size < 1 or a rank outside 0 .. size - 1.
Slice block(std::size_t n, int rank, int size);

}  // namespace microrov::scaleout
