// `microrov robust --ensemble N`: the gains flown on N uncertain vehicles (Monte Carlo on the
// nonlinear simulator), summarised as pass rates with intervals, percentiles, drivers and the
// worst samples. Under mpirun the samples are split over the ranks; rank 0 prints.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "microrov/ensemble/sample_run.hpp"

namespace microrov::cli {

struct EnsembleArgs {
  std::size_t size = 0;
  std::string config;       // the nominal vehicle (default: built in)
  std::string uncertainty;  // the distributions (default: the config's [uncertainty], else built in)
  std::string sampling;     // overrides the table's: latin_hypercube or monte_carlo
  std::uint64_t seed = 1;
  std::string csv, worst_dir;
  std::size_t worst = 3;
  unsigned threads = 0;
  bool json = false;
};

// `gains` is the controller's description for the output (values and where they came from).
void run_ensemble(const EnsembleArgs& a, const ensemble::Gains& g, const nlohmann::json& gains);

}  // namespace microrov::cli
