#include "microrov/ensemble/ensemble.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace microrov::ensemble {

std::vector<SampleOutcome> run_samples(const vehicle::VehicleParams& nominal, const vehicle::Uncertainty& u,
                                       const vehicle::EnsembleDesign& d, std::size_t begin, std::size_t end,
                                       const Gains& g, const Experiments& e, unsigned threads) {
  if (begin > end || end > d.size) throw std::invalid_argument("run_samples: the range is outside the ensemble");
  std::vector<SampleOutcome> out(end - begin);
  const std::size_t n = end - begin;
  const unsigned workers = static_cast<unsigned>(
      std::max<std::size_t>(1, std::min<std::size_t>(n, threads ? threads : std::max(1u, std::thread::hardware_concurrency()))));
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(workers);
  auto work = [&](unsigned w) {
    try {
      for (std::size_t i = next++; i < n; i = next++) {
        const vehicle::VehicleSample s = vehicle::sample(nominal, u, d, begin + i);
        out[i] = run_sample(s.params, s.sensor_seed, g, e);
        out[i].index = begin + i;
      }
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& ex : errors)
    if (ex) std::rethrow_exception(ex);
  return out;
}

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names{
      "heave.peak_time_s",      "heave.overshoot_pct",    "heave.settling_time_s", "yaw.peak_time_s",
      "yaw.overshoot_pct",      "yaw.settling_time_s",    "scenario1.yaw_peak_rad", "scenario1.yaw_rms_rad",
      "scenario1.saturated_s",  "scenario2.depth_peak_m", "scenario2.depth_rms_m",  "scenario2.saturated_s"};
  return names;
}

double metric(const SampleOutcome& o, std::size_t i) {
  switch (i) {
    case 0: return o.heave.peak_time_s;
    case 1: return o.heave.overshoot_pct;
    case 2: return o.heave.settling_time_s;
    case 3: return o.yaw.peak_time_s;
    case 4: return o.yaw.overshoot_pct;
    case 5: return o.yaw.settling_time_s;
    case 6: return o.scenario1_yaw_peak_rad;
    case 7: return o.scenario1_yaw_rms_rad;
    case 8: return o.scenario1_saturated_s;
    case 9: return o.scenario2_depth_peak_m;
    case 10: return o.scenario2_depth_rms_m;
    case 11: return o.scenario2_saturated_s;
  }
  throw std::out_of_range("ensemble: no metric " + std::to_string(i));
}

Summary summarise(const std::vector<SampleOutcome>& outcomes, const vehicle::Uncertainty& u,
                  const std::vector<std::vector<double>>& values, std::size_t worst_count) {
  if (outcomes.empty()) throw std::invalid_argument("summarise: no samples");
  if (values.size() != outcomes.size()) throw std::invalid_argument("summarise: values and outcomes differ in number");
  Summary s;
  s.size = outcomes.size();
  for (const SampleOutcome& o : outcomes) s.failed += o.completed() ? 0 : 1;

  using Check = bool (*)(const SampleOutcome&);
  const std::vector<std::pair<const char*, Check>> specs{
      {"heave.peak_time", [](const SampleOutcome& o) { return o.completed() && o.heave_pass.peak_time; }},
      {"heave.overshoot", [](const SampleOutcome& o) { return o.completed() && o.heave_pass.overshoot; }},
      {"heave.settling_time", [](const SampleOutcome& o) { return o.completed() && o.heave_pass.settling_time; }},
      {"yaw.peak_time", [](const SampleOutcome& o) { return o.completed() && o.yaw_pass.peak_time; }},
      {"yaw.overshoot", [](const SampleOutcome& o) { return o.completed() && o.yaw_pass.overshoot; }},
      {"yaw.settling_time", [](const SampleOutcome& o) { return o.completed() && o.yaw_pass.settling_time; }},
      {"all", [](const SampleOutcome& o) { return o.all(); }}};
  for (const auto& [name, check] : specs) {
    PassRate p;
    p.spec = name;
    p.total = s.size;
    p.passed = static_cast<std::size_t>(std::count_if(outcomes.begin(), outcomes.end(), check));
    p.rate = static_cast<double>(p.passed) / static_cast<double>(p.total);
    p.interval = wilson(p.passed, p.total);
    s.pass.push_back(p);
  }

  std::vector<double> column(s.size);
  for (std::size_t m = 0; m < metric_names().size(); ++m) {
    for (std::size_t i = 0; i < s.size; ++i) column[i] = metric(outcomes[i], m);
    s.metrics.push_back({metric_names()[m], percentile(column, 5), percentile(column, 50), percentile(column, 95),
                         *std::max_element(column.begin(), column.end())});
  }

  // Which parameters move the worst spec ratio (failed samples rank above every completed one)
  // and the failures: rank correlations need no model of how the vehicle responds.
  std::vector<double> score(s.size), failure(s.size), x(s.size);
  for (std::size_t i = 0; i < s.size; ++i) {
    score[i] = outcomes[i].score;
    failure[i] = outcomes[i].all() ? 0.0 : 1.0;
  }
  for (std::size_t j = 0; j < u.parameters.size(); ++j) {
    for (std::size_t i = 0; i < s.size; ++i) x[i] = values[i].at(j);
    s.drivers.push_back({u.parameters[j].key, spearman(x, score), spearman(x, failure)});
  }
  std::stable_sort(s.drivers.begin(), s.drivers.end(),
                   [](const Driver& a, const Driver& b) { return std::abs(a.rho_score) > std::abs(b.rho_score); });

  std::vector<std::size_t> order(s.size);
  std::iota(order.begin(), order.end(), 0);
  // Failed samples first (a never-settled step also scores inf), then by score.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const SampleOutcome &oa = outcomes[a], &ob = outcomes[b];
    return oa.completed() != ob.completed() ? !oa.completed() : oa.score > ob.score;
  });
  for (std::size_t k = 0; k < std::min(worst_count, s.size); ++k) s.worst.push_back(outcomes[order[k]].index);
  return s;
}

}  // namespace microrov::ensemble
