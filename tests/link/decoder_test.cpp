#include <gtest/gtest.h>

#include <cstdint>
#include <iterator>
#include <random>
#include <vector>

#include "link_test_support.hpp"
#include "microrov/link/link.hpp"
#include "reference_frames.hpp"

// Inside microrov so that link:: is the library, not POSIX link().
namespace microrov {
using link_test::append;
using link_test::Bytes;
using link_test::bytes;
using link_test::decode_all;
using link_test::frame_of;

namespace {

std::vector<Bytes> all_reference_frames() {
  return {bytes(reference::kHeartbeat),        bytes(reference::kParamRequestRead),
          bytes(reference::kParamRequestList), bytes(reference::kParamValue),
          bytes(reference::kParamSet),         bytes(reference::kScaledPressure),
          bytes(reference::kAttitude),         bytes(reference::kLocalPositionNed),
          bytes(reference::kServoOutputRaw),   bytes(reference::kManualControl),
          bytes(reference::kCommandLong),      bytes(reference::kCommandAck),
          bytes(reference::kSetPositionTargetLocalNed), bytes(reference::kNamedValueFloat),
          bytes(reference::kStatustext)};
}

// Every byte pushed is in an accepted frame, dropped, or still buffered.
template <typename D>
void expect_accounted(const D& d, std::size_t pushed, const std::vector<Bytes>& frames) {
  std::size_t in_frames = 0;
  for (const Bytes& f : frames) in_frames += f.size();
  EXPECT_EQ(pushed, in_frames + d.stats().bytes_dropped + d.buffered());
}

// A random frame of a random known message: random payload bytes, truncated as a sender would.
Bytes random_frame(std::mt19937& rng, uint8_t seq) {
  struct Known {
    uint32_t id;
    uint8_t extra;
    uint8_t length;
  };
  static const Known known[] = {
      {link::Heartbeat::id, link::Heartbeat::crc_extra, link::Heartbeat::length},
      {link::ParamRequestRead::id, link::ParamRequestRead::crc_extra, link::ParamRequestRead::length},
      {link::ParamRequestList::id, link::ParamRequestList::crc_extra, link::ParamRequestList::length},
      {link::ParamValue::id, link::ParamValue::crc_extra, link::ParamValue::length},
      {link::ParamSet::id, link::ParamSet::crc_extra, link::ParamSet::length},
      {link::ScaledPressure::id, link::ScaledPressure::crc_extra, link::ScaledPressure::length},
      {link::Attitude::id, link::Attitude::crc_extra, link::Attitude::length},
      {link::LocalPositionNed::id, link::LocalPositionNed::crc_extra, link::LocalPositionNed::length},
      {link::ServoOutputRaw::id, link::ServoOutputRaw::crc_extra, link::ServoOutputRaw::length},
      {link::ManualControl::id, link::ManualControl::crc_extra, link::ManualControl::length},
      {link::CommandLong::id, link::CommandLong::crc_extra, link::CommandLong::length},
      {link::CommandAck::id, link::CommandAck::crc_extra, link::CommandAck::length},
      {link::SetPositionTargetLocalNed::id, link::SetPositionTargetLocalNed::crc_extra,
       link::SetPositionTargetLocalNed::length},
      {link::NamedValueFloat::id, link::NamedValueFloat::crc_extra, link::NamedValueFloat::length},
      {link::Statustext::id, link::Statustext::crc_extra, link::Statustext::length},
  };
  const Known& k = known[std::uniform_int_distribution<std::size_t>(0, std::size(known) - 1)(rng)];
  std::uniform_int_distribution<int> byte(0, 255);
  Bytes payload(k.length);
  for (uint8_t& b : payload) b = static_cast<uint8_t>(byte(rng));
  return link_test::raw_frame(k.id, k.extra, payload, seq);
}

}  // namespace

TEST(Decoder, DecodesEveryReferenceFrameByteByByte) {
  link::Decoder d;
  Bytes stream;
  const std::vector<Bytes> refs = all_reference_frames();
  for (const Bytes& f : refs) append(stream, f);
  link_test::Collector c;
  for (const uint8_t b : stream) d.push(b, c);
  EXPECT_EQ(c.frames, refs);
  EXPECT_EQ(d.stats().frames_ok, refs.size());
  EXPECT_EQ(d.stats().crc_errors, 0u);
  EXPECT_EQ(d.stats().unknown_ids, 0u);
  EXPECT_EQ(d.stats().bytes_dropped, 0u);
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(Decoder, ExposesTheHeader) {
  link::Decoder d;
  int got = 0;
  d.push(reference::kStatustext, sizeof reference::kStatustext, [&](const link::Frame& f) {
    ++got;
    EXPECT_EQ(f.msgid(), 253u);  // 0xFD in the header must not confuse the parser
    EXPECT_EQ(f.seq(), 14);
    EXPECT_EQ(f.sysid(), 1);
    EXPECT_EQ(f.compid(), 1);
    EXPECT_EQ(f.payload_len(), 16);
    EXPECT_EQ(f.payload(), f.data + 10);
    EXPECT_FALSE(f.is_signed());
    EXPECT_EQ(f.signature(), nullptr);
    EXPECT_EQ(f.size, sizeof reference::kStatustext);
  });
  EXPECT_EQ(got, 1);
}

TEST(Decoder, ResynchronisesAfterSeededGarbage) {
  std::mt19937 rng(20240601);
  std::uniform_int_distribution<int> byte(0, 255);
  link::Decoder d;
  Bytes stream;
  std::vector<Bytes> sent;
  for (int i = 0; i < 200; ++i) {
    const int garbage = std::uniform_int_distribution<int>(0, 40)(rng);
    for (int g = 0; g < garbage; ++g) stream.push_back(static_cast<uint8_t>(byte(rng)));
    sent.push_back(frame_of(link::vehicle_heartbeat(link::Mode::manual), static_cast<uint8_t>(i)));
    append(stream, sent.back());
  }
  // Flush a garbage header that may still wait for its bytes (at most a 280-byte frame).
  link::Statustext flush;
  link::set_text(flush.text, "flush flush flush flush flush flush flush flush");
  for (int i = 0; i < 6; ++i) append(stream, frame_of(flush));
  const std::vector<Bytes> got = decode_all(d, stream);
  ASSERT_GE(got.size(), sent.size());
  EXPECT_EQ(std::vector<Bytes>(got.begin(), got.begin() + static_cast<std::ptrdiff_t>(sent.size())), sent);
  EXPECT_GT(d.stats().bytes_dropped, 0u);
  expect_accounted(d, stream.size(), got);
}

TEST(Decoder, FindsAFrameThatCutAnotherShort) {
  // A frame cut after 15 bytes (say, a reconnect), then complete frames.
  const Bytes attitude = bytes(reference::kAttitude);
  Bytes stream(attitude.begin(), attitude.begin() + 15);
  const Bytes hb = bytes(reference::kHeartbeat);
  const Bytes ack = bytes(reference::kCommandAck);
  append(stream, hb);
  append(stream, ack);
  append(stream, hb);
  link::Decoder d;
  const std::vector<Bytes> got = decode_all(d, stream);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], hb);
  EXPECT_EQ(got[1], ack);
  EXPECT_EQ(got[2], hb);
  EXPECT_EQ(d.stats().crc_errors, 1u);  // the cut ATTITUDE, once its length was in
  EXPECT_EQ(d.stats().bytes_dropped, 15u);
  expect_accounted(d, stream.size(), got);
}

