# Design study 2b (thesis §3.2.2, Fig. 3.14): as 2a with half the mass (148.05 kg; the thesis
# says "half (150 kg)"). The inertia tensor is halved entry by entry: the same geometry with
# half the density everywhere, so the radii of gyration and the CoG height stay the same.
# The tyre (FNOMIN 726 N) is unchanged. Thesis: a brief lift-off of a wheel (rear right).
name: rough_road_c_half_mass
description: "50 km/h on an ISO 8608 class C road, 148 kg (thesis 3.2.2)"
duration: 15
plant_step: 0.001
output_step: 0.005
seed: 1
vehicle:
  mass: 148.045
  inertia: {ixx: 67.010071, iyy: 154.459768, izz: 151.331818, ixy: 0, ixz: 18.780266, iyz: 0}
road:
  type: iso8608
  class: C
  length_m: 300
  x_start: -10
initial: {x: -12, y: 0, yaw_deg: 0, speed_kmh: 50}   # on the flat lead-in before the profile
inputs:
  drive:
    type: speed_servo
    speed_kmh: 50
  steer:
    layout: front_ackermann
    angle_deg: 0
