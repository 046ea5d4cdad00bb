#include "omnisteer/scenario/trajectory_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "omnisteer/trajectory/reference_builder.h"

namespace omnisteer {
namespace {

// the problems of a file that must fail
std::vector<Problem> Problems(const std::string& text) {
  try {
    (void)ReadTrajectoryYaml(text, "route.yaml");
  } catch (const InputError& e) {
    return e.problems();
  }
  ADD_FAILURE() << "expected InputError for:\n" << text;
  return {};
}

// exactly one problem, at `line`, with `key_path` and a message containing `text`
void ExpectOneProblem(const std::string& yaml, int line, const std::string& key_path,
                      const std::string& text) {
  const std::vector<Problem> p = Problems(yaml);
  ASSERT_EQ(p.size(), 1u) << yaml;
  EXPECT_EQ(p[0].file, "route.yaml");
  EXPECT_EQ(p[0].line, line) << p[0].ToString();
  EXPECT_EQ(p[0].key_path, key_path) << p[0].ToString();
  EXPECT_NE(p[0].message.find(text), std::string::npos) << p[0].ToString();
}

// `polar:` without `points:` is a problem at the key (it used to be yaml-cpp's "invalid node",
// exit 1 and no line).
TEST(TrajectoryFileTest, PolarWithoutPointsNamesTheMissingKey) {
  const std::vector<Problem> p = Problems("polar:\n  start: {x: 0, y: 0, v: 1}\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].line, 2) << p[0].ToString();
  EXPECT_EQ(p[0].key_path, "polar.points") << p[0].ToString();
  EXPECT_NE(p[0].message.find("required key is missing (expected a list of points)"),
            std::string::npos)
      << p[0].ToString();
}

TEST(TrajectoryFileTest, ReadsTheCartesianForm) {
  const TrajectorySpec spec = ReadTrajectoryYaml(
      "waypoints:\n"
      "  - {x: 0,  y: 0,  v: 2.0, beta_deg: 0}\n"
      "  - {x: 10, y: 10, v: 2.0}\n"
      "  - {x: 20, y: 0,  v: 1.5, beta_deg: -90, shape: line}\n",
      "route.yaml");
  EXPECT_EQ(spec.form, TrajectoryForm::kWaypoints);
  EXPECT_EQ(spec.time_step, 0.005);
  EXPECT_EQ(spec.lateral_acceleration_limit_g, 0.5);
  ASSERT_EQ(spec.waypoints.size(), 3u);
  EXPECT_EQ(spec.waypoints[1].position_W, Vector2(10.0, 10.0));
  EXPECT_EQ(spec.waypoints[1].beta, 0.0);
  EXPECT_EQ(spec.waypoints[1].shape, SegmentShape::kAuto);
  EXPECT_EQ(spec.waypoints[2].speed, 1.5);
  EXPECT_NEAR(spec.waypoints[2].beta, -kPi / 2.0, 1e-15);
  EXPECT_EQ(spec.waypoints[2].shape, SegmentShape::kLine);
  EXPECT_EQ(spec.waypoints[2].source.line, 4);
}

TEST(TrajectoryFileTest, ReadsTopLevelSettings) {
  const TrajectorySpec spec = ReadTrajectoryYaml(
      "time_step: 0.01\nlateral_acceleration_limit_g: 0.3\n"
      "waypoints: [{x: 0, y: 0, v: 1}, {x: 1, y: 0, v: 1}]\n",
      "route.yaml");
  EXPECT_EQ(spec.time_step, 0.01);
  EXPECT_EQ(spec.lateral_acceleration_limit_g, 0.3);
}

TEST(TrajectoryFileTest, ReadsThePieceForm) {
  const TrajectorySpec spec = ReadTrajectoryYaml(
      "start: {x: 1, y: 2, heading_deg: 90, v: 0.5}\n"
      "pieces:\n"
      "  - {line: 20, v: 13.9}\n"
      "  - {clothoid: 15, curvature_end: 0.025, v: 13.9}\n"
      "  - {arc_deg: 120, v: 13.9}\n"
      "  - {arc_deg: -30, radius: 50, v: 13.9}\n"
      "  - {arc: 5, v: 13.9, beta_deg: 10}\n",
      "route.yaml");
  EXPECT_EQ(spec.form, TrajectoryForm::kPieces);
  EXPECT_NEAR(spec.start.heading, kPi / 2.0, 1e-15);
  ASSERT_EQ(spec.pieces.size(), 5u);
  EXPECT_EQ(spec.pieces[1].kind, PieceSpecKind::kClothoid);
  EXPECT_EQ(spec.pieces[1].curvature_end, 0.025);
  EXPECT_TRUE(spec.pieces[2].has_angle);
  EXPECT_FALSE(spec.pieces[2].has_curvature);
  EXPECT_NEAR(spec.pieces[3].curvature, -0.02, 1e-15);
  EXPECT_EQ(spec.pieces[4].length, 5.0);
  const ReferenceTable table = BuildReference(spec);
  // 20 + 15 + 120°/0.025 + 30°·50 + 5 metres
  EXPECT_NEAR(table.length(), 20.0 + 15.0 + DegToRad(120.0) / 0.025 + DegToRad(30.0) * 50.0 + 5.0,
              1e-9);
}

TEST(TrajectoryFileTest, PolarFormEqualsTheCartesianFile) {
  // start (0, 0); 10 m at 0°, 10 m at 90°, then 10·√2 m at 135° → (10, 0), (10, 10), (0, 20)
  const TrajectorySpec polar = ReadTrajectoryYaml(
      "polar:\n"
      "  start: {x: 0, y: 0, v: 0.5, beta_deg: 5}\n"
      "  points:\n"
      "    - {distance: 10, direction_deg: 0, v: 2.0}\n"
      "    - {distance: 10, direction_deg: 90, v: 2.0, shape: line}\n"
      "    - {distance: 14.142135623730951, direction_deg: 135, v: 1.0, beta_deg: 30}\n",
      "polar.yaml");
  const TrajectorySpec cartesian = ReadTrajectoryYaml(
      "waypoints:\n"
      "  - {x: 0, y: 0, v: 0.5, beta_deg: 5}\n"
      "  - {x: 10, y: 0, v: 2.0}\n"
      "  - {x: 10, y: 10, v: 2.0, shape: line}\n"
      "  - {x: 0, y: 20, v: 1.0, beta_deg: 30}\n",
      "cartesian.yaml");
  const ReferenceTable a = BuildReference(polar);
  const ReferenceTable b = BuildReference(cartesian);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.segments()[2].piece.kind, PieceKind::kArc);
  for (std::size_t k = 0; k < a.size(); ++k) {
    const ReferenceRow& p = a.rows()[k];
    const ReferenceRow& q = b.rows()[k];
    EXPECT_NEAR(p.x, q.x, 1e-12);
    EXPECT_NEAR(p.y, q.y, 1e-12);
    EXPECT_NEAR(p.s, q.s, 1e-11);
    EXPECT_NEAR(p.t, q.t, 1e-11);
    EXPECT_NEAR(p.beta, q.beta, 1e-12);
    EXPECT_NEAR(p.curvature, q.curvature, 1e-12);
    EXPECT_EQ(p.user_point, q.user_point);
  }
}

TEST(TrajectoryFileTest, MalformedYamlNamesTheLine) {
  ExpectOneProblem("waypoints:\n  - {x: 0, y: 0, v: 1\n  - {x: 1, y: 0, v: 1}\n", 3, "",
                   "not valid YAML");
}

TEST(TrajectoryFileTest, MissingKey) {
  ExpectOneProblem("waypoints:\n  - {x: 0, y: 0, v: 1}\n  - {x: 1, y: 0}\n", 3, "waypoints[1].v",
                   "required key is missing");
}

TEST(TrajectoryFileTest, NonFiniteNumber) {
  ExpectOneProblem("waypoints:\n  - {x: .inf, y: 0, v: 1}\n  - {x: 1, y: 0, v: 1}\n", 2,
                   "waypoints[0].x", "finite");
}

TEST(TrajectoryFileTest, NotANumber) {
  ExpectOneProblem("waypoints:\n  - {x: 0, y: zero, v: 1}\n  - {x: 1, y: 0, v: 1}\n", 2,
                   "waypoints[0].y", "expected a number");
}

TEST(TrajectoryFileTest, OutOfRangeNumbers) {
  ExpectOneProblem("waypoints:\n  - {x: 0, y: 0, v: -1}\n  - {x: 1, y: 0, v: 1}\n", 2,
                   "waypoints[0].v", ">= 0");
  ExpectOneProblem("time_step: 0\nwaypoints:\n  - {x: 0, y: 0, v: 1}\n  - {x: 1, y: 0, v: 1}\n", 1,
                   "time_step", "> 0");
  ExpectOneProblem("waypoints:\n  - {x: 0, y: 0, v: 1, beta_deg: 1000}\n  - {x: 1, y: 0, v: 1}\n",
                   2, "waypoints[0].beta_deg", "<= 720");
}

TEST(TrajectoryFileTest, UnknownKeys) {
  ExpectOneProblem("waypoints:\n  - {x: 0, y: 0, z: 3, v: 1}\n  - {x: 1, y: 0, v: 1}\n", 2,
                   "waypoints[0].z", "unknown key");
  ExpectOneProblem(
      "waypoint_list: []\nwaypoints:\n  - {x: 0, y: 0, v: 1}\n  - {x: 1, y: 0, v: 1}\n", 1,
      "waypoint_list", "unknown key");
}

TEST(TrajectoryFileTest, UnknownShape) {
  ExpectOneProblem("waypoints:\n  - {x: 0, y: 0, v: 1}\n  - {x: 1, y: 0, v: 1, shape: curve}\n", 3,
                   "waypoints[1].shape", "expected one of: auto, line, arc");
}

TEST(TrajectoryFileTest, DuplicateConsecutiveWaypoints) {
  ExpectOneProblem(
      "waypoints:\n  - {x: 0, y: 0, v: 1}\n  - {x: 5, y: 0, v: 1}\n  - {x: 5, y: 0, v: 1}\n", 4,
      "waypoints[2]", "coincides with waypoint 1");
}

TEST(TrajectoryFileTest, ZeroSpeedAtAnInteriorPoint) {
  ExpectOneProblem(
      "waypoints:\n  - {x: 0, y: 0, v: 1}\n  - {x: 5, y: 0, v: 0}\n  - {x: 9, y: 0, v: 1}\n", 3,
      "waypoints[1].v", "interior");
}

TEST(TrajectoryFileTest, SegmentWithoutMotion) {
  ExpectOneProblem("waypoints:\n  - {x: 0, y: 0, v: 0}\n  - {x: 5, y: 0, v: 0}\n", 3,
                   "waypoints[1].v", "zero speed at both ends");
}

TEST(TrajectoryFileTest, FewerThanTwoWaypoints) {
  ExpectOneProblem("waypoints:\n  - {x: 0, y: 0, v: 1}\n", 0, "waypoints", "at least 2");
}

TEST(TrajectoryFileTest, ArcIntoWaypointOneNeedsAThirdPoint) {
  ExpectOneProblem("waypoints:\n  - {x: 0, y: 0, v: 1}\n  - {x: 5, y: 0, v: 1, shape: arc}\n", 3,
                   "waypoints[1].shape",
                   "'arc' into waypoint 1 needs a waypoint 2 (the first segment is the arc of the "
                   "circle through waypoints 0, 1 and 2); found 2 waypoints");
}

TEST(TrajectoryFileTest, ArcIntoWaypointOneThroughCollinearPoints) {
  ExpectOneProblem(
      "waypoints:\n  - {x: 0, y: 0, v: 1}\n  - {x: 5, y: 0, v: 1, shape: arc}\n"
      "  - {x: 9, y: 0, v: 1}\n",
      3, "waypoints[1].shape", "waypoints 0, 1 and 2 are collinear");
}

// A waypoint without a coordinate on an arc is the one problem of its missing key: the arc's
// circle is not built through the unknown point (the internal check of ArcOnCircle aborted the
// program on its NaN radius; a fuzzing finding, fuzz/regressions/trajectory_file/).
TEST(TrajectoryFileTest, ArcThroughAWaypointWithoutACoordinate) {
  ExpectOneProblem(
      "waypoints:\n  - {x: 0, y: 0, v: 2}\n  - {x: 10, y: 10, v: 2}\n  - {x: 30, v: 2, shape: "
      "arc}\n",
      4, "waypoints[2].y", "missing");
  ExpectOneProblem(
      "waypoints:\n  - {x: 0, y: 0, v: 2}\n  - {x: 10, y: 10, v: 2, shape: arc}\n  - {y: 0, v: "
      "2}\n",
      4, "waypoints[2].x", "missing");
}

TEST(TrajectoryFileTest, CollinearArcNamesTheIndices) {
  ExpectOneProblem(
      "waypoints:\n  - {x: 0, y: 0, v: 1}\n  - {x: 5, y: 0, v: 1}\n"
      "  - {x: 9, y: 0, v: 1, shape: arc}\n",
      4, "waypoints[2].shape", "waypoints 0, 1 and 2 are collinear");
}

TEST(TrajectoryFileTest, NoFormOrTwoForms) {
  ExpectOneProblem("time_step: 0.01\n", 1, "", "expected one of 'waypoints', 'polar'");
  ExpectOneProblem(
      "waypoints: [{x: 0, y: 0, v: 1}, {x: 1, y: 0, v: 1}]\n"
      "polar: {start: {x: 0, y: 0, v: 1}, points: [{distance: 1, direction_deg: 0, v: 1}]}\n",
      1, "", "more than one");
}

TEST(TrajectoryFileTest, PolarProblems) {
  ExpectOneProblem(
      "polar:\n  start: {x: 0, y: 0, v: 1}\n  points:\n    - {distance: 0, direction_deg: 0, v: "
      "1}\n",
      4, "polar.points[0].distance", "> 0");
}

TEST(TrajectoryFileTest, PieceProblems) {
  const std::vector<Problem> p = Problems(
      "start: {x: 0, y: 0, v: 1}\n"
      "pieces:\n"
      "  - {line: 10, arc: 5, v: 1}\n"
      "  - {clothoid: 10, v: 1}\n"
      "  - {line: 10, curvature_end: 0.1, v: 1}\n"
      "  - {arc: 10, v: 1}\n");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].line, 3);
  EXPECT_NE(p[0].message.find("exactly one of"), std::string::npos);
  EXPECT_EQ(p[1].key_path, "pieces[1].curvature_end");
  EXPECT_EQ(p[2].key_path, "pieces[2].curvature_end");
  // the arc after a straight has no curvature: found by the geometry check
  EXPECT_EQ(p[3].key_path, "pieces[3]");
  EXPECT_EQ(p[3].line, 6);
  EXPECT_NE(p[3].message.find("zero curvature"), std::string::npos);
}

