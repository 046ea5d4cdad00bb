#pragma once
/// @file
/// The co-simulation loop of the closed loop (Fig. 4.1, §4.3.6): the vehicle model at the plant
/// period (default 1 ms) and the motion controller at the controller period (T_csim = 5 ms,
/// Tab. B.3) with a zero-order hold on its commands — the run loop of run_loop.h with the
/// motion controller as its driver.
///
/// The driver, per tick k (t = k·plant_step, end of the step at t + plant_step), with
/// m = controller_period/plant_step (an integer):
///   if k mod m = 0:  meas = Measure(sensors, output(t))            // sensors.h
///                    cmd  = motion_control::Step(controller, table, meas)  // motion_controller.h
///                    input ← cmd (held for the next m plant steps)
///   the plant-side faults on a copy of the vehicle and of the input (below)
///   after the step: cones, the controller's stop and the goal (the ends below)
/// The loop steps the plant, folds every step into the metrics (metrics.h, with the controller's
/// steering targets and demands, every wheel steered) and records every output_step. The
/// recorder's first sample is the initial state at t = 0 (plant::OutputAtState) with the
/// controller's first command, taken before the first plant step; the metrics never see it.
///
/// A run ends with one of (Termination of summary.h):
///   goal_reached     the CoG is within goal_tolerance of the goal and slower than the
///                    standstill speed of the monitors;
///   monitor_fault    a fault monitor fired; the run goes on through the controlled stop until
///                    the robot stands (or the duration ends);
///   duration         the scenario's duration was reached first;
///   non_finite_state the plant state became non-finite (that step is recorded, not in the
///                    metrics);
///   wall_time_limit  the wall-clock limit was exceeded;
///   fault_undetected the run would have ended goal_reached or duration, but a fault injected
///                    into it (ClosedLoopSpec::faults) was never followed by a fault monitor
///                    event: the run is not a success (`omnisteer run` exits 3).
///
/// Fault injection (faults.h), applied by this loop and never seen by the controller: sensor
/// faults at each controller sample (SensorFaults of sensors.h, at controller time t), plant
/// faults at each plant step (at its start time): a blocked steering joint is locked in a copy of
/// the vehicle's wheel lanes (VehicleLanes::steer_free), a lost motor's torque is 0 in the plant's
/// input (the controller's command is not changed), a friction drop sets the wheel's
/// VehicleInput::friction_override. A fault counts as detected at the first fault event of the
/// controller's monitor log at or after its at_s (ClosedLoopSummary::injected_faults).
///
/// Metrics (ClosedLoopSummary, on top of the RunSummary of every run, metrics.h):
///   cross-track error: the locator (eq. 4.15–4.20) on the TRUE CoG position, at every controller
///   sample (not what a noisy sensor shows); body-angle error: the controller's e (eq. 4.33);
///   final position error: |CoG − goal| at the end; cones_hit (ISO 3888-2 only): see
///   CountConesHit.

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "omnisteer/motion_control/motion_controller.h"
#include "omnisteer/plant/road/road.h"
#include "omnisteer/plant/vehicle_model.h"
#include "omnisteer/sim/faults.h"
#include "omnisteer/sim/open_loop.h"
#include "omnisteer/sim/metrics.h"
#include "omnisteer/sim/run_loop.h"
#include "omnisteer/sim/sensors.h"
#include "omnisteer/sim/summary.h"
#include "omnisteer/trajectory/feasibility.h"
#include "omnisteer/trajectory/generators.h"
#include "omnisteer/trajectory/reference_table.h"
#include "omnisteer/trajectory/speed_profile.h"

