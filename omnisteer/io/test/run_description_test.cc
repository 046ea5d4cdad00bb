#include "omnisteer/io/run_description.h"
#include "omnisteer/core/test/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "omnisteer/scenario/vehicle_file.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer::io {
namespace {

namespace fs = std::filesystem;

ReferenceTable Straight() {
  TrajectorySpec spec;
  spec.time_step = 0.05;
  Waypoint a, b;
  a.speed = 1.0;
  b.position_W = Vector2(2.0, 0.0);
  b.speed = 1.0;
  spec.waypoints = {a, b};
  return BuildReference(spec);
}

TEST(RunDescriptionTest, VehicleGeometryAndTrackAreWritten) {
  const plant::VehicleParams vehicle = plant::ThesisRobotParams(LoadScenarioTyre("", "."));
  Iso3888Track track;
  track.cones = {{1.0, 2.0}, {3.0, -4.0}};
  track.lanes = {{0.0, 12.0, 0.8, -0.8}};
  RunDescription d;
  d.kind = "closed_loop";
  d.scenario = "iso";
  d.vehicle = &vehicle;
  d.track = &track;
  const nlohmann::json j = RunDescriptionToJson(d);
  EXPECT_EQ(j["format"], "omnisteer-run");
  EXPECT_EQ(j["kind"], "closed_loop");
  ASSERT_EQ(j["vehicle"]["wheels"].size(), 4u);
  EXPECT_EQ(j["vehicle"]["wheels"][0]["name"], "fl");
  EXPECT_NEAR(j["vehicle"]["wheels"][0]["x_m"].get<double>(), 0.5021, 1e-12);
  EXPECT_NEAR(j["vehicle"]["wheels"][1]["y_m"].get<double>(), -0.5, 1e-12);
  // footprint: foremost wheel + R0, leftmost wheel + WIDTH/2
  const double r0 = vehicle.tyre.dimension.unloaded_radius;
  EXPECT_NEAR(j["vehicle"]["footprint"]["front_m"].get<double>(), 0.5021 + r0, 1e-12);
  EXPECT_NEAR(j["vehicle"]["footprint"]["left_m"].get<double>(),
              0.5 + 0.5 * vehicle.tyre.dimension.width, 1e-12);
  ASSERT_EQ(j["track"]["cones"].size(), 2u);
  EXPECT_EQ(j["track"]["cones"][1]["y_m"].get<double>(), -4.0);
  EXPECT_EQ(j["track"]["lanes"][0]["x_end_m"].get<double>(), 12.0);
  EXPECT_TRUE(j["reference_file"].is_null());
}

// the limits the report draws: the motor's torque–speed envelope, the steering torque limits
// and the lateral-acceleration limit, each as given; unknown limits are null
TEST(RunDescriptionTest, LimitsForTheReportAreWritten) {
  plant::VehicleParams vehicle = plant::ThesisRobotParams(LoadScenarioTyre("", "."));
  vehicle.motor.peak_torque = 21.5;
  vehicle.motor.gear_ratio = 6.5;
  vehicle.motor.gear_efficiency = 0.9;
  vehicle.motor.base_wheel_speed = 35.0;
  vehicle.motor.max_wheel_speed = 70.0;
  vehicle.motor.regenerative = false;
  vehicle.brake.max_torque = 321.0;
  RunDescription d;
  d.vehicle = &vehicle;
  nlohmann::json j = RunDescriptionToJson(d);
  const nlohmann::json& m = j["vehicle"]["motor"];
  EXPECT_EQ(m["peak_torque_nm"].get<double>(), 21.5);
  EXPECT_EQ(m["gear_ratio"].get<double>(), 6.5);
  EXPECT_EQ(m["gear_efficiency"].get<double>(), 0.9);
  EXPECT_EQ(m["base_wheel_speed_rads"].get<double>(), 35.0);
  EXPECT_EQ(m["max_wheel_speed_rads"].get<double>(), 70.0);
  EXPECT_FALSE(m["regenerative"].get<bool>());
  EXPECT_EQ(j["vehicle"]["brake_max_torque_nm"].get<double>(), 321.0);
  EXPECT_EQ(j["vehicle"]["gravity_mps2"].get<double>(), vehicle.gravity);
  EXPECT_EQ(j["vehicle"]["wheels"][0]["max_steer_rad"].get<double>(),
            vehicle.wheels[0].max_steer_angle);
  ASSERT_TRUE(j["limits"].is_object());
  EXPECT_TRUE(j["limits"]["steering_torque_nm"].is_null());
  EXPECT_TRUE(j["limits"]["lateral_acceleration_g"].is_null());
  EXPECT_TRUE(j["limits"]["goal_tolerance_m"].is_null());

  d.steering_torque_min = -55.0;
  d.steering_torque_max = 58.0;
  d.lateral_acceleration_limit_g = 0.4;
  j = RunDescriptionToJson(d);
  EXPECT_EQ(j["limits"]["steering_torque_nm"]["min"].get<double>(), -55.0);
  EXPECT_EQ(j["limits"]["steering_torque_nm"]["max"].get<double>(), 58.0);
  EXPECT_EQ(j["limits"]["lateral_acceleration_g"].get<double>(), 0.4);
}

// a closed-loop run's description takes the steering controller's torque limits
TEST(RunDescriptionTest, ClosedLoopDescriptionHasTheControllerTorqueLimits) {
  sim::ClosedLoopSetup setup;
  setup.vehicle = plant::ThesisRobotModel(LoadScenarioTyre("", "."));
  setup.spec.controller.steering.min_torque = -42.0;
  setup.spec.controller.steering.max_torque = 44.0;
  setup.spec.goal_tolerance = 0.25;
  const RunDescription d = ClosedLoopRunDescription("s", setup);
  EXPECT_EQ(d.steering_torque_min, -42.0);
  EXPECT_EQ(d.steering_torque_max, 44.0);
  const nlohmann::json j = RunDescriptionToJson(d);
  EXPECT_EQ(j["limits"]["steering_torque_nm"]["max"].get<double>(), 44.0);
  EXPECT_EQ(j["limits"]["goal_tolerance_m"].get<double>(), 0.25);
}

// every row, with its numbers read back exactly (ReferenceTableCsv) or to 9 significant
// digits (WriteReferenceCsv)
TEST(RunDescriptionTest, ReferenceCsvHasTheTrajectoryHeaderAndEveryRow) {
  const ReferenceTable table = Straight();
  const fs::path file = test_support::FreshTempDir("reference_csv") / "reference.csv";
  WriteReferenceCsv(table, file);
  std::ifstream written(file);
  const std::string nine((std::istreambuf_iterator<char>(written)),
                         std::istreambuf_iterator<char>());
  for (const bool round_trip : {true, false}) {
    std::istringstream in(round_trip ? ReferenceTableCsv(table) : nine);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "x,y,s,beta,v,t,tx,ty,curvature,cx,cy,a,user_point");
    std::size_t rows = 0, user = 0;
    while (std::getline(in, line)) {
      ASSERT_LT(rows, table.size());
      const ReferenceRow& r = table.rows()[rows];
      const double expected[] = {r.x,  r.y,  r.s,         r.beta, r.v,  r.t,
                                 r.tx, r.ty, r.curvature, r.cx,   r.cy, r.a};
      std::istringstream fields(line);
      std::string field;
      for (const double e : expected) {
        ASSERT_TRUE(std::getline(fields, field, ',')) << line;
        const double v = std::stod(field);
        if (round_trip) {
          EXPECT_EQ(v, e) << field;
        } else {
          EXPECT_LE(std::abs(v - e), 5e-9 * std::abs(e)) << field;
        }
      }
      ASSERT_TRUE(std::getline(fields, field, ','));
      EXPECT_EQ(field, r.user_point ? "1" : "0");
      ++rows;
      if (r.user_point) ++user;
    }
    EXPECT_EQ(rows, table.size());
    EXPECT_EQ(user, table.user_point_count());
  }
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(RunDescriptionTest, WritesBothFilesWithoutTemporaries) {
  const plant::VehicleParams vehicle = plant::ThesisRobotParams(LoadScenarioTyre("", "."));
  const ReferenceTable table = Straight();
  const fs::path dir = test_support::FreshTempDir("run_description");
  RunDescription d;
  d.vehicle = &vehicle;
  d.reference = &table;
  WriteRunDescription(d, dir);
  EXPECT_TRUE(fs::exists(dir / "run.json"));
  EXPECT_TRUE(fs::exists(dir / "reference.csv"));
  EXPECT_FALSE(fs::exists(dir / "run.json.tmp"));
  EXPECT_FALSE(fs::exists(dir / "reference.csv.tmp"));
  std::ifstream in(dir / "run.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["reference_file"], "reference.csv");
  EXPECT_TRUE(j["track"].is_null());
}

}  // namespace
}  // namespace omnisteer::io
