#include <gtest/gtest.h>

#include <cstdint>

#include "link_test_support.hpp"
#include "microrov/link/link.hpp"

// Inside microrov so that link:: is the library, not POSIX link().
namespace microrov {

TEST(LinkStats, CountsGapsPerSender) {
  link::LinkStats<4> s;
  EXPECT_EQ(s.record(1, 1, 10), 0);  // first frame: no reference yet
  EXPECT_EQ(s.record(1, 1, 11), 0);
  EXPECT_EQ(s.record(1, 1, 14), 2);
  EXPECT_EQ(s.record(255, 190, 0), 0);  // another sender, its own numbering
  EXPECT_EQ(s.record(255, 190, 1), 0);
  EXPECT_EQ(s.record(1, 1, 15), 0);
  EXPECT_EQ(s.received(), 6u);
  EXPECT_EQ(s.lost(), 2u);
  ASSERT_NE(s.find(1, 1), nullptr);
  EXPECT_EQ(s.find(1, 1)->received, 4u);
  EXPECT_EQ(s.find(1, 1)->lost, 2u);
  EXPECT_EQ(s.find(255, 190)->lost, 0u);
  EXPECT_EQ(s.find(1, 2), nullptr);
  EXPECT_EQ(s.source_count(), 2);
}

TEST(LinkStats, SequenceNumbersWrap) {
  link::LinkStats<1> s;
  s.record(1, 1, 254);
  EXPECT_EQ(s.record(1, 1, 255), 0);
  EXPECT_EQ(s.record(1, 1, 0), 0);
  EXPECT_EQ(s.record(1, 1, 3), 2);
  EXPECT_EQ(s.lost(), 2u);
}

TEST(LinkStats, SendersBeyondTheTableAreCountedApart) {
  link::LinkStats<1> s;
  s.record(1, 1, 0);
  EXPECT_EQ(s.record(2, 1, 0), 0);
  EXPECT_EQ(s.untracked(), 1u);
  EXPECT_EQ(s.received(), 1u);
  s.reset();
  EXPECT_EQ(s.source_count(), 0);
  EXPECT_EQ(s.untracked(), 0u);
}

TEST(LinkStats, MeasuresLossOnADecodedStream) {
  link::Sender tx(1, 1);
  link::Decoder rx;
  link::LinkStats<2> stats;
  uint8_t buf[link::frame_capacity<link::Attitude>()];
  int dropped = 0;
  for (int i = 0; i < 1000; ++i) {
    link::Attitude a;
    a.time_boot_ms = static_cast<uint32_t>(i);
    const uint16_t n = tx.encode(buf, a);
    if (i % 7 == 3) {  // lost on the way
      ++dropped;
      continue;
    }
    rx.push(buf, n, [&](const link::Frame& f) { stats.record(f); });
  }
  EXPECT_EQ(stats.received(), 1000u - static_cast<uint32_t>(dropped));
  EXPECT_EQ(stats.lost(), static_cast<uint32_t>(dropped));
}

}  // namespace microrov
