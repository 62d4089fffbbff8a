// Compiled as C++14 without exceptions, RTTI or the hosted library — and by avr-g++ for the
// ATmega328P (see CMakeLists.txt): the controller code must build the way the firmware builds it.
#include "microrov/control/mimo_controller.hpp"
#include "microrov/control/pi.hpp"
#include "microrov/control/specs.hpp"

float microrov_freestanding_step(float depth_sp, float depth, float yaw_sp, float yaw) {
  microrov::control::MimoConfig<float> c;
  c.heave.kp = 400.0f;
  c.heave.ki = 104.0f;
  c.yaw.kp = 270.0f;
  c.yaw.ki = 68.0f;
  microrov::control::MimoController<float> mimo(c);
  const microrov::control::ThrusterCommands<float> u = mimo.update(depth_sp, depth, yaw_sp, yaw);
  const microrov::control::AxisVerdict v =
      microrov::control::check({true, 4.0, 10.0, 9.0, __builtin_huge_val(), 70.0}, microrov::control::heave_specs);
  return u.vertical + u.left - u.right + (v.all() ? 1.0f : 0.0f);
}
