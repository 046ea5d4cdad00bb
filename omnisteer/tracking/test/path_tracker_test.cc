#include "omnisteer/tracking/path_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "omnisteer/core/units.h"
#include "omnisteer/tracking/test/tables.h"
#include "omnisteer/tracking/twist_controller.h"

namespace omnisteer {
namespace {

using testing::kDt;

TwistControllerParams Improved() {
  TwistControllerParams p;
  p.tracker = TrackerLaw::kImproved;
  return p;
}

// the feed-forward alone: no look-ahead and no feedback; the plant is kinematic, so the tyres'
// slip (K_s) is zero
TwistControllerParams FeedForwardOnly() {
  TwistControllerParams p = Improved();
  p.path.slip_gain = 0.0;
  p.path.look_ahead_time = 0.0;
  p.path.look_ahead_min = 0.0;
  p.path.path_window = 0.0;  // the path at the point itself (the window smooths the arc's entry)
  p.path.cross_track_gain = 0.0;
  p.path.cross_track_damping = 0.0;
  p.path.heading_gain = 0.0;
  return p;
}

// A kinematic body: the body twist held over dt is integrated exactly (the motion on SE(2)
// under a constant body twist), so the plant follows the command with no lag and no slip.
Pose2 Move(const Pose2& pose, const Twist2& twist_B, double dt) {
  const double w = twist_B.omega;
  const double th = w * dt;
  // displacement in B over dt: ∫ R(ω τ) v_B dτ
  double dx = 0.0;
  double dy = 0.0;
  if (std::abs(th) < 1e-12) {
    dx = twist_B.vx * dt;
    dy = twist_B.vy * dt;
  } else {
    const double s = std::sin(th) / w;
    const double c = (1.0 - std::cos(th)) / w;
    dx = s * twist_B.vx - c * twist_B.vy;
    dy = c * twist_B.vx + s * twist_B.vy;
  }
  const double ct = std::cos(pose.theta);
  const double st = std::sin(pose.theta);
  return {pose.x + ct * dx - st * dy, pose.y + st * dx + ct * dy, pose.theta + th};
}

struct KinematicRun {
  double max_abs_cross_track = 0.0;    // over the whole arc [m]
  double steady_abs_cross_track = 0.0;  // over the arc's second half [m]
  double final_arc_length = 0.0;
  double final_signed_cross_track = 0.0;  // S_e at the last step on the arc [m]
};

// Runs the twist block in closed loop with the kinematic body from `start` while the located
// row lies on the arc (the table's first `arc_length` metres).
// `lag` > 0: the body follows the commanded twist through a first-order lag of that time
// constant [s] (each component, in B) instead of at once.
KinematicRun RunOnArc(const TwistControllerParams& params, const ReferenceTable& table,
                      double arc_length, Pose2 start, double dt, double lag = 0.0) {
  TwistControllerState state;
  Pose2 pose = start;
  Twist2 previous{};
  KinematicRun run;
  for (int k = 0; k < 200000; ++k) {
    const double t = k * dt;
    const Twist2 w_W = BodyToWorld(previous, pose.theta);
    const Vector2 v_W{w_W.vx, w_W.vy};
    const TwistControllerOutput out = Step(params, table, {pose, v_W, t}, dt, &state);
    if (out.location.arc_length > arc_length) break;
    const double e = std::abs(out.location.cross_track_error);
    run.max_abs_cross_track = std::max(run.max_abs_cross_track, e);
    if (out.location.arc_length > 0.5 * arc_length) {
      run.steady_abs_cross_track = std::max(run.steady_abs_cross_track, e);
    }
    run.final_arc_length = out.location.arc_length;
    run.final_signed_cross_track = out.location.cross_track_error;
    Twist2 applied = out.twist_B;
    if (lag > 0.0) {
      const double a = 1.0 - std::exp(-dt / lag);
      applied = {previous.vx + a * (out.twist_B.vx - previous.vx),
                 previous.vy + a * (out.twist_B.vy - previous.vy),
                 previous.omega + a * (out.twist_B.omega - previous.omega)};
    }
    pose = Move(pose, applied, dt);
    previous = applied;
  }
  return run;
}

TEST(PathTrackerTest, FeedForwardAloneStaysOnAnArcInCarMode) {
  // radius 20 m, 3 rad of arc at 10 m/s, the body starting on the path along its tangent
  const double kappa = 0.05;
  const ReferenceTable table = testing::ArcThenLine(kappa, 3.0, 10.0, 10.0, BodyMode::kCar);
  const KinematicRun run = RunOnArc(FeedForwardOnly(), table, 3.0 / kappa, {0.0, 0.0, 0.0}, kDt);
  EXPECT_GT(run.final_arc_length, 0.95 * 3.0 / kappa);
  EXPECT_LT(run.max_abs_cross_track, 1e-4);
  EXPECT_LT(run.steady_abs_cross_track, 1e-4);
}

TEST(PathTrackerTest, FeedForwardAloneStaysOnAnArcInRobotMode) {
  // robot mode: the body keeps its yaw, the velocity turns in the body frame; the hold term
  // puts the held chord on the arc
  const double kappa = -0.05;
  const ReferenceTable table = testing::ArcThenLine(kappa, -3.0, 10.0, 10.0, BodyMode::kRobot);
  const KinematicRun run =
      RunOnArc(FeedForwardOnly(), table, 3.0 / std::abs(kappa), {0.0, 0.0, 0.0}, kDt);
  EXPECT_GT(run.final_arc_length, 0.95 * 3.0 / std::abs(kappa));
  EXPECT_LT(run.max_abs_cross_track, 1e-4);

  // without it the held chords drift outwards: (v·Δt)²/(2R) per step
  TwistControllerParams no_hold = FeedForwardOnly();
  no_hold.path.hold_compensation = false;
  const KinematicRun drift =
      RunOnArc(no_hold, table, 3.0 / std::abs(kappa), {0.0, 0.0, 0.0}, kDt);
  EXPECT_GT(drift.max_abs_cross_track, 100.0 * run.max_abs_cross_track);
}

TEST(PathTrackerTest, FeedbackPullsAnOffsetBodyOntoTheArc) {
  // 0.5 m left of an arc, with the cross-track and heading feedback and no look-ahead (a
  // kinematic body has no lag to compensate): the cross-track error decays to nothing on the
  // arc. No damping T_d: it feeds the measured velocity back, and on a body without lag that
  // loop closes within one period with the gain k_y·T_d·v (2 here), unstable beyond 1.
  const double kappa = 0.05;
  const ReferenceTable table = testing::ArcThenLine(kappa, 3.0, 10.0, 10.0, BodyMode::kCar);
  TwistControllerParams p = Improved();
  p.path.look_ahead_time = 0.0;
  p.path.look_ahead_min = 0.0;
  p.path.heading_look_ahead_time = 0.0;
  p.path.slip_gain = 0.0;
  p.path.cross_track_damping = 0.0;
  const KinematicRun run = RunOnArc(p, table, 3.0 / kappa, {0.0, 0.5, 0.0}, kDt);
  EXPECT_GT(run.max_abs_cross_track, 0.45);
  EXPECT_LT(run.steady_abs_cross_track, 1e-3);
}

TEST(PathTrackerTest, ThePreviewOnABodyWithoutLagSitsInsideTheArcByKappaLOverKy) {
  // the default look-ahead (no slip: the body has no tyres) on a body without lag: the preview
  // turns the velocity κ·L early, the cross-track feedback balances it where
  // atan(k_y·S_e) = κ·L, inside the arc (docs/tracker.md); on the vehicle the preview and the
  // slip term are what its lag and its tyres' slip take back
  const double kappa = 0.05;
  const ReferenceTable table = testing::ArcThenLine(kappa, 3.0, 10.0, 10.0, BodyMode::kCar);
  TwistControllerParams p = Improved();
  p.path.slip_gain = 0.0;
  p.path.cross_track_damping = 0.0;  // see FeedbackPullsAnOffsetBodyOntoTheArc
  const KinematicRun run = RunOnArc(p, table, 3.0 / kappa, {0.0, 0.0, 0.0}, kDt);
  const double l = p.path.look_ahead_time * 10.0;
  const double expected = std::tan(kappa * l) / p.path.cross_track_gain;
  EXPECT_NEAR(run.steady_abs_cross_track, expected, 0.1 * expected);
  EXPECT_GT(run.final_signed_cross_track, 0.0);  // inside (left) of the left turn
}

TEST(PathTrackerTest, LookAheadDistanceDoesNotDependOnThePeriod) {
  // the same pose and speed, tables and controllers at 5 ms and at 10 ms: the same look-ahead
  // distance (the thesis's, a number of rows, doubles)
  std::vector<double> improved;
  std::vector<double> thesis;
  for (const double dt : {0.005, 0.01}) {
    TrajectorySpec spec;
    spec.waypoints.resize(2);
    spec.waypoints[0].position_W = {0.0, 0.0};
    spec.waypoints[0].speed = 8.0;
    spec.waypoints[1].position_W = {100.0, 0.0};
    spec.waypoints[1].speed = 8.0;
    spec.time_step = dt;
    const ReferenceTable table = BuildReference(spec);
    for (const TrackerLaw law : {TrackerLaw::kImproved, TrackerLaw::kThesis}) {
      TwistControllerParams p;
      p.tracker = law;
      p.direction.look_ahead_points = 20;
      TwistControllerState state;
      const TwistControllerOutput out =
          Step(p, table, {{30.0, 0.2, 0.0}, {8.0, 0.0}, 3.0}, dt, &state);
      (law == TrackerLaw::kImproved ? improved : thesis).push_back(out.direction.look_ahead_distance);
    }
  }
  EXPECT_NEAR(improved[0], PathTrackerParams{}.look_ahead_time * 8.0, 1e-9);
  EXPECT_NEAR(improved[0], improved[1], 1e-9);
  EXPECT_GT(thesis[1], 1.9 * thesis[0]);
}

TEST(PathTrackerTest, LookAheadGrowsWithSpeedAboveItsMinimum) {
  const ReferenceTable table = testing::Straight(0.0, 0.0, 100.0, 0.0, 10.0);
  PathTrackerParams p;
  p.look_ahead_time = 0.2;
  p.look_ahead_min = 0.5;
  LocatorState ls;
  const LocatorOutput where = Step(LocatorParams{}, table, {10.0, 0.0}, &ls);
  PathTrackerState ps1;
  PathTrackerState ps2;
  const PathTrackerOutput slow =
      Step(p, table, {{10.0, 0.0, 0.0}, {1.0, 0.0}, where, 1.0}, kDt, &ps1);
  const PathTrackerOutput fast =
      Step(p, table, {{10.0, 0.0, 0.0}, {10.0, 0.0}, where, 10.0}, kDt, &ps2);
  EXPECT_DOUBLE_EQ(slow.look_ahead_distance, 0.5);
  EXPECT_DOUBLE_EQ(fast.look_ahead_distance, 2.0);
  EXPECT_NEAR(fast.look_ahead_point_W.x(), 12.0, 1e-9);
}

TEST(PathTrackerTest, CrossTrackAndHeadingFeedbackSigns) {
  // left of a straight along +x, yawed to the left: steer right, turn right
  const ReferenceTable table = testing::Straight(0.0, 0.0, 100.0, 0.0, 5.0);
  PathTrackerParams p;
  LocatorState ls;
  const LocatorOutput where = Step(LocatorParams{}, table, {10.0, 0.4}, &ls);
  ASSERT_GT(where.cross_track_error, 0.0);
  PathTrackerState ps1;
  PathTrackerState ps2;
  const PathTrackerOutput out =
      Step(p, table, {{10.0, 0.4, 0.1}, {5.0, 0.0}, where, 5.0}, kDt, &ps1);
  EXPECT_NEAR(out.correction, -std::atan(p.cross_track_gain * 0.4), 1e-9);
  EXPECT_LT(out.direction_W, 0.0);
  EXPECT_NEAR(out.heading_error, -0.1, 1e-12);
  EXPECT_NEAR(out.omega, -0.1 * p.heading_gain, 1e-9);
  // the gains do not depend on the look-ahead
  PathTrackerParams far = p;
  far.look_ahead_min = 5.0;
  const PathTrackerOutput out_far =
      Step(far, table, {{10.0, 0.4, 0.1}, {5.0, 0.0}, where, 5.0}, kDt, &ps2);
  EXPECT_DOUBLE_EQ(out_far.correction, out.correction);
  EXPECT_DOUBLE_EQ(out_far.omega, out.omega);
}

TEST(PathTrackerTest, TheDirectionInTheBodyChangesAtMostAtItsRate) {
  // a corner (a 90° arc of 0.1 m) within the window: the window's chord points about 45° left;
  // from a last direction of 0 the direction in B turns by at most r_α·Δt per step
  const ReferenceTable table = testing::ArcThenLine(10.0, 0.5 * kPi, 20.0, 1.0, BodyMode::kRobot);
  PathTrackerParams p;
  p.look_ahead_min = 1.0;
  PathTrackerState state;
  state.initialised = true;
  LocatorState ls;
  double previous = 0.0;
  double largest = 0.0;
  bool limited = false;
  for (int k = 0; k < 400; ++k) {
    const LocatorOutput where = Step(LocatorParams{}, table, {0.0, 0.0}, &ls);
    const PathTrackerOutput out = Step(p, table, {{0.0, 0.0, 0.0}, {1.0, 0.0}, where, 1.0}, kDt,
                                       &state);
    if (k > 0) largest = std::max(largest, std::abs(AngleDifference(out.direction, previous)));
    limited = limited || out.rate_limited;
    previous = out.direction;
  }
  EXPECT_TRUE(limited);
  EXPECT_LE(largest, p.max_direction_rate * kDt + 1e-12);
  EXPECT_GT(previous, 0.5);  // it got there
}

TEST(PathTrackerTest, ValidateNamesTheKeys) {
  TwistControllerParams p = Improved();
  EXPECT_TRUE(Validate(p).empty());
  p.path.look_ahead_time = -0.1;
  p.path.look_ahead_min = std::nan("");
  p.path.cross_track_gain = -1.0;
  p.path.cross_track_damping = -1.0;
  p.path.heading_gain = -1.0;
  p.path.heading_look_ahead_time = -1.0;
  p.path.slip_gain = -1.0;
  p.path.path_window = -1.0;
  p.path.max_direction_rate = 0.0;
  const std::vector<std::string> problems = Validate(p);
  for (const char* key :
       {"controller.look_ahead_time_s", "controller.look_ahead_min_m",
        "controller.cross_track_gain_per_m", "controller.cross_track_damping_s",
        "controller.heading_gain_per_s", "controller.heading_look_ahead_time_s",
        "controller.slip_gain_rad_per_mps2", "controller.path_window_m",
        "controller.max_direction_rate_rad_s"}) {
    EXPECT_TRUE(std::any_of(problems.begin(), problems.end(),
                            [&](const std::string& s) { return s.rfind(key, 0) == 0; }))
        << key;
  }
}

// ---- stability margins of the linearised loops (docs/tracker.md, "Stability margins") ----
//
// Lateral: ė = v·(χ − θ), the actual direction χ following the command through a first-order
// lag τ and a dead time T_d; the command's feedback part is −k_y·(e + T_D·ė):
//   L_y(s) = k_y·v·(1 + T_D·s)·e^{−s·T_d} / (s·(1 + τ·s)).
// Heading: φ̇ = ω, the body rate following its command through τ_φ and T_d:
//   L_φ(s) = k_φ·e^{−s·T_d} / (s·(1 + τ_φ·s)).
struct Margins {
  double crossover = 0.0;      // [rad/s]
  double phase_margin = 0.0;   // [deg]
  double gain_margin_db = 0.0;  // [dB], ∞ when the phase never reaches −180°
};

template <typename Loop>
Margins MarginsOf(Loop loop) {
  Margins m;
  m.gain_margin_db = std::numeric_limits<double>::infinity();
  double w_prev = 1e-3;
  std::complex<double> l_prev = loop(w_prev);
  double phase_prev = std::arg(l_prev);
  double unwrap = 0.0;
  bool crossed = false;
  bool phase_crossed = false;
  for (double w = 1e-3 * 1.001; w < 1e4; w *= 1.001) {
    const std::complex<double> l = loop(w);
    double phase = std::arg(l);
    if (phase - phase_prev > kPi) unwrap -= 2.0 * kPi;
    if (phase - phase_prev < -kPi) unwrap += 2.0 * kPi;
    phase_prev = phase;
    const double ph = phase + unwrap;
    if (!crossed && std::abs(l) < 1.0) {
      crossed = true;
      m.crossover = w;
      m.phase_margin = 180.0 + ph * 180.0 / kPi;
    }
    if (!phase_crossed && ph < -kPi) {
      phase_crossed = true;
      m.gain_margin_db = -20.0 * std::log10(std::abs(l));
    }
    (void)w_prev;
    w_prev = w;
  }
  return m;
}

// the actuator model of the linearisation (docs/tracker.md), fitted to the closed loop on the
// full vehicle model: the velocity direction follows its command with τ = 0.11 s (0.18 s in the
// lane change) and T_d = 25 ms; the yaw rate follows its command with τ_φ ≈ 0.4 s
constexpr double kDeadTime = 0.025;  // [s]

TEST(PathTrackerTest, LinearisedLoopsHaveMargins) {
  const PathTrackerParams p;
  const std::complex<double> j{0.0, 1.0};
  for (const double lag : {0.11, 0.18}) {
    for (const double v : {1.0, 5.0, 8.0, 13.9}) {
      const Margins lateral = MarginsOf([&](double w) {
        const std::complex<double> s = j * w;
        return p.cross_track_gain * v * (1.0 + p.cross_track_damping * s) *
               std::exp(-s * kDeadTime) / (s * (1.0 + lag * s));
      });
      std::printf("lateral tau = %.2f s, v = %5.1f m/s: crossover %6.2f rad/s, phase margin %5.1f "
                  "deg, gain margin %5.1f dB\n",
                  lag, v, lateral.crossover, lateral.phase_margin, lateral.gain_margin_db);
      EXPECT_GT(lateral.phase_margin, 45.0) << v;
      EXPECT_GT(lateral.gain_margin_db, 6.0) << v;
    }
  }
  constexpr double kYawLag = 0.4;  // [s]
  const Margins heading = MarginsOf([&](double w) {
    const std::complex<double> s = j * w;
    return p.heading_gain * std::exp(-s * kDeadTime) / (s * (1.0 + kYawLag * s));
  });
  std::printf("heading: crossover %6.2f rad/s, phase margin %5.1f deg, gain margin %5.1f dB\n",
              heading.crossover, heading.phase_margin, heading.gain_margin_db);
  EXPECT_GT(heading.phase_margin, 45.0);
  EXPECT_GT(heading.gain_margin_db, 6.0);
}

}  // namespace
}  // namespace omnisteer
