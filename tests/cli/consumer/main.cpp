// A program of another project, built against an installed microrov (find_package): the loop
// 1 / (s (s + 1) (s + 2)) has its gain margin 6 at w = sqrt(2) rad/s, an ARX fit recovers
// y(k) = 0.8 y(k-1) + 0.5 u(k-1) from a PRBS experiment exactly, and one known value from each
// of the other installed libraries (the header-only control and link among them).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "microrov/control/float_ops.hpp"
#include "microrov/excitation/signals.hpp"
#include "microrov/link/crc.hpp"
#include "microrov/lti/margin.hpp"
#include "microrov/lti/transfer_function.hpp"
#include "microrov/sysid/arx.hpp"
#include "microrov/sysid/id_data.hpp"
#include "microrov/tune/cost.hpp"
#include "microrov/vehicle/paper_models.hpp"

namespace {

bool near(const char* what, double value, double expected, double tol) {
  const bool ok = std::abs(value - expected) <= tol;
  std::printf("%s = %.6f (expected %.6f)%s\n", what, value, expected, ok ? "" : "  WRONG");
  return ok;
}

}  // namespace

int main() {
  using namespace microrov;
  const lti::TransferFunction loop({1.0}, {1.0, 3.0, 2.0, 0.0});
  const lti::Margins m = lti::margin(loop);
  bool ok = near("gain margin", m.gain_margin, 6.0, 1e-9);
  ok = near("phase crossover rad/s", m.wcg.value_or(0.0), std::sqrt(2.0), 1e-9) && ok;

  const std::vector<double> u = excitation::prbs(7, 1.0, 1, 200, 1);
  std::vector<double> y(u.size(), 0.0);
  for (std::size_t k = 1; k < u.size(); ++k) y[k] = 0.8 * y[k - 1] + 0.5 * u[k - 1];
  const sysid::PolyModel arx = sysid::arx(sysid::IdData(u, y, 0.1), sysid::ArxOrders(1, 1, 1));
  ok = near("ARX a1", arx.a.at(1), -0.8, 1e-9) && ok;
  ok = near("ARX b1", arx.b.at(0).back(), 0.5, 1e-9) && ok;

  // Eq 30's DC gain, 0.0007853 / 0.1273.
  ok = near("paper heave DC gain", vehicle::paper_heave()(0.0).real(), 0.0007853 / 0.1273, 1e-12) && ok;
  // MAVLink's X.25 CRC (CRC-16/MCRF4XX) of "123456789" is 0x6F91.
  const std::string check = "123456789";
  const std::uint16_t crc = link::crc_calculate(reinterpret_cast<const std::uint8_t*>(check.data()), check.size());
  ok = near("link CRC", crc, 0x6F91, 0.0) && ok;
  ok = near("control magnitude", control::magnitude(-2.5), 2.5, 0.0) && ok;
  const bool cost_ok = std::string(tune::to_string(tune::parse_cost("itae"))) == "itae";
  std::printf("tune cost name round trip%s\n", cost_ok ? "" : "  WRONG");
  return ok && cost_ok ? 0 : 1;
}
