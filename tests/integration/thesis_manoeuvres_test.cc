// Every closed-loop manoeuvre of thesis §4.4 shipped in scenarios/thesis/, run end to end
// (vehicle model + motion controller) with its engineering outcome asserted. The bands and why
// they were chosen are in docs/closed_loop.md ("Bands of the integration tests"). ManoeuvreRun from the
// project root.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "omnisteer/core/units.h"
#include "omnisteer/sim/closed_loop_run.h"
#include "omnisteer/sim/scenario_file.h"

namespace omnisteer {
namespace {

// What the tests look at in the time series, every recorded sample.
struct Sample {
  double t = 0.0;
  double yaw = 0.0;
  double speed = 0.0;
  std::array<double, 4> fz{};
  std::array<double, 4> delta{};
  std::array<double, 4> delta_target{};
};

class Keep final : public sim::Recorder {
 public:
  void Begin(const plant::VehicleParams&, sim::RunKind) override {}
  void Record(const sim::RunSample& s) override {
    Sample k;
    k.t = s.t;
    k.yaw = s.plant->pose.theta;
    k.speed = s.plant->speed;
    for (std::size_t i = 0; i < 4; ++i) {
      k.fz[i] = s.plant->wheels[i].fz;
      k.delta[i] = s.plant->wheels[i].steer_angle;
      k.delta_target[i] = s.controller->wheels[i].steer_target;
    }
    samples.push_back(k);
  }
  void End() override {}
  std::vector<Sample> samples;
};

struct ManoeuvreRun {
  sim::ScenarioSpec spec;
  sim::ClosedLoopSummary summary;
  std::vector<Sample> samples;
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs a shipped scenario; `edit` (optional) is inserted after its `plant_step:` line, e.g. a
// `vehicle:` override, and `replace` (optional) swaps one piece of text of the file for another,
// so that the variant is the shipped file plus exactly that change.
ManoeuvreRun RunThesis(const std::string& name, const std::string& edit = "",
                       const std::pair<std::string, std::string>& replace = {}) {
  const std::string path = "scenarios/thesis/" + name + ".yaml";
  std::string text = ReadText(path);
  if (!replace.first.empty()) {
    const std::size_t at = text.find(replace.first);
    EXPECT_NE(at, std::string::npos) << path << ": " << replace.first;
    if (at != std::string::npos) text.replace(at, replace.first.size(), replace.second);
  }
  if (!edit.empty()) {
    const std::size_t at = text.find("\nplant_step:");
    EXPECT_NE(at, std::string::npos) << path;
    const std::size_t eol = text.find('\n', at + 1);
    text.insert(eol + 1, edit + "\n");
  }
  ManoeuvreRun run;
  run.spec = sim::ReadScenarioYaml(text, path, "scenarios/thesis");
  const sim::ClosedLoopSetup setup = sim::MakeClosedLoopScenario(run.spec);
  Keep keep;
  run.summary = sim::RunClosedLoop(setup, &keep);
  run.samples = std::move(keep.samples);
  return run;
}

bool AnyFault(const sim::ClosedLoopSummary& s) {
  for (const motion_control::MonitorEvent& e : s.monitor_events) {
    if (e.fault) return true;
  }
  return false;
}

// smallest load of the front (fl, fr) or rear (rl, rr) wheels over [t0, t1]
double MinAxleLoad(const ManoeuvreRun& run, bool front, double t0 = 0.0, double t1 = 1e9) {
  double m = 1e9;
  for (const Sample& s : run.samples) {
    if (s.t < t0 || s.t > t1) continue;
    m = std::min(m, front ? std::min(s.fz[0], s.fz[1]) : std::min(s.fz[2], s.fz[3]));
  }
  return m;
}

// static wheel loads of the thesis robot: m·g·(x_other/L)/2, CoG 0.5021 m behind the front axle
constexpr double kStaticFront = 296.09 * 9.80665 * (0.4979 / 1.0) / 2.0;  // ≈ 723 N
constexpr double kStaticRear = 296.09 * 9.80665 * (0.5021 / 1.0) / 2.0;   // ≈ 729 N

void ExpectGoalWithoutFault(const ManoeuvreRun& r) {
  EXPECT_EQ(r.summary.termination, sim::Termination::kGoalReached)
      << r.summary.termination_detail;
  EXPECT_FALSE(AnyFault(r.summary));
  EXPECT_LE(r.summary.final_position_error_m, r.spec.closed_loop->goal_tolerance + 1e-9);
  EXPECT_LE(r.summary.run.max_abs_steering_torque_nm, 60.0 + 1e-9);
}

// --- §4.4.1 steering-angle step ----------------------------------------------------------

TEST(ThesisManoeuvresTest, SteeringStepFollowsWithoutOvershootBeyondFivePercent) {
  const ManoeuvreRun r = RunThesis("steering_step");
  EXPECT_EQ(r.summary.termination, sim::Termination::kDuration);
  EXPECT_FALSE(AnyFault(r.summary));
  EXPECT_FALSE(r.summary.tracking);  // a commanded twist: no reference to track
  const double step = DegToRad(10.0);
  for (std::size_t i = 0; i < 4; ++i) {
    double peak = -1e9, t90 = -1.0, final_angle = 0.0;
    for (const Sample& s : r.samples) {
      if (s.t < 5.0) {
        EXPECT_LT(std::abs(s.delta[i]), DegToRad(0.5)) << "before the step, wheel " << i;
        continue;
      }
      peak = std::max(peak, s.delta[i]);
      if (t90 < 0.0 && s.delta[i] > 0.9 * step) t90 = s.t - 5.0;
      final_angle = s.delta[i];
    }
    // robot mode: every wheel at the step's angle; the PT1 (0.05 s) and the super-twisting loop
    // reach 90 % within 0.5 s and overshoot by a few per cent at most
    EXPECT_GT(t90, 0.0) << i;
    EXPECT_LT(t90, 0.5) << i;
    EXPECT_LT(peak, 1.05 * step) << i;
    EXPECT_NEAR(final_angle, step, DegToRad(0.2)) << i;
  }
  // the robot kept its speed and yaw through the step (robot mode: crab, no rotation)
  EXPECT_NEAR(r.samples.back().speed, 10.0 / 3.6, 0.3);
  EXPECT_LT(std::abs(r.samples.back().yaw), DegToRad(1.0));
}

// --- §4.4.2 wheel-speed step, filtered and unfiltered ------------------------------------

TEST(ThesisManoeuvresTest, UnfilteredWheelSpeedStepUnloadsTheFrontFarMoreThanFiltered) {
  const ManoeuvreRun filtered = RunThesis("wheel_speed_step_filtered");
  const ManoeuvreRun unfiltered = RunThesis("wheel_speed_step_unfiltered");
  for (const ManoeuvreRun* r : {&filtered, &unfiltered}) {
    EXPECT_EQ(r->summary.termination, sim::Termination::kDuration);
    EXPECT_FALSE(AnyFault(r->summary));
    EXPECT_NEAR(r->samples.back().speed, 30.0 / 3.6, 0.5);  // both get to 30 km/h
  }
  // unfiltered: every motor at its limit at once, the body pitches on the tyres and the front
  // wheels unload to a fifth of their static load (the thesis's ADAMS model lifted them; with
  // the thesis's CoG height of 0.254 m this model does not, see the raised-CoG test below)
  EXPECT_LT(MinAxleLoad(unfiltered, true), 0.25 * kStaticFront);
  EXPECT_GT(unfiltered.summary.run.max_abs_slip_ratio_front, 0.3);  // the light wheels spin
  // filtered: no saturation, the front keeps more than half of its load
  EXPECT_GT(MinAxleLoad(filtered, true), 0.55 * kStaticFront);
  EXPECT_LT(filtered.summary.run.max_abs_slip_ratio_front, 0.1);
  EXPECT_EQ(filtered.summary.run.wheel_lift_time_s, 0.0);
}

TEST(ThesisManoeuvresTest, WithARaisedCogTheUnfilteredStepLiftsTheFrontAndTheFilteredDoesNot) {
  const std::string high_cog = "vehicle: {cog_height: 0.38}";
  const ManoeuvreRun filtered = RunThesis("wheel_speed_step_filtered", high_cog);
  const ManoeuvreRun unfiltered = RunThesis("wheel_speed_step_unfiltered", high_cog);
  EXPECT_GT(unfiltered.summary.run.wheel_lift_time_s, 0.0);
  EXPECT_EQ(unfiltered.summary.run.first_lift_wheel.substr(0, 1), "f");  // a front wheel
  EXPECT_EQ(filtered.summary.run.wheel_lift_time_s, 0.0);
}

// --- §4.4.3 corner ---------------------------------------------------------------------------

TEST(ThesisManoeuvresTest, CornerCarModeOnTheQuarterCircleTurnsTheBodyBy90Degrees) {
  const ManoeuvreRun r = RunThesis("corner_car");
  ExpectGoalWithoutFault(r);
  EXPECT_LT(r.summary.max_abs_cross_track_error_m, 0.10);
  EXPECT_NEAR(r.samples.back().yaw, -kPi / 2.0, DegToRad(2.0));  // right turn, car mode
  EXPECT_LT(r.summary.max_abs_body_angle_error_rad, 0.2);
}

TEST(ThesisManoeuvresTest, CornerRobotModeKeepsTheYawAndCutsTheKinkBriefly) {
  const ManoeuvreRun r = RunThesis("corner_robot");
  ExpectGoalWithoutFault(r);
  EXPECT_LT(r.summary.max_abs_cross_track_error_m, 0.8);
  EXPECT_LT(r.summary.rms_cross_track_error_m, 0.1);
  EXPECT_LT(std::abs(r.samples.back().yaw), DegToRad(1.0));
  EXPECT_LT(r.summary.max_abs_body_angle_error_rad, 0.03);
}

// --- §4.4.4 μ-split braking ------------------------------------------------------------------

// The reference brakes at the thesis's 0.7 g; the robot brakes each wheel at its own friction
// (the drive allocation's friction estimate) and keeps its body within a few degrees.
TEST(ThesisManoeuvresTest, MuSplitBrakingStopsWithTheBodyBackNearItsStartAngle) {
  const ManoeuvreRun r = RunThesis("mu_split_braking");
  ExpectGoalWithoutFault(r);
  EXPECT_LT(r.samples.back().speed, 0.05);
  EXPECT_LT(std::abs(r.samples.back().yaw), DegToRad(1.0));  // 0.02°
  double max_yaw = 0.0;
  for (const auto& sample : r.samples) max_yaw = std::max(max_yaw, std::abs(sample.yaw));
  EXPECT_LT(max_yaw, DegToRad(10.0));  // 7.4° while braking (86° with the thesis's loops)
  EXPECT_LT(r.summary.max_abs_body_angle_error_rad, 0.15);
  EXPECT_LT(r.summary.run.min_longitudinal_acceleration_g, -0.6);  // it did brake hard
  EXPECT_LT(r.summary.max_abs_cross_track_error_m, 0.1);
}

// --- §4.4.5 clothoid half circle -------------------------------------------------------------

void ExpectClothoid(const ManoeuvreRun& r) {
  ExpectGoalWithoutFault(r);
  EXPECT_LT(r.summary.max_abs_cross_track_error_m, 0.25);
  EXPECT_LT(r.summary.rms_cross_track_error_m, 0.08);
  EXPECT_GT(r.summary.run.max_lateral_acceleration_g, 0.4);  // the thesis's limit region
  EXPECT_LT(r.summary.run.max_lateral_acceleration_g, 0.6);
  EXPECT_GT(r.summary.run.min_wheel_load_n, 0.0);
  // car mode: the body turned with the half circle
  EXPECT_NEAR(std::abs(WrapToPi(r.samples.back().yaw)), kPi, DegToRad(2.0));
}

TEST(ThesisManoeuvresTest, ClothoidAt50KmhReachesTheGoal) { ExpectClothoid(RunThesis("clothoid")); }

TEST(ThesisManoeuvresTest, ClothoidWithAccelerationInTheCurveReachesTheGoal) {
  ExpectClothoid(RunThesis("clothoid_accelerate"));
}

TEST(ThesisManoeuvresTest, ClothoidWithBrakingInTheCurveReachesTheGoal) {
  ExpectClothoid(RunThesis("clothoid_brake"));
}

TEST(ThesisManoeuvresTest, ClothoidWithAThreeQuarterBodyTurnEndsTurnedBy270Degrees) {
  const ManoeuvreRun r = RunThesis("clothoid_three_quarter_turn");
  ExpectGoalWithoutFault(r);
  EXPECT_LT(r.summary.max_abs_cross_track_error_m, 0.2);
  // path heading π at the goal, β = the turn: yaw = π − 270° ≡ −90°
  EXPECT_NEAR(WrapToPi(r.samples.back().yaw), -kPi / 2.0, DegToRad(2.0));
}

// A full body turn with ±135° stops makes every wheel flip through 180° while the robot drives
// (docs/closed_loop.md, "Wheel re-orientation"). The shipped file flips diagonal pairs one after
// the other (their sliding forces' yaw moments cancel) with the steering integrals held, and
// feeds the body-angle target's rate forward: the robot reaches the goal turned by 360° (the
// target turns by 2π and the error stays under 0.35 rad, so the yaw turned with it), and it
// does so from 25 to 35 km/h, not only at the file's 30.
TEST(ThesisManoeuvresTest, ClothoidWithAFullBodyTurnGetsThroughTheWheelFlips) {
  for (const char* speed : {"speed_kmh: 30", "speed_kmh: 25", "speed_kmh: 35"}) {
    SCOPED_TRACE(speed);
    const ManoeuvreRun r = RunThesis("clothoid_full_turn", "", {"speed_kmh: 30", speed});
    ExpectGoalWithoutFault(r);
    EXPECT_LT(r.summary.max_abs_cross_track_error_m, 0.3);
    EXPECT_LT(r.summary.max_abs_body_angle_error_rad, 0.35);  // the monitor's bound is 0.5
    EXPECT_NEAR(WrapToPi(r.samples.back().yaw), 0.0, DegToRad(2.0));  // 2π ≡ 0
  }
}

// --- §4.4.6 S-curve --------------------------------------------------------------------------

TEST(ThesisManoeuvresTest, SCurveCarModeReachesTheGoal) {
  const ManoeuvreRun r = RunThesis("s_curve_car");
  ExpectGoalWithoutFault(r);
  EXPECT_LT(r.summary.max_abs_cross_track_error_m, 0.25);
  EXPECT_LT(r.summary.rms_cross_track_error_m, 0.1);
  EXPECT_LT(std::abs(WrapToPi(r.samples.back().yaw)), DegToRad(2.0));  // +90° then −90°
}

TEST(ThesisManoeuvresTest, SCurveRobotModeReachesTheGoalWithoutTurning) {
  const ManoeuvreRun r = RunThesis("s_curve_robot");
  ExpectGoalWithoutFault(r);
  EXPECT_LT(r.summary.max_abs_cross_track_error_m, 0.2);
  EXPECT_LT(r.summary.max_abs_body_angle_error_rad, 0.03);
  double max_yaw = 0.0;
  for (const Sample& s : r.samples) max_yaw = std::max(max_yaw, std::abs(s.yaw));
  EXPECT_LT(max_yaw, DegToRad(2.0));
}

// --- §4.4.8 acceleration and braking ---------------------------------------------------------

TEST(ThesisManoeuvresTest, AccelerationBrakingUnloadsTheFrontThenTheRear) {
  const ManoeuvreRun r = RunThesis("acceleration_braking");
  ExpectGoalWithoutFault(r);
  EXPECT_GT(r.summary.run.max_longitudinal_acceleration_g, 0.6);
  EXPECT_LT(r.summary.run.min_longitudinal_acceleration_g, -0.6);
  // accelerating (first second) the front unloads, braking (after the cruise) the rear
  EXPECT_LT(MinAxleLoad(r, true, 0.0, 1.0), 0.3 * kStaticFront);
  double braking_start = 0.0;
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    if (r.samples[k].speed < r.samples[k - 1].speed - 1e-3 && r.samples[k].t > 2.0) {
      braking_start = r.samples[k].t;
      break;
    }
  }
  ASSERT_GT(braking_start, 0.0);
  EXPECT_LT(MinAxleLoad(r, false, braking_start), 0.5 * kStaticRear);
  double front_peak = 0.0;  // the front loads up while braking
  for (const Sample& s : r.samples) {
    if (s.t >= braking_start) front_peak = std::max(front_peak, std::max(s.fz[0], s.fz[1]));
  }
  EXPECT_GT(front_peak, 1.3 * kStaticFront);
}

TEST(ThesisManoeuvresTest, AccelerationWithARaisedCogLiftsTheFrontWheels) {
  const ManoeuvreRun r = RunThesis("acceleration_braking", "vehicle: {cog_height: 0.38}");
  EXPECT_GT(r.summary.run.wheel_lift_time_s, 0.0);
  EXPECT_EQ(r.summary.run.first_lift_wheel.substr(0, 1), "f");
  EXPECT_LT(r.summary.run.first_lift_time_s, 1.5);  // while accelerating
}


// --- the improved tracker (controller.tracker: improved, docs/tracker.md) -----------------

// the shipped scenario with `tracker: improved` (the default) or `tracker: thesis` written into
// its controller section
const std::pair<std::string, std::string> kImproved{"controller:\n",
                                                    "controller:\n  tracker: improved\n"};
const std::pair<std::string, std::string> kThesisTracker{"controller:\n",
                                                         "controller:\n  tracker: thesis\n"};

TEST(ThesisManoeuvresTest, ImprovedTrackerHalvesTheCrossTrackErrorOfTheThesisLaw) {
  for (const char* name : {"clothoid", "s_curve_car", "s_curve_robot"}) {
    const ManoeuvreRun thesis = RunThesis(name, "", kThesisTracker);
    const ManoeuvreRun improved = RunThesis(name, "", kImproved);
    ExpectGoalWithoutFault(thesis);
    ExpectGoalWithoutFault(improved);
    EXPECT_LE(improved.summary.max_abs_cross_track_error_m,
              0.5 * thesis.summary.max_abs_cross_track_error_m)
        << name;
    EXPECT_LT(improved.summary.rms_cross_track_error_m, thesis.summary.rms_cross_track_error_m)
        << name;
  }
}

TEST(ThesisManoeuvresTest, ImprovedTrackerDrivesTheLaneChangeAtFiftyInBothModes) {
  // 50 km/h, the robot's top speed: the reference asks 1.28 g on 15 m arcs, beyond the tyres;
  // the tracker cuts inside the cones
  for (const char* mode : {"robot", "car"}) {
    const std::string tail = "  entry_length: 20\n  exit_length: 25\n  mode: ";
    const ManoeuvreRun r =
        RunThesis("iso3888_2_robot", "",
                  {"  speed_kmh: 30\n  start_speed_kmh: 30\n" + tail + "robot\ncontroller:\n",
                   "  speed_kmh: 50\n  start_speed_kmh: 50\n" + tail + mode +
                       "\ncontroller:\n  tracker: improved\n"});
    ExpectGoalWithoutFault(r);
    EXPECT_EQ(r.summary.cones_hit, 0) << mode;
  }
}

}  // namespace
}  // namespace omnisteer
