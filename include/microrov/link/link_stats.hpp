// Loss counting from MAVLink sequence numbers: every sender numbers its frames 0..255 per
// (sysid, compid), so a jump from one received frame to the next counts the frames lost between.
// Freestanding C++14; a fixed table of Sources senders.
#ifndef MICROROV_LINK_LINK_STATS_HPP
#define MICROROV_LINK_LINK_STATS_HPP

#include <stdint.h>

#include "microrov/link/frame.hpp"

namespace microrov {
namespace link {

struct SourceStats {
  uint8_t sysid;
  uint8_t compid;
  uint8_t last_seq;
  uint32_t received;
  uint32_t lost;  // by sequence gap; a repeated or reordered frame reads as a gap of up to 255
};

template <uint8_t Sources = 4>
class LinkStats {
  static_assert(Sources > 0, "at least one source");

 public:
  // Records a frame accepted by the decoder; returns how many frames from its sender were
  // missed just before it.
  uint8_t record(const Frame& f) { return record(f.sysid(), f.compid(), f.seq()); }

  uint8_t record(uint8_t sysid, uint8_t compid, uint8_t seq) {
    SourceStats* s = find_or_add(sysid, compid);
    if (s == nullptr) {
      ++untracked_;
      return 0;
    }
    // The first frame from a sender has nothing to compare with.
    const uint8_t gap = s->received == 0 ? uint8_t(0) : static_cast<uint8_t>(seq - s->last_seq - 1);
    s->lost += gap;
    ++s->received;
    s->last_seq = seq;
    return gap;
  }

  uint32_t received() const {
    uint32_t r = 0;
    for (uint8_t i = 0; i < count_; ++i) r += sources_[i].received;
    return r;
  }
  uint32_t lost() const {
    uint32_t l = 0;
    for (uint8_t i = 0; i < count_; ++i) l += sources_[i].lost;
    return l;
  }

  const SourceStats* find(uint8_t sysid, uint8_t compid) const {
    for (uint8_t i = 0; i < count_; ++i)
      if (sources_[i].sysid == sysid && sources_[i].compid == compid) return &sources_[i];
    return nullptr;
  }
  uint8_t source_count() const { return count_; }
  const SourceStats& source(uint8_t i) const { return sources_[i]; }
  uint32_t untracked() const { return untracked_; }  // frames from senders beyond the table

  void reset() {
    count_ = 0;
    untracked_ = 0;
  }

 private:
  SourceStats* find_or_add(uint8_t sysid, uint8_t compid) {
    for (uint8_t i = 0; i < count_; ++i)
      if (sources_[i].sysid == sysid && sources_[i].compid == compid) return &sources_[i];
    if (count_ == Sources) return nullptr;
    SourceStats& s = sources_[count_++];
    s = SourceStats{sysid, compid, 0, 0, 0};
    return &s;
  }

  SourceStats sources_[Sources] = {};
  uint8_t count_ = 0;
  uint32_t untracked_ = 0;
};

}  // namespace link
}  // namespace microrov

#endif
