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
goal_tolerance: 0.1