namespace omnisteer::sim {

/// The vehicle's footprint for the cone check: a rectangle in B around the CoG.
struct Footprint {
  double front = 0.0;  ///< x of the front edge [m]
  double rear = 0.0;   ///< x of the rear edge [m] (negative)
  double left = 0.0;   ///< y of the left edge [m]
  double right = 0.0;  ///< y of the right edge [m] (negative)
};

/// The footprint from the wheel positions: max/min wheel x ± tyre radius, max/min wheel y ±
/// half the tyre width (the wheels are the outermost parts of the thesis robot, Fig. 3.5).
[[nodiscard]] Footprint VehicleFootprint(const plant::VehicleParams& vehicle);

/// `base` with the wheels of `vehicle`: their positions and names, and the steering stops of
/// the first wheel (the layout has one range for all); the rest of `base` (wheel radius, hold
/// speed) as it is. The controller and the feasibility check see the vehicle through this.
[[nodiscard]] WheelLayout VehicleLayout(const plant::VehicleParams& vehicle, WheelLayout base);

/// The vehicle as the feasibility check sees it (VehicleLimits), from the model `vehicle`
/// on `road`: its mass, CoG height, gravity, motor (torque–speed curve, gear,
/// efficiency, regeneration), brake and air drag; the wheel radius Re of the tyre at the mean
/// static deflection (as the motion controller's layout has it); Σ over the wheels of the spin
/// inertia with the reflected rotor; the tyre's rolling-resistance arm R0·QSY1·LMY and peak
/// friction PDX1·LMUX, PDY1·LMUY; the road's μ, read at each contact point unless the road is
/// uniform (Road::IsUniform). `road` is kept by the result.
[[nodiscard]] VehicleLimits VehicleLimitsOf(const plant::VehicleModel& vehicle,
                                            std::shared_ptr<const plant::Road> road);

/// A commanded body twist instead of a reference (the thesis's steering-angle and wheel-speed
/// tests, §4.4.1–4.4.2): the motion controller alone (motion_control::StepTwist). The CoG velocity has
/// magnitude `speed` and direction `direction` in B (0 = along body x), the body turns at
/// `yaw_rate`; `speed` passes a PT1 of `speed_filter` [s] first (0: none, a step stays a step —
/// the thesis's "unverzögerter Drehzahlsprung").
struct TwistCommandSpec {
  ProfileSpec speed;          ///< [m/s]
  ProfileSpec direction;      ///< [rad]
  ProfileSpec yaw_rate;       ///< [rad/s]
  double speed_filter = 0.0;  ///< [s]
};

/// Everything a closed-loop run needs besides the plant (allocates; the loop does not).
struct ClosedLoopSpec {
  ReferenceTable table;                     ///< the reference (matrix M); empty with `command`
  /// the fastest speed profile the table was built with (`trajectory.speed_profile: fastest`);
  /// no samples with the given speeds
  SpeedProfile speed_profile;
  std::optional<TwistCommandSpec> command;  ///< set: follow this twist, no path tracking
  motion_control::MotionControllerParams controller;
  SensorParams sensors;
  double goal_tolerance = 0.1;        ///< [m], see the file comment
  std::optional<Iso3888Track> track;  ///< ISO 3888-2 cone track (cones_hit)
  std::vector<FaultSpec> faults;      ///< injected by the loop (faults.h), at most kMaxFaults
};

/// Summary of a closed-loop run.
struct ClosedLoopSummary {
  RunSummary run;  ///< the open-loop metrics (accelerations, wheel loads, torques, …)
  /// false for a commanded twist: no reference, so the cross-track, body-angle and goal metrics
  /// do not apply (written as null)
  bool tracking = true;
  Termination termination = Termination::kDuration;  ///< one of the closed loop's (file comment)
  std::string termination_detail;
  double max_abs_cross_track_error_m = 0.0;
  double rms_cross_track_error_m = 0.0;
  double final_position_error_m = 0.0;
  double max_abs_body_angle_error_rad = 0.0;
  double max_abs_drive_torque_command_nm = 0.0;  ///< at the wheel [N m]
  int cones_hit = -1;                            ///< −1 when the scenario has no cone track
  /// [s], NaN (JSON null) when the goal was not reached
  double time_to_goal_s = std::numeric_limits<double>::quiet_NaN();
  std::vector<motion_control::MonitorEvent> monitor_events;
  long long monitor_events_dropped = 0;
  std::vector<InjectedFault> injected_faults;  ///< one per ClosedLoopSpec::faults, in its order
};

/// The setup of one run.
struct ClosedLoopSetup {
  std::string name = "closed_loop";
  plant::VehicleModel vehicle;
  std::shared_ptr<const plant::Road> road;
  plant::VehicleState initial_state;
  ClosedLoopSpec spec;
  motion_control::MotionControllerModel controller;
  double duration = 10.0;
  double plant_step = 0.001;
  long long tick_count = 0;
  long long controller_every = 5;  ///< plant ticks per controller period
  long long output_every = 5;      ///< plant ticks per recorded sample
  double wall_time_limit = 0.0;    ///< [s], 0: none
};

/// Whether `step` is a whole multiple (at least 1) of `plant_step` to a relative 1e-6 (the
/// controller period and the output step are counted in plant ticks); false for a step ≤ 0.
[[nodiscard]] bool IsWholeMultiple(double step, double plant_step) noexcept;

/// Builds the setup; the controller's layout is taken from the vehicle (wheel positions, stops,
/// the rolling radius at the static load). Throws InputError on bad input.
[[nodiscard]] ClosedLoopSetup MakeClosedLoopSetup(
    std::string name, const plant::VehicleModel& vehicle, std::shared_ptr<const plant::Road> road,
    const plant::VehicleState& initial_state, ClosedLoopSpec spec, double duration,
    double plant_step, double controller_period, double output_step);

/// The initial state at the table's first user point: yaw ψ₀ − β₀, speed v₀ along the path.
[[nodiscard]] plant::VehicleState InitialStateOnTable(const plant::VehicleModel& vehicle,
                                                      const plant::Road& road,
                                                      const ReferenceTable& table);

/// Runs the closed loop (the run loop of run_loop.h with the motion controller as the driver);
/// `recorder` may be null and receives samples with `RunSample::controller`, `reference` and
/// `cross_track_error` set (RunKind::kClosedLoop).
[[nodiscard]] ClosedLoopSummary RunClosedLoop(const ClosedLoopSetup& setup, Recorder* recorder);

/// Where a cone of an ISO 3888-2 track counts as hit: on its boundary line at y, within
/// x ∈ [x_min, x_max] (the cone ± half the spacing to its nearest neighbour on the same line,
/// clipped to its lane), when the footprint reaches beyond y to the outside of the lane.
struct ConeWindow {
  double x_min = 0.0, x_max = 0.0;  ///< [m]
  double y = 0.0;                   ///< the line through the cone [m]
  bool left = false;                ///< on the lane's left line (outside = larger y)
  bool on_lane = false;             ///< false: the cone stands on no lane line (never counted)
};

/// The windows of every cone of `track`, in the order of track.cones (built once per run).
[[nodiscard]] std::vector<ConeWindow> MakeConeWindows(const Iso3888Track& track);

/// The windows on a lane line in ascending x_min, for the check every plant step: a step looks
/// only at the windows around the footprint (built once per run by `SortConeWindows`).
struct SortedConeWindows {
  std::vector<ConeWindow> windows;  ///< by ascending x_min
  std::vector<std::size_t> cone;    ///< the cone (index in track.cones) of each window
  double max_width = 0.0;           ///< the widest window's x_max − x_min [m]
};

/// `windows` (in cone order, as from MakeConeWindows) sorted, those on no lane line left out.
[[nodiscard]] SortedConeWindows SortConeWindows(const std::vector<ConeWindow>& windows);

/// Cones the footprint at `pose` touches: cone i counts when the footprint reaches across its
/// line within its window. `hit` (one flag per cone) is or-ed; returns the number of flags
/// newly set. Allocation-free.
int CountConesHit(const SortedConeWindows& windows, const Footprint& footprint, const Pose2& pose,
                  std::vector<char>* hit) noexcept;

}  // namespace omnisteer::sim