TEST(Decoder, HandsOverSeveralFramesFromOneRejectedCandidate) {
  // Noise that looks like a SET_POSITION_TARGET_LOCAL_NED header (53 bytes) hides two frames
  // until its CRC fails.
  Bytes stream = {0xFD, 0x35, 0x00, 0x00, 0x00, 0x01, 0x01, 0x54, 0x00, 0x00};
  const Bytes hb = bytes(reference::kHeartbeat);
  append(stream, hb);
  append(stream, hb);
  while (stream.size() < link::header_len + 0x35 + link::checksum_len) stream.push_back(0x55);
  link::Decoder d;
  link_test::Collector c;
  for (std::size_t i = 0; i + 1 < stream.size(); ++i) d.push(stream[i], c);
  EXPECT_TRUE(c.frames.empty());  // still waiting for the candidate's CRC
  d.push(stream.back(), c);
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.frames[0], hb);
  EXPECT_EQ(c.frames[1], hb);
  EXPECT_EQ(d.stats().crc_errors, 1u);
}

TEST(Decoder, CountsACrcErrorAndDecodesTheNextFrame) {
  Bytes bad = bytes(reference::kHeartbeat);
  bad[12] ^= 0x10;  // a payload bit
  Bytes stream = bad;
  append(stream, bytes(reference::kAttitude));
  link::Decoder d;
  const std::vector<Bytes> got = decode_all(d, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], bytes(reference::kAttitude));
  EXPECT_EQ(d.stats().crc_errors, 1u);
  EXPECT_EQ(d.stats().frames_ok, 1u);
  EXPECT_EQ(d.stats().bytes_dropped, bad.size());
}

