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
