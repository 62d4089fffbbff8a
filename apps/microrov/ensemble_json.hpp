// The JSON of ensembles, shared by `robust --ensemble` and the reproduce results (keys in cli.md).
#pragma once

#include <nlohmann/json.hpp>

#include "microrov/ensemble/ensemble.hpp"

namespace microrov::cli {

nlohmann::json outcome_json(const ensemble::SampleOutcome& o);
nlohmann::json parameters_json(const vehicle::Uncertainty& u);
nlohmann::json pass_rates_json(const ensemble::Summary& s);
nlohmann::json metrics_json(const ensemble::Summary& s);
nlohmann::json drivers_json(const ensemble::Summary& s);

}  // namespace microrov::cli
