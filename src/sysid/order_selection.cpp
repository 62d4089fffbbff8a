#include "microrov/sysid/order_selection.hpp"

#include <algorithm>
#include <stdexcept>

namespace microrov::sysid {

Criterion parse_criterion(const std::string& name) {
  if (name == "aic") return Criterion::aic;
  if (name == "fpe") return Criterion::fpe;
  if (name == "bic") return Criterion::bic;
  if (name == "validation") return Criterion::validation;
  if (name == "residuals") return Criterion::residuals;
  throw std::invalid_argument("unknown criterion '" + name + "' (use aic, fpe, bic, validation or residuals)");
}

const char* to_string(Criterion c) {
  switch (c) {
    case Criterion::aic: return "aic";
    case Criterion::fpe: return "fpe";
    case Criterion::bic: return "bic";
    case Criterion::validation: return "validation";
    case Criterion::residuals: return "residuals";
  }
  return "?";
}

std::vector<OrderCandidate> select_order(ModelType type, const IdData& est, const IdData* val,
                                         const std::vector<OrderRange>& ranges, Criterion criterion,
                                         const EstimateOptions& opt) {
  if (criterion == Criterion::validation && val == nullptr)
    throw std::invalid_argument("order selection by validation fit needs validation data");
  std::size_t combos = 1;
  for (const OrderRange& r : ranges) {
    if (r.lo < 0 || r.hi < r.lo) throw std::invalid_argument("order range " + std::to_string(r.lo) + ":" + std::to_string(r.hi) + " is empty or negative");
    combos *= static_cast<std::size_t>(r.hi - r.lo + 1);
    if (combos > 500) throw std::invalid_argument("order selection: more than 500 combinations; narrow the ranges");
  }
  std::vector<OrderCandidate> out;
  std::vector<int> cur;
  for (const OrderRange& r : ranges) cur.push_back(r.lo);
  for (std::size_t c = 0; c < combos; ++c) {
    OrderCandidate cand;
    cand.orders = cur;
    try {
      const Identified m = estimate(type, est, cur, opt);
      cand.criteria = m.report().criteria;
      cand.fit_pct = compare(m, est).fit_pct;
      if (val) cand.validation_fit_pct = compare(m, *val).fit_pct;
      cand.parameters = m.parameter_count();
      if (criterion == Criterion::residuals) {
        const ResidResult r = resid(m, est);
        cand.resid_pass = r.acf_pass && r.ccf_pass;
      }
    } catch (const std::exception& e) {
      cand.error = e.what();
    }
    out.push_back(cand);
    for (std::size_t i = cur.size(); i-- > 0;) {  // next combination, last order fastest
      if (++cur[i] <= ranges[i].hi) break;
      cur[i] = ranges[i].lo;
    }
  }
  auto key = [&](const OrderCandidate& k) {
    switch (criterion) {
      case Criterion::aic: return k.criteria.aic;
      case Criterion::fpe: return k.criteria.fpe;
      case Criterion::bic: return k.criteria.bic;
      case Criterion::validation: return -k.validation_fit_pct.value_or(-1e300);
      case Criterion::residuals: return k.criteria.aic;
    }
    return 0.0;
  };
  std::stable_sort(out.begin(), out.end(), [&](const OrderCandidate& x, const OrderCandidate& y) {
    if (x.error.empty() != y.error.empty()) return x.error.empty();
    if (!x.error.empty()) return false;
    if (criterion == Criterion::residuals) {
      if (x.resid_pass != y.resid_pass) return x.resid_pass;
      if (x.resid_pass && x.parameters != y.parameters) return x.parameters < y.parameters;
    }
    return key(x) < key(y);
  });
  return out;
}

}  // namespace microrov::sysid
