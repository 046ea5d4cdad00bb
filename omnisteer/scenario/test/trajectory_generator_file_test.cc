#include "omnisteer/scenario/trajectory_generator_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "omnisteer/core/units.h"
#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer {
namespace {

std::vector<Problem> SectionProblems(const std::string& text) {
  try {
    (void)ReadTrajectorySectionYaml(text, "scenario.yaml");
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "expected InputError for:\n" << text;
  return {};
}

const Problem* Find(const std::vector<Problem>& problems, const std::string& key_path) {
  for (const Problem& p : problems) {
    if (p.key_path == key_path) return &p;
  }
  return nullptr;
}

TEST(TrajectoryGeneratorFileTest, ReadsAnIsoGeneratorWithItsKeys) {
  const TrajectorySection s = ReadTrajectorySectionYaml(
      "vehicle: {ignored: here}\n"
      "trajectory:\n"
      "  generator: iso3888_2\n"
      "  vehicle_width: 1.1\n"
      "  speed_kmh: 27\n"
      "  time_step: 0.01\n",
      "scenario.yaml");
  EXPECT_EQ(s.generator, "iso3888_2");
  EXPECT_EQ(s.spec.form, TrajectoryForm::kPieces);
  EXPECT_EQ(s.spec.body_mode, BodyMode::kRobot);
  EXPECT_EQ(s.spec.time_step, 0.01);
  EXPECT_EQ(s.spec.file, "scenario.yaml");
  ASSERT_TRUE(s.iso3888_track.has_value());
  EXPECT_NEAR(s.iso3888_track->lane_width[0], 1.46, 1e-12);
  EXPECT_NEAR(s.iso3888_track->lane_centre_y[1], 2.78, 1e-12);
  EXPECT_NEAR(s.spec.pieces[2].speed, 27.0 / 3.6, 1e-12);
}

TEST(TrajectoryGeneratorFileTest, ModeOverridesTheGeneratorDefault) {
  const TrajectorySection s = ReadTrajectorySectionYaml(
      "trajectory: {generator: corner, mode: robot, replacement: none, leg_length: 20}\n",
      "scenario.yaml");
  EXPECT_EQ(s.spec.body_mode, BodyMode::kRobot);
  ASSERT_EQ(s.spec.waypoints.size(), 5u);
  EXPECT_EQ(s.spec.waypoints[2].position_W, Vector2(20.0, 0.0));
  EXPECT_FALSE(s.iso3888_track.has_value());
}

TEST(TrajectoryGeneratorFileTest, BodyTurnDefaultsToWaypointMode) {
  const TrajectorySection s = ReadTrajectorySectionYaml(
      "trajectory: {generator: clothoid_half_circle, body_turn: full}\n", "scenario.yaml");
  EXPECT_EQ(s.spec.body_mode, BodyMode::kWaypoints);
  // exit straight: β = π − 2π
  EXPECT_NEAR(s.spec.pieces.back().beta, -kPi, 1e-9);
}

TEST(TrajectoryGeneratorFileTest, ReadsSCurveArcs) {
  const TrajectorySection s = ReadTrajectorySectionYaml(
      "trajectory:\n"
      "  generator: s_curve\n"
      "  speed_kmh: 18\n"
      "  arcs:\n"
      "    - {radius: 10, angle_deg: 45}\n"
      "    - {radius: 20, angle_deg: -45}\n",
      "scenario.yaml");
  const ReferenceTable table = BuildReference(s.spec);
  ASSERT_EQ(table.segments().size(), 4u);
  EXPECT_NEAR(table.segments()[1].piece.curvature_start, 0.1, 1e-15);
  EXPECT_NEAR(table.segments()[2].piece.curvature_start, -0.05, 1e-15);
  EXPECT_NEAR(table.segments()[1].piece.length, 10.0 * kPi / 4.0, 1e-12);
}

TEST(TrajectoryGeneratorFileTest, ReadsTheWaypointFormsWithPrefixedKeys) {
  const TrajectorySection s = ReadTrajectorySectionYaml(
      "trajectory:\n"
      "  mode: car\n"
      "  waypoints:\n"
      "    - {x: 0, y: 0, v: 1}\n"
      "    - {x: 10, y: 0, v: 1}\n",
      "scenario.yaml");
  EXPECT_TRUE(s.generator.empty());
  EXPECT_EQ(s.spec.body_mode, BodyMode::kCar);
  ASSERT_EQ(s.spec.waypoints.size(), 2u);
  EXPECT_EQ(s.spec.waypoints[1].source.key_path, "trajectory.waypoints[1]");
}

TEST(TrajectoryGeneratorFileTest, ReportsEveryProblemOfAWaypointSectionWithPaths) {
  const std::vector<Problem> p = SectionProblems(
      "trajectory:\n"
      "  time_step: -1\n"
      "  colour: red\n"
      "  waypoints:\n"
      "    - {x: 0, y: 0, v: 1}\n"
      "    - {x: 10, y: zero, v: 1}\n");
  ASSERT_EQ(p.size(), 3u);
  const Problem* dt = Find(p, "trajectory.time_step");
  ASSERT_NE(dt, nullptr);
  EXPECT_EQ(dt->line, 2);
  const Problem* unknown = Find(p, "trajectory.colour");
  ASSERT_NE(unknown, nullptr);
  EXPECT_EQ(unknown->line, 3);
  EXPECT_NE(unknown->message.find("generator"), std::string::npos) << unknown->message;
  const Problem* y = Find(p, "trajectory.waypoints[1].y");
  ASSERT_NE(y, nullptr);
  EXPECT_EQ(y->line, 6);
}

TEST(TrajectoryGeneratorFileTest, ReportsEveryProblemOfAGeneratorAtOnce) {
  const std::vector<Problem> p = SectionProblems(
      "trajectory:\n"
      "  generator: clothoid_half_circle\n"
      "  speed_kmh: -50\n"
      "  radius: 0\n"
      "  body_turn: half\n"
      "  spead: 3\n"
      "  mode: sideways\n"
      "  turn: up\n");
  ASSERT_EQ(p.size(), 6u);
  for (const Problem& q : p) EXPECT_EQ(q.file, "scenario.yaml");
  const Problem* speed = Find(p, "trajectory.speed_kmh");
  ASSERT_NE(speed, nullptr);
  EXPECT_EQ(speed->line, 3);
  EXPECT_EQ(speed->message, "found -50, expected > 0 and <= 360 (100 m/s)");
  const Problem* radius = Find(p, "trajectory.radius");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->line, 4);
  const Problem* turn = Find(p, "trajectory.body_turn");
  ASSERT_NE(turn, nullptr);
  EXPECT_EQ(turn->line, 5);
  EXPECT_NE(turn->message.find("expected one of: none, full, three_quarter"), std::string::npos);
  const Problem* unknown = Find(p, "trajectory.spead");
  ASSERT_NE(unknown, nullptr);
  EXPECT_EQ(unknown->line, 6);
  EXPECT_NE(unknown->message.find("speed_kmh"), std::string::npos) << unknown->message;
  ASSERT_NE(Find(p, "trajectory.mode"), nullptr);
  ASSERT_NE(Find(p, "trajectory.turn"), nullptr);
}

TEST(TrajectoryGeneratorFileTest, ReportsNestedGeneratorProblems) {
  const std::vector<Problem> p = SectionProblems(
      "trajectory:\n"
      "  generator: s_curve\n"
      "  arcs:\n"
      "    - {radius: 10, angle_deg: 90}\n"
      "    - {radius: -3, angle_deg: 0}\n"
      "    - {radius: 5}\n");
  ASSERT_EQ(p.size(), 3u);
  const Problem* radius = Find(p, "trajectory.arcs[1].radius");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->line, 5);
  EXPECT_NE(Find(p, "trajectory.arcs[1].angle_deg"), nullptr);
  const Problem* missing = Find(p, "trajectory.arcs[2].angle_deg");
  ASSERT_NE(missing, nullptr);
  EXPECT_EQ(missing->line, 6);
}

TEST(TrajectoryGeneratorFileTest, RejectsUnknownGeneratorsAndSectionLengths) {
  std::vector<Problem> p = SectionProblems("trajectory: {generator: slalom}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "trajectory.generator");
  EXPECT_NE(p[0].message.find("iso3888_2"), std::string::npos) << p[0].message;
  p = SectionProblems("trajectory: {generator: iso3888_2, section_lengths: [12, 13.5, 11]}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "trajectory.section_lengths");
  p = SectionProblems("other: 1\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "trajectory");
}

}  // namespace
}  // namespace omnisteer
