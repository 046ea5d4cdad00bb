#include "omnisteer/io/closed_loop_output.h"

#include <gtest/gtest.h>

#include <string>

namespace omnisteer::io {
namespace {

// a summary with a vehicle-level event (wheel −1), an event of wheel 2 (rl) and one of a wheel
// index the vehicle does not have
sim::ClosedLoopSummary SummaryWithEvents() {
  sim::ClosedLoopSummary s;
  s.termination = sim::Termination::kMonitorFault;
  s.monitor_events.push_back({0.0, motion_control::Monitor::kBodyAngleError, -1, 1.0472, true});
  s.monitor_events.push_back({0.25, motion_control::Monitor::kSteeringAngleError, 2, 0.125, false});
  s.monitor_events.push_back({0.5, motion_control::Monitor::kWheelSpeedError, 7, 3.5, false});
  return s;
}

plant::VehicleParams FourNamedWheels() {
  plant::VehicleParams v;
  v.wheels.clear();
  for (const char* name : {"fl", "fr", "rl", "rr"}) {
    plant::WheelParams w;
    w.name = name;
    v.wheels.push_back(w);
  }
  return v;
}

// A monitor of the whole vehicle is at "vehicle", not at "wheel -1"; a wheel's event names the
// wheel.
TEST(ClosedLoopOutputTest, AMonitorEventIsAtItsWheelByNameOrAtTheVehicle) {
  const sim::ClosedLoopSummary s = SummaryWithEvents();
  const plant::VehicleParams v = FourNamedWheels();
  EXPECT_EQ(MonitorEventPlace(s.monitor_events[0], v), "vehicle");
  EXPECT_EQ(MonitorEventPlace(s.monitor_events[1], v), "wheel rl");
  EXPECT_EQ(MonitorEventPlace(s.monitor_events[2], v), "wheel 7");

  const std::string text = FormatClosedLoopSummary(s, v);
  EXPECT_NE(text.find("  monitor events                     3\n"
                      "    t = 0.000 s  body_angle_error             vehicle   value 1.047  fault\n"
                      "    t = 0.250 s  steering_angle_error         wheel rl  value 0.125  "
                      "warning\n"
                      "    t = 0.500 s  wheel_speed_error            wheel 7   value 3.5  "
                      "warning\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("-1"), std::string::npos) << text;
}

// summary.json: the wheel's name, null for the vehicle (and for a wheel the vehicle lacks)
TEST(ClosedLoopOutputTest, TheJsonEventOfTheVehicleHasANullWheel) {
  const nlohmann::json j =
      ClosedLoopSummaryToJson(SummaryWithEvents(), sim::ScenarioSpec{}, FourNamedWheels());
  const nlohmann::json& events = j.at("monitor_events");
  ASSERT_EQ(events.size(), 3u);
  EXPECT_TRUE(events[0].at("wheel").is_null());
  EXPECT_EQ(events[0].at("monitor"), "body_angle_error");
  EXPECT_EQ(events[0].at("severity"), "fault");
  EXPECT_EQ(events[1].at("wheel"), "rl");
  EXPECT_TRUE(events[2].at("wheel").is_null());
}

}  // namespace
}  // namespace omnisteer::io
