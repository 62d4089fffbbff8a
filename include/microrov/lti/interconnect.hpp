// Block-diagram algebra on transfer functions: series, parallel, feedback.
#pragma once

#include "microrov/lti/transfer_function.hpp"

namespace microrov::lti {

TransferFunction series(const TransferFunction& a, const TransferFunction& b);    // b * a
TransferFunction parallel(const TransferFunction& a, const TransferFunction& b);  // a + b

// Closed loop of forward path g and feedback path h: g / (1 + g h) for negative feedback
// (sign = -1, the default), g / (1 - g h) for positive feedback (sign = +1).
TransferFunction feedback(const TransferFunction& g, const TransferFunction& h, int sign = -1);
TransferFunction feedback(const TransferFunction& g, double h = 1.0, int sign = -1);

TransferFunction operator*(const TransferFunction& a, const TransferFunction& b);
TransferFunction operator+(const TransferFunction& a, const TransferFunction& b);
TransferFunction operator-(const TransferFunction& a, const TransferFunction& b);
TransferFunction operator-(const TransferFunction& a);

}  // namespace microrov::lti