TEST(Decoder, NoSingleBitFlipGetsThroughOrLosesTheFramesAfterIt) {
  const Bytes original = bytes(reference::kParamSet);
  const Bytes next = bytes(reference::kAttitude);
  for (std::size_t bit = 0; bit < original.size() * 8; ++bit) {
    Bytes stream = original;
    stream[bit / 8] = static_cast<uint8_t>(stream[bit / 8] ^ (1u << (bit % 8)));
    // Enough frames after it to outlast any length the flip can produce.
    for (int i = 0; i < 8; ++i) append(stream, next);
    link::Decoder d;
    const std::vector<Bytes> got = decode_all(d, stream);
    ASSERT_EQ(got.size(), 8u) << "bit " << bit;
    for (const Bytes& f : got) ASSERT_EQ(f, next) << "bit " << bit;
    if (bit / 8 >= link::header_len) {
      EXPECT_EQ(d.stats().crc_errors, 1u) << "bit " << bit;
    }
    expect_accounted(d, stream.size(), got);
  }
}

TEST(Decoder, SkipsUnknownMessageIds) {
  // SYS_STATUS (id 1) is not in the subset: its CRC cannot be checked.
  Bytes payload(31, 0x22);
  Bytes stream = link_test::raw_frame(1, 124, payload);
  const std::size_t unknown_size = stream.size();
  append(stream, bytes(reference::kHeartbeat));
  link::Decoder d;
  const std::vector<Bytes> got = decode_all(d, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], bytes(reference::kHeartbeat));
  EXPECT_EQ(d.stats().unknown_ids, 1u);
  EXPECT_EQ(d.stats().crc_errors, 0u);
  EXPECT_EQ(d.stats().bytes_dropped, unknown_size);
}

TEST(Decoder, AcceptsMoreIdsThroughItsLookup) {
  link::Decoder d([](uint32_t id) { return id == 1 ? link::MessageCheck{124, 43} : link::message_check_of(id); });
  Bytes stream = link_test::raw_frame(1, 124, Bytes(31, 0x22));
  append(stream, bytes(reference::kHeartbeat));
  EXPECT_EQ(decode_all(d, stream).size(), 2u);
  EXPECT_EQ(d.stats().unknown_ids, 0u);
}

