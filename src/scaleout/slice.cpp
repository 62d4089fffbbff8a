#include "microrov/scaleout/slice.hpp"

#include <stdexcept>
#include <string>

namespace microrov::scaleout {

Slice block(std::size_t n, int rank, int size) {
  if (size < 1) throw std::invalid_argument("block: size " + std::to_string(size) + " must be at least 1");
  if (rank < 0 || rank >= size)
    throw std::invalid_argument("block: rank " + std::to_string(rank) + " is outside 0.." + std::to_string(size - 1));
  const auto r = static_cast<std::size_t>(rank), s = static_cast<std::size_t>(size);
  const std::size_t base = n / s, extra = n % s;
  const std::size_t begin = r * base + (r < extra ? r : extra);
  return {begin, begin + base + (r < extra ? 1 : 0)};
}

}  // namespace microrov::scaleout
