#include "fil.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <tuple>

#include "cli_support.hpp"
#include "microrov/fil/emulator.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/station/command_limits.hpp"
#include "microrov/station/fil_scenario.hpp"
#include "microrov/vehicle/config.hpp"

namespace microrov::cli {

namespace {

struct FilArgs {
  std::string scenario;
  std::string elf;
  double duration = 0.0;
  std::uint64_t seed = 1;
  std::string heave_pi, yaw_pi;
  double ff = 0.0;
  std::string out;
  bool json = false;
};

void run(const FilArgs& a) {
  if (a.out.empty()) throw InputError("--out: an output CSV path is required");
  check_range(a.duration, 0.0, max_simulated_s, "--duration", "s");
  if (a.scenario != "1" && a.scenario != "2") throw InputError("--scenario: '" + a.scenario + "' is not one of 1, 2");
  station::FilScenarioOptions o;
  o.scenario = a.scenario == "1" ? 1 : 2;
  o.elf = a.elf.empty() ? fil::default_firmware_elf() : a.elf;
  if (o.elf.empty()) throw InputError("--elf: this build has no firmware; name the firmware ELF");
  if (!std::filesystem::exists(o.elf)) throw InputError("--elf: " + o.elf + ": no such file (build the firmware target)");
  o.heave = parse_gains(a.heave_pi, "--heave-pi", o.heave);
  o.yaw = parse_gains(a.yaw_pi, "--yaw-pi", o.yaw);
  o.heave_to_yaw_ff = a.ff;
  // Sent as PARAM_SET: refused here when the firmware would refuse them.
  const std::tuple<const char*, const char*, double> sent[] = {{"--heave-pi", "HV_KP", o.heave.kp}, {"--heave-pi", "HV_KI", o.heave.ki},
                                                              {"--yaw-pi", "YAW_KP", o.yaw.kp},    {"--yaw-pi", "YAW_KI", o.yaw.ki},
                                                              {"--heave-to-yaw-ff", "HV_FF", o.heave_to_yaw_ff}};
  for (const auto& [option, id, v] : sent)
    if (const std::string why = station::param_error(id, v); !why.empty()) throw InputError(std::string(option) + ": " + why);
  o.duration_s = a.duration;
  o.seed = a.seed;
  station::FilScenarioResult r = station::run_fil_scenario(o);
  const double speed = r.wall_s > 0.0 ? r.emulated_s / r.wall_s : 0.0;
  r.record.metadata()["parameters"] = vehicle::flatten(vehicle::default_params());
  r.record.metadata()["generator"] = "microrov fil 0.1.0";
  r.record.metadata()["control_step_cycles"] = {{"steps", r.cycles.steps}, {"max", r.cycles.max}, {"mean", r.cycles.mean}};
  r.record.metadata()["emulated_s_per_wall_s"] = speed;
  r.record.metadata()["resets"] = r.resets;
  r.record.write(a.out);
  if (a.json) {
    std::cout << io::json_text(nlohmann::json{{"out", a.out},
                                              {"rows", r.record.rows()},
                                              {"columns", r.record.columns()},
                                              {"firmware", o.elf},
                                              {"emulated_s", r.emulated_s},
                                              {"wall_s", r.wall_s},
                                              {"emulated_s_per_wall_s", speed},
                                              {"control_step_cycles", {{"steps", r.cycles.steps}, {"max", r.cycles.max}, {"mean", r.cycles.mean}}},
                                              {"resets", r.resets},
                                              {"metadata", r.record.metadata()}})
              << "\n";
  } else {
    fmt::print("wrote {} ({} rows, {:.1f} s) and {}.json\n", a.out, r.record.rows(), r.record.column("t").back(), a.out);
    fmt::print("emulator: {:.2f} emulated s per wall s; control step: max {} cycles, mean {:.0f} ({} steps)\n", speed,
               r.cycles.max, r.cycles.mean, r.cycles.steps);
  }
}

}  // namespace

void add_fil(CLI::App& app) {
  auto args = std::make_shared<FilArgs>();
  CLI::App* sub = app.add_subcommand("fil", "Fly Scenario I or II with the vehicle's firmware in the emulator");
  sub->add_option("--scenario", args->scenario, "1 (heave steps, yaw held) or 2 (yaw steps, heave held)")->required();
  sub->add_option("--elf", args->elf, "Firmware ELF (default: the one this build produced)");
  sub->add_option("--duration", args->duration, "Simulated seconds (default: the scenario's own)");
  sub->add_option("--seed", args->seed, "Seed of the sensor noise")->default_val(1);
  sub->add_option("--heave-pi", args->heave_pi, "Heave PI gains KP,KI sent as PARAM_SET (default: 400,104)");
  sub->add_option("--yaw-pi", args->yaw_pi, "Yaw PI gains KP,KI sent as PARAM_SET (default: 270,68)");
  sub->add_option("--heave-to-yaw-ff", args->ff, "HV_FF sent as PARAM_SET: u_yaw += K u_heave")
      ->check(CLI::Range(-2.0, 2.0))
      ->default_val(0.0);
  sub->add_option("--out", args->out, "Output CSV (a JSON sidecar F.json records seed, firmware and timing)")->required();
  sub->add_flag("--json", args->json, "Print a JSON summary");
  sub->callback([args] { run(*args); });
}

}  // namespace microrov::cli