TEST(Decoder, SkipsTheSignatureOfSignedFrames) {
  Bytes stream = bytes(reference::kSignedHeartbeat);
  append(stream, bytes(reference::kAttitude));
  link::Decoder d;
  link_test::Collector c;
  int signed_frames = 0;
  d.push(stream.data(), stream.size(), [&](const link::Frame& f) {
    if (f.is_signed()) {
      ++signed_frames;
      EXPECT_EQ(f.size, 10 + 9 + 2 + 13);
      EXPECT_EQ(f.signature(), f.data + 21);
      EXPECT_EQ(f.signature()[0], 1);  // link id
      link::Heartbeat h;
      EXPECT_TRUE(link::decode(f, h));
      EXPECT_EQ(h.custom_mode, 3u);
    }
    c(f);
  });
  EXPECT_EQ(signed_frames, 1);
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.frames[0], bytes(reference::kSignedHeartbeat));
  EXPECT_EQ(c.frames[1], bytes(reference::kAttitude));
  // The fake header inside the signature was never parsed.
  EXPECT_EQ(d.stats().unknown_ids, 0u);
  EXPECT_EQ(d.stats().crc_errors, 0u);
  EXPECT_EQ(d.stats().bytes_dropped, 0u);
}

TEST(Decoder, DropsFramesWithUnknownIncompatFlags) {
  Bytes odd = bytes(reference::kHeartbeat);
  odd[2] = 0x02;  // a flag this decoder does not implement: the frame must not be used
  Bytes stream = odd;
  append(stream, bytes(reference::kHeartbeat));
  link::Decoder d;
  const std::vector<Bytes> got = decode_all(d, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], bytes(reference::kHeartbeat));
  EXPECT_EQ(d.stats().bytes_dropped, odd.size());
}

TEST(Decoder, AcceptsAnEmptyPayload) {
  // node-mavlink 2.3.0 sends an all-zero PARAM_REQUEST_LIST with len 0 (we keep one byte).
  const Bytes empty = {0xFD, 0x00, 0x00, 0x00, 0x00, 0x01, 0x01, 0x15, 0x00, 0x00, 0x60, 0x52};
  link::Decoder d;
  link::ParamRequestList p;
  p.target_system = 9;
  int got = 0;
  d.push(empty.data(), empty.size(), [&](const link::Frame& f) { got += link::decode(f, p) ? 1 : 0; });
  ASSERT_EQ(got, 1);
  EXPECT_EQ(p.target_system, 0);
  EXPECT_EQ(p.target_component, 0);
}

TEST(Decoder, ZeroExtendsTruncatedPayloads) {
  link::ServoOutputRaw s;
  s.time_usec = 1;
  const Bytes f = frame_of(s);
  ASSERT_EQ(f[1], 1);  // only the low byte of time_usec went out
  link::Decoder d;
  link::ServoOutputRaw out;
  out.servo_raw[7] = 1234;
  out.port = 9;
  d.push(f.data(), f.size(), [&](const link::Frame& fr) { EXPECT_TRUE(link::decode(fr, out)); });
  EXPECT_EQ(out.time_usec, 1u);
  EXPECT_EQ(out.servo_raw[7], 0);
  EXPECT_EQ(out.port, 0);
}

TEST(Decoder, ASmallBufferRejectsLongFramesButKeepsGoing) {
  link::BasicDecoder<40> d;  // up to 28 payload bytes unsigned
  link::Statustext t;
  link::set_text(t.text, "a text long enough not to fit forty bytes");
  Bytes stream = frame_of(t);
  ASSERT_GT(stream.size(), 40u);
  append(stream, bytes(reference::kAttitude));  // 40 bytes: fits exactly
  append(stream, bytes(reference::kHeartbeat));
  const std::vector<Bytes> got = decode_all(d, stream);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], bytes(reference::kAttitude));
  EXPECT_EQ(got[1], bytes(reference::kHeartbeat));
  expect_accounted(d, stream.size(), got);
}

