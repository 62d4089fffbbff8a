// Compiled as C++14 without exceptions, RTTI or the hosted library (see CMakeLists.txt): the
// controller code must build the way the firmware builds it.
#include "microrov/control/pi.hpp"

float microrov_freestanding_pi_step(float sp, float y) {
  microrov::control::PiConfig<float> c;
  c.kp = 2.0f;
  c.ki = 0.5f;
  microrov::control::Pi<float> pi(c);
  return pi.update(sp, y);
}
