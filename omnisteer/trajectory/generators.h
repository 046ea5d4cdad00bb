#pragma once
/// @file
/// Generators of the thesis's manoeuvre trajectories (§4.4): pure functions that turn a few typed
/// parameters into a TrajectorySpec (waypoint or piece form) for BuildReference.
///
/// Conventions: SI inside (speeds in m/s; the scenario file uses `speed_kmh`), world frame x/y in
/// the ground plane, every path starts at the origin heading along +x unless stated otherwise.
/// Speeds are linear in time between user points (eq. 4.5–4.7), so a straight "accelerate over
/// d metres from v0 to v1" has the constant acceleration (v1² − v0²)/(2d).
///
/// Each spec has `Validate(spec)`, which returns one message per bad value in the form
/// `trajectory.KEY: found …, expected …` with KEY the scenario-file key (see
/// scenario/trajectory_generator_file.h); the Generate functions throw InputError with those
/// messages.

#include <array>
#include <string>
#include <vector>

#include "omnisteer/trajectory/waypoints.h"

namespace omnisteer {

/// Which way a curve turns.
enum class TurnDirection {
  kLeft,   ///< counter-clockwise, κ > 0
  kRight,  ///< clockwise, κ < 0
};

// ---------------------------------------------------------------------------------------------
// straight, acceleration–braking (§4.4.8), μ-split braking (§4.4.4)

/// A straight along +x: accelerate from `start_speed` to `speed` over `accelerate_distance`, hold
/// `speed`, brake to `end_speed` over the last `brake_distance`. A phase of zero distance is left
/// out (then the start speed is `speed`, or the end speed is `speed`).
struct StraightSpec {
  double length = 50.0;               ///< total length [m], > 0 (`length`)
  double speed = 10.0 / 3.6;          ///< cruise speed [m/s], > 0 (`speed_kmh`, default 10)
  double start_speed = 0.0;           ///< speed at the start [m/s], ≥ 0 (`start_speed_kmh`)
  double end_speed = 0.0;             ///< speed at the end [m/s], ≥ 0 (`end_speed_kmh`)
  double accelerate_distance = 10.0;  ///< [m], ≥ 0 (`accelerate_distance`)
  double brake_distance = 10.0;       ///< [m], ≥ 0 (`brake_distance`)
  double heading = 0.0;               ///< direction of the straight [rad] (`heading_deg`)
  BodyMode mode = BodyMode::kCar;     ///< β source; on a straight car and robot mode coincide
};

[[nodiscard]] std::vector<std::string> Validate(const StraightSpec& spec);
/// The straight as pieces: up to three lines (accelerate, cruise, brake).
[[nodiscard]] TrajectorySpec GenerateStraight(const StraightSpec& spec);

/// §4.4.8: accelerate from rest to `speed` at `acceleration`, hold it for `cruise_length`, brake
/// to a stop at `deceleration`. Distances d = v²/(2a). Defaults: 30 km/h, 1 g both ways (the
/// thesis exceeds 1 g in both phases with the full motor torque), 5 m cruise.
struct AccelerationBrakingSpec {
  double speed = 30.0 / 3.6;      ///< target speed [m/s], > 0 (`speed_kmh`)
  double acceleration = 9.80665;  ///< [m/s²], > 0 (`acceleration_g`, default 1)
  double deceleration = 9.80665;  ///< [m/s²], > 0 (`deceleration_g`, default 1)
  double cruise_length = 5.0;     ///< [m], ≥ 0 (`cruise_length`)
  BodyMode mode = BodyMode::kCar;
};

[[nodiscard]] std::vector<std::string> Validate(const AccelerationBrakingSpec& spec);
/// The equivalent StraightSpec (length = d_acc + cruise + d_brake).
[[nodiscard]] StraightSpec ToStraight(const AccelerationBrakingSpec& spec);
[[nodiscard]] TrajectorySpec GenerateAccelerationBraking(const AccelerationBrakingSpec& spec);

/// §4.4.4: accelerate to just under 30 km/h (default 29 km/h) at a moderate `acceleration`, hold
/// the speed for `cruise_length` (where the μ-split zone should begin), then brake to a stop at
/// ≈ 0.7 g. The friction zones themselves belong to the road, not to the trajectory.
struct MuSplitBrakingSpec {
  double speed = 29.0 / 3.6;            ///< [m/s], > 0 (`speed_kmh`)
  double acceleration = 1.5;            ///< [m/s²], > 0 (`acceleration_g`, ≈ 0.153 g)
  double cruise_length = 10.0;          ///< [m], ≥ 0 (`cruise_length`)
  double deceleration = 0.7 * 9.80665;  ///< [m/s²], > 0 (`deceleration_g`, default 0.7)
  BodyMode mode = BodyMode::kCar;
};

[[nodiscard]] std::vector<std::string> Validate(const MuSplitBrakingSpec& spec);
/// Distance from the start to where braking begins [m] (acceleration + cruise).
[[nodiscard]] double BrakeStartDistance(const MuSplitBrakingSpec& spec);
[[nodiscard]] StraightSpec ToStraight(const MuSplitBrakingSpec& spec);
[[nodiscard]] TrajectorySpec GenerateMuSplitBraking(const MuSplitBrakingSpec& spec);

// ---------------------------------------------------------------------------------------------
// corner (§4.4.3)

/// The replacement trajectory for car mode (§4.4.3.1): the corner is "cut".
enum class CornerReplacement {
  kNone,           ///< the 90° kink as is (robot mode, §4.4.3.2)
  kChamfer,        ///< chords of the quarter circle below (thesis: "zwei lineare Geradenstücke",
                   ///< the default of `chamfer_segments` = 2)
  kQuarterCircle,  ///< the quarter circle of `radius` tangent to both legs
};

/// A 90° corner at (leg_length, 0): along +x from the origin to the corner, then along ∓y for
/// `second_leg_length`. The thesis's corner (Fig. 4.42) is at (15, 0) and its quarter circle has
/// the centre (10, −5) and r = 5, i.e. the path turns right (towards −y) in the world frame; that
/// is the default (`turn: right`), `turn: left` mirrors it (centre (10, 5)). The replacement
/// starts at (leg_length − radius, 0) and ends at (leg_length, ∓radius); chamfer points lie on the
/// quarter circle at equal angles. Speed: accelerate from rest over `accelerate_distance`, then
/// constant (the thesis drives the corner "at constant low speed"), brake over `brake_distance`.
struct CornerSpec {
  double leg_length = 15.0;          ///< start → corner [m], > 0 (`leg_length`)
  double second_leg_length = 15.0;   ///< corner → goal [m], > 0 (`second_leg_length`)
  double speed = 1.5;                ///< [m/s], > 0 (`speed_kmh`, default 5.4)
  double accelerate_distance = 3.0;  ///< [m], > 0 (`accelerate_distance`)
  double brake_distance = 3.0;       ///< [m], > 0 (`brake_distance`)
  CornerReplacement replacement = CornerReplacement::kChamfer;  ///< (`replacement`)
  double radius = 5.0;       ///< replacement radius [m], > 0, < each leg minus its speed phase
  int chamfer_segments = 2;  ///< chords of a chamfer, 1…16 (`chamfer_segments`)
  TurnDirection turn = TurnDirection::kRight;  ///< (`turn`)
  BodyMode mode = BodyMode::kCar;              ///< (`mode`)
};

[[nodiscard]] std::vector<std::string> Validate(const CornerSpec& spec);
/// kNone and kChamfer: Cartesian waypoints with `line` segments (kinks); kQuarterCircle: pieces.
[[nodiscard]] TrajectorySpec GenerateCorner(const CornerSpec& spec);

// ---------------------------------------------------------------------------------------------
// clothoid half circle (§4.4.5)

/// Speed variants of §4.4.5.1.
enum class CurveSpeedChange {
  kConstant,    ///< `speed` throughout the curve
  kAccelerate,  ///< enter at speed − speed_change, reach `speed` in the middle third of the arc
  kBrake,       ///< enter at `speed`, slow to speed − speed_change in the middle third of the arc
};

/// Body turn of §4.4.5.2 while driving the curve.
enum class BodyTurn {
  kNone,          ///< β from `mode`
  kFull,          ///< the body yaw φ turns by 2π (in the sense of the curve) over the curve
  kThreeQuarter,  ///< φ turns by 3π/2
};

/// Straight, clothoid (κ 0 → ±1/R), arc, clothoid (κ → 0), straight: a half circle whose
/// heading turns by exactly π with continuous curvature (Fig. 4.56–4.57). The arc turns
/// π − L_c/R (each clothoid turns L_c/(2R)) and is split into three equal user-point pieces so
/// that the speed variants can change speed in its middle third. Body turn: β per user point such
/// that φ = ψ − β grows linearly in time from 0 at the curve entry to ±2π (±3π/2) at its exit,
/// and stays there on the exit straight (β = ±(π − 2π) there); needs `mode` = waypoints.
/// Defaults: 50 km/h on R = 40 m → a_y = 13.89²/40 = 4.82 m/s² = 0.49 g (the thesis calls it
/// "grenzwertig"), 20 m clothoids, 60 m entry (accelerating from rest) and 40 m exit (braking).
struct ClothoidHalfCircleSpec {
  double speed = 50.0 / 3.6;      ///< curve speed [m/s], > 0 (`speed_kmh`)
  double radius = 40.0;           ///< arc radius [m], > 0 (`radius`)
  double clothoid_length = 20.0;  ///< each clothoid [m], ≥ 0, < π·radius (`clothoid_length`)
  double entry_length = 60.0;     ///< straight before [m], ≥ 0 (`entry_length`)
  double exit_length = 40.0;      ///< straight after [m], ≥ 0 (`exit_length`)
  double start_speed = 0.0;       ///< [m/s] at the start, ≥ 0 (`start_speed_kmh`)
  double end_speed = 0.0;         ///< [m/s] at the goal, ≥ 0 (`end_speed_kmh`)
  CurveSpeedChange speed_change = CurveSpeedChange::kConstant;  ///< (`speed_change`)
  double speed_change_amount = 20.0 / 3.6;    ///< [m/s], in (0, speed) (`speed_change_kmh`)
  BodyTurn body_turn = BodyTurn::kNone;       ///< (`body_turn`)
  TurnDirection turn = TurnDirection::kLeft;  ///< (`turn`)
  BodyMode mode = BodyMode::kCar;             ///< (`mode`)
};

[[nodiscard]] std::vector<std::string> Validate(const ClothoidHalfCircleSpec& spec);
[[nodiscard]] TrajectorySpec GenerateClothoidHalfCircle(const ClothoidHalfCircleSpec& spec);

// ---------------------------------------------------------------------------------------------
// S-curve (§4.4.6)

/// One arc of an S-curve.
struct SCurveArc {
  double radius = 15.0;  ///< [m], > 0 (`radius`)
  double angle = 0.0;    ///< signed turning angle [rad], ≠ 0, positive left (`angle_deg`)
};

/// Straight, arcs placed end to end (optionally with straights between them), straight. The
/// curvature jumps at each arc's start and end (Fig. 4.72): 0 → κ_1 → κ_2 → … → 0, with
/// κ_i = sign(angle_i)/radius_i. Defaults: two 90° arcs of R = 15 m, left then right, at 8 m/s
/// (a_y = 64/15 = 4.27 m/s² = 0.43 g, "hohe Querbeschleunigung in beide Richtungen"), 20 m
/// straights accelerating from and braking to rest.
struct SCurveSpec {
  double speed = 8.0;           ///< [m/s], > 0 (`speed_kmh`, default 28.8)
  double start_speed = 0.0;     ///< [m/s], ≥ 0 (`start_speed_kmh`)
  double end_speed = 0.0;       ///< [m/s], ≥ 0 (`end_speed_kmh`)
  double entry_length = 20.0;   ///< [m], ≥ 0 (`entry_length`)
  double between_length = 0.0;  ///< straight between consecutive arcs [m], ≥ 0
  double exit_length = 20.0;    ///< [m], ≥ 0 (`exit_length`)
  std::vector<SCurveArc> arcs = {{15.0, 1.5707963267948966}, {15.0, -1.5707963267948966}};
  BodyMode mode = BodyMode::kCar;  ///< (`mode`)
};

[[nodiscard]] std::vector<std::string> Validate(const SCurveSpec& spec);
[[nodiscard]] TrajectorySpec GenerateSCurve(const SCurveSpec& spec);

// ---------------------------------------------------------------------------------------------
// ISO 3888-2 obstacle avoidance (§4.4.7)

/// A cone of the track, its centre on a lane boundary line [m], world frame.
struct Cone {
  double x = 0.0;
  double y = 0.0;
};

/// A lane of the track between two boundary lines, over x ∈ [x_start, x_end] [m].
struct LaneBoundary {
  double x_start = 0.0;
  double x_end = 0.0;
  double y_left = 0.0;   ///< left boundary (larger y) [m]
  double y_right = 0.0;  ///< right boundary [m]
};

/// The ISO 3888-2:2011 track for a vehicle of width W, and the path through it.
///
/// Track (ISO 3888-2 Tab. 1): sections of 12 / 13.5 / 11 / 12.5 / 12 m starting at x = 0; lanes in
/// sections 1, 3 and 5 of widths w1 = 1.1·W + 0.25, w2 = W + 1 and w3 = max(1.3·W + 0.25, 3 m)
/// (the 3 m minimum applies to the exit lane, section 5, as in the standard); sections 2 and 4
/// have no cones. Lane 1 is centred on y = 0; lane 2 lies to the left with a lateral gap of 1 m
/// between lane 1's left line and lane 2's right line, so its centre is at
/// y2 = w1/2 + gap + w2/2; lane 3's right line continues lane 1's right line (y = −w1/2, as
/// drawn in the standard), its centre is at y3 = w3/2 − w1/2.
///
/// Cones: centres on both boundary lines of each lane, from its start to its end at equal
/// spacing no larger than `cone_spacing` (default 3 m: 5 cones per line on sections of 12 and
/// 11 m, 2.75 m apart on section 3), 30 cones for the defaults. The standard's cone bases are
/// tangent to the lane lines; here the lines pass through the cone centres (the lines, not the
/// cones, are what a footprint check should use).
///
/// Path (robot mode by default, as in the thesis): an entry straight (accelerating from
/// `start_speed`), straight on the lane centres in sections 1, 3 and 5, and in sections 2 and 4 a
/// lane change that fills the section: an S of two mirrored halves, each a clothoid
/// (κ 0 → κ_max), an arc and a clothoid back to 0, the clothoids taking `transition_fraction` of
/// each half's arc length (0: plain arcs with curvature jumps, 1: clothoids only); then an exit
/// straight braking to `end_speed`. Peak lateral acceleration of a lane change of length L and
/// offset h: exactly v²·4h/(L² + h²) for plain arcs (q = 0, radius (L² + h²)/(4h)), and about
/// that divided by (1 − q/2) with clothoids (same middle heading, turned over a shorter arc);
/// for W = 1.1 m (h = 2.78 m, L = 13.5 m), 30 km/h and q = 0.2: 4.51 m/s² = 0.46 g in section 2,
/// below the 0.5 g limit; q = 0.2 keeps a short curvature ramp with margin to it.
struct Iso3888Spec {
  /// Vehicle width [m], > 0: the thesis robot's track (wheel centres at ±0.5 m, Tab. B.4) plus one
  /// tyre width (0.105 m, data/tyres/robot_10in.tir): 1.0 + 0.105 = 1.105 m (`vehicle_width`).
  double vehicle_width = 1.105;
  double speed = 30.0 / 3.6;   ///< [m/s] through the track, > 0 (`speed_kmh`)
  double start_speed = 0.0;    ///< [m/s] at the start of the entry straight (`start_speed_kmh`)
  double end_speed = 0.0;      ///< [m/s] at the goal (`end_speed_kmh`)
  double entry_length = 30.0;  ///< straight before section 1 [m], ≥ 0 (`entry_length`)
  double exit_length = 20.0;   ///< straight after section 5 [m], ≥ 0 (`exit_length`)
  std::array<double, 5> section_lengths = {12.0, 13.5, 11.0, 12.5, 12.0};  ///< [m], > 0
  double lateral_gap = 1.0;          ///< lane 1 left line → lane 2 right line [m], ≥ 0
  double transition_fraction = 0.2;  ///< q ∈ [0, 1] (`transition_fraction`)
  double cone_spacing = 3.0;         ///< largest cone spacing [m], > 0 (`cone_spacing`)
  BodyMode mode = BodyMode::kRobot;  ///< (`mode`)
};

/// The track of an Iso3888Spec.
struct Iso3888Track {
  std::array<double, 6> section_x = {};      ///< section boundaries [m]: 0, 12, 25.5, 36.5, 49, 61
  std::array<double, 3> lane_width = {};     ///< w1, w2, w3 [m]
  std::array<double, 3> lane_centre_y = {};  ///< 0, y2, y3 [m]
  std::vector<LaneBoundary> lanes;           ///< sections 1, 3, 5 in order
  std::vector<Cone> cones;                   ///< line by line: lane 1 right, left, lane 2 …
};

[[nodiscard]] std::vector<std::string> Validate(const Iso3888Spec& spec);
/// The track (lanes and cones). Throws InputError when Validate finds a problem.
[[nodiscard]] Iso3888Track Iso3888Layout(const Iso3888Spec& spec);
/// The path through the track (pieces). Throws InputError when Validate finds a problem.
[[nodiscard]] TrajectorySpec GenerateIso3888(const Iso3888Spec& spec);

/// A lane change along +x by `dx` and sideways by `dy` (≠ 0): two mirrored halves, each clothoid
/// – arc – clothoid with the clothoids taking `transition_fraction` of the half's arc length.
/// Every piece ends with `speed` and β = 0. Solved by bisection on the heading reached at the
/// middle; requires |dy| < dx.
[[nodiscard]] std::vector<PieceSpec> LaneChangePieces(double dx, double dy,
                                                      double transition_fraction, double speed);

}  // namespace omnisteer