TEST(Decoder, ResetForgetsAPartialFrame) {
  link::Decoder d;
  const Bytes hb = bytes(reference::kHeartbeat);
  link_test::Collector c;
  d.push(hb.data(), 12, c);
  EXPECT_EQ(d.buffered(), 12u);
  d.reset();
  EXPECT_EQ(d.buffered(), 0u);
  EXPECT_EQ(d.stats().bytes_dropped, 12u);
  d.push(hb.data(), hb.size(), c);
  EXPECT_EQ(c.frames.size(), 1u);
  d.clear_stats();
  EXPECT_EQ(d.stats().frames_ok, 0u);
}

TEST(Decoder, RecoversEveryIntactFrameFromAHundredThousandRandomBytes) {
  std::mt19937 rng(0x5EED);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> burst(0, 64);
  Bytes stream;
  std::vector<Bytes> sent;
  std::size_t noise = 0;
  uint8_t seq = 0;
  while (noise < 100000) {
    const int n = burst(rng);
    for (int i = 0; i < n; ++i) stream.push_back(static_cast<uint8_t>(byte(rng)));
    noise += static_cast<std::size_t>(n);
    // Now and then a frame cut short, which must not take the next one with it.
    if (byte(rng) < 32) {
      const Bytes cut = random_frame(rng, seq++);
      stream.insert(stream.end(), cut.begin(),
                    cut.begin() + std::uniform_int_distribution<std::ptrdiff_t>(1, static_cast<std::ptrdiff_t>(cut.size()) - 1)(rng));
    }
    sent.push_back(random_frame(rng, seq++));
    append(stream, sent.back());
  }
  // Frames long enough to flush whatever noise header is still waiting for its bytes.
  std::vector<Bytes> tail;
  for (int i = 0; i < 6; ++i) {
    link::Statustext t;
    link::set_text(t.text, "flush flush flush flush flush flush flush flush");
    tail.push_back(frame_of(t, seq++));
    append(stream, tail.back());
  }

  link::Decoder d;
  link_test::Collector c;
  for (const uint8_t b : stream) d.push(b, c);

  // In order, none lost; noise may add (with odds of 2^-16 a CRC) nothing else here.
  std::vector<Bytes> expected = sent;
  expected.insert(expected.end(), tail.begin(), tail.end());
  ASSERT_EQ(c.frames.size(), expected.size());
  EXPECT_EQ(c.frames, expected);
  EXPECT_GT(d.stats().crc_errors + d.stats().unknown_ids, 0u);
  expect_accounted(d, stream.size(), c.frames);
}

TEST(Decoder, RefusesALengthLongerThanItsMessageAtOnce) {
  // A HEARTBEAT has 9 payload bytes: any longer claim is a corrupted length byte, refused without
  // waiting for the bytes it claims, so the next frame is decoded as soon as it is in.
  const Bytes hb = bytes(reference::kHeartbeat);
  for (int len = link::Heartbeat::max_length + 1; len <= 255; ++len) {
    Bytes stream = hb;
    stream[1] = static_cast<uint8_t>(len);
    append(stream, hb);
    link::Decoder d;
    const std::vector<Bytes> got = decode_all(d, stream);
    ASSERT_EQ(got.size(), 1u) << "len " << len;
    EXPECT_EQ(got[0], hb);
    EXPECT_EQ(d.stats().length_errors, 1u) << "len " << len;
    EXPECT_EQ(d.buffered(), 0u) << "len " << len;
    expect_accounted(d, stream.size(), got);
  }
  // Extensions not modelled still fit: MANUAL_CONTROL is 11 bytes here, 30 on the wire.
  EXPECT_EQ(link::message_check_of(link::ManualControl::id).max_length, 30);
  EXPECT_EQ(link::message_check_of(link::ServoOutputRaw::id).max_length, 37);
  EXPECT_FALSE(link::message_check_of(1).known());
  EXPECT_FALSE(link::message_check_of(0x10000).known());
  Bytes manual = link_test::raw_frame(link::ManualControl::id, link::ManualControl::crc_extra, Bytes(30, 0x11));
  link::Decoder d;
  EXPECT_EQ(decode_all(d, manual).size(), 1u);
}