TEST(TrajectoryFileTest, RadiusOfAnArcPiece) {
  // {arc_deg: 90, radius: 8} after a line is a quarter circle to the left, κ = 1/8, b = 4π; the
  // sign of arc_deg turns it right: from (10, 0) heading 0 the left turn ends at (18, 8) heading
  // 90°, the right turn at (18, −8) heading −90°
  for (const double sign : {1.0, -1.0}) {
    const TrajectorySpec spec =
        ReadTrajectoryYaml(std::string("start: {x: 0, y: 0, heading_deg: 0, v: 2}\n"
                                       "pieces:\n"
                                       "  - {line: 10, v: 2}\n"
                                       "  - {arc_deg: ") +
                               (sign > 0.0 ? "90" : "-90") + ", radius: 8, v: 2}\n",
                           "route.yaml");
    ASSERT_EQ(spec.pieces.size(), 2u);
    EXPECT_TRUE(spec.pieces[1].has_curvature);
    EXPECT_EQ(spec.pieces[1].curvature, sign * 0.125);
    const ReferenceTable table = BuildReference(spec);
    EXPECT_NEAR(table.segments()[1].piece.length, 4.0 * kPi, 1e-14);
    const ReferenceRow& end = table.rows()[table.user_rows()[2]];
    EXPECT_NEAR(end.x, 18.0, 1e-12);
    EXPECT_NEAR(end.y, sign * 8.0, 1e-12);
    EXPECT_NEAR(end.ty, sign, 1e-15);
  }
}

