// The ranges the station checks before it sends a setpoint or a parameter, and the paths that
// send one: parameters confirmed as the float32 the vehicle holds, dashboard commands refused
// with the reason.
#include "microrov/station/command_limits.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "microrov/station/live_state.hpp"
#include "microrov/station/sim_transport.hpp"
#include "microrov/station/station.hpp"

namespace microrov::station {
namespace {

using nlohmann::json;

TEST(CommandLimits, SetpointsWithinTheVehiclesRanges) {
  EXPECT_EQ(max_depth_setpoint_m(), 30.0);  // DEPTH_MAX_M's largest value
  EXPECT_EQ(depth_setpoint_error(0.0), "");
  EXPECT_EQ(depth_setpoint_error(30.0), "");
  EXPECT_EQ(depth_setpoint_error(1e30), "depth 1e+30 m is outside 0 .. 30 m");
  EXPECT_EQ(depth_setpoint_error(-0.5), "depth -0.5 m is outside 0 .. 30 m");
  EXPECT_EQ(depth_setpoint_error(std::numeric_limits<double>::infinity()), "depth must be a finite number");
  EXPECT_EQ(yaw_setpoint_error(3.0), "");
  EXPECT_EQ(yaw_setpoint_error(-6.0), "");
  EXPECT_EQ(yaw_setpoint_error(90.0), "yaw 90 rad is outside -6.28319 .. 6.28319 rad (a heading in degrees? yaw is in radians)");
  EXPECT_EQ(yaw_setpoint_error(std::nan("")), "yaw must be a finite number");
}

TEST(CommandLimits, ParametersAsTheFirmwaresTableHasThem) {
  EXPECT_EQ(param_error("HV_KP", 400.0), "");
  EXPECT_EQ(param_error("HV_KP", 2000.0), "");
  EXPECT_EQ(param_error("HV_KP", 2000.5), "HV_KP = 2000.5 is outside its range 0 .. 2000");
  EXPECT_EQ(param_error("HV_KP", 1e39), "HV_KP = 1e+39 is outside its range 0 .. 2000");
  EXPECT_EQ(param_error("HV_FF", -2.5), "HV_FF = -2.5 is outside its range -2 .. 2");
  EXPECT_EQ(param_error("YAW_KI", std::nan("")), "YAW_KI must be a finite number");
  EXPECT_EQ(param_error("CTRL_RATE_HZ", 50.5), "CTRL_RATE_HZ = 50.5 must be a whole number");
  EXPECT_EQ(param_error("EXP_SEED", 7.0), "");
  const std::string unknown = param_error("HV_KD", 1.0);
  EXPECT_EQ(unknown.rfind("'HV_KD' is not a parameter of the vehicle (one of: HV_KP, HV_KI, YAW_KP, ", 0), 0u) << unknown;
  EXPECT_NE(param_error("A_NAME_OF_17_CHRS", 1.0).find("is not a parameter"), std::string::npos);
  EXPECT_EQ(param_names().size(), 31u);
  EXPECT_EQ(param_names().front(), "HV_KP");
  EXPECT_EQ(param_names().back(), "SRV_REV_R");
  EXPECT_EQ(param_error("SRV_RATE_HZ", 401.0), "SRV_RATE_HZ = 401 is outside its range 50 .. 400");
}

// PARAM_SET and PARAM_VALUE carry float32: 1e39 does not fit one (the vehicle would get inf,
// refuse it and echo the old value), and a whole-number parameter refuses 50.00001 while the
// echo 50 lies within any relative tolerance of it. Neither may be reported as kept.
TEST(CommandLimits, AParameterIsConfirmedOnlyAsTheExactFloatTheVehicleHolds) {
  SimTransport t({});
  Station st(t);
  ASSERT_TRUE(st.run_until([&] { return st.link().connected; }, 5.0));
  EXPECT_THROW(st.apply_param("HV_KP", 1e39), std::invalid_argument);
  EXPECT_THROW(st.apply_param("HV_KP", -1e39), std::invalid_argument);
  EXPECT_FALSE(st.apply_param("CTRL_RATE_HZ", 50.00001));
  EXPECT_EQ(st.vehicle().params.at("CTRL_RATE_HZ"), 50.0f);
  EXPECT_FALSE(st.apply_param("HV_KP", 5000.0));  // out of range: the vehicle keeps its own
  EXPECT_EQ(st.vehicle().params.at("HV_KP"), 400.0f);
  EXPECT_TRUE(st.apply_param("HV_KP", 433.3));  // the float32 nearest 433.3
  EXPECT_EQ(st.vehicle().params.at("HV_KP"), 433.3f);
}

TEST(CommandLimits, ADashboardCommandOutOfRangeGetsAnErrorAnswer) {
  LiveState live;
  struct Case {
    json command;
    const char* message;
  };
  const Case refused[] = {
      {{{"action", "setpoint"}, {"yaw", 90.0}}, "yaw 90 rad is outside -6.28319 .. 6.28319 rad (a heading in degrees? yaw is in radians)"},
      {{{"action", "setpoint"}, {"depth", 1e30}}, "depth 1e+30 m is outside 0 .. 30 m"},
      {{{"action", "setpoint"}, {"depth", 1.0}, {"yaw", -7.0}}, "yaw -7 rad is outside"},
      {{{"action", "setpoint"}, {"depth", "deep"}}, "depth must be a finite number"},
      {{{"action", "param"}, {"name", "HV_KP"}, {"value", 1e39}}, "HV_KP = 1e+39 is outside its range 0 .. 2000"},
      {{{"action", "param"}, {"name", "CTRL_RATE_HZ"}, {"value", 50.5}}, "CTRL_RATE_HZ = 50.5 must be a whole number"},
      {{{"action", "param"}, {"name", "NO_SUCH"}, {"value", 1.0}}, "'NO_SUCH' is not a parameter of the vehicle"},
  };
  for (const Case& c : refused) {
    const json reply = live.queue_command(c.command);
    EXPECT_EQ(reply.at("ok"), false) << c.command.dump();
    EXPECT_NE(reply.at("message").get<std::string>().find(c.message), std::string::npos) << reply.dump();
  }
  EXPECT_TRUE(live.take_commands().empty());
  EXPECT_EQ(live.queue_command({{"action", "setpoint"}, {"depth", 1.0}, {"yaw", 3.1}}).at("ok"), true);
  EXPECT_EQ(live.queue_command({{"action", "param"}, {"name", "HV_KP"}, {"value", 420.0}}).at("ok"), true);
  EXPECT_EQ(live.take_commands().size(), 2u);
}

}  // namespace
}  // namespace microrov::station
