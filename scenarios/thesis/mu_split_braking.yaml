# μ-split braking (thesis §4.4.4, Fig. 4.50-4.55): accelerate to just under 30 km/h, cruise, then
# brake on a road with μ = 1.0 on the left and 0.5 on the right (the right wheels, fr and rr, run
# on the wet side). The unequal longitudinal forces yaw the body; the body-angle controller turns
# it back while the robot comes to a stop. The thesis braked at 0.7 g; here the reference brakes
# at 0.45 g: the four wheel-speed loops share the motor torque equally, so the wheels on the
# μ = 0.5 side limit the deceleration to about 0.5 g (docs/closed_loop.md, "Where the results
# differ from the thesis").
name: mu_split_braking
description: "mu-split braking from 29 km/h at 0.45 g (thesis 0.7 g), mu 1.0 left / 0.5 right (thesis 4.4.4)"
duration: 40
plant_step: 0.001
output_step: 0.005
road:
  friction: {mu_left: 1.0, mu_right: 0.5, split_y: 0}
trajectory:
  generator: mu_split_braking
  mode: car
  speed_kmh: 29
  deceleration_g: 0.45
controller:
  period_s: 0.005
goal_tolerance: 0.1
