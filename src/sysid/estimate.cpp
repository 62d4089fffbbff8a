#include "microrov/sysid/estimate.hpp"

#include <stdexcept>

#include "microrov/sysid/armax.hpp"
#include "microrov/sysid/arx.hpp"
#include "microrov/sysid/iv4.hpp"
#include "microrov/sysid/oe.hpp"
#include "microrov/sysid/tfest.hpp"

namespace microrov::sysid {

ModelType parse_model_type(const std::string& name) {
  if (name == "arx") return ModelType::arx;
  if (name == "iv4") return ModelType::iv4;
  if (name == "armax") return ModelType::armax;
  if (name == "oe") return ModelType::oe;
  if (name == "tf") return ModelType::tf;
  throw std::invalid_argument("unknown model type '" + name + "' (use tf, arx, armax, oe or iv4)");
}

const char* to_string(ModelType t) {
  switch (t) {
    case ModelType::arx: return "arx";
    case ModelType::iv4: return "iv4";
    case ModelType::armax: return "armax";
    case ModelType::oe: return "oe";
    case ModelType::tf: return "tf";
  }
  return "?";
}

const char* order_names(ModelType t) {
  switch (t) {
    case ModelType::arx:
    case ModelType::iv4: return "na,nb,nk";
    case ModelType::armax: return "na,nb,nc,nk";
    case ModelType::oe: return "nb,nf,nk";
    case ModelType::tf: return "np,nz";
  }
  return "?";
}

const EstimationReport& Identified::report() const { return poly ? poly->report : tf->report; }

std::size_t Identified::parameter_count() const {
  return poly ? poly->parameter_count() : static_cast<std::size_t>(tf->np() + tf->nz() + 1);
}

namespace {

std::string orders_text(const std::vector<int>& o) {
  std::string s = "[";
  for (std::size_t i = 0; i < o.size(); ++i) s += (i ? " " : "") + std::to_string(o[i]);
  return s + "]";
}

// Splits [na nb.. nc nk..] for ni inputs; the single-input form repeats nb and nk.
void per_input(const std::vector<int>& o, std::size_t lead, std::size_t mid, std::size_t ni, ModelType t, int& na,
               std::vector<int>& nb, int& nc, std::vector<int>& nk) {
  const std::size_t single = lead + 1 + mid + 1, full = lead + ni + mid + ni;
  if (o.size() != single && o.size() != full)
    throw std::invalid_argument(std::string("--orders: ") + to_string(t) + " takes " + order_names(t) + " (" +
                                std::to_string(single) + " numbers" +
                                (ni > 1 ? ", or " + std::to_string(full) + " with nb and nk per input" : std::string()) +
                                "), not " + orders_text(o));
  const bool rep = o.size() == single;
  na = lead ? o[0] : 0;
  nb.clear();
  nk.clear();
  for (std::size_t i = 0; i < ni; ++i) nb.push_back(o[lead + (rep ? 0 : i)]);
  const std::size_t c_at = lead + (rep ? 1 : ni);
  nc = mid ? o[c_at] : 0;
  for (std::size_t i = 0; i < ni; ++i) nk.push_back(o[c_at + mid + (rep ? 0 : i)]);
}

}  // namespace

Identified estimate(ModelType type, const IdData& data, const std::vector<int>& orders, const EstimateOptions& opt) {
  Identified r;
  r.type = type;
  r.orders = orders;
  const std::size_t ni = std::max<std::size_t>(data.inputs(), 1);
  int na = 0, nc = 0;
  std::vector<int> nb, nk;
  switch (type) {
    case ModelType::arx:
    case ModelType::iv4:
      per_input(orders, 1, 0, ni, type, na, nb, nc, nk);
      r.poly = type == ModelType::arx ? arx(data, ArxOrders(na, nb, nk)) : iv4(data, ArxOrders(na, nb, nk));
      break;
    case ModelType::armax:
      per_input(orders, 1, 1, ni, type, na, nb, nc, nk);
      r.poly = armax(data, ArmaxOrders(na, nb, nc, nk), PemOptions{opt.initial_condition, opt.search});
      break;
    case ModelType::oe: {
      if (orders.size() != 3) throw std::invalid_argument(std::string("--orders: oe takes nb,nf,nk, not ") + orders_text(orders));
      r.poly = oe(data, OeOrders{orders[0], orders[1], orders[2]}, PemOptions{opt.initial_condition, opt.search});
      break;
    }
    case ModelType::tf: {
      if (orders.size() != 2 && orders.size() != 1)
        throw std::invalid_argument("--orders: tf takes np,nz (or np alone for np - 1 zeros), not " + orders_text(orders));
      TfestOptions o;
      o.initial_condition = opt.initial_condition;
      o.search = opt.search;
      const int np = orders[0];
      r.tf = tfest(data, np, orders.size() == 2 ? orders[1] : np - 1, o);
      break;
    }
  }
  return r;
}

CompareResult compare(const Identified& m, const IdData& data, int horizon, InitialCondition ic) {
  return m.poly ? compare(*m.poly, data, horizon, ic) : compare(*m.tf, data, horizon, ic);
}

ResidResult resid(const Identified& m, const IdData& data, const ResidOptions& opt) {
  return m.poly ? resid(*m.poly, data, opt) : resid(*m.tf, data, opt);
}

}  // namespace microrov::sysid
