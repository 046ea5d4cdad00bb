# Design study 2a (thesis §3.2.2, Fig. 3.13): top speed on an ISO 8608 class C road, standard
# mass (296.09 kg). No suspension: only the tyres' vertical spring and damper.
# The drive holds 50 km/h with the wheel-speed servo; steering straight (front Ackermann, rear
# locked). Thesis: no wheel lifts off at the standard mass.
name: rough_road_c_full_mass
description: "50 km/h on an ISO 8608 class C road, 296 kg (thesis 3.2.2)"
duration: 15
plant_step: 0.001
output_step: 0.005
seed: 1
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
