#include "microrov/tune/mpa.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace microrov::tune {

using pagmo::vector_double;

Mpa::Mpa(unsigned iterations, unsigned seed, double p, double fads, double beta)
    : iterations_(iterations), p_(p), fads_(fads), beta_(beta), seed_(seed), engine_(seed) {
  if (iterations == 0) throw std::invalid_argument("MPA: iterations must be positive");
  if (!(fads >= 0.0 && fads <= 1.0)) throw std::invalid_argument("MPA: FADs must be in [0, 1]");
  if (!(beta > 0.0 && beta <= 2.0)) throw std::invalid_argument("MPA: the Levy exponent must be in (0, 2]");
}

void Mpa::set_seed(unsigned seed) {
  seed_ = seed;
  engine_.seed(seed);
}

std::string Mpa::get_extra_info() const {
  std::ostringstream os;
  os << "\tIterations: " << iterations_ << "\n\tP: " << p_ << "\n\tFADs: " << fads_ << "\n\tbeta: " << beta_
     << "\n\tSeed: " << seed_ << "\n\tBatch evaluation: " << (bfe_ ? bfe_->get_name() : std::string("none")) << "\n";
  return os.str();
}

double Mpa::levy_sigma(double beta) {
  const double num = std::tgamma(1.0 + beta) * std::sin(M_PI * beta / 2.0);
  const double den = std::tgamma((1.0 + beta) / 2.0) * beta * std::pow(2.0, (beta - 1.0) / 2.0);
  return std::pow(num / den, 1.0 / beta);
}

double Mpa::cf(unsigned t, unsigned iterations) {
  const double r = static_cast<double>(t) / static_cast<double>(iterations);
  return std::pow(1.0 - r, 2.0 * r);
}

Mpa::Phase Mpa::phase(unsigned t, unsigned iterations) {
  const double tt = static_cast<double>(t), third = static_cast<double>(iterations) / 3.0;
  if (tt < third) return Phase::one;
  if (tt > third && tt < 2.0 * third) return Phase::two;
  return Phase::three;
}

pagmo::population Mpa::evolve(pagmo::population pop) const {
  const auto& prob = pop.get_problem();
  if (prob.get_nobj() != 1 || prob.get_nc() != 0) throw std::invalid_argument("MPA: needs a single-objective, unconstrained problem");
  if (prob.is_stochastic()) throw std::invalid_argument("MPA: stochastic problems are not supported");
  const std::size_t n = pop.size(), dim = prob.get_nx();
  if (n < 2) throw std::invalid_argument("MPA: needs at least 2 agents");
  const auto [lb, ub] = prob.get_bounds();

  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double sigma_u = levy_sigma(beta_);

  std::vector<vector_double> prey = pop.get_x();
  std::vector<double> fit(n);
  for (std::size_t i = 0; i < n; ++i) fit[i] = pop.get_f()[i][0];
  std::size_t best_i = static_cast<std::size_t>(std::min_element(fit.begin(), fit.end()) - fit.begin());
  double best_f = fit[best_i];
  vector_double best_x = prey[best_i];
  std::vector<vector_double> mem_x = prey;
  std::vector<double> mem_f = fit;

  // Clip, evaluate, keep the best, and apply the marine memory (an old slot survives only when
  // strictly better).
  // With a bfe the clipped positions go out as one batch and the best is then updated in the same
  // agent order as the serial loop does, so both paths give the same population bit for bit.
  vector_double batch_x, batch_f;
  auto evaluate_and_remember = [&] {
    if (bfe_) {
      batch_x.resize(n * dim);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < dim; ++j) batch_x[i * dim + j] = prey[i][j] = std::clamp(prey[i][j], lb[j], ub[j]);
      batch_f = (*bfe_)(pop.get_problem(), batch_x);
      for (std::size_t i = 0; i < n; ++i) {
        fit[i] = batch_f[i];
        if (fit[i] < best_f) {
          best_f = fit[i];
          best_x = prey[i];
        }
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < dim; ++j) prey[i][j] = std::clamp(prey[i][j], lb[j], ub[j]);
        fit[i] = pop.get_problem().fitness(prey[i])[0];
        if (fit[i] < best_f) {
          best_f = fit[i];
          best_x = prey[i];
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (mem_f[i] < fit[i]) {
        prey[i] = mem_x[i];
        fit[i] = mem_f[i];
      }
    }
    mem_x = prey;
    mem_f = fit;
  };

  log_.clear();
  std::vector<double> rb(n * dim), rl(n * dim);
  std::vector<std::size_t> perm1(n), perm2(n);
  for (unsigned t = 0; t < iterations_; ++t) {
    // Pass A: the population of t = 0 was evaluated when pagmo built it.
    if (t > 0) evaluate_and_remember();
    const double cf_t = cf(t, iterations_);
    for (std::size_t k = 0; k < n * dim; ++k) {
      rb[k] = normal(engine_);
      const double u = sigma_u * normal(engine_), v = normal(engine_);
      rl[k] = 0.05 * u / std::pow(std::abs(v), 1.0 / beta_);
    }
    const Phase ph = phase(t, iterations_);
    for (std::size_t i = 0; i < n; ++i) {
      const bool first_half = static_cast<double>(i + 1) <= static_cast<double>(n) / 2.0;
      for (std::size_t j = 0; j < dim; ++j) {
        const double b = rb[i * dim + j], l = rl[i * dim + j], e = best_x[j], x = prey[i][j];
        const double r = uniform(engine_);
        if (ph == Phase::one) {
          prey[i][j] = x + p_ * r * (b * (e - b * x));  // prey moves, Brownian (eq 12)
        } else if (ph == Phase::two && first_half) {
          prey[i][j] = x + p_ * r * (l * (e - l * x));  // prey moves, Levy (eq 13)
        } else if (ph == Phase::two) {
          prey[i][j] = e + p_ * cf_t * (b * (b * e - x));  // predator moves, Brownian (eq 14)
        } else {
          prey[i][j] = e + p_ * cf_t * (l * (l * e - x));  // predator moves, Levy (eq 15)
        }
      }
    }
    evaluate_and_remember();  // pass D
    // FADs or eddy formation (eq 16), one decision for the whole population; evaluated next pass.
    if (uniform(engine_) < fads_) {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < dim; ++j) {
          const double point = lb[j] + uniform(engine_) * (ub[j] - lb[j]);
          const bool mask = uniform(engine_) < fads_;
          if (mask) prey[i][j] += cf_t * point;
        }
    } else {
      const double r = uniform(engine_);
      std::iota(perm1.begin(), perm1.end(), std::size_t{0});
      std::iota(perm2.begin(), perm2.end(), std::size_t{0});
      std::shuffle(perm1.begin(), perm1.end(), engine_);
      std::shuffle(perm2.begin(), perm2.end(), engine_);
      const std::vector<vector_double> snapshot = prey;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < dim; ++j)
          prey[i][j] += (fads_ * (1.0 - r) + r) * (snapshot[perm1[i]][j] - snapshot[perm2[i]][j]);
    }
    log_.push_back(best_f);
  }
  // The last FADs move is never evaluated (as in the original): return the remembered,
  // evaluated population, which holds the best position.
  for (std::size_t i = 0; i < n; ++i) pop.set_xf(i, mem_x[i], {mem_f[i]});
  return pop;
}

}  // namespace microrov::tune
