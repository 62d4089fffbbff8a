#include "simulate.hpp"

#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_support.hpp"
#include "microrov/io/json_text.hpp"
#include "microrov/vehicle/config.hpp"
#include "microrov/vehicle/linear_plant.hpp"
#include "microrov/vehicle/scenario.hpp"
#include "microrov/vehicle/simulator.hpp"

namespace microrov::cli {

namespace {

struct SimulateArgs {
  std::string scenario;
  std::string config;
  std::uint64_t seed = 1;
  double duration = 0.0;
  std::string out;
  std::string axis = "heave";
  double amplitude = 0.0;
  double depth = 1.0;
  std::string plant = "nonlinear";
  std::string heave_pi, yaw_pi;
  double ff = 0.0;
  bool ideal_sensors = false;
  bool json = false;
};

// The experiment on this vehicle, as the options ask.
vehicle::Record fly(const SimulateArgs& a, const vehicle::VehicleParams& p) {
  std::unique_ptr<vehicle::Plant> plant;
  if (a.plant == "nonlinear") plant = std::make_unique<vehicle::Simulator>(p, a.seed);
  else if (a.plant == "paper") plant = std::make_unique<vehicle::LinearPlant>(vehicle::LinearPlant::paper(a.seed, p));
  else throw InputError("--plant: '" + a.plant + "' is not one of nonlinear, paper");
  if (a.scenario == "open-loop") {
    vehicle::Axis axis;
    if (a.axis == "heave") axis = vehicle::Axis::heave;
    else if (a.axis == "yaw") axis = vehicle::Axis::yaw;
    else throw InputError("--axis: '" + a.axis + "' is not one of heave, yaw");
    vehicle::OpenLoopOptions o = vehicle::default_open_loop(axis, a.seed);
    o.depth_m = a.depth;
    if (a.duration > 0.0) o.excitation.duration_s = a.duration;
    if (a.amplitude > 0.0) o.excitation.amplitude = a.amplitude;
    return vehicle::run_open_loop(*plant, p, o);
  }
  if (a.scenario == "1" || a.scenario == "2") {
    vehicle::ClosedLoopOptions o = vehicle::default_scenario(a.scenario == "1" ? 1 : 2);
    o.heave = parse_gains(a.heave_pi, "--heave-pi", o.heave);
    o.yaw = parse_gains(a.yaw_pi, "--yaw-pi", o.yaw);
    o.heave_to_yaw_ff = a.ff;
    if (a.duration > 0.0) o.duration_s = a.duration;
    return vehicle::run_closed_loop(*plant, p, o);
  }
  throw InputError("--scenario: '" + a.scenario + "' is not one of 1, 2, open-loop");
}

void run(const SimulateArgs& a) {
  if (a.out.empty()) throw InputError("--out: an output CSV path is required");
  check_range(a.duration, 0.0, max_simulated_s, "--duration", "s");
  if (!(a.depth >= 0.0) || !std::isfinite(a.depth)) throw InputError("--depth: must be a depth >= 0 m");
  const std::string vehicle_name = a.config.empty() ? "<built-in microrov.toml>" : a.config;
  vehicle::VehicleParams p = a.config.empty() ? vehicle::default_params() : vehicle::load_config(a.config);
  if (a.ideal_sensors) {
    p.depth_sensor.enabled = false;
    p.gyro.enabled = false;
  }
  vehicle::Record rec({"t"});
  try {
    rec = fly(a, p);
  } catch (const InputError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    // What this vehicle cannot do (trim at the depth, hold the heading), named with the vehicle.
    throw InputError(vehicle_name + ": " + e.what());
  }
  // A vehicle or gains that make the simulation blow up: refused, not a CSV of empty fields.
  if (const std::optional<vehicle::NonFiniteValue> bad = rec.first_non_finite())
    throw InputError(fmt::format("{}: the simulation diverged: {} is {} at t = {:g} s; nothing written (check the vehicle's "
                                 "parameters and the gains)",
                                 vehicle_name, bad->column, std::isnan(bad->value) ? "NaN" : bad->value > 0.0 ? "+Inf" : "-Inf",
                                 rec.column("t")[bad->row]));
  rec.metadata()["seed"] = a.seed;
  rec.metadata()["plant"] = a.plant;
  rec.metadata()["config"] = vehicle_name;
  rec.metadata()["parameters"] = vehicle::flatten(p);
  rec.metadata()["generator"] = "microrov simulate 0.1.0";
  rec.write(a.out);
  if (a.json) {
    std::cout << io::json_text({{"out", a.out}, {"rows", rec.rows()}, {"columns", rec.columns()}, {"metadata", rec.metadata()}}) << "\n";
  } else {
    fmt::print("wrote {} ({} rows, {:.1f} s) and {}.json\n", a.out, rec.rows(), rec.column("t").back(), a.out);
  }
}

}  // namespace

void add_simulate(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate an experiment on the vehicle and write a telemetry CSV");
  sub->add_option("--scenario", args->scenario, "1 (heave steps, yaw held), 2 (yaw steps, heave held) or open-loop")->required();
  sub->add_option("--config", args->config, "Vehicle TOML (default: the built-in MicroROV)");
  sub->add_option("--seed", args->seed, "Seed of the sensor noise and of the excitation pattern")->default_val(1);
  sub->add_option("--duration", args->duration, "Seconds (default: the scenario's own, 150 s open loop)");
  sub->add_option("--out", args->out, "Output CSV (a JSON sidecar F.json records seed and config)")->required();
  sub->add_option("--axis", args->axis, "open-loop: the excited input, heave or yaw")->default_val("heave");
  sub->add_option("--amplitude", args->amplitude, "open-loop: multistep amplitude in the paper's input units");
  sub->add_option("--depth", args->depth, "open-loop: trim depth in metres")->default_val(1.0);
  sub->add_option("--plant", args->plant, "nonlinear (the simulator) or paper (the paper's transfer functions)")->default_val("nonlinear");
  sub->add_option("--heave-pi", args->heave_pi, "Heave PI gains KP,KI (default: the paper's MPA 400,104)");
  sub->add_option("--yaw-pi", args->yaw_pi, "Yaw PI gains KP,KI (default: the paper's MPA 270,68)");
  sub->add_option("--heave-to-yaw-ff", args->ff, "Scenarios: u_yaw += K u_heave, K from the models (reproduce reports it)")
      ->check(CLI::Range(-2.0, 2.0))
      ->default_val(0.0);
  sub->add_flag("--ideal-sensors", args->ideal_sensors, "Switch off sensor noise, bias and quantisation");
  sub->add_flag("--json", args->json, "Print a JSON summary");
  sub->callback([args] { run(*args); });
}

}  // namespace microrov::cli
