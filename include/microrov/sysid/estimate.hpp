// One entry point for every model structure, with MATLAB's order vectors: what the CLI and the
// order search use.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "microrov/sysid/compare.hpp"
#include "microrov/sysid/id_data.hpp"
#include "microrov/sysid/id_tf.hpp"
#include "microrov/sysid/poly_model.hpp"
#include "microrov/sysid/predict.hpp"
#include "microrov/sysid/resid.hpp"
#include "microrov/sysid/search.hpp"

namespace microrov::sysid {

enum class ModelType { arx, iv4, armax, oe, tf };
ModelType parse_model_type(const std::string& name);  // "arx", "iv4", "armax", "oe", "tf"
const char* to_string(ModelType t);

// The order vector each structure takes, e.g. "na nb nk" for arx.
const char* order_names(ModelType t);

// Orders as MATLAB writes them: arx and iv4 [na nb nk], armax [na nb nc nk], oe [nb nf nk],
// tf [np nz]. With several inputs, nb and nk repeat per input ([na nb1 nb2 nk1 nk2]); the
// single-input form is applied to every input.
struct EstimateOptions {
  SearchOptions search;
  InitialCondition initial_condition = InitialCondition::estimate;  // armax, oe and tf
};

struct Identified {
  ModelType type = ModelType::arx;
  std::vector<int> orders;
  std::optional<PolyModel> poly;  // arx, iv4, armax, oe
  std::optional<IdTf> tf;         // tf
  const EstimationReport& report() const;
  std::size_t parameter_count() const;
};

// Throws std::invalid_argument for an order vector of the wrong length or bad values.
Identified estimate(ModelType type, const IdData& data, const std::vector<int>& orders, const EstimateOptions& opt = {});

CompareResult compare(const Identified& m, const IdData& data, int horizon = infinite_horizon,
                      InitialCondition ic = InitialCondition::estimate);
ResidResult resid(const Identified& m, const IdData& data, const ResidOptions& opt = {});

}  // namespace microrov::sysid
