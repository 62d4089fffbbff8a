// The telemetry schedule (logic/telemetry.hpp): which stream goes out at which control tick.
#include "logic/telemetry.hpp"

#include <gtest/gtest.h>

namespace fw = microrov::fw;

// A PARAM_REQUEST_LIST asks for the next PARAM_VALUE as soon as one is sent (as Vehicle does),
// all the while: ATTITUDE and LOCAL_POSITION_NED still leave at their tick, every 5th at 50 Hz
// and 10 Hz, and the list takes the slots they leave (when it went first, it took all three).
TEST(Telemetry, AParameterListNeverDelaysAttitudeOrPosition) {
  fw::TelemetryScheduler t;
  t.configure(50, 10);
  int params = 0;
  for (int tick = 0; tick < 200; ++tick) {
    t.tick();
    t.request(fw::s_param);
    bool attitude = false, position = false;
    uint8_t sent = 0;
    for (uint8_t s = t.next(sent); s != 0; s = t.next(sent)) {
      if (s == fw::s_attitude) attitude = true;
      if (s == fw::s_position) position = true;
      if (s == fw::s_param) {
        ++params;
        t.request(fw::s_param);
      }
    }
    const bool due = tick % 5 == 4;  // the fast streams fall due every 5th tick
    EXPECT_EQ(attitude, due) << "tick " << tick;
    EXPECT_EQ(position, due) << "tick " << tick;
  }
  // Per 5 ticks: 1 beside attitude and position, 2 beside the controller's values, 3 x 3 on the
  // others, less the 1 Hz heartbeat and flags: about 12.
  EXPECT_GT(params, 200 / 5 * 11);
}
