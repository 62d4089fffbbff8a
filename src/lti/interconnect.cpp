#include "microrov/lti/interconnect.hpp"

#include <stdexcept>

namespace microrov::lti {

TransferFunction series(const TransferFunction& a, const TransferFunction& b) {
  require_same_ts(a, b, "series");
  return make_tf_trimmed(polymul(a.num(), b.num()), polymul(a.den(), b.den()), a.ts());
}

TransferFunction parallel(const TransferFunction& a, const TransferFunction& b) {
  require_same_ts(a, b, "parallel");
  Poly num = polyadd(polymul(a.num(), b.den()), polymul(b.num(), a.den()));
  return make_tf_trimmed(std::move(num), polymul(a.den(), b.den()), a.ts());
}

TransferFunction feedback(const TransferFunction& g, const TransferFunction& h, int sign) {
  require_same_ts(g, h, "feedback");
  if (sign != 1 && sign != -1) throw std::invalid_argument("feedback: sign must be -1 (negative) or +1 (positive)");
  // g/(1 - sign g h) = ng dh / (dg dh - sign ng nh)
  const Poly num = polymul(g.num(), h.den());
  const Poly den = polyadd(polymul(g.den(), h.den()), polyscale(polymul(g.num(), h.num()), -sign));
  return make_tf_trimmed(num, den, g.ts());
}

TransferFunction feedback(const TransferFunction& g, double h, int sign) {
  return feedback(g, TransferFunction::gain(h, g.ts()), sign);
}

TransferFunction operator*(const TransferFunction& a, const TransferFunction& b) { return series(a, b); }
TransferFunction operator+(const TransferFunction& a, const TransferFunction& b) { return parallel(a, b); }
TransferFunction operator-(const TransferFunction& a) { return make_tf_trimmed(polyscale(a.num(), -1.0), a.den(), a.ts()); }
TransferFunction operator-(const TransferFunction& a, const TransferFunction& b) { return parallel(a, -b); }

}  // namespace microrov::lti
