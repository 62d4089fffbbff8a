// microrov: from pool-test data to deployed, verified controllers for a compact underwater vehicle.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "analyze.hpp"
#include "cli_support.hpp"
#include "design.hpp"
#include "fil.hpp"
#include "identify.hpp"
#include "reproduce.hpp"
#include "robust.hpp"
#include "simulate.hpp"
#include "station.hpp"
#include "survey.hpp"
#include "tune.hpp"

int main(int argc, char** argv) {
  CLI::App app{"microrov: model, identify, tune, deploy and verify a compact underwater vehicle"};
  app.set_version_flag("--version", "microrov 0.1.0");
  app.require_subcommand(1);
  microrov::cli::add_analyze(app);
  microrov::cli::add_simulate(app);
  microrov::cli::add_identify(app);
  microrov::cli::add_tune(app);
  microrov::cli::add_design(app);
  microrov::cli::add_reproduce(app);
  microrov::cli::add_fil(app);
  microrov::cli::add_station(app);
  microrov::cli::add_survey(app);
  microrov::cli::add_robust(app);
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      known = known || sub->get_name() == argv[1];
    if (!known) {
      fmt::print(stderr, "microrov: unknown subcommand '{}' (see microrov --help)\n", argv[1]);
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "microrov: {}\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // bad input, including InputError
    fmt::print(stderr, "microrov: {}\n", e.what());
    return 2;
  } catch (const std::domain_error& e) {  // a well-formed request with no answer (e.g. d2c)
    fmt::print(stderr, "microrov: {}\n", e.what());
    return 2;
  } catch (const std::runtime_error& e) {  // e.g. an output file that cannot be written
    fmt::print(stderr, "microrov: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "microrov: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
