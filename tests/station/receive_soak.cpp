// A soak of the station's receive path, as tests/link/decoder_fuzz.cpp is the decoder's: valid
// frames of every message the station reads, with random contents (NaN, infinities, any text,
// any clock), some of them mutated (bits flipped, cut, doubled, another system id) among random
// bytes, into a Station through a scripted transport, with its live state and log. Whatever
// comes, the station must not crash (the sanitizer pass checks memory and undefined behaviour),
// what it keeps stays within its bounds, its texts stay printable and serialisable, its derived
// state (the dead-reckoned track) stays finite, and no frame stalls the loop.
//
//   station_receive_soak [--seed N] [--frames N] [--seconds S]
//
// stops after N frames or S seconds, whichever comes first; CI runs a fixed seed and count.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "microrov/station/live_state.hpp"
#include "microrov/station/station.hpp"
#include "microrov/station/telemetry_log.hpp"
#include "scripted_vehicle.hpp"

namespace {

namespace station = microrov::station;
namespace link = microrov::link;

using station::ScriptedVehicle;

class Soak {
 public:
  explicit Soak(std::uint64_t seed) : rng_(seed) {}

  // One frame of Msg with random payload bytes (so random floats, texts and clocks), from the
  // vehicle or, now and then, from another system id.
  template <typename Msg>
  void frame(std::vector<std::uint8_t>& out) {
    std::uint8_t payload[255];
    for (std::uint8_t& b : payload) b = byte();
    Msg m;
    m.unpack(payload, Msg::length);
    // Half the time, a plausible clock (increasing by 100 ms) instead of random bits, so that the
    // dead reckoning and the live series run rather than reset at every frame.
    if constexpr (requires { m.time_boot_ms; })
      if (coin(0.5)) m.time_boot_ms = static_cast<std::uint32_t>(clock_ms_ += 100);
    link::Sender s(coin(0.95) ? 1 : byte(), 1);
    std::uint8_t buf[link::frame_capacity<Msg>()];
    const std::uint16_t n = s.encode(buf, m);
    std::vector<std::uint8_t> f(buf, buf + n);
    mutate(f);
    out.insert(out.end(), f.begin(), f.end());
  }

  void any_frame(std::vector<std::uint8_t>& out) {
    switch (std::uniform_int_distribution<int>(0, 8)(rng_)) {
      case 0: frame<link::Heartbeat>(out); break;
      case 1: frame<link::Attitude>(out); break;
      case 2: frame<link::LocalPositionNed>(out); break;
      case 3: frame<link::ServoOutputRaw>(out); break;
      case 4: frame<link::NamedValueFloat>(out); break;
      case 5: frame<link::ParamValue>(out); break;
      case 6: frame<link::CommandAck>(out); break;
      case 7: frame<link::Statustext>(out); break;
      default:  // noise
        for (int k = std::uniform_int_distribution<int>(1, 40)(rng_); k > 0; --k) out.push_back(byte());
    }
  }

 private:
  void mutate(std::vector<std::uint8_t>& f) {
    if (coin(0.8)) return;  // most frames arrive whole
    switch (std::uniform_int_distribution<int>(0, 3)(rng_)) {
      case 0: f[index(f)] ^= static_cast<std::uint8_t>(1u << std::uniform_int_distribution<int>(0, 7)(rng_)); break;
      case 1: f.resize(index(f)); break;
      case 2: f.insert(f.end(), f.begin(), f.end()); break;
      default: f[1] = byte(); break;  // the length byte
    }
  }
  std::size_t index(const std::vector<std::uint8_t>& f) { return std::uniform_int_distribution<std::size_t>(0, f.size() - 1)(rng_); }
  std::uint8_t byte() { return static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, 255)(rng_)); }
  bool coin(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }

  std::mt19937_64 rng_;
  std::uint64_t clock_ms_ = 0;
};

