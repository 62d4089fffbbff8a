#include "microrov/scaleout/launch.hpp"

#include <charconv>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace microrov::scaleout {

namespace {

// A process count from a launcher's variable; nullopt when unset or not a number.
std::optional<long> count(const char* value) {
  if (!value) return std::nullopt;
  const std::string_view s(value);
  long n = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return n;
}

}  // namespace

bool launched_by_mpi(const Environment& env) {
  if (const char* forced = env("MICROROV_MPI"); forced && *forced) {
    const std::string_view s(forced);
    if (s == "1") return true;
    if (s == "0") return false;
    throw std::invalid_argument("MICROROV_MPI is '" + std::string(s) +
                                "': it must be 1 (use MPI) or 0 (one process), or unset (as launched)");
  }
  if (!env("OMPI_COMM_WORLD_SIZE") && !env("PMI_SIZE") && !env("PMIX_RANK")) return false;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"})
    if (const auto n = count(env(name))) return *n > 1;
  return true;  // a launcher without a size it states: MPI will tell
}

bool launched_by_mpi() {
  return launched_by_mpi([](const char* name) { return std::getenv(name); });
}

}  // namespace microrov::scaleout
