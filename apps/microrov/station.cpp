#include "station.hpp"

#include <fmt/core.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>

#include "cli_support.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/station/command_limits.hpp"
#include "microrov/station/dashboard.hpp"
#include "microrov/station/fil_transport.hpp"
#include "microrov/station/gains_file.hpp"
#include "microrov/station/live_state.hpp"
#include "microrov/station/mission.hpp"
#include "microrov/station/serial_transport.hpp"
#include "microrov/station/sim_transport.hpp"
#include "microrov/station/station.hpp"
#include "microrov/station/survey.hpp"
#include "microrov/station/telemetry_log.hpp"
#include "microrov/station/udp_relay.hpp"

namespace microrov::cli {

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void on_signal(int) { stop_requested = true; }

struct StationArgs {
  bool sim = false, fil = false;
  std::string port, elf;
  unsigned baud = 115200;
  std::string mission, log_dir = "logs";
  double speed = -1.0, duration = 0.0, depth = 0.5;
  std::uint64_t seed = 1;
  std::vector<std::string> gains;
  std::string save_params, udp, udp_accept = "target", http, token, assets;
  std::string config, survey;
  bool json = false, quiet = false;
};

nlohmann::json link_json(const station::LinkReport& l, const station::UdpRelay* relay, const link::DecoderStats& relay_in) {
  nlohmann::json j = {{"frames", l.frames},           {"lost", l.lost},
                      {"crc_errors", l.crc_errors},   {"bytes_dropped", l.bytes_dropped},
                      {"sent", l.sent},               {"bytes_unsent", l.bytes_unsent},
                      {"latency_ms", {{"mean", l.latency_mean_ms}, {"max", l.latency_max_ms}, {"samples", l.latency_samples}}},
                      {"link_losses", l.link_losses}, {"connected", l.connected}};
  if (relay)
    j["udp"] = {{"peer", relay->peer()},
                {"sent", relay->sent()},
                {"refused", relay->refused()},
                {"frames_in", relay_in.frames_ok},
                {"bytes_dropped", relay_in.bytes_dropped}};
  return j;
}

nlohmann::json drops_json(const station::StationDrops& d) {
  return {{"events_cut", d.events_cut},       {"events_unlogged", d.events_unlogged}, {"events_untaken", d.events_untaken},
          {"statustexts", d.statustexts},     {"named_values", d.named_values},       {"params", d.params}};
}

// The spans, rates and depths of the options: finite, within what is physical or stated.
void check_bounds(const StationArgs& a) {
  check_range(a.duration, 0.0, max_station_run_s, "--duration", "s");
  // Pacing at less than a hundredth of real time would sleep for hours between loop periods.
  if (a.speed != -1.0 && a.speed != 0.0 && !(a.speed >= 0.01 && a.speed <= 1000.0))
    throw InputError(fmt::format("--speed: {:g} is neither 0 (as fast as the host allows) nor within 0.01 .. 1000 times real time", a.speed));
  if (const std::string why = station::depth_setpoint_error(a.depth); !why.empty()) throw InputError("--depth: " + why);
}

void run(const StationArgs& a) {
  const int kinds = (a.sim ? 1 : 0) + (a.fil ? 1 : 0) + (a.port.empty() ? 0 : 1);
  if (kinds != 1) throw InputError("choose one of --port DEVICE, --sim or --fil");
  check_bounds(a);
  // Load everything that can be wrong before opening the link.
  std::optional<station::Mission> mission;
  if (!a.mission.empty()) {
    try {
      mission = station::load_mission(a.mission);
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
  }
  std::vector<station::GainsFile> gains;
  for (const std::string& g : a.gains) {
    try {
      gains.push_back(station::load_gains_file(g));
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("--gains: ") + e.what());
    }
  }
  // Shown even with --quiet: they are about the input, not progress.
  if (mission)
    for (const std::string& w : mission->warnings) fmt::print(stderr, "microrov: warning: {}\n", w);
  for (const station::GainsFile& g : gains)
    for (const std::string& w : g.warnings) fmt::print(stderr, "microrov: warning: --gains: {}\n", w);

  vehicle::VehicleParams params = vehicle::default_params();
  if (!a.config.empty()) {
    try {
      params = vehicle::load_config(a.config);
    } catch (const std::exception& e) {
      throw InputError(std::string("--config: ") + e.what());
    }
  }

  std::unique_ptr<station::Transport> t;
  const station::VehicleStart start{.seed = a.seed, .depth_m = a.depth};
  if (a.sim) {
    station::SimTransportOptions o;
    o.params = params;
    o.start = start;
    try {
      t = std::make_unique<station::SimTransport>(o);
    } catch (const std::invalid_argument& e) {  // a vehicle that cannot trim at --depth
      throw InputError((a.config.empty() ? std::string("<built-in microrov.toml>") : a.config) + ": " + e.what());
    }
  } else if (a.fil) {
    station::FilTransportOptions o;
    o.elf = a.elf;
    o.params = params;
    o.start = start;
    try {
      t = std::make_unique<station::FilTransport>(o);
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("--fil: ") + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError((a.config.empty() ? std::string("<built-in microrov.toml>") : a.config) + ": " + e.what());
    }
  } else {
    try {
      t = std::make_unique<station::SerialTransport>(a.port, a.baud);
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("--port: ") + e.what());
    }
  }
  station::StationOptions so;
  so.model = params;
  // A mission or a fixed run goes as fast as the host allows; an open-ended one or one with the
  // dashboard (an operator watching) in real time.
  so.speed = a.speed >= 0.0 ? a.speed : ((mission || a.duration > 0.0) && a.http.empty() ? 0.0 : 1.0);
  station::Station st(*t, so);
  // Created once every check has passed: a refused start leaves nothing in --log.
  std::unique_ptr<station::TelemetryLog> log;
  std::unique_ptr<station::UdpRelay> relay;
  if (a.udp.empty() && a.udp_accept != "target") throw InputError("--udp-accept: needs --udp");
  if (!a.udp.empty()) {
    if (a.udp_accept != "target" && a.udp_accept != "first")
      throw InputError("--udp-accept: '" + a.udp_accept + "': expected target or first");
    try {
      relay = std::make_unique<station::UdpRelay>(a.udp, a.udp_accept == "first" ? station::UdpAccept::first : station::UdpAccept::target);
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }  // std::invalid_argument: exit 2 too
    st.set_forward([&](const std::uint8_t* f, std::size_t n) { relay->send(f, n); });
  }
  station::LiveState live;
  station::MissionStatus status;
  if (mission) {
    status.name = mission->name;
    status.steps = mission->steps.size();
  }
  bool mission_requested = mission && a.http.empty(), mission_stop = false;
  std::unique_ptr<station::Dashboard> dash;
  if (!a.http.empty()) {
    station::DashboardOptions d;
    const std::size_t colon = a.http.rfind(':');
    d.host = colon == std::string::npos ? "127.0.0.1" : a.http.substr(0, colon);
    const std::string port = colon == std::string::npos ? a.http : a.http.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || p < 0 || p > 65535) throw InputError("--http: '" + a.http + "': expected [HOST:]PORT");
    d.port = static_cast<int>(p);
    d.token = a.token;
    d.assets_dir = a.assets.empty() ? station::default_dashboard_assets() : a.assets;
    try {
      dash = std::make_unique<station::Dashboard>(d, [&] { return live.snapshot(); },
                                                  [&](const nlohmann::json& c) { return live.queue_command(c); });
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--http: ") + e.what());
    }
  }
  log = std::make_unique<station::TelemetryLog>(a.log_dir, t->truth().has_value());
  st.set_log(log.get());
  stop_requested = false;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  st.set_interrupt(&stop_requested);  // no wait of the station's outlasts a signal
  auto say = [&](const std::string& s) {
    if (!a.quiet) fmt::print(stderr, "[{:8.2f} s] {}\n", st.now(), s);
  };
  // Every loop period: the relay's return path, events, the dashboard's state and commands.
  st.set_on_step([&] {
    if (relay) {
      const std::vector<std::uint8_t> in = relay->receive();
      if (!in.empty()) st.relay_to_vehicle(in.data(), in.size());
    }
    const std::vector<std::string> events = st.take_events();
    for (const std::string& e : events) say(e);  // the station logs them itself
    if (!dash) return;
    for (const nlohmann::json& c : live.take_commands()) {
      if (c.at("action") == "mission") {
        if (!mission) continue;
        if (c.at("run").get<bool>()) mission_requested = status.state != "running";
        else mission_stop = true;
      } else {
        st.annotate(station::apply_command(st, c));
      }
    }
    live.update(st, status, events);
  });
  say(fmt::format("station on {}; logging to {}", t->describe(), log->csv_path()));
  if (relay)
    say(fmt::format("relaying the vehicle's MAVLink to udp:{} from {}; commands accepted only from {}", relay->target(),
                    relay->local_address(), relay->peer()));
  if (dash) say("dashboard at " + dash->url());

  std::string failure;
  bool completed = !mission;
  if (!st.run_until([&] { return st.link().connected || stop_requested; }, 10.0) || stop_requested) {
    failure = stop_requested ? "interrupted" : "no HEARTBEAT from the vehicle within 10 s";
  }
  for (const station::GainsFile& g : gains) {
    if (!failure.empty()) break;
    const std::string p = g.axis == "heave" ? "HV_" : "YAW_";
    for (const auto& [id, v] : {std::pair{p + "KP", g.kp}, {p + "KI", g.ki}}) {
      if (!st.apply_param(id, v)) {
        failure = fmt::format("--gains: {} = {} was not kept by the vehicle", id, v);
        break;
      }
      say(fmt::format("{} = {} confirmed", id, v));
    }
  }
  if (failure.empty() && dash) st.read_all_params(5.0);  // the dashboard shows the gains
  // Runs the mission now; true when it completed.
  auto fly = [&] {
    mission_requested = mission_stop = false;
    status.state = "running";
    status.message.clear();
    say(fmt::format("mission '{}': {} steps", mission->name, mission->steps.size()));
    const station::MissionResult mr = station::run_mission(
        st, *mission, [&] { return mission_stop || stop_requested; }, [&](std::size_t k) { status.step = k; });
    status.step = mr.steps_done;
    status.state = mr.completed ? "completed" : (mission_stop || stop_requested ? "stopped" : "failed");
    status.message = mr.completed ? fmt::format("completed in {:.1f} s", mr.duration_s) : mr.failure;
    say(mr.completed ? "mission " + status.message : "mission failed: " + mr.failure);
    if (!mr.completed) failure = mr.failure;
    return mr.completed;
  };
  if (failure.empty() && mission && !dash) completed = fly();
  if (failure.empty() && (a.duration > 0.0 || !mission || dash)) {
    // Open-ended (or for --duration): the dashboard may start and stop the mission meanwhile;
    // only the last run's outcome counts.
    const double end = a.duration > 0.0 ? st.now() + a.duration : 1e300;
    while (!stop_requested && st.now() < end) {
      if (mission_requested) {
        failure.clear();
        completed = fly();
      }
      st.step();
    }
    if (dash && mission && status.state == "idle") failure.clear();  // never started: not a failure
  }
  if (failure.empty() && !a.save_params.empty()) {
    stop_requested = false;  // the signal that ended the run: saving follows, and a second one interrupts it
    if (const std::optional<std::size_t> n = st.save_params(a.save_params)) say(fmt::format("{} parameters saved to {}", *n, a.save_params));
    else failure = "--save-params: not every parameter came back";
  }
  dash.reset();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const station::LinkReport lr = st.link();
  nlohmann::json meta = {{"generator", "microrov station 0.1.0"},
                         {"transport", t->describe()},
                         {"seed", a.seed},
                         {"mission", a.mission},
                         {"completed", completed && failure.empty()},
                         {"failure", failure},
                         {"link", link_json(lr, relay.get(), st.relay_stats())},
                         {"dropped", drops_json(st.drops())},
                         {"duration_s", st.now()}};
  if (auto* fil = dynamic_cast<station::FilTransport*>(t.get())) {
    const fil::CycleStats c = fil->control_step_cycles();
    meta["firmware"] = {{"control_step_cycles", {{"max", c.max}, {"mean", c.mean}, {"steps", c.steps}}},
                        {"resets", fil->resets()},
                        {"emulated_s_per_wall_s", fil->emulated_s_per_wall_s()}};
  }
  nlohmann::json written = log->close(meta);
  if (!a.survey.empty()) {
    // The survey product from this run's log (the last set, after a reboot).
    const station::SurveyResult sr = station::make_survey(log->csv_path(), a.survey);
    written["survey"] = sr.summary;
    if (!a.quiet && !a.json) say(fmt::format("survey: {} readings ({} at a rail, {} below zero, {} missing), {} profile bins, track {:.1f} m -> {}",
                                             sr.readings, sr.rail, sr.below_zero, sr.missing, sr.profile.size(), sr.track_length_m, a.survey));
  }
  if (a.json) {
    std::cout << io::json_text(written) << "\n";
  } else if (!a.quiet) {
    fmt::print("link: {} frames received, {} lost, {} CRC errors, {} bytes dropped, {} sent; latency {:.1f} ms mean, {:.1f} ms max ({} replies); {} link losses\n",
               lr.frames, lr.lost, lr.crc_errors, lr.bytes_dropped, lr.sent, lr.latency_mean_ms, lr.latency_max_ms,
               lr.latency_samples, lr.link_losses);
    if (lr.bytes_unsent > 0) fmt::print("link: {} bytes not sent: the vehicle's end was not reading\n", lr.bytes_unsent);
    if (relay)
      fmt::print("udp: {} frames relayed to {}, {} frames from it to the vehicle ({} bytes in no frame dropped), {} datagrams refused from other senders\n",
                 relay->sent(), relay->peer(), st.relay_stats().frames_ok, st.relay_stats().bytes_dropped, relay->refused());
    if (st.drops().total() > 0) {
      const station::StationDrops& d = st.drops();
      fmt::print("bounds: {} event texts cut, {} events not in the sidecar, {} STATUSTEXTs and {} NAMED_VALUE_FLOAT names and {} parameters "
                 "not kept (the tlog has every frame)\n",
                 d.events_cut, d.events_unlogged + d.events_untaken, d.statustexts, d.named_values, d.params);
    }
    fmt::print("log: {} ({} rows), {}\n", log->csv_path(), log->rows(), log->tlog_path());
    if (written.contains("firmware")) {
      const nlohmann::json& c = written["firmware"]["control_step_cycles"];
      fmt::print("firmware: control step max {} cycles, mean {:.0f} ({} steps); {} resets\n", c["max"].get<std::uint64_t>(),
                 c["mean"].get<double>(), c["steps"].get<std::uint64_t>(), written["firmware"]["resets"].get<int>());
    }
  }
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace

