#include "microrov/sysid/continuous.hpp"

#include <stdexcept>

#include "microrov/lti/discretize.hpp"

namespace microrov::sysid {

ContinuousModel to_continuous(const PolyModel& m, std::size_t input) {
  if (input >= m.inputs()) throw std::invalid_argument("to_continuous: no input " + std::to_string(input));
  const int extra = std::max(m.nk[input] - 1, 0);
  Poly b(m.b[input].begin() + extra, m.b[input].end());
  const Poly den = conv(m.a, m.f[input]);
  const lti::TransferFunction gd = lti::TransferFunction::from_z_inverse(b, den, m.ts);
  lti::D2cOptions opt;
  opt.add_states = true;
  ContinuousModel c;
  c.tf = lti::d2c(gd, opt);
  c.iodelay_s = extra * m.ts;
  c.states_added = c.tf.order() > gd.order();
  return c;
}

}  // namespace microrov::sysid