bool printable(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7F) return false;
  }
  return true;
}

int failures = 0;
void check(bool ok, const char* what, std::uint64_t frames) {
  if (ok) return;
  std::fprintf(stderr, "station_receive_soak: after %llu frames: %s\n", static_cast<unsigned long long>(frames), what);
  ++failures;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1, max_frames = 200000;
  double seconds = 600.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--seed") seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (k == "--frames") max_frames = std::strtoull(argv[i + 1], nullptr, 10);
    else if (k == "--seconds") seconds = std::strtod(argv[i + 1], nullptr);
    else {
      std::fprintf(stderr, "usage: station_receive_soak [--seed N] [--frames N] [--seconds S]\n");
      return 2;
    }
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("microrov-soak-" + std::to_string(seed));
  std::filesystem::remove_all(dir);
  ScriptedVehicle v;
  station::Station st(v);
  station::LiveState live;
  const station::MissionStatus mission;
  std::uint64_t frames = 0, steps = 0, events = 0;
  double worst_step_s = 0.0;
  {
    station::TelemetryLog log(dir.string(), false);
    st.set_log(&log);
    Soak soak(seed);
    const auto start = std::chrono::steady_clock::now();
    while (frames < max_frames && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds) {
      for (int k = 0; k < 20; ++k, ++frames) soak.any_frame(v.pending);
      const auto t0 = std::chrono::steady_clock::now();
      st.step();
      const std::vector<std::string> e = st.take_events();
      live.update(st, mission, e);
      worst_step_s = std::max(worst_step_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      ++steps;
      events += e.size();
      for (const std::string& s : e) check(printable(s), "an event is not printable", frames);
      if (steps % 50 != 0) continue;
      const station::VehicleState& s = st.vehicle();
      check(s.named.size() <= station::max_named_values, "more named values than max_named_values", frames);
      check(s.params.size() <= station::max_params, "more parameters than max_params", frames);
      check(s.statustext.size() <= 2 * station::max_statustexts, "STATUSTEXTs beyond their bound", frames);
      for (const auto& [name, value] : s.named) check(printable(name), "a named value's name is not printable", frames);
      for (const auto& [id, value] : s.params) check(printable(id), "a parameter id is not printable", frames);
      for (const std::string& t : s.statustext) check(printable(t), "a STATUSTEXT is not printable", frames);
      if (s.track)
        check(std::isfinite(s.track->north_m) && std::isfinite(s.track->east_m) && std::isfinite(s.track->speed_m_s),
              "the dead-reckoned track is not finite", frames);
      try {
        const std::string snapshot = live.snapshot().dump();  // strict: throws on text that is not UTF-8
        check(snapshot.size() < 2'000'000, "the dashboard's snapshot is over 2 MB", frames);
      } catch (const std::exception& ex) {
        check(false, ex.what(), frames);
      }
      if (failures > 10) break;
    }
    try {
      log.close({{"soak", seed}});
    } catch (const std::exception& ex) {
      check(false, ex.what(), frames);
    }
  }
  // A loop period is 10 ms; a frame that makes one step take seconds would freeze a real station.
  check(worst_step_s < 3.0, "one step of 20 frames took over 3 s", frames);
  const station::LinkReport l = st.link();
  std::printf("station_receive_soak: seed %llu, %llu frames in %llu steps: %llu accepted, %llu CRC errors, %llu bytes dropped, "
              "%llu events, %llu dropped by the bounds; slowest step %.1f ms\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(frames), static_cast<unsigned long long>(steps),
              static_cast<unsigned long long>(l.frames), static_cast<unsigned long long>(l.crc_errors),
              static_cast<unsigned long long>(l.bytes_dropped), static_cast<unsigned long long>(events),
              static_cast<unsigned long long>(st.drops().total()), worst_step_s * 1e3);
  std::filesystem::remove_all(dir);
  return failures == 0 ? 0 : 1;
}
