// microrov: from pool-test data to deployed, verified controllers for a compact underwater vehicle.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <exception>
#include <string_view>

#include "analyze.hpp"
#include "cli_support.hpp"
#include "design.hpp"
#include "fil.hpp"
#include "flash.hpp"
#include "identify.hpp"
#include "reproduce.hpp"
#include "robust.hpp"
#include "simulate.hpp"
#include "station.hpp"
#include "survey.hpp"
#include "tune.hpp"

namespace {

struct Subcommand {
  std::string_view name;  // as its add_* registers it
  void (*add)(CLI::App&);
};

constexpr Subcommand subcommands[] = {
    {"analyze", microrov::cli::add_analyze},   {"simulate", microrov::cli::add_simulate}, {"identify", microrov::cli::add_identify},
    {"tune", microrov::cli::add_tune},         {"design", microrov::cli::add_design},     {"reproduce", microrov::cli::add_reproduce},
    {"fil", microrov::cli::add_fil},           {"station", microrov::cli::add_station},   {"survey", microrov::cli::add_survey},
    {"robust", microrov::cli::add_robust},     {"flash", microrov::cli::add_flash},
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"microrov: model, identify, tune, deploy and verify a compact underwater vehicle"};
  app.set_version_flag("--version", "microrov 0.1.0");
  app.require_subcommand(1);
  // CLI11 builds every option when a subcommand is registered, most of the start-up of a call:
  // only the subcommand asked for is registered, none for --version, all for the list (--help,
  // no subcommand). Scripts call microrov in loops.
  const std::string_view first = argc > 1 ? argv[1] : "";
  const Subcommand* chosen = nullptr;
  for (const Subcommand& s : subcommands)
    if (s.name == first) chosen = &s;
  if (chosen) {
    chosen->add(app);
  } else if (!first.empty() && first[0] != '-') {
    fmt::print(stderr, "microrov: unknown subcommand '{}' (see microrov --help)\n", first);
    return 2;
  } else if (!(argc == 2 && first == "--version")) {
    for (const Subcommand& s : subcommands) s.add(app);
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
