#include "microrov/sysid/continuous.hpp"

#include <algorithm>
#include <stdexcept>

#include "microrov/lti/discretize.hpp"

namespace microrov::sysid {

ContinuousModel to_continuous(const PolyModel& m, std::size_t input) {
  if (input >= m.inputs()) throw std::invalid_argument("to_continuous: no input " + std::to_string(input));
  // nk - 1 of B's leading zeros are a dead time (the hold accounts for one sample); poles at z = 0
  // that B / (A F) has beyond them (nb = na + nf + 1) are a further delay.
  const int extra = std::max(m.nk[input] - 1, 0);
  const Poly b(m.b[input].begin() + extra, m.b[input].end());
  const lti::DelayedTransferFunction g =
      lti::extract_delay(lti::TransferFunction::from_z_inverse(b, conv(m.a, m.f[input]), m.ts));
  lti::D2cOptions opt;
  opt.add_states = true;
  ContinuousModel r;
  r.tf = lti::d2c(g.tf, opt);
  r.iodelay_s = extra * m.ts + g.delay_s;
  r.states_added = r.tf.order() > g.tf.order();
  return r;
}

}  // namespace microrov::sysid