TEST(TrajectoryFileTest, RadiusProblems) {
  // a radius with a length-given arc, a radius of 0 or below, a radius on a line or a clothoid
  const std::vector<Problem> p = Problems(
      "start: {x: 0, y: 0, v: 1}\n"
      "pieces:\n"
      "  - {arc_deg: 90, radius: 0, v: 1}\n"
      "  - {arc_deg: 90, radius: -8, v: 1}\n"
      "  - {arc: 12, radius: 8, v: 1}\n"
      "  - {line: 5, radius: 8, v: 1}\n"
      "  - {clothoid: 5, curvature_end: 0.1, radius: 8, v: 1}\n");
  const auto find = [&p](const std::string& key) -> const Problem* {
    for (const Problem& q : p) {
      if (q.key_path == key) return &q;
    }
    return nullptr;
  };
  const Problem* zero = find("pieces[0].radius");
  ASSERT_NE(zero, nullptr);
  EXPECT_EQ(zero->line, 3);
  EXPECT_NE(zero->message.find("found 0"), std::string::npos) << zero->ToString();
  const Problem* negative = find("pieces[1].radius");
  ASSERT_NE(negative, nullptr);
  EXPECT_NE(negative->message.find("found -8"), std::string::npos) << negative->ToString();
  const Problem* with_arc = find("pieces[2].radius");
  ASSERT_NE(with_arc, nullptr);
  EXPECT_EQ(with_arc->line, 5);
  EXPECT_EQ(with_arc->message, "a radius needs arc_deg (its sign gives the direction), not arc");
  for (const char* key : {"pieces[3].radius", "pieces[4].radius"}) {
    const Problem* q = find(key);
    ASSERT_NE(q, nullptr) << key;
    EXPECT_EQ(q->message,
              "applies to an arc_deg piece only (a line has no curvature, a clothoid ends at "
              "curvature_end)")
        << key;
  }
}

TEST(TrajectoryFileTest, AllProblemsOfAFileAtOnce) {
  // three defects: a missing y, an unknown key, a zero interior speed
  const std::vector<Problem> p = Problems(
      "waypoints:\n"
      "  - {x: 0, v: 1}\n"
      "  - {x: 5, y: 0, v: 0, colour: red}\n"
      "  - {x: 9, y: 0, v: 1}\n");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].ToString().substr(0, 15), "route.yaml:2:5:");
  EXPECT_EQ(p[0].key_path, "waypoints[0].y");
  EXPECT_EQ(p[1].key_path, "waypoints[1].colour");
  EXPECT_EQ(p[1].line, 3);
  EXPECT_EQ(p[2].key_path, "waypoints[1].v");
  EXPECT_EQ(p[2].line, 3);
}

TEST(TrajectoryFileTest, MissingFile) {
  EXPECT_THROW((void)ReadTrajectoryFile("no/such/route.yaml"), InputError);
}

}  // namespace
}  // namespace omnisteer