void add_station(CLI::App& app) {
  auto a = std::make_shared<StationArgs>();
  CLI::App* sub = app.add_subcommand("station", "Ground station: telemetry, logs, missions and gains over MAVLink");
  sub->add_flag("--sim", a->sim, "Talk to the native simulator (the firmware's logic on the host)");
  sub->add_flag("--fil", a->fil, "Talk to the vehicle's firmware in the emulator");
  sub->add_option("--elf", a->elf, "--fil: the firmware ELF (default: the one this build produced)");
  sub->add_option("--port", a->port, "Talk to a vehicle on this serial port (e.g. /dev/ttyUSB0, or a pseudo-terminal)");
  sub->add_option("--baud", a->baud, "--port: baud rate")->default_val(115200);
  sub->add_option("--mission", a->mission,
                  "Run this mission (TOML): at once, or from the dashboard's Start with --http; the exit code says whether it completed");
  sub->add_option("--log", a->log_dir, "Directory for the logs (a new name each run)")->default_val("logs");
  sub->add_option("--gains", a->gains, "Apply a `microrov tune --json` or `microrov design --json` result (repeatable), confirmed by PARAM_VALUE");
  sub->add_option("--save-params", a->save_params, "Read every parameter back at the end and save them (JSON)");
  sub->add_option("--duration", a->duration, "Seconds to run (after the mission, if any); 0: until Ctrl-C");
  sub->add_option("--speed", a->speed,
                  "--sim/--fil: 1 real time, 0 as fast as possible (default: 0 with --mission or --duration, else 1)");
  sub->add_option("--seed", a->seed, "--sim/--fil: seed of the sensor noise")->default_val(1);
  sub->add_option("--depth", a->depth, "--sim/--fil: depth where the vehicle starts, m")->default_val(0.5);
  sub->add_option("--udp", a->udp,
                  "Relay the vehicle's MAVLink to [HOST:]PORT for QGroundControl or MAVProxy (e.g. 14550); only that peer may answer");
  sub->add_option("--udp-accept", a->udp_accept,
                  "--udp: whose datagrams reach the vehicle: target (HOST:PORT only) or first (the first sender from HOST, any port)")
      ->default_val("target");
  sub->add_option("--http", a->http, "Serve the live dashboard on [HOST:]PORT (e.g. 127.0.0.1:8080; another host needs --token)");
  sub->add_option("--token", a->token, "--http: every request must carry this token (the URL printed has it)");
  sub->add_option("--assets", a->assets, "--http: the page's directory (default: the one this build installed)");
  sub->add_option("--config", a->config, "Vehicle TOML: the simulated vehicle (--sim) and the dead reckoning's model (default: the built-in MicroROV)");
  sub->add_option("--survey", a->survey, "After the run, write the survey product (CSV, profile, figures) of its log to this directory");
  sub->add_flag("--json", a->json, "Print a JSON summary (what the log's sidecar holds)");
  sub->add_flag("--quiet", a->quiet, "No progress on stderr");
  sub->callback([a] { run(*a); });
}

}  // namespace microrov::cli
