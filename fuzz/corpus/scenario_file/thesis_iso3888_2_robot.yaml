# ISO 3888-2 double lane change (obstacle avoidance), robot mode, 30 km/h (§4.4.7).
# The cone track is computed from the vehicle width (wheel track + tyre width) per ISO 3888-2;
# the body yaw stays constant (crab motion), all four wheels show the same steering angle.
# Controller: Tab. B.1-B.3 except the keys below (docs/closed_loop.md, "Tuning").
name: iso3888_2_robot
description: "ISO 3888-2 double lane change, robot mode, 30 km/h"
duration: 30
plant_step: 0.001
output_step: 0.01
trajectory:
  generator: iso3888_2
  speed_kmh: 30
  start_speed_kmh: 30
  entry_length: 20
  exit_length: 25
  mode: robot
controller:
  period_s: 0.005
  steering_law: equivalent_control
  look_ahead_points: 80      # thesis 250: 10.4 m at 30 km/h cuts the lane change (cones hit)
  epsilon: 0.1               # thesis 0.01: the yaw loop oscillates at low speed before the goal
  steering:
    p: 20                    # thesis 1: sliding surface e-time-constant 1 s -> 50 ms
    U_s: 100                 # thesis 0.409: lambda = 10, W = 110
  wheel:
    P_motion: 10             # thesis 2
    I_motion: 25             # thesis 0.5: the integral wound up in braking, the robot rolled back
goal_tolerance: 0.1
