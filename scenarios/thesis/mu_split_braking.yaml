# μ-split braking (thesis §4.4.4, Fig. 4.50-4.55): accelerate to just under 30 km/h, cruise, then
# brake at 0.7 g on a road with μ = 1.0 on the left and 0.5 on the right (the right wheels, fr and
# rr, run on the wet side). Each wheel brakes at its own friction: the drive allocation splits the
# braking by load and by each wheel's friction estimate, which falls when the wheel slips. The
# unequal brake forces yaw the body; the body-angle controller steers it back while the robot
# comes to a stop. 0.7 g is about the most this robot can brake here: its motors give at most
# 147 N m at a wheel, and with μ 0.5 under the right wheels that is about 0.65 g; the speed
# target's braking curve begins the braking early enough to stop at the goal (docs/closed_loop.md,
# "Where the results differ from the thesis").
name: mu_split_braking
description: "mu-split braking from 29 km/h, 0.7 g asked, mu 1.0 left / 0.5 right (thesis 4.4.4)"
duration: 40
plant_step: 0.001
output_step: 0.005
road:
  friction: {mu_left: 1.0, mu_right: 0.5, split_y: 0}
trajectory:
  generator: mu_split_braking
  mode: car
  speed_kmh: 29
  deceleration_g: 0.7
controller:
  period_s: 0.005
goal_tolerance: 0.1