TEST(Decoder, GivesUpAFrameAfterAGapInItsBytes) {
  const Bytes hb = bytes(reference::kHeartbeat);
  link_test::Collector c;
  link::Decoder d;
  d.push(hb.data(), 12, 1000, c);  // cut after 12 bytes
  d.push(hb.data(), hb.size(), 1000 + link::frame_gap_ms + 1, c);
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0], hb);
  EXPECT_EQ(d.stats().gap_drops, 1u);
  EXPECT_EQ(d.stats().bytes_dropped, 12u);
  EXPECT_EQ(d.stats().crc_errors, 0u) << "given up at the gap, not when the next bytes made its CRC fail";
  expect_accounted(d, 12 + hb.size(), c.frames);

  // A gap of frame_gap_ms itself is still inside a frame, across a wrap of the clock too.
  link::Decoder w;
  link_test::Collector cw;
  const uint32_t t0 = 0xFFFFFFF0u;
  w.push(hb.data(), 12, t0, cw);
  w.push(hb.data() + 12, hb.size() - 12, t0 + link::frame_gap_ms, cw);
  ASSERT_EQ(cw.frames.size(), 1u);
  EXPECT_EQ(w.stats().gap_drops, 0u);
  w.push(hb.data(), 12, t0 + link::frame_gap_ms, cw);
  w.expire(t0 + 2 * link::frame_gap_ms + 1, cw);
  EXPECT_EQ(w.buffered(), 0u);
  EXPECT_EQ(w.stats().gap_drops, 1u);
}

TEST(Decoder, ExpireHandsOverTheFramesHeldBehindABadCandidate) {
  // A MANUAL_CONTROL of x alone (2 payload bytes) whose length byte says 30 (its longest) waits
  // for 42 bytes; a HEARTBEAT after it is complete, but found only when the candidate is given up.
  link::ManualControl m;
  m.x = 300;
  Bytes bad = frame_of(m);
  ASSERT_EQ(bad[1], 2);
  bad[1] = 30;
  const Bytes hb = bytes(reference::kHeartbeat);
  link::Decoder d;
  link_test::Collector c;
  d.push(bad.data(), bad.size(), 0, c);
  d.push(hb.data(), hb.size(), 2, c);
  d.expire(2 + link::frame_gap_ms, c);
  EXPECT_TRUE(c.frames.empty());
  d.expire(3 + link::frame_gap_ms, c);
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0], hb);
  EXPECT_EQ(d.stats().gap_drops, 1u);
  EXPECT_EQ(d.buffered(), 0u);
  expect_accounted(d, bad.size() + hb.size(), c.frames);
}

namespace {

// A frame sent at a time (ms).
struct Sent {
  uint32_t at_ms;
  Bytes frame;
};
struct Delivered {
  uint32_t at_ms;
  Bytes frame;
};

// The link as the vehicle's main loop sees it at 115200 baud: a frame's bytes follow each other
// every 87 us from its send time; each millisecond the bytes that came are pushed with that time,
// then expire() runs.
template <typename D>
std::vector<Delivered> run_link(D& d, const std::vector<Sent>& sent, uint32_t end_ms) {
  std::vector<std::pair<uint32_t, uint8_t>> bytes;
  for (const Sent& s : sent)
    for (std::size_t i = 0; i < s.frame.size(); ++i)
      bytes.emplace_back(s.at_ms + static_cast<uint32_t>(i * 87 / 1000), s.frame[i]);
  std::vector<Delivered> out;
  uint32_t now = 0;
  auto handler = [&](const link::Frame& f) { out.push_back({now, Bytes(f.data, f.data + f.size)}); };
  std::size_t k = 0;
  for (now = 0; now <= end_ms; ++now) {
    for (; k < bytes.size() && bytes[k].first <= now; ++k) d.push(bytes[k].second, now, handler);
    d.expire(now, handler);
  }
  return out;
}

// Heartbeats at 1 Hz for 6 s, with or without 10 Hz traffic (MANUAL_CONTROL and
// SET_POSITION_TARGET_LOCAL_NED, as the station streams them) in between.
std::vector<Sent> heartbeat_stream(bool traffic) {
  std::vector<Sent> s;
  link::Sender gcs(255, 190);
  link::Heartbeat h;
  h.type = 6;  // MAV_TYPE_GCS
  for (uint32_t t = 0; t < 6000; t += 50) {
    auto add = [&](const auto& m) {
      Bytes b(link::frame_capacity<std::decay_t<decltype(m)>>());
      b.resize(gcs.encode(b.data(), m));
      s.push_back({t, b});
    };
    if (t % 1000 == 0) add(h);
    if (!traffic) continue;
    if (t % 100 == 50) {
      link::ManualControl m;
      m.x = static_cast<int16_t>(t % 700);
      m.z = 400;
      m.r = -200;
      m.target = 1;
      add(m);
    }
    if (t % 200 == 100) add(link::depth_yaw_target(1.5f, 0.25f, 1, 1, t));
  }
  return s;
}

// Flips each bit of frame `hit`, one per run, and checks that the decoder loses that frame and no
// other, and hands each over within the frame's own transmission time and frame_gap_ms.
template <typename D>
void expect_only_the_frame_hit_is_lost(const std::vector<Sent>& clean, std::size_t hit) {
  const std::size_t nbits = clean[hit].frame.size() * 8;
  for (std::size_t bit = 0; bit < nbits; ++bit) {
    std::vector<Sent> sent = clean;
    Bytes& f = sent[hit].frame;
    f[bit / 8] = static_cast<uint8_t>(f[bit / 8] ^ (1u << (bit % 8)));
    D d;
    const std::vector<Delivered> got = run_link(d, sent, 6200);
    std::vector<Sent> expected = clean;
    expected.erase(expected.begin() + static_cast<std::ptrdiff_t>(hit));
    ASSERT_EQ(got.size(), expected.size()) << "frame " << hit << " byte " << bit / 8 << " bit " << bit % 8;
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].frame, expected[i].frame) << "byte " << bit / 8 << " bit " << bit % 8 << ", frame " << i;
      const uint32_t late = got[i].at_ms - expected[i].at_ms;
      ASSERT_LE(late, expected[i].frame.size() * 87 / 1000 + link::frame_gap_ms + 1u)
          << "byte " << bit / 8 << " bit " << bit % 8 << ": frame " << i << " held back " << late << " ms";
    }
  }
}

std::size_t index_of_heartbeat(const std::vector<Sent>& s, uint32_t at_ms) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i].at_ms == at_ms && s[i].frame[7] == 0) return i;
  return s.size();
}

}  // namespace

TEST(Decoder, OneFlippedBitInAHeartbeatStreamLosesOnlyTheFrameHit) {
  const std::vector<Sent> quiet = heartbeat_stream(false);
  const std::size_t hb = index_of_heartbeat(quiet, 2000);
  ASSERT_LT(hb, quiet.size());
  expect_only_the_frame_hit_is_lost<link::Decoder>(quiet, hb);
  expect_only_the_frame_hit_is_lost<link::BasicDecoder<78>>(quiet, hb);  // the vehicle's size
}

TEST(Decoder, OneFlippedBitWithTrafficBetweenHeartbeatsLosesOnlyTheFrameHit) {
  const std::vector<Sent> busy = heartbeat_stream(true);
  const std::size_t hb = index_of_heartbeat(busy, 2000);
  ASSERT_LT(hb, busy.size());
  // The heartbeat, and the traffic frames either side of it (a bad one can hold the heartbeat).
  for (std::size_t hit : {hb - 1, hb, hb + 1}) {
    expect_only_the_frame_hit_is_lost<link::Decoder>(busy, hit);
    expect_only_the_frame_hit_is_lost<link::BasicDecoder<78>>(busy, hit);
  }
}

}  // namespace microrov
